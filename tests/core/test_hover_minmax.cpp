// Min-max allocation: never lowers X2, equals least squares where symmetry
// forces equal thrusts, and the fast bisection agrees with the Ipopt epigraph.
#include <gtest/gtest.h>

#include <cmath>

#include "core/hover_minmax.hpp"
#include "core/orientation_grid.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
namespace {

const char* kPaper[] = {"tet_rot", "oct_rot", "cub_rot", "hex_rot", "sqr_rot",
                        "oct_fix", "cub_fix", "odar_fix", "o7p_fix", "hex_fix"};

TEST(HoverMinMax, NeverLowersX2AndSatisfiesTheHoverWrench) {
  const OrientationGrid grid = make_grid("paper:20");
  int raised = 0;
  for (const char* name : kPaper) {
    const Airframe af = load_airframe(test::geometry(name));
    const WrenchMap map(af, {});
    const HoverProblem ls(map), mm(map, {}, HoverObjective::MinMax);
    for (const auto& o : grid.points) {
      const Wrench t = ls.hover_wrench(o.up_body, 1.0);
      const HoverResult a = ls.solve(t), b = mm.solve(t);
      ASSERT_TRUE(a.ok() && b.ok()) << name;
      EXPECT_LE((map.matrix() * b.w - t).norm(), 1e-9) << name;
      const double x2_ls = efficiency_metrics(a.thrust, 1).X2, x2_mm = efficiency_metrics(b.thrust, 1).X2;
      EXPECT_GE(x2_mm, x2_ls * (1 - 1e-9)) << name << " at " << o.roll_deg << "," << o.pitch_deg;
      if (x2_mm > x2_ls * (1 + 1e-3)) ++raised;
      // Lower bound: |sum f| <= N max|f|, so X2 <= 1.
      EXPECT_LE(x2_mm, 1 + 1e-9);
    }
  }
  EXPECT_GT(raised, 100);  // it does matter somewhere
}

TEST(HoverMinMax, EqualsLeastSquaresWhereSymmetryForcesEqualThrusts) {
  // hex_rot upright: every motor carries 1/6 (X2 = 1 under both objectives).
  const Airframe hex = load_airframe(test::geometry("hex_rot"));
  const WrenchMap hmap(hex, {});
  const HoverProblem mm(hmap, {}, HoverObjective::MinMax);
  const HoverResult r = mm.solve(mm.hover_wrench(Eigen::Vector3d::UnitZ(), 1.0));
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(efficiency_metrics(r.thrust, 1).X2, 1.0, 1e-9);
  // cub_rot with a body diagonal (an arm) vertical: 3-fold symmetry, least squares
  // gives equal thrusts on the symmetric arms; min-max cannot do better than the
  // largest of them when the least-squares thrusts are all equal.
  const Airframe cub = load_airframe(test::geometry("cub_rot"));
  const WrenchMap cmap(cub, {});
  const HoverProblem cls(cmap), cmm(cmap, {}, HoverObjective::MinMax);
  for (const Eigen::Vector3d up : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}) {
    const Wrench t = cls.hover_wrench(up, 1.0);
    const HoverResult a = cls.solve(t), b = cmm.solve(t);
    ASSERT_TRUE(a.ok() && b.ok());
    ASSERT_LT(a.thrust.maxCoeff() - a.thrust.minCoeff(), 1e-12);  // symmetric: all equal
    EXPECT_NEAR(efficiency_metrics(b.thrust, 1).X2, efficiency_metrics(a.thrust, 1).X2, 1e-9);
  }
}

TEST(HoverMinMax, FastBisectionMatchesIpoptEpigraph) {
  const OrientationGrid grid = make_grid("sphere:4");
  for (const char* name : kPaper) {
    const Airframe af = load_airframe(test::geometry(name));
    const WrenchMap map(af, {});
    HoverLimits lim;
    lim.unidirectional = af.all_fixed() && std::string(name) == "cub_fix";
    for (const auto& o : grid.points) {
      const Wrench t = HoverProblem(map).hover_wrench(o.up_body, 1.0);
      const HoverResult fast = solve_hover_minmax_fast(map, lim, t);
      const HoverResult ref = solve_hover_minmax_ipopt(map, lim, t);
      ASSERT_EQ(fast.status, ref.status) << name;
      if (!fast.ok()) continue;
      EXPECT_NEAR(fast.thrust.maxCoeff(), ref.thrust.maxCoeff(), 1e-6) << name;
      EXPECT_FALSE(fast.used_ipopt);
      EXPECT_TRUE(ref.used_ipopt);
    }
  }
}

TEST(HoverMinMax, RespectsLimitsAndReportsInfeasible) {
  const Airframe af = load_airframe(test::geometry("hex_rot"));
  const WrenchMap map(af, {});
  HoverLimits lim;
  lim.max_thrust = ArmVector::Constant(6, 0.16);  // 6 x 0.16 < 1: cannot hold the weight
  const Wrench t = (Wrench() << 0, 0, 1, 0, 0, 0).finished();
  EXPECT_EQ(solve_hover_minmax_fast(map, lim, t).status, HoverStatus::Infeasible);
  EXPECT_EQ(solve_hover_minmax_ipopt(map, lim, t).status, HoverStatus::Infeasible);
}

}  // namespace
}  // namespace momav
