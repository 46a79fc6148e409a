// The paper's set-point trajectories (flight/setpoint_trajectory.hpp): the
// sweep pattern and timing, the cosine profile and its derivative (against
// finite differences), and the roll revolutions.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.hpp"
#include "flight/setpoint_trajectory.hpp"
#include "io/errors.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
namespace {

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

TEST(SetpointTrajectory, OrientationSweepVisitsTheSetpointsInThePapersOrder) {
  const SetpointTrajectory tr(TrajectoryKind::OrientationSweep);
  EXPECT_DOUBLE_EQ(tr.duration_s(), 72.0);
  // Ends of the moves: 0, +yaw, 0, +pitch, 0, +roll, 0, -yaw, 0, -pitch, 0, -roll, 0.
  const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
                                   -Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitX()};
  for (int leg = 0; leg < 6; ++leg) {
    const double t_out = (2 * leg + 1) * 6.0, t_back = (2 * leg + 2) * 6.0;
    EXPECT_NEAR(angle_between(tr.at(t_back).orientation, Eigen::Quaterniond::Identity()), 0.0, 1e-9) << leg;
    const Setpoint sp = tr.at(t_out);
    EXPECT_NEAR(angle_between(sp.orientation, Eigen::Quaterniond::Identity()), kPi, 1e-9) << leg;
    // halfway out: 90 degrees about the leg's axis, positive or negative
    const Setpoint half = tr.at(t_out - 3.0);
    const Eigen::AngleAxisd aa(half.orientation);
    EXPECT_NEAR(aa.angle(), kPi / 2, 1e-9);
    EXPECT_NEAR(aa.axis().dot(axes[leg]), 1.0, 1e-9) << leg;
    EXPECT_NEAR(sp.position_m.norm(), 0.0, 0.0);
  }
}

TEST(SetpointTrajectory, CosineProfileHasZeroRateAtTheEndsAndPeakRateInTheMiddle) {
  const SetpointTrajectory tr(TrajectoryKind::OrientationSweep);
  // peak of (1 - cos(pi t / T)) / 2 * pi rad: pi^2 / (2 T)
  const double peak = kPi * kPi / (2 * 6.0);
  EXPECT_NEAR(tr.at(3.0).angular_velocity_rad_s.norm(), peak, 1e-9);
  EXPECT_NEAR(tr.at(6.0).angular_velocity_rad_s.norm(), 0.0, 1e-9);
  EXPECT_NEAR(tr.at(12.0).angular_velocity_rad_s.norm(), 0.0, 1e-9);
  // angular velocity against a finite difference of the orientation
  for (double t : {1.0, 4.2, 8.5, 15.1, 33.3, 50.0, 70.5}) {
    const double h = 1e-5;
    const Eigen::Quaterniond dq = tr.at(t + h).orientation * tr.at(t - h).orientation.inverse();
    const Eigen::AngleAxisd aa(dq);
    const Eigen::Vector3d w_fd = aa.axis() * aa.angle() / (2 * h);
    EXPECT_LT((w_fd - tr.at(t).angular_velocity_rad_s).norm(), 1e-5) << t;
  }
}

TEST(SetpointTrajectory, PositionSweepMovesHalfAMetreAlongXYZ) {
  SetpointTrajectoryOptions o;
  o.origin_m = Eigen::Vector3d(1, 2, 3);
  o.rest_s = 2.0;
  const SetpointTrajectory tr(TrajectoryKind::PositionSweep, o);
  EXPECT_DOUBLE_EQ(tr.duration_s(), 76.0);
  const Eigen::Vector3d ends[6] = {{0.5, 0, 0}, {0, 0.5, 0}, {0, 0, 0.5}, {-0.5, 0, 0}, {0, -0.5, 0}, {0, 0, -0.5}};
  for (int leg = 0; leg < 6; ++leg) {
    const Setpoint out = tr.at(2.0 + (2 * leg + 1) * 6.0);
    EXPECT_LT((out.position_m - o.origin_m - ends[leg]).norm(), 1e-12) << leg;
    EXPECT_LT((tr.at(2.0 + (2 * leg + 2) * 6.0).position_m - o.origin_m).norm(), 1e-12);
    EXPECT_NEAR(angle_between(out.orientation, Eigen::Quaterniond::Identity()), 0.0, 1e-12);
  }
  EXPECT_LT((tr.at(1.0).position_m - o.origin_m).norm(), 1e-12);  // resting
  const double h = 1e-6, t = 2.0 + 6.0 * 4 + 1.7;
  const Eigen::Vector3d v_fd = (tr.at(t + h).position_m - tr.at(t - h).position_m) / (2 * h);
  EXPECT_LT((v_fd - tr.at(t).velocity_m_s).norm(), 1e-6);
}

TEST(SetpointTrajectory, TenRollRevolutionsAtEightSecondsEach) {
  const SetpointTrajectory tr(TrajectoryKind::RollRevolutions);
  EXPECT_DOUBLE_EQ(tr.duration_s(), 88.0);  // (10 + 1) * 8: ramps of half a revolution at each end
  EXPECT_NEAR(tr.at(tr.duration_s()).rpy_deg(0), 3600.0, 1e-9);
  EXPECT_NEAR(tr.at(8.0).rpy_deg(0), 180.0, 1e-9);                     // end of the ramp
  EXPECT_NEAR(tr.at(40.0).angular_velocity_rad_s.x(), 2 * kPi / 8, 1e-12);  // full rate
  EXPECT_NEAR(tr.at(40.0).rpy_deg(0) - tr.at(32.0).rpy_deg(0), 360.0, 1e-9);  // one revolution per 8 s
  EXPECT_NEAR(tr.at(0.0).angular_velocity_rad_s.norm(), 0.0, 1e-12);
  EXPECT_NEAR(tr.at(88.0).angular_velocity_rad_s.norm(), 0.0, 1e-12);
  for (double t : {3.0, 8.0, 50.0, 85.0}) {
    const double h = 1e-6;
    const double fd = deg2rad(tr.at(t + h).rpy_deg(0) - tr.at(t - h).rpy_deg(0)) / (2 * h);
    EXPECT_NEAR(fd, tr.at(t).angular_velocity_rad_s.x(), 1e-6) << t;
  }
}

TEST(SetpointTrajectory, NamesParseAndBadOptionsAreInputErrors) {
  EXPECT_EQ(parse_trajectory_kind("orientation-sweep"), TrajectoryKind::OrientationSweep);
  EXPECT_EQ(parse_trajectory_kind("position-sweep"), TrajectoryKind::PositionSweep);
  EXPECT_EQ(parse_trajectory_kind("roll-revolutions"), TrajectoryKind::RollRevolutions);
  EXPECT_THROW(parse_trajectory_kind("loop"), InputError);
  SetpointTrajectoryOptions o;
  o.move_s = 0;
  EXPECT_THROW(SetpointTrajectory(TrajectoryKind::OrientationSweep, o), InputError);
}

}  // namespace
}  // namespace momav
