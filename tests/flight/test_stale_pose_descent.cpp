// The stale-pose descent's rotation (flight/stale_pose_descent.hpp): the estimated rotation braked at
// the angular-deceleration limit, the attitude dead-reckoned. Checked against the closed form of a
// constant deceleration (angle w^2 / (2 alpha), time w / alpha, plus w tau for a first-order torque
// lag) and against an independent rigid-body integration of Euler's equations in the body frame.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "flight/stale_pose_descent.hpp"
#include "io/errors.hpp"

using namespace momav;
using namespace momav::flight;

namespace {

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a * b.conjugate()).angle();
}

StalePoseConfig braking(double alpha, double lag_s) {
  StalePoseConfig c;
  c.angular_deceleration_rad_s2 = alpha;
  c.torque_lag_s = lag_s;
  return c;
}

// Brakes a rotation of w0 (world) from q0 for `seconds`; returns the predicted orientation.
Eigen::Quaterniond brake(StalePoseDescent& d, const Eigen::Quaterniond& q0, const Eigen::Vector3d& w0, double dt,
                         double seconds) {
  d.begin(0.0, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero(), q0, w0, 0.0, 0.0);
  Eigen::Vector3d F, M;
  for (int k = 0; k * dt < seconds; ++k) {
    d.step(dt, F, M);
  }
  return d.orientation();
}

const Eigen::Vector3d kInertia(0.0214, 0.0192, 0.0208);  // geometries/momav.yaml

TEST(StalePoseDescent, ARotationIsBrakedThroughTheClosedFormAngleAndEndsAtRest) {
  const double alpha = 0.785, w = 1.2;
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 0.5, -0.2).normalized();
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, 1, 0).normalized()));
  // No lag: the braking angle is w^2 / (2 alpha) about the rotation's axis, reached after w / alpha.
  StalePoseDescent d(braking(alpha, 1e-5), 2.5, 9.80665, kInertia);
  const double dt = 0.004;
  const Eigen::Quaterniond q_half = brake(d, q0, w * axis, dt, 0.5 * w / alpha);
  EXPECT_NEAR(d.predicted_angular_velocity().norm(), 0.5 * w, 2 * alpha * dt);
  const Eigen::Quaterniond q_end = brake(d, q0, w * axis, dt, 3.0);
  EXPECT_EQ(d.predicted_angular_velocity().norm(), 0.0);
  const Eigen::AngleAxisd turned(q_end * q0.conjugate());
  EXPECT_NEAR(turned.angle(), w * w / (2 * alpha), 1e-3);
  EXPECT_NEAR(std::abs(turned.axis().dot(axis)), 1.0, 1e-9);
  // Half-way in time, three quarters of the angle: w t - alpha t^2 / 2 at t = w / (2 alpha).
  EXPECT_NEAR(angle_between(q_half, q0), 0.75 * w * w / (2 * alpha), 2 * w * dt);
  // A first-order torque lag tau delays the braking by tau on average: w^2 / (2 alpha) + w tau.
  const double tau = 0.03;
  StalePoseDescent lagged(braking(alpha, tau), 2.5, 9.80665, kInertia);
  const Eigen::Quaterniond q_lag = brake(lagged, q0, w * axis, dt, 4.0);
  EXPECT_NEAR(angle_between(q_lag, q0), w * w / (2 * alpha) + w * tau, w * dt);
  EXPECT_EQ(lagged.predicted_angular_velocity().norm(), 0.0);
  // A faster deceleration turns less: 1.2^2 / (2 * 4) = 0.18 rad.
  StalePoseDescent fast(braking(4.0, 1e-5), 2.5, 9.80665, kInertia);
  EXPECT_NEAR(angle_between(brake(fast, q0, w * axis, dt, 2.0), q0), w * w / 8.0, 1e-3);
}

