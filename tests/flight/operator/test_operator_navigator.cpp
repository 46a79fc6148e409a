// Stick set-points: the reference's ranges, and the velocity and
// acceleration limits of the set-point (checked on the produced motion).
#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.hpp"
#include "flight/operator/operator_navigator.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::flight;

namespace {
RadioFrame sticks(double x, double y, double z, double yaw, double pitch, double roll, double run = 0,
                  double select = 0.5) {
  RadioFrame f;
  f.value.fill(0.5);
  f.value[2] = x;
  f.value[1] = y;
  f.value[0] = z;
  f.value[12] = yaw;
  f.value[15] = pitch;
  f.value[13] = roll;
  f.value[11] = run;
  f.value[10] = select;
  f.value[9] = 1;
  return f;
}
}  // namespace

TEST(StickNavigator, StickRangesOfTheReference) {
  RemoteConfig c;
  RemoteInput in(c);
  StickNavigator nav(c);
  in.on_frame(0, sticks(0, 0, 0, 0, 0, 0));
  Eigen::Vector3d p, rpy;
  nav.stick_targets(in, p, rpy);
  EXPECT_DOUBLE_EQ(p.x(), -1.0);
  EXPECT_DOUBLE_EQ(p.y(), 1.0);
  EXPECT_DOUBLE_EQ(p.z(), -0.15);
  EXPECT_NEAR(rad2deg(rpy[2]), 90, 1e-9);   // yaw
  EXPECT_NEAR(rad2deg(rpy[1]), 90, 1e-9);   // pitch
  EXPECT_NEAR(rad2deg(rpy[0]), -90, 1e-9);  // roll
  RemoteInput in2(c);
  in2.on_frame(0, sticks(1, 1, 1, 1, 1, 1));
  nav.stick_targets(in2, p, rpy);
  EXPECT_DOUBLE_EQ(p.x(), 1.0);
  EXPECT_DOUBLE_EQ(p.y(), -1.0);
  EXPECT_DOUBLE_EQ(p.z(), 0.8);
  EXPECT_NEAR(rad2deg(rpy[2]), -90, 1e-9);
  EXPECT_NEAR(rad2deg(rpy[0]), 90, 1e-9);
}

TEST(StickNavigator, SetpointKeepsVelocityAndAccelerationLimits) {
  RemoteConfig c;
  RemoteInput in(c);
  StickNavigator nav(c);
  in.on_frame(0, sticks(0.5, 0.5, 0.0, 0.5, 0.5, 0.5));
  nav.reset(in);
  EXPECT_NEAR(nav.setpoint().position_m.z(), -0.15, 1e-12);
  // Full stick step: z to 0.8 m, x to 1 m, yaw to -90 deg (the smoothing settles within ~0.3 s).
  const double dt = 0.004;
  double vmax = 0, amax = 0, wmax = 0, prev_vz = 0, prev_wz = 0;
  double t_reach = -1;
  for (int k = 1; k <= 2500; ++k) {
    in.on_frame(k * dt, sticks(1.0, 0.5, 1.0, 1.0, 0.5, 0.5));
    nav.update(dt, in);
    const Setpoint& s = nav.setpoint();
    vmax = std::max(vmax, s.velocity_m_s.cwiseAbs().maxCoeff());
    amax = std::max(amax, std::abs(s.velocity_m_s.z() - prev_vz) / dt);
    wmax = std::max(wmax, std::abs(s.angular_velocity_rad_s.z()));
    EXPECT_LE(std::abs(s.angular_velocity_rad_s.z() - prev_wz) / dt, 0.785 + 1e-6);
    prev_vz = s.velocity_m_s.z();
    prev_wz = s.angular_velocity_rad_s.z();
    if (t_reach < 0 && std::abs(s.position_m.z() - 0.8) < 1e-3) t_reach = k * dt;
  }
  EXPECT_LE(vmax, 1.0 + 1e-9);
  EXPECT_LE(amax, 0.5 + 1e-6);
  EXPECT_LE(wmax, 1.571 + 1e-9);
  EXPECT_NEAR(nav.setpoint().position_m.z(), 0.8, 1e-6);
  EXPECT_NEAR(nav.setpoint().position_m.x(), 1.0, 1e-6);
  EXPECT_NEAR(rad2deg(euler_zyx(nav.setpoint().orientation.toRotationMatrix())[2]), -90, 1e-3);
  // 0.95 m with |a| <= 0.5 and |v| <= 1: about the bang-bang time 2 sqrt(0.95 / 0.5) = 2.76 s
  // (within 1 mm of the target: 0.06 s less).
  EXPECT_GE(t_reach, 2 * std::sqrt(0.95 / 0.5) - 0.1);
  EXPECT_LE(t_reach, 2 * std::sqrt(0.95 / 0.5) + 0.6);  // plus the input smoothing and braking slack
}

TEST(StickNavigator, RunSwitchStartsTheSelectedTrajectoryFromTheCurrentSetpoint) {
  RemoteConfig c;
  RemoteInput in(c);
  StickNavigator nav(c);
  const double dt = 0.004;
  in.on_frame(0, sticks(0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0, 0.1));  // select < 0.25: position sweep
  nav.reset(in);
  const Eigen::Vector3d start = nav.setpoint().position_m;
  double max_dx = 0;
  for (int k = 1; k < 4000; ++k) {
    in.on_frame(k * dt, sticks(0.5, 0.5, 0.5, 0.5, 0.5, 0.5, k * dt > 1.0 ? 1 : 0, 0.1));
    nav.update(dt, in);
    if (nav.mode() == StickNavigator::Mode::Trajectory)
      max_dx = std::max(max_dx, std::abs(nav.setpoint().position_m.x() - start.x()));
  }
  EXPECT_EQ(nav.running_kind(), TrajectoryKind::PositionSweep);
  EXPECT_NEAR(max_dx, 0.5, 1e-3);  // 0.5 m steps about the current set-point
  // Lowering the switch hands back to the sticks.
  for (int k = 0; k < 10; ++k) {
    in.on_frame(20 + k * dt, sticks(0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0, 0.1));
    nav.update(dt, in);
  }
  EXPECT_EQ(nav.mode(), StickNavigator::Mode::Sticks);
}
