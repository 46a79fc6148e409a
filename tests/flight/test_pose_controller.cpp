#include <gtest/gtest.h>

#include <cmath>

#include "flight/pose_controller.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;

TEST(PoseController, GainsComeFromTheAirframeFile) {
  const PoseControllerGains g = load_pose_controller_gains(test::geometry("momav"));
  EXPECT_DOUBLE_EQ(g.orientation.P, 1.80);
  EXPECT_DOUBLE_EQ(g.orientation.I, 3.60);
  EXPECT_DOUBLE_EQ(g.orientation.D, 0.25);
  EXPECT_DOUBLE_EQ(g.orientation.integral_limit, 0.8);
  EXPECT_DOUBLE_EQ(g.position.P, 100);
  EXPECT_DOUBLE_EQ(g.position.I, 200);
  EXPECT_DOUBLE_EQ(g.position.D, 18);
  EXPECT_DOUBLE_EQ(g.position.integral_limit, 10);
}

TEST(PoseController, ProportionalTermsAndGravityCompensation) {
  PoseControllerGains g;
  g.position = {100, 0, 0, 10};
  g.orientation = {1.8, 0, 0, 0.8};
  PoseController c(g, 2.5, 9.80665);
  PoseTarget t;
  t.position_m = {0.01, -0.02, 0.0};
  t.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()));
  c.update(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), t, 0.004);
  EXPECT_NEAR((c.force_world() - Eigen::Vector3d(1.0, -2.0, 2.5 * 9.80665)).norm(), 0, 1e-9);
  EXPECT_NEAR((c.torque_world() - Eigen::Vector3d(0, 0.18, 0)).norm(), 0, 1e-9);
}

TEST(PoseController, IntegralIsClampedToItsLimit) {
  PoseControllerGains g;
  g.position = {0, 200, 0, 10};
  g.orientation = {0, 3.6, 0, 0.8};
  g.integral_saturation_s = 0;  // the clamp alone (the 4 s rate limit: test_pose_controller_limits.cpp)
  PoseController c(g, 1.0, 0.0);
  PoseTarget t;
  t.position_m = {1.0, 0, 0};
  t.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ()));
  for (int k = 0; k < 250; ++k) c.update(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), t, 0.004);
  EXPECT_NEAR(c.force_world().x(), 10.0, 1e-9);  // 200 * 1 m * 1 s = 200 N, clamped at 10 N
  EXPECT_NEAR(c.torque_world().z(), 0.8, 1e-9);
  // Early on, before the clamp: I * e * t.
  PoseController d(g, 1.0, 0.0);
  for (int k = 0; k < 5; ++k) d.update(Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(), t, 0.004);
  EXPECT_NEAR(d.force_world().x(), 200 * 1.0 * 0.02, 1e-9);
}

TEST(PoseController, DerivativeFromDifferencedPoses) {
  PoseControllerGains g;
  g.position = {0, 0, 18, 10};
  g.orientation = {0, 0, 0.25, 0.8};
  g.derivative_cutoff_hz = 1e6;  // no filtering
  PoseController c(g, 1.0, 0.0);
  PoseTarget t;
  const double dt = 0.004;
  for (int k = 0; k < 10; ++k) {
    const Eigen::Vector3d p(0.5 * k * dt, 0, 0);  // 0.5 m/s along x
    const Eigen::Quaterniond q(Eigen::AngleAxisd(2.0 * k * dt, Eigen::Vector3d::UnitX()));  // 2 rad/s
    c.update(p, q, t, dt);
  }
  EXPECT_NEAR(c.velocity_estimate().x(), 0.5, 1e-9);
  EXPECT_NEAR(c.force_world().x(), -18 * 0.5, 1e-6);
  EXPECT_NEAR(c.angular_velocity_estimate().x(), 2.0, 1e-6);
  EXPECT_NEAR(c.torque_world().x(), -0.25 * 2.0, 1e-6);
}

TEST(PoseController, RotationVectorClosedForm) {
  for (double angle : {0.0, 0.3, 2.0, M_PI - 1e-6}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
    const Eigen::Vector3d v = rotation_vector(Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis)));
    EXPECT_NEAR((v - angle * axis).norm(), 0, 1e-9) << angle;
  }
  // q and -q are the same rotation.
  Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  Eigen::Quaterniond mq(-q.w(), -q.x(), -q.y(), -q.z());
  EXPECT_NEAR((rotation_vector(mq) - Eigen::Vector3d(0, 0, 0.7)).norm(), 0, 1e-9);
}

TEST(PoseController, GainsFromTextKeepDefaultsAndRejectBadValues) {
  const PoseControllerGains g =
      parse_pose_controller_gains("pose_controller:\n  orientation: {P: 2.5}\n  position: {D: 7}\n", "mem.yaml");
  EXPECT_DOUBLE_EQ(g.orientation.P, 2.5);
  EXPECT_DOUBLE_EQ(g.position.D, 7.0);
  EXPECT_DOUBLE_EQ(g.orientation.I, PoseControllerGains{}.orientation.I);  // absent: default
  try {
    parse_pose_controller_gains("pose_controller:\n  position: {P: -1}\n", "mem.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "mem.yaml");
    EXPECT_EQ(e.field(), "pose_controller.position.P");
  }
}
