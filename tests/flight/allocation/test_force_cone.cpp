// The force cone of the wrench limiter (closed form against geometry and a
// brute-force search) and the SQP allocator's bound on arm set-point steps.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/airframe.hpp"
#include "core/rotation.hpp"
#include "flight/allocation/sqp_allocator.hpp"
#include "flight/allocation/wrench_limiter.hpp"
#include "test_support.hpp"

using namespace momav::core;
using namespace momav::flight;

namespace momav {
namespace {

bool in_cone(const Eigen::Vector3d& F, const Eigen::Vector3d& up, const ForceCone& c, double tol = 1e-9) {
  const double z = F.dot(up);
  return z >= c.min_lift_N - tol && (F - z * up).norm() <= std::tan(c.half_angle_rad) * z + tol;
}

TEST(ForceCone, HalfAngleIsTheOctahedralArmAxesAngleLessTheMargin) {
  const Airframe af = load_airframe(test::geometry("momav"));
  // MOMAV's six axes are the octahedron's: acos(1 / sqrt 3) = 54.7356 deg from the body z axis.
  const double g = std::acos(1.0 / std::sqrt(3.0));
  EXPECT_NEAR(force_cone_half_angle(af, 0.0), g, 1e-5);
  EXPECT_NEAR(force_cone_half_angle(af, deg2rad(10)), g - deg2rad(10), 1e-5);
}

TEST(ForceCone, ProjectionClosedForms) {
  ForceCone c;
  c.half_angle_rad = deg2rad(45);
  c.min_lift_N = 5;
  const Eigen::Vector3d up(0, 0, 1);
  // Inside: unchanged.
  const Eigen::Vector3d in(3, -2, 20);
  EXPECT_EQ(project_into_force_cone(in, up, c), in);
  // Straight down: the bottom of the set, f_min up.
  EXPECT_TRUE(project_into_force_cone(Eigen::Vector3d(0, 0, -30), up, c).isApprox(Eigen::Vector3d(0, 0, 5)));
  // Far sideways at 45 deg: onto the cone's side, the foot of the perpendicular on the ray (1, 0, 1)/sqrt 2:
  // t = (h + z) / sqrt 2, P = t (1, 0, 1) / sqrt 2 = ((h + z) / 2, 0, (h + z) / 2).
  const Eigen::Vector3d side(20, 0, 6);
  EXPECT_TRUE(project_into_force_cone(side, up, c).isApprox(Eigen::Vector3d(13, 0, 13), 1e-12));
  // Sideways and down: the corner (f_min tan 45, f_min) when the side's foot lies below f_min.
  EXPECT_TRUE(project_into_force_cone(Eigen::Vector3d(6, 0, -20), up, c).isApprox(Eigen::Vector3d(5, 0, 5), 1e-12));
  // Below f_min inside the angle: straight up to f_min (h kept).
  EXPECT_TRUE(project_into_force_cone(Eigen::Vector3d(1, 2, 1), up, c).isApprox(Eigen::Vector3d(1, 2, 5), 1e-12));
}

TEST(ForceCone, ProjectionIsTheNearestPointOfTheSetForAnyUp) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 15);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 300; ++trial) {
    ForceCone c;
    c.half_angle_rad = deg2rad(10 + 70 * u(rng));
    c.min_lift_N = 10 * u(rng);
    const Eigen::Vector3d up = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    const Eigen::Vector3d F(n(rng), n(rng), n(rng));
    const Eigen::Vector3d P = project_into_force_cone(F, up, c);
    ASSERT_TRUE(in_cone(P, up, c, 1e-9)) << trial;
    // Brute force over the set (random points of C): none is nearer than P.
    const double d = (F - P).norm();
    const Eigen::Vector3d e1 = up.unitOrthogonal(), e2 = up.cross(e1);
    for (int k = 0; k < 4000; ++k) {
      const double z = c.min_lift_N + 60 * u(rng);
      const double r = std::tan(c.half_angle_rad) * z * std::sqrt(u(rng)), phi = 2 * kPi * u(rng);
      const Eigen::Vector3d Q = z * up + r * (std::cos(phi) * e1 + std::sin(phi) * e2);
      ASSERT_GE((F - Q).norm(), d - 1e-9) << trial;
    }
    if (in_cone(F, up, c, 0)) {
      EXPECT_EQ(P, F);
    }
  }
}

