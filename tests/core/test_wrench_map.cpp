// The actuator effectiveness against the paper's Eq. G written out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/airframe.hpp"
#include "core/wrench_map.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;

TEST(WrenchMap, ActuatorWrenchMatchesPaperEquationG) {
  const Airframe af = load_airframe(test::geometry("momav"));
  const WrenchMap map(af, WrenchMap::Options{true});
  ASSERT_TRUE(map.drag_torque());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0, 1), A(-10, 10);
  for (int trial = 0; trial < 50; ++trial) {
    ArmVector u(6), a(6);
    for (int i = 0; i < 6; ++i) u(i) = U(rng), a(i) = A(rng);
    // Paper: n_i = q(a_i, x_i) z_i (quaternion rotation), f_i = mu u_i n_i,
    // m_i = mu u_i (r_i x n_i) + tau s_i u_i n_i.
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    for (int i = 0; i < 6; ++i) {
      const Arm& arm = af.arms[i];
      const Eigen::Quaterniond q(Eigen::AngleAxisd(a(i), arm.rotation_axis));
      const Eigen::Vector3d n = q * arm.thrust_at_zero;
      F += 13.0 * u(i) * n;
      M += 13.0 * u(i) * arm.position_m.cross(n) + 0.18 * arm.spin * u(i) * n;
    }
    const Wrench w = map.actuator_wrench(u, a);
    EXPECT_LT((w.head<3>() - F).norm(), 1e-12);
    EXPECT_LT((w.tail<3>() - M).norm(), 1e-12);
    // The linear view: force coordinates (mu u cos a, mu u sin a) along (z_i, x_i x z_i).
    DofVector c(12);
    for (int i = 0; i < 6; ++i) c(2 * i) = 13.0 * u(i) * std::cos(a(i)), c(2 * i + 1) = 13.0 * u(i) * std::sin(a(i));
    EXPECT_LT((map.wrench(c) - w).norm(), 1e-12);
    const ArmVector mag = map.thrust_magnitudes(c);
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(mag(i), 13.0 * u(i), 1e-12);
  }
}

TEST(WrenchMap, DragTorqueOnlyWhenAskedFor) {
  const Airframe af = load_airframe(test::geometry("momav"));
  const WrenchMap with(af, WrenchMap::Options{true}), without(af, WrenchMap::Options{false});
  DofVector w = DofVector::Zero(12);
  w(0) = 1.0;  // 1 N along arm 0's z_0
  const Wrench a = with.wrench(w), b = without.wrench(w);
  EXPECT_LT((a.head<3>() - b.head<3>()).norm(), 1e-15);
  // The difference is tau/mu * s_0 * z_0 (s_0 = -1).
  EXPECT_LT((a.tail<3>() - b.tail<3>() - (-0.18 / 13.0) * af.arms[0].thrust_at_zero).norm(), 1e-15);
  // A paper configuration has no motor constants: no drag even if asked.
  const Airframe oct = load_airframe(test::geometry("oct_rot"));
  EXPECT_FALSE(WrenchMap(oct, WrenchMap::Options{true}).drag_torque());
}

TEST(WrenchMap, FixedArmColumnsByHand) {
  // hex_fix arm 0: r = (1, 0, 0), n = (0, -sin 30, cos 30); r x n worked out
  // by hand: (0*cos30 - 0*(-sin30), 0*0 - 1*cos30, 1*(-sin30) - 0*0).
  const Airframe af = load_airframe(test::geometry("hex_fix"));
  const WrenchMap map(af, WrenchMap::Options{false});
  ASSERT_EQ(map.dof(), 6);
  const double c = std::sqrt(3.0) / 2;
  Eigen::Matrix<double, 6, 1> expected;
  expected << 0, -0.5, c, 0, -c, -0.5;
  EXPECT_LT((map.matrix().col(0) - expected).norm(), 1e-12);
  // Arm 3 at (-1, 0, 0), tilted -30 deg about its radial axis (-1, 0, 0):
  // n = (0, -0.5, c) again (both the axis and the angle flip), r x n = (0, c, 0.5).
  expected << 0, -0.5, c, 0, c, 0.5;
  EXPECT_LT((map.matrix().col(3) - expected).norm(), 1e-12);
}
