// The SQP allocator (flight/allocation/sqp_allocator.hpp): it reaches the optimum of the
// allocation problem (checked against the closed-form least-norm hover
// allocation and by perturbing along the constraint manifold), it satisfies
// the wrench, it falls back and faults as specified, it allocates nothing per
// solve, and along the paper's orientation sweep it keeps the arm speed near
// its bound where the pseudoinverse flips an arm.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/hover_problem.hpp"
#include "core/rotation.hpp"
#include "flight/allocation/allocator_sweep.hpp"
#include "flight/allocation/pinv_allocator.hpp"
#include "flight/allocation/sqp_allocator.hpp"
#include "heap_counter.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
namespace {

class SqpAllocatorTest : public ::testing::TestWithParam<SqpVariant> {
 protected:
  Airframe af = load_airframe(test::geometry("momav"));
  AllocatorSettings settings = load_allocator_settings(test::geometry("momav"));
  double weight() const { return *af.mass_kg * af.gravity_m_s2; }
  AllocatorInput hover(double roll_deg, double pitch_deg, double yaw_deg, double dt = 0.004) const {
    AllocatorInput in;
    in.orientation = quaternion_zyx(deg2rad(roll_deg), deg2rad(pitch_deg), deg2rad(yaw_deg));
    in.force_world_N = Eigen::Vector3d(0, 0, weight());
    in.dt_s = dt;
    return in;
  }
  AllocatorSettings with_variant(AllocatorSettings s) const {
    s.variant = GetParam();
    return s;
  }
  // Repeats solves at a fixed input until the output stops moving.
  static const AllocatorOutput& settle(Allocator& a, const AllocatorInput& in, int max_ticks = 4000) {
    ArmVector prev_u = a.allocate(in).throttle, prev_a = a.last().arm_angle_rad;
    for (int k = 0; k < max_ticks; ++k) {
      const AllocatorOutput& o = a.allocate(in);
      const double change = std::max((o.throttle - prev_u).cwiseAbs().maxCoeff(),
                                     (o.arm_angle_rad - prev_a).cwiseAbs().maxCoeff());
      prev_u = o.throttle;
      prev_a = o.arm_angle_rad;
      if (change < 1e-9) break;
    }
    return a.last();
  }
};

TEST_P(SqpAllocatorTest, SettingsComeFromTheAirframeFile) {
  EXPECT_DOUBLE_EQ(settings.upw, 1.0e4);
  EXPECT_DOUBLE_EQ(settings.upl, 0.05);
  EXPECT_DOUBLE_EQ(settings.aw, 5.0e-6);
  EXPECT_DOUBLE_EQ(settings.aph_rad_s, 3.14);
  EXPECT_EQ(settings.max_iter, 16);
  EXPECT_EQ(settings.max_fail, 4);
}

// Without the lower throttle penalty the steady state is the analysis problem
// (min sum u^2 = sum |f|^2 / mu^2): the closed-form least norm. Start at one
// orientation and settle at another 40 degrees away.
TEST_P(SqpAllocatorTest, SteadyStateIsTheLeastNormHoverOptimum) {
  AllocatorSettings s = with_variant(settings);
  s.lower_band_penalty = false;
  SqpAllocator sqp(af, s);
  const WrenchMap drag(af, {true});
  const HoverProblem hover_problem(drag);
  sqp.allocate(hover(10, 20, 0));
  for (const auto& rpy : {Eigen::Vector3d(50, 20, 0), Eigen::Vector3d(50, -15, 30), Eigen::Vector3d(100, -40, 30)}) {
    const AllocatorInput in = hover(rpy(0), rpy(1), rpy(2));
    const AllocatorOutput& o = settle(sqp, in);
    ASSERT_EQ(o.status, AllocatorStatus::Converged);
    const Wrench t = body_wrench(in);
    const ArmVector f_opt = drag.thrust_magnitudes(hover_problem.least_norm(t));
    for (int i = 0; i < af.arm_count(); ++i)
      EXPECT_NEAR(af.motor.thrust_constant_N * o.throttle(i), f_opt(i), 2e-3) << "arm " << i;
    EXPECT_LT(o.residual, s.tol_G);
  }
}

// With the band as configured the steady state is a constrained optimum: no
// move along the constraint manifold lowers O (at steady state the arm
// velocity term vanishes, O = sum p_u).
TEST_P(SqpAllocatorTest, SteadyStateIsLocallyOptimalOnTheConstraintManifold) {
  SqpAllocator sqp(af, with_variant(settings));
  const AllocatorInput in = hover(0, 35.26, 45);  // the arm-0 axis near vertical: lower band active
  const AllocatorOutput& o = settle(sqp, in);
  ASSERT_EQ(o.status, AllocatorStatus::Converged);
  const AllocationModel& m = sqp.model();
  const Wrench t = body_wrench(in);
  const ArmVector u0 = o.throttle, a0 = o.arm_angle_rad;
  const double O0 = m.objective(u0, a0, a0, in.dt_s);
  std::mt19937 rng(7);
  std::normal_distribution<double> nd(0, 1);
  const int n = af.arm_count();
  for (int trial = 0; trial < 40; ++trial) {
    ArmVector du(n), da(n);
    for (int i = 0; i < n; ++i) {
      du(i) = 0.01 * nd(rng);
      da(i) = 0.05 * nd(rng);
    }
    ArmVector u = u0 + du, a = a0 + da;
    // back onto G = 0 by Gauss-Newton in u (G is linear in u)
    for (int k = 0; k < 20; ++k) {
      ArmJacobian Gu, Ga;
      m.constraint_jacobian(u, a, Gu, Ga);
      const Wrench G = m.constraint(u, a, t);
      u -= Gu.transpose() * (Gu * Gu.transpose()).ldlt().solve(G);
    }
    ASSERT_LT(m.constraint(u, a, t).norm(), 1e-10);
    EXPECT_GE(m.objective(u, a, a, in.dt_s), O0 - 1e-6 * O0) << "trial " << trial;
  }
}

TEST_P(SqpAllocatorTest, MeetsArbitraryWrenchesWithinTolerance) {
  SqpAllocator sqp(af, with_variant(settings));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(-180, 180), f(-4, 4), m(-0.4, 0.4);
  for (int trial = 0; trial < 20; ++trial) {
    AllocatorInput in = hover(ang(rng), ang(rng) / 2, ang(rng));
    in.force_world_N += Eigen::Vector3d(f(rng), f(rng), f(rng));
    in.torque_world_Nm = Eigen::Vector3d(m(rng), m(rng), m(rng));
    const AllocatorOutput& o = sqp.solve_once(in);
    EXPECT_EQ(o.status, AllocatorStatus::Converged);
    EXPECT_LT(o.residual, settings.tol_G * 1.01);
    EXPECT_GE(o.throttle.minCoeff(), 0.0);
    EXPECT_LE(o.throttle.maxCoeff(), 1.0);
    // the residual is the physical wrench error, recomputed independently
    const WrenchMap drag(af, {true});
    EXPECT_NEAR((drag.actuator_wrench(o.throttle, o.arm_angle_rad) - body_wrench(in)).norm(), o.residual, 1e-9);
  }
}

TEST_P(SqpAllocatorTest, NoHeapAllocationPerSolve) {
  SqpAllocator sqp(af, with_variant(settings));
  PinvAllocator pinv(af, settings);
  sqp.allocate(hover(0, 0, 0));
  pinv.allocate(hover(0, 0, 0));
  const long before = test::heap_allocations();
  for (int k = 0; k < 200; ++k) {
    sqp.allocate(hover(k, 0.5 * k, 0));
    pinv.allocate(hover(k, 0.5 * k, 0));
  }
  sqp.solve_once(hover(90, 0, 0));
  EXPECT_EQ(test::heap_allocations() - before, 0);
}

// A request beyond the motors' capacity (6 x 13 N < 300 N) is brought back
// inside (torque kept, the force scaled back towards hover): a valid
// allocation, no fallback, no fault. Only when even hovering is out of reach
// (a 100 kg airframe: 981 N) is the wrench unproducible: every solve fails, is
// answered by the (clamped) pseudoinverse, and after max_fail consecutive
// failures the throttles are cut.
TEST_P(SqpAllocatorTest, FailedSolvesFallBackThenFaultAfterMaxFail) {
  const AllocatorSettings s = with_variant(settings);
  {
    SqpAllocator sqp(af, s);
    EXPECT_EQ(sqp.allocate(hover(0, 0, 0)).status, AllocatorStatus::Converged);
    AllocatorInput too_much = hover(0, 0, 0);
    too_much.force_world_N.z() = 300.0;
    for (int k = 0; k < 3 * s.max_fail; ++k) {
      const AllocatorOutput& o = sqp.allocate(too_much);
      EXPECT_FALSE(o.fault);
      EXPECT_TRUE(o.wrench_limited);
      EXPECT_LE(o.throttle.maxCoeff(), 1.0);
      // At most the motors' 6 x 13 N, at least well above hover.
      const WrenchMap drag(af, {true});
      const Wrench w = drag.actuator_wrench(o.throttle, o.arm_angle_rad);
      EXPECT_LE(w.head<3>().norm(), 6 * 13.0 + 1e-6);
      EXPECT_GT(w.z(), 1.5 * weight());
      EXPECT_LT(w.tail<3>().norm(), 0.01);  // the torque (0) is kept
    }
    EXPECT_EQ(sqp.stats().faults, 0);
  }
  Airframe heavy = af;
  heavy.mass_kg = 100.0;
  SqpAllocator sqp(heavy, s);
  PinvAllocator pinv(heavy, s);
  EXPECT_EQ(sqp.allocate(hover(0, 0, 0)).status, AllocatorStatus::Converged);
  pinv.allocate(hover(0, 0, 0));
  AllocatorInput too_much = hover(0, 0, 0);
  too_much.force_world_N.z() = 981.0;
  for (int k = 0; k < s.max_fail - 1; ++k) {
    const AllocatorOutput& o = sqp.allocate(too_much);
    EXPECT_EQ(o.status, AllocatorStatus::Fallback);
    EXPECT_FALSE(o.fault);
    EXPECT_EQ(o.consecutive_failures, k + 1);
    EXPECT_LE(o.throttle.maxCoeff(), 1.0);
  }
  const AllocatorOutput& o = sqp.allocate(too_much);
  EXPECT_EQ(o.status, AllocatorStatus::Fault);
  EXPECT_TRUE(o.fault);
  EXPECT_EQ(o.throttle.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(sqp.allocate(hover(0, 0, 0)).fault);  // latched
  EXPECT_EQ(sqp.stats().fallbacks, s.max_fail);
  EXPECT_EQ(sqp.stats().faults, 1);
  sqp.reset();
  EXPECT_FALSE(sqp.fault());
  EXPECT_EQ(sqp.stats().fallbacks, 0);
  too_much.force_world_N.z() = 100.0;  // producible again
  EXPECT_FALSE(sqp.allocate(too_much).fault);
}

TEST_P(SqpAllocatorTest, NonFiniteRequestNeverGivesNonFiniteOrOutOfRangeThrottles) {
  SqpAllocator sqp(af, with_variant(settings));
  sqp.allocate(hover(0, 0, 0));
  AllocatorInput bad = hover(0, 0, 0);
  bad.force_world_N.x() = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < settings.max_fail; ++k) {
    const AllocatorOutput& o = sqp.allocate(bad);
    EXPECT_NE(o.status, AllocatorStatus::Converged);
    EXPECT_TRUE(o.throttle.allFinite());
    EXPECT_TRUE(o.arm_angle_rad.allFinite());
    EXPECT_EQ(o.throttle.cwiseAbs().maxCoeff(), 0.0);
  }
  EXPECT_TRUE(sqp.fault());
  AllocatorInput bad_dt = hover(0, 0, 0);
  bad_dt.dt_s = 0;
  SqpAllocator sqp2(af, with_variant(settings));
  EXPECT_EQ(sqp2.allocate(bad_dt).status, AllocatorStatus::Fallback);
}

// Any rotating-arm airframe: the cube's eight arms, with motor constants added.
TEST_P(SqpAllocatorTest, AllocatesForAnEightArmAirframe) {
  Airframe cube = load_airframe(test::geometry("cub_rot"));
  cube.motor.thrust_constant_N = 10.0;
  cube.motor.torque_constant_Nm = 0.15;
  for (int i = 0; i < cube.arm_count(); ++i) cube.arms[i].spin = (i % 2) ? 1 : -1;
  SqpAllocator sqp(cube, with_variant(settings));
  AllocatorInput in;
  in.orientation = quaternion_zyx(0.3, -0.7, 1.1);
  in.force_world_N = Eigen::Vector3d(0, 0, 30.0);
  in.torque_world_Nm = Eigen::Vector3d(0.2, 0, -0.1);
  const AllocatorOutput& o = sqp.solve_once(in);
  ASSERT_EQ(o.throttle.size(), 8);
  EXPECT_EQ(o.status, AllocatorStatus::Converged);
  EXPECT_LT(o.residual, settings.tol_G);
  const AllocatorOutput& s = settle(sqp, in);
  EXPECT_LT(s.residual, settings.tol_G);
}

// The paper's orientation sweep at hover. SQP keeps
// the largest arm speed within 1.5 times the bound with no fallback, while
// the pseudoinverse turns an arm by about 180 degrees in one tick.
TEST_P(SqpAllocatorTest, OrientationSweepArmSpeedStaysNearTheBoundWherePinvFlips) {
  for (double rate : {250.0, 1000.0}) {
    AllocatorSweepOptions opt;
    opt.rate_hz = rate;
    opt.time_solves = false;
    opt.arm_speed_bound_rad_s = settings.aph_rad_s;
    SqpAllocator sqp(af, with_variant(settings));
    PinvAllocator pinv(af, settings);
    const AllocatorSweepReport rs = run_allocator_sweep(sqp, af, opt);
    const AllocatorSweepReport rp = run_allocator_sweep(pinv, af, opt);
    EXPECT_LE(rs.max_arm_speed_rad_s, 1.5 * settings.aph_rad_s) << rate << " Hz";
    EXPECT_EQ(rs.fallbacks, 0) << rate << " Hz";
    EXPECT_EQ(rs.max_iter_hits, 0) << rate << " Hz";
    EXPECT_LT(rs.max_wrench_error, settings.tol_G) << rate << " Hz";
    EXPECT_GT(rp.max_arm_step_rad, 0.9 * kPi) << rate << " Hz";  // a flip of ~180 degrees in one tick
    EXPECT_LT(rp.max_wrench_error, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, SqpAllocatorTest, ::testing::Values(SqpVariant::Paper, SqpVariant::Guarded),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace momav
