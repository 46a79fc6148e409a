// Pose controller limits of the reference: integrals take at least 4 s to
// saturate and run only when enabled; wrench set-points beyond 10 N (except
// -Z) or 1.5 N m are rejected (clamped).
#include <gtest/gtest.h>

#include <cmath>

#include "flight/pose_controller.hpp"

using namespace momav;
using namespace momav::flight;

namespace {
PoseController make() {
  PoseControllerGains g;
  g.position.D = 0;
  g.orientation.D = 0;
  return PoseController(g, 2.5, 9.80665);
}
}  // namespace

TEST(PoseControllerLimits, IntegralTakesFourSecondsToSaturate) {
  PoseController pid = make();
  PoseTarget t;
  t.position_m = Eigen::Vector3d(0.01, 0, 0);  // 10 mm error: small enough to stay within the force limit
  const double dt = 0.004;
  const Eigen::Vector3d p = Eigen::Vector3d::Zero();
  // Rate limit: integral of e at most (limit / I) / 4 s per second -> I * e_eff = 10 N / 4 s = 2.5 N/s;
  // e = 0.01 m gives I e = 2 N/s, below the cap: the integral grows at 2 N/s and saturates at 5 s.
  for (int k = 1; k <= 1500; ++k) {
    pid.update(p, Eigen::Quaterniond::Identity(), t, dt);
    const double time = k * dt;
    EXPECT_NEAR(pid.integral_force().x(), std::min(10.0, 2.0 * time), 1e-9) << time;
  }
  // A large error: capped at 2.5 N/s, so 10 N after exactly 4 s.
  PoseController big = make();
  t.position_m = Eigen::Vector3d(0, 0, 0.5);
  for (int k = 1; k <= 1250; ++k) {
    big.update(p, Eigen::Quaterniond::Identity(), t, dt);
    EXPECT_NEAR(big.integral_force().z(), std::min(10.0, 2.5 * k * dt), 1e-9) << k;
  }
  // Orientation: 0.8 N m in 4 s.
  PoseController ori = make();
  PoseTarget to;
  to.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitX()));
  for (int k = 1; k <= 500; ++k) ori.update(p, Eigen::Quaterniond::Identity(), to, dt);
  EXPECT_NEAR(ori.integral_torque().x(), 0.4, 1e-9);  // 2 s of 0.2 N m/s
}

TEST(PoseControllerLimits, IntegralsOnlyWhenActive) {
  PoseController pid = make();
  PoseTarget t;
  t.position_m = Eigen::Vector3d(0.05, 0, -0.15);
  pid.set_integral_active(false);
  for (int k = 0; k < 1000; ++k) pid.update(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), t, 0.004);
  EXPECT_EQ(pid.integral_force(), Eigen::Vector3d::Zero());
  EXPECT_EQ(pid.integral_torque(), Eigen::Vector3d::Zero());
}

TEST(PoseControllerLimits, WrenchBeyondTheLimitsIsRejected) {
  PoseController pid = make();
  pid.set_integral_active(false);
  PoseTarget t;
  t.position_m = Eigen::Vector3d(0.2, -0.05, -0.5);  // P e = (20, -5, -50) N
  pid.update(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), t, 0.004);
  EXPECT_TRUE(pid.wrench_limited());
  EXPECT_NEAR(pid.force_world().x(), 10.0, 1e-12);
  EXPECT_NEAR(pid.force_world().y(), -5.0, 1e-12);
  EXPECT_NEAR(pid.force_world().z(), 2.5 * 9.80665 - 50.0, 1e-9);  // -Z is not limited
  t.position_m = Eigen::Vector3d(0, 0, 0.2);  // +Z: 20 N -> 10 N above the weight
  pid.update(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), t, 0.004);
  EXPECT_NEAR(pid.force_world().z(), 2.5 * 9.80665 + 10.0, 1e-9);
  PoseTarget r;
  r.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()));  // P e = 1.8 N m
  pid.update(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), r, 0.004);
  EXPECT_TRUE(pid.wrench_limited());
  EXPECT_NEAR(pid.torque_world().y(), 1.5, 1e-12);
  PoseTarget small;
  small.position_m = Eigen::Vector3d(0.05, 0, 0);
  pid.update(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), small, 0.004);
  EXPECT_FALSE(pid.wrench_limited());
  EXPECT_NEAR(pid.force_world().x(), 5.0, 1e-12);
}