TEST(StalePoseDescent, TheBrakingTorqueTurnsARigidBodyAsPredictedGyroscopicTermIncluded) {
  // An independent integration of Euler's equations in the body frame, J dw_b/dt + w_b x J w_b = M_b,
  // with the torque the descent commands, for a strongly unequal J and a rotation off the principal
  // axes (the gyroscopic term matters): the body must end where the descent predicts, at rest.
  const Eigen::Vector3d J(0.01, 0.02, 0.035);
  StalePoseConfig c = braking(1.5, 1e-5);
  StalePoseDescent d(c, 2.5, 9.80665, J);
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, -1, 0.5).normalized()));
  const Eigen::Vector3d w0_world(0.9, 0.8, 0.6);
  d.begin(0.0, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero(), q0, w0_world, 0.0, 0.0);
  // Body 1 gets the commanded torque; body 2 the same less the gyroscopic term w x (J_w w) of the
  // prediction (what a descent without it would command): only body 1 may end at the prediction.
  Eigen::Quaterniond q[2] = {q0, q0};
  Eigen::Vector3d wb[2] = {q0.conjugate() * w0_world, q0.conjugate() * w0_world};
  const double dt = 0.004;
  const int sub = 40;  // body integration steps per tick
  Eigen::Vector3d F, M;
  for (int k = 0; k < 750; ++k) {
    const Eigen::Vector3d w = d.predicted_angular_velocity();
    const Eigen::Matrix3d R = d.orientation().toRotationMatrix();
    const Eigen::Vector3d gyro = w.cross(R * J.asDiagonal() * R.transpose() * w);
    d.step(dt, F, M);  // M: the world torque for this tick (trim 0: nothing observed)
    for (int b = 0; b < 2; ++b)
      for (int s = 0; s < sub; ++s) {
        const double h = dt / sub;
        const Eigen::Vector3d Mb = q[b].conjugate() * (b == 0 ? M : Eigen::Vector3d(M - gyro));
        const Eigen::Vector3d wdot = (Mb - wb[b].cross(J.cwiseProduct(wb[b]))).cwiseQuotient(J);
        const Eigen::Vector3d w_mid = wb[b] + 0.5 * h * wdot;
        const double a = w_mid.norm() * h;
        if (a > 0) q[b] = (q[b] * Eigen::Quaterniond(Eigen::AngleAxisd(a, w_mid.normalized()))).normalized();
        wb[b] += h * wdot;
      }
  }
  EXPECT_EQ(d.predicted_angular_velocity().norm(), 0.0);
  EXPECT_LT(wb[0].norm(), 0.02);
  EXPECT_LT(angle_between(q[0], d.orientation()), 0.01);
  EXPECT_GT(angle_between(q[1], d.orientation()) + wb[1].norm(), 0.1);
  // Braked about a fixed world axis: the closed-form angle again.
  EXPECT_NEAR(angle_between(d.orientation(), q0), w0_world.squaredNorm() / (2 * 1.5), 1e-3);
}

TEST(StalePoseDescent, ChangesFromTheTrimAreDividedByTheThrustGainAndTheTrimLeavesOutWhatAccelerated) {
  StalePoseConfig c = braking(0.785, 1e-5);
  c.thrust_increment_gain = 2.0;
  c.trim_time_constant_s = 0.5;
  const double m = 2.5, g = 9.80665;
  StalePoseDescent d(c, m, g, kInertia);
  // A drone holding a steady command while it accelerates steadily upwards at 1 m/s^2 for 5 s
  // (10 time constants): the low-passed velocity lags by a tau, so the trim is the command less
  // m a / gain.
  const Eigen::Vector3d F_cmd(0.3, -0.2, 27.0), M_cmd(0.01, 0.02, -0.01);
  const double dt = 0.004;
  for (int k = 0; k <= 1250; ++k)
    d.observe(F_cmd, M_cmd, Eigen::Vector3d(0, 0, 1.0 * k * dt), Eigen::Vector3d::Zero(),
              Eigen::Quaterniond::Identity(), dt);
  d.begin(5.0, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
          Eigen::Vector3d::Zero(), 0.0, 0.0);
  EXPECT_NEAR((d.trim_force() - (F_cmd - Eigen::Vector3d(0, 0, m * 1.0 / 2.0))).norm(), 0.0, 0.01);
  EXPECT_NEAR((d.trim_torque() - M_cmd).norm(), 0.0, 1e-5);
  // Braking the vertical velocity (0 -> -0.2 m/s at 0.5 m/s^2): force = trim + m a / gain.
  Eigen::Vector3d F, M;
  d.step(dt, F, M);
  EXPECT_NEAR(F.z(), d.trim_force().z() - m * 0.5 / 2.0, 1e-9);
}

