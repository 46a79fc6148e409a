// The state estimator (flight/pose_input/state_estimator.hpp): the order-2 polynomial
// fit is exact on quadratic motion (also with frames missing and at any
// frame spacing), its noise on the velocity is the least-squares closed form
// sigma^2 [(X^T X)^-1]_11, a repeated frame is not a new measurement, and
// the latency compensation extrapolates along the fit.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "flight/pose_controller.hpp"
#include "flight/pose_input/state_estimator.hpp"

using namespace momav;
using namespace momav::flight;

namespace {
const Eigen::Vector3d kP0(0.1, -0.2, 1.0), kV0(0.3, -0.1, 0.2), kA(0.5, 1.0, -2.0);
const Eigen::Vector3d kW(0.4, -0.7, 1.1);  // constant world angular velocity, rad/s
PoseSample truth(double t) {
  PoseSample s;
  s.position_m = kP0 + kV0 * t + 0.5 * kA * t * t;
  const Eigen::Vector3d r = kW * t;
  s.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(r.norm(), r.normalized())) *
                  Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  s.time_s = t;
  return s;
}
}  // namespace

TEST(StateEstimator, PolynomialFitIsExactOnQuadraticMotionWithMissingFrames) {
  StateEstimatorOptions o;
  o.kind = EstimatorKind::PolynomialFit;
  StateEstimator e(o);
  double t = 1.0;
  for (int k = 0; k < 100; ++k) {
    t += 1.0 / 240;
    if (k % 7 == 3) continue;  // a dropped frame is simply absent
    e.add(truth(t), t + 0.003);
  }
  const PoseSample s = truth(t);
  EXPECT_LT((e.estimate().velocity_m_s - (kV0 + kA * t)).norm(), 1e-9);
  EXPECT_LT((e.estimate().position_m - s.position_m).norm(), 1e-9);
  EXPECT_LT((e.estimate().angular_velocity_rad_s - kW).norm(), 1e-6);
  EXPECT_LT(rotation_vector(e.estimate().orientation * s.orientation.conjugate()).norm(), 1e-9);
  EXPECT_EQ(e.samples(), 24);
}

TEST(StateEstimator, RepeatedFrameIsNotANewMeasurementAndOldFramesAge) {
  StateEstimatorOptions o;
  o.kind = EstimatorKind::PolynomialFit;
  StateEstimator e(o);
  for (int k = 1; k <= 5; ++k) e.add(truth(k / 240.0), k / 240.0);
  EXPECT_EQ(e.samples(), 5);
  e.add(truth(5 / 240.0), 6 / 240.0);  // the same frame again (same frame time)
  EXPECT_EQ(e.samples(), 5);
  e.add(truth(1.0), 1.0);  // after a long gap (an occlusion) the old frames are not used
  EXPECT_EQ(e.samples(), 1);
  EXPECT_EQ(e.estimate().velocity_m_s, Eigen::Vector3d::Zero());
}

TEST(StateEstimator, VelocityNoiseIsTheLeastSquaresClosedForm) {
  StateEstimatorOptions o;
  o.kind = EstimatorKind::PolynomialFit;
  StateEstimator e(o);
  const double sigma = 0.001, h = 1.0 / 240;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, sigma);
  double se = 0;
  int count = 0;
  for (int k = 0; k < 40000; ++k) {
    PoseSample s;
    s.time_s = 1.0 + k * h;
    s.position_m = Eigen::Vector3d(n(rng), n(rng), n(rng));
    e.add(s, s.time_s);
    if (k >= 24 && k % 24 == 0) {  // windows that do not overlap: independent
      se += e.estimate().velocity_m_s.squaredNorm();
      count += 3;
    }
  }
  // var(c1) = sigma^2 [(X^T X)^-1]_11 for X = [1, tau, tau^2], tau = -k h, k = 0..23.
  Eigen::Matrix<double, 24, 3> X;
  for (int k = 0; k < 24; ++k) X.row(k) << 1.0, -k * h, k * h * k * h;
  const double expected = sigma * std::sqrt((X.transpose() * X).inverse()(1, 1));
  EXPECT_NEAR(std::sqrt(se / count), expected, 0.05 * expected);
}

TEST(StateEstimator, LatencyCompensationExtrapolatesAlongTheFit) {
  StateEstimatorOptions o;
  o.kind = EstimatorKind::PolynomialFit;
  o.latency_compensation_s = 0.008;
  StateEstimator e(o);
  double t = 0;
  for (int k = 0; k < 30; ++k) {
    t = k / 240.0;
    e.add(truth(t), t);
  }
  const PoseSample ahead = truth(t + 0.008);
  EXPECT_LT((e.estimate().position_m - ahead.position_m).norm(), 1e-9);
  EXPECT_LT((e.estimate().velocity_m_s - (kV0 + kA * (t + 0.008))).norm(), 1e-9);
  EXPECT_LT(rotation_vector(e.estimate().orientation * ahead.orientation.conjugate()).norm(), 1e-5);
}

TEST(StateEstimator, ParsesItsName) {
  EXPECT_EQ(parse_estimator_kind("polyfit"), EstimatorKind::PolynomialFit);
  EXPECT_EQ(parse_estimator_kind("difference"), EstimatorKind::Difference);
  EXPECT_ANY_THROW(parse_estimator_kind("kalman"));
}