TEST(ForceCone, TheAllocatorNeverReceivesADownwardForce) {
  const Airframe af = load_airframe(test::geometry("momav"));
  SqpAllocator alloc(af, AllocatorSettings{});
  const double mg = *af.mass_kg * af.gravity_m_s2;
  AllocatorInput in;
  in.orientation = quaternion_zyx(0.3, -0.2, 1.0);
  in.force_world_N = Eigen::Vector3d(0, 0, mg);
  alloc.allocate(in);
  in.force_world_N = Eigen::Vector3d(2, 0, -6);  // what a 0.3 m step down asked of the PID
  const AllocatorOutput& out = alloc.allocate(in);
  EXPECT_TRUE(out.wrench_limited);
  EXPECT_GE(alloc.stats().cone_projected, 1);
  // The force produced, in the world frame, lies within the cone (not down, not sideways).
  const Wrench w = alloc.model().wrench(out.throttle, out.arm_angle_rad);
  const Eigen::Vector3d F = in.orientation * Eigen::Vector3d(w.head<3>());
  ForceCone c;
  c.half_angle_rad = force_cone_half_angle(af, deg2rad(AllocatorSettings{}.force_cone_margin_deg));
  c.min_lift_N = AllocatorSettings{}.force_cone_min_lift * mg;
  EXPECT_TRUE(in_cone(F, Eigen::Vector3d::UnitZ(), c, 1e-2)) << F.transpose();
  for (int i = 0; i < af.arm_count(); ++i) {
    EXPECT_GE(out.throttle[i], 0.0);
    EXPECT_LE(out.throttle[i], 1.0);
  }
}

TEST(ArmStepBound, ArmSetpointsNeverMoveFurtherPerTickThanTheArmCanFollow) {
  const Airframe af = load_airframe(test::geometry("momav"));
  const AllocatorSettings s;
  SqpAllocator alloc(af, s);
  const double mg = *af.mass_kg * af.gravity_m_s2, dt = 0.004;
  const double bound = s.arm_max_speed_rad_s * dt + s.arm_step_margin_rad;
  // Armed with the arms at rest (0): the hover angles are up to ~1 rad away.
  alloc.reset(ArmVector::Zero(af.arm_count()));
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1);
  ArmVector prev = ArmVector::Zero(af.arm_count());
  long bounded = 0;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int k = 0; k < 5000; ++k) {
    AllocatorInput in;
    // Every 250 ticks the orientation jumps by up to 90 deg, and the wrench is noisy: both ask arms to turn far.
    if (k % 250 == 0 && k > 0) q = (q * quaternion_zyx(1.5 * n(rng), 1.5 * n(rng), 1.5 * n(rng))).normalized();
    in.orientation = q;
    in.force_world_N = Eigen::Vector3d(3 * n(rng), 3 * n(rng), mg + 3 * n(rng));
    in.torque_world_Nm = Eigen::Vector3d(0.2 * n(rng), 0.2 * n(rng), 0.2 * n(rng));
    in.dt_s = dt;
    const AllocatorOutput& out = alloc.allocate(in);
    ASSERT_FALSE(out.fault) << k;
    for (int i = 0; i < af.arm_count(); ++i) {
      ASSERT_LE(std::abs(out.arm_angle_rad[i] - prev[i]), bound + 1e-12) << "tick " << k << " arm " << i;
      ASSERT_GE(out.throttle[i], 0.0);
      ASSERT_LE(out.throttle[i], 1.0);
    }
    if (out.arm_step_bounded) ++bounded;
    prev = out.arm_angle_rad;
  }
  EXPECT_GT(bounded, 0);  // the start from rest and the jumps did need it
  EXPECT_EQ(alloc.stats().arm_steps_bounded, bounded);
  // Once the arms have caught up, hover is exact again.
  AllocatorInput in;
  in.orientation = q;
  in.force_world_N = Eigen::Vector3d(0, 0, mg);
  for (int k = 0; k < 100; ++k) alloc.allocate(in);
  EXPECT_LT(alloc.last().residual, s.tol_G);
  EXPECT_FALSE(alloc.last().arm_step_bounded);
}

}  // namespace
}  // namespace momav
