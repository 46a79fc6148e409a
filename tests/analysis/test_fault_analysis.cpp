// Fault analysis (analysis/fault_analysis.hpp) against independent
// references: the airframe's symmetry (exact), rank arguments, the intact
// feasibility map (analysis/feasibility.hpp), and Ipopt on the bounded
// degraded problems.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/fault_analysis.hpp"
#include "analysis/feasibility.hpp"
#include "core/hover_minmax.hpp"
#include "core/rotation.hpp"
#include "io/errors.hpp"
#include "sanitizer_sizes.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::analysis;
namespace {

OrientationGrid rotated(const OrientationGrid& g, const Eigen::Matrix3d& R) {
  OrientationGrid out = g;
  for (auto& p : out.points) p.up_body = R * p.up_body;
  return out;
}

// hex_rot is symmetric under a 60 degree turn about z that takes arm i to
// arm i+1: motor i out at gravity direction u is exactly motor i+1 out at
// R u. So each single failure, evaluated on the grid turned by i x 60 deg,
// must give the same answer as motor 0 on the original grid.
TEST(FaultAnalysis, SymmetricAirframeSingleFailuresAreAlike) {
  const Airframe af = load_airframe(test::geometry("hex_rot"));
  FaultOptions opt;
  opt.mass_kg = 1.0;
  opt.max_thrust_N = 3.6;  // 0.367 x weight: binds after a failure (intact needs 1/3 of the weight per motor)
  opt.polygon_sides = 8;   // the symmetry is exact at any sampling of the disks
  opt.progress = false;
  const OrientationGrid g = make_grid("sphere:400");
  ActuatorFailures f0;
  f0.fail_motor(0);
  const FaultCase ref = analyze_fault_case(af, f0, g, opt);
  EXPECT_TRUE(ref.fully_actuated);
  EXPECT_GT(ref.feasible, 0u);
  EXPECT_LT(ref.feasible, g.points.size());  // the limit binds somewhere
  for (int i = 1; i < 6; ++i) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(i * kPi / 3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    ActuatorFailures f;
    f.fail_motor(i);
    const FaultCase c = analyze_fault_case(af, f, rotated(g, R), opt);
    EXPECT_EQ(c.feasible, ref.feasible) << i;
    EXPECT_NEAR(c.X2_min, ref.X2_min, 1e-9) << i;
    EXPECT_NEAR(c.X1_min, ref.X1_min, 1e-9) << i;
    EXPECT_NEAR(c.max_thrust_needed_per_weight, ref.max_thrust_needed_per_weight, 1e-9) << i;
    EXPECT_EQ(c.worst_index, ref.worst_index) << i;
    EXPECT_NEAR(c.force_margin_N, ref.force_margin_N, 1e-6) << i;
    EXPECT_NEAR(c.torque_margin_Nm, ref.torque_margin_Nm, 1e-6) << i;
  }
  // And on the report: the intact case first, then six alike single cases.
  const FaultReport r = analyze_faults(af, make_grid("paper:10"), opt);
  ASSERT_EQ(r.cases.size(), 7u);
  EXPECT_TRUE(r.cases[0].intact());
  EXPECT_EQ(r.cases[0].feasible_fraction, 1.0);
  EXPECT_FALSE(r.survives_single_failures());
}

TEST(FaultAnalysis, SixDofAirframeCannotHoverAfterAnyFailure) {
  const Airframe af = load_airframe(test::geometry("hex_fix"));
  FaultOptions opt;
  opt.mass_kg = 1.0;
  opt.failures = 2;
  opt.progress = false;
  const FaultReport r = analyze_faults(af, make_grid("sphere:500"), opt);
  ASSERT_EQ(r.cases.size(), 1u + 6u + 15u);
  EXPECT_TRUE(r.cases[0].fully_actuated);
  EXPECT_EQ(r.cases[0].feasible_fraction, 1.0);  // no limit: the intact airframe hovers everywhere
  for (std::size_t k = 1; k < r.cases.size(); ++k) {
    const FaultCase& c = r.cases[k];
    EXPECT_FALSE(c.fully_actuated) << c.label();
    EXPECT_LE(c.rank, 6 - int(c.failed.size())) << c.label();
    // Five columns span a 5-D subspace: hover wrenches (u, 0) lie in it only
    // on a great circle of u, which the lattice misses.
    EXPECT_EQ(c.feasible, 0u) << c.label();
    EXPECT_TRUE(std::isinf(c.max_thrust_needed_per_weight)) << c.label();
  }
  EXPECT_FALSE(r.survives_single_failures());
}

TEST(FaultAnalysis, IntactCaseEqualsTheFeasibilityMap) {
  const Airframe af = load_airframe(test::geometry("momav"));
  const OrientationGrid g = make_grid("sphere:300");
  FaultOptions opt;
  opt.mass_kg = 2.5;
  opt.max_thrust_N = 6.0;  // tight: hover infeasible at some orientations
  opt.polygon_sides = 8;
  opt.progress = false;
  const FaultCase c = analyze_fault_case(af, ActuatorFailures{}, g, opt);
  FeasibilityOptions fo;
  fo.mass_kg = 2.5;
  fo.max_thrust_N = 6.0;
  fo.polygon_sides = 8;
  fo.progress = false;
  const FeasibilityMap m = compute_feasibility(af, g, fo);
  const FeasibilitySummary s = summarize(m);
  EXPECT_EQ(c.feasible, s.feasible);
  EXPECT_GT(s.infeasible, 0u);
  EXPECT_NEAR(c.X2_min, s.X2.min, 1e-9);
  // The unlimited least-squares max thrust is the closed form's (no push-only arm).
  const FeasibilityPoint& p = m.points[c.worst_index];
  if (p.status == HoverStatus::Optimal) {
    EXPECT_NEAR(c.force_margin_N, p.force_margin_N, 1e-9);
    EXPECT_NEAR(c.torque_margin_Nm, p.torque_margin_Nm, 1e-9);
  }
  const WrenchMap wm(af, WrenchMap::Options{false});
  const HoverProblem hp(wm);
  double needed = 0;
  for (const auto& o : g.points) needed = std::max(needed, hp.solve(hp.hover_wrench(o.up_body, 1.0)).thrust.maxCoeff());
  EXPECT_NEAR(c.max_thrust_needed_per_weight, needed, 1e-12);
  EXPECT_NEAR(c.max_thrust_needed_N, needed * 2.5 * af.gravity_m_s2, 1e-9);
}

// Bounded degraded problems (a jammed push-only arm, tight limits) against
// Ipopt: feasibility decisions and X2 per orientation, least squares and
// min-max.
TEST(FaultAnalysis, BoundedJamCaseAgreesWithIpopt) {
  const Airframe af = load_airframe(test::geometry("momav"));
  for (const HoverObjective obj : {HoverObjective::LeastSquares, HoverObjective::MinMax}) {
    // Under the sanitizers (sanitizer_sizes.hpp) a third and a fifth of the orientations.
    const OrientationGrid g = make_grid(obj == HoverObjective::MinMax ? test::sized<std::string>("sphere:24", "sphere:8")
                                                                      : test::sized<std::string>("sphere:60", "sphere:12"));
    FaultOptions opt;
    opt.mass_kg = 2.5;
    opt.max_thrust_N = 7.0;
    opt.objective = obj;
    opt.margins = false;
    opt.progress = false;
    ActuatorFailures f;
    f.jam_arm(1, 2.0);
    const FaultCase c = analyze_fault_case(af, f, g, opt);
    const DegradedAirframe d = apply_failures(af, f);
    const WrenchMap wm(d.airframe, WrenchMap::Options{false});
    HoverLimits lim;
    lim.push_only_arms = 1u << 1;
    lim.max_thrust = ArmVector::Constant(6, 7.0 / (2.5 * af.gravity_m_s2));
    HoverLimits unl;
    unl.push_only_arms = 1u << 1;
    int feasible = 0, compared = 0, ipopt_failed = 0;
    double needed = 0;
    for (std::size_t k = 0; k < g.points.size(); ++k) {
      Wrench t;
      t << g.points[k].up_body, Eigen::Vector3d::Zero();
      const HoverResult r = obj == HoverObjective::MinMax ? solve_hover_minmax_ipopt(wm, lim, t) : solve_hover_ipopt(wm, lim, t);
      const HoverResult u = obj == HoverObjective::MinMax ? solve_hover_minmax_ipopt(wm, unl, t) : solve_hover_ipopt(wm, unl, t);
      if (r.status == HoverStatus::SolverFailed || !u.ok()) {  // Ipopt gave up here: no reference
        ++ipopt_failed;
        continue;
      }
      needed = std::max(needed, u.thrust.maxCoeff());
      EXPECT_EQ(c.status[k] == HoverStatus::Optimal, r.ok()) << k;
      if (r.ok() && c.status[k] == HoverStatus::Optimal) {
        ++compared;
        EXPECT_NEAR(c.X2[k], efficiency_metrics(r.thrust, 1.0).X2, 2e-5) << k;
      }
      feasible += r.ok();
    }
    EXPECT_LE(ipopt_failed, 4);
    EXPECT_GT(compared, 5);
    EXPECT_LT(feasible, int(g.points.size()));  // the limits bind somewhere
    if (ipopt_failed == 0) EXPECT_NEAR(c.max_thrust_needed_per_weight, needed, 2e-5);
    else EXPECT_GE(c.max_thrust_needed_per_weight, needed - 2e-5);
  }
}

TEST(FaultAnalysis, WorstJamAngleIsNoBetterThanAnyOtherAngle) {
  const Airframe af = load_airframe(test::geometry("momav"));
  FaultOptions opt;
  opt.mass_kg = 2.5;
  opt.max_thrust_N = 13.0;
  opt.margins = false;
  opt.progress = false;
  opt.jam_angle_steps = 12;
  const double a = worst_jam_angle(af, 0, opt);
  const OrientationGrid g = make_grid(opt.jam_search_grid);
  ActuatorFailures fw;
  fw.jam_arm(0, a);
  const FaultCase worst = analyze_fault_case(af, fw, g, opt);
  for (int k = 0; k < 12; ++k) {  // the coarse sweep's angles
    ActuatorFailures f;
    f.jam_arm(0, k * kPi / 6);
    const FaultCase c = analyze_fault_case(af, f, g, opt);
    EXPECT_LE(worst.feasible_fraction, c.feasible_fraction) << k;
    if (worst.feasible_fraction == c.feasible_fraction)
      EXPECT_GE(worst.max_thrust_needed_per_weight, c.max_thrust_needed_per_weight - 1e-9) << k;
  }
}

TEST(FaultAnalysis, BadOptionsAreInputErrors) {
  const Airframe af = load_airframe(test::geometry("momav"));
  FaultOptions opt;
  opt.progress = false;
  EXPECT_THROW(analyze_faults(af, make_grid("sphere:10"), opt), InputError);  // no mass
  opt.mass_kg = 2.5;
  opt.failures = 3;
  EXPECT_THROW(analyze_faults(af, make_grid("sphere:10"), opt), InputError);
}

}  // namespace
}  // namespace momav