TEST(StalePoseDescent, AWildEstimateIsClippedAndNonFiniteInputsAreIgnored) {
  StalePoseDescent d(braking(0.785, 0.03), 2.5, 9.80665, kInertia);
  d.begin(0.0, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
          Eigen::Vector3d(50, 0, 0), 0.0, 0.0);
  EXPECT_NEAR(d.predicted_angular_velocity().norm(), 3.0, 1e-12);  // max_angular_velocity_rad_s
  d.begin(0.0, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
          Eigen::Vector3d(NAN, 0, 0), 0.0, 0.0);
  EXPECT_EQ(d.predicted_angular_velocity().norm(), 0.0);
  Eigen::Vector3d F, M;
  for (int k = 0; k < 100; ++k) d.step(0.004, F, M);
  EXPECT_TRUE(F.allFinite());
  EXPECT_TRUE(M.allFinite());
  // Without an inertia the rotation is not braked (the attitude held, the old behaviour).
  StalePoseDescent no_j(braking(0.785, 0.03), 2.5, 9.80665);
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  no_j.begin(0.0, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d::Zero(), q0, Eigen::Vector3d(1, 0, 0), 0.0, 0.0);
  for (int k = 0; k < 100; ++k) no_j.step(0.004, F, M);
  EXPECT_LT(angle_between(no_j.orientation(), q0), 1e-12);
  EXPECT_LT(M.norm(), 1e-12);
}

TEST(StalePoseDescent, TheHoldKeepsTheVelocitiesAndTheDescentStartsFromThePrediction) {
  StalePoseDescent d(braking(0.785, 1e-5), 2.5, 9.80665, kInertia);
  const Eigen::Vector3d w(0, 0.5, 0), v(0.2, 0, 0);
  // A pose 0.03 s old is carried forward: 0.015 rad and 6 mm.
  d.hold(0.0, Eigen::Vector3d(0, 0, 1), v, Eigen::Quaterniond::Identity(), w, 0.03);
  EXPECT_TRUE(d.holding());
  EXPECT_FALSE(d.expired(100.0));  // a hold is never over by itself
  EXPECT_NEAR(d.predicted_position().x(), 0.006, 1e-12);
  EXPECT_NEAR(angle_between(d.orientation(), Eigen::Quaterniond::Identity()), 0.015, 1e-12);
  Eigen::Vector3d F, M;
  for (int k = 0; k < 25; ++k) d.step(0.004, F, M);  // 0.1 s more at constant velocities
  EXPECT_NEAR(angle_between(d.orientation(), Eigen::Quaterniond::Identity()), 0.065, 1e-9);
  EXPECT_NEAR(d.predicted_angular_velocity().y(), 0.5, 1e-12);
  d.descend(0.1, 0.0);
  EXPECT_TRUE(d.descending());
  for (int k = 0; k < 500; ++k) d.step(0.004, F, M);
  EXPECT_NEAR(angle_between(d.orientation(), Eigen::Quaterniond::Identity()), 0.065 + 0.25 / (2 * 0.785), 1e-3);
}

TEST(StalePoseConfig, TheNewNumbersAreReadAndABadOneNamesTheFileAndField) {
  const YAML::Node n = YAML::Load(
      "p: {angular_deceleration_rad_s2: 2.5, torque_lag_s: 0.04, thrust_increment_gain: 1.7, "
      "max_angular_velocity_rad_s: 4, coast_after_s: 0.03}");
  const StalePoseConfig c = parse_stale_pose_section(n["p"], "a.yaml");
  EXPECT_DOUBLE_EQ(c.angular_deceleration_rad_s2, 2.5);
  EXPECT_DOUBLE_EQ(c.torque_lag_s, 0.04);
  EXPECT_DOUBLE_EQ(c.thrust_increment_gain, 1.7);
  EXPECT_DOUBLE_EQ(c.max_angular_velocity_rad_s, 4.0);
  EXPECT_DOUBLE_EQ(c.coast_after_s, 0.03);
  for (const char* bad : {"p: {angular_deceleration_rad_s2: -1}", "p: {torque_lag_s: 0}",
                          "p: {thrust_increment_gain: .nan}", "p: {coast_after_s: fast}"}) {
    try {
      parse_stale_pose_section(YAML::Load(bad)["p"], "a.yaml");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("a.yaml"), std::string::npos) << what;
      EXPECT_NE(what.find("flight.stale_pose."), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

}  // namespace
