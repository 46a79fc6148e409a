// The dual Newton bounded solver against Ipopt (an independent solver of the
// same QP) on every paper configuration, and against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "core/airframe.hpp"
#include "core/hover_dual_newton.hpp"
#include "core/hover_problem.hpp"
#include "core/orientation_grid.hpp"
#include "sanitizer_sizes.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
namespace {

const char* kPaper[] = {"tet_rot", "oct_rot", "cub_rot", "hex_rot", "sqr_rot",
                        "oct_fix", "cub_fix", "odar_fix", "o7p_fix", "hex_fix"};

// Largest least-norm thrust over a grid (weight 1).
double max_ls_thrust(const HoverProblem& p, const OrientationGrid& g) {
  double m = 0;
  for (const auto& o : g.points) m = std::max(m, p.map().thrust_magnitudes(p.least_norm(p.hover_wrench(o.up_body, 1))).maxCoeff());
  return m;
}

void compare_with_ipopt(const Airframe& af, const HoverLimits& lim, const OrientationGrid& grid, int& bounded,
                        int& infeasible) {
  const WrenchMap map(af, {});
  const HoverProblem prob(map, lim);
  for (const auto& o : grid.points) {
    const Wrench t = prob.hover_wrench(o.up_body, 1.0);
    if (prob.within_limits(prob.least_norm(t))) continue;  // closed form is optimal there
    ++bounded;
    const HoverResult fast = solve_hover_dual_newton(map, lim, t);
    const HoverResult ref = solve_hover_ipopt(map, lim, t);
    ASSERT_NE(fast.status, HoverStatus::SolverFailed) << af.name << " at " << o.roll_deg << "," << o.pitch_deg;
    if (ref.status == HoverStatus::SolverFailed) continue;  // no reference there
    ASSERT_EQ(fast.status, ref.status) << af.name << " at " << o.roll_deg << "," << o.pitch_deg;
    if (fast.status == HoverStatus::Infeasible) {
      ++infeasible;
      continue;
    }
    EXPECT_LE((map.matrix() * fast.w - t).norm(), 1e-9);
    EXPECT_TRUE(prob.within_limits(fast.w, 1e-9));
    EXPECT_NEAR(fast.w.squaredNorm(), ref.w.squaredNorm(), 1e-6) << af.name;
    EXPECT_LE((fast.w - ref.w).norm(), 1e-4) << af.name;
  }
}

// Under the sanitizers (sanitizer_sizes.hpp) a 120-degree grid: 16 instead of 49 orientations.
std::string compare_grid() { return test::sized<std::string>("paper:60", "paper:120"); }

TEST(HoverDualNewton, MatchesIpoptOnEveryPaperConfiguration) {
  const OrientationGrid grid = make_grid(compare_grid());
  int bounded = 0, infeasible = 0;
  for (const char* name : kPaper) {
    const Airframe af = load_airframe(test::geometry(name));
    const WrenchMap map(af, {});
    const double m = max_ls_thrust(HoverProblem(map), grid);
    HoverLimits lim;
    lim.unidirectional = af.all_fixed();
    lim.max_thrust = ArmVector::Constant(af.arm_count(), 0.85 * m);
    compare_with_ipopt(af, lim, grid, bounded, infeasible);
  }
  // The limits were chosen so that bounds are active and some orientations infeasible.
  EXPECT_GT(bounded, 25);
  EXPECT_GT(infeasible, 1);
  EXPECT_LT(infeasible, bounded);
}

TEST(HoverDualNewton, UnidirectionalWithoutThrustLimitMatchesIpopt) {
  const OrientationGrid grid = make_grid(compare_grid());
  int bounded = 0, infeasible = 0;
  for (const char* name : {"oct_fix", "cub_fix", "hex_fix"}) {
    const Airframe af = load_airframe(test::geometry(name));
    HoverLimits lim;
    lim.unidirectional = true;
    compare_with_ipopt(af, lim, grid, bounded, infeasible);
  }
  EXPECT_GT(bounded, 8);
}

TEST(HoverDualNewton, SingleActiveDiskClosedForm) {
  // Two coincident rotating arms would not be fully actuated; instead check a
  // hand-computable case: hex_rot hovering upright. All six arms carry 1/6;
  // with a cap below 1/6 it is infeasible (sum of vertical thrust <= 6 cap).
  const Airframe af = load_airframe(test::geometry("hex_rot"));
  const WrenchMap map(af, {});
  HoverLimits lim;
  lim.max_thrust = ArmVector::Constant(6, 1.0 / 6.0 * (1 - 1e-6));
  const Wrench t = (Wrench() << 0, 0, 1, 0, 0, 0).finished();
  EXPECT_EQ(solve_hover_dual_newton(map, lim, t).status, HoverStatus::Infeasible);
  lim.max_thrust = ArmVector::Constant(6, 1.0 / 6.0 * (1 + 1e-6));
  const HoverResult r = solve_hover_dual_newton(map, lim, t);
  ASSERT_TRUE(r.ok());
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(r.thrust(i), 1.0 / 6.0, 1e-9);
}

TEST(HoverDualNewton, AutoSolverUsesItAndIpoptStaysAvailable) {
  const Airframe af = load_airframe(test::geometry("oct_fix"));
  const WrenchMap map(af, {});
  HoverLimits lim;
  lim.unidirectional = true;
  const HoverProblem prob(map, lim);
  const Wrench t = prob.hover_wrench(Eigen::Vector3d(0.3, -0.5, 0.81).normalized(), 1.0);
  ASSERT_FALSE(prob.within_limits(prob.least_norm(t)));
  const HoverResult a = prob.solve(t, HoverSolver::Auto);
  const HoverResult b = prob.solve(t, HoverSolver::Ipopt);
  EXPECT_FALSE(a.used_ipopt);
  EXPECT_TRUE(b.used_ipopt);
  ASSERT_EQ(a.status, b.status);
  if (a.ok()) {
    for (int i = 0; i < af.arm_count(); ++i) EXPECT_NEAR(a.thrust(i), b.thrust(i), 1e-5);
  }
}

}  // namespace
}  // namespace momav
