// --objective minmax through the efficiency and feasibility maps.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "analysis/efficiency.hpp"
#include "analysis/feasibility.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::analysis;
namespace {

TEST(Objective, MinMaxEfficiencyMapNeverLowersX2) {
  const OrientationGrid grid = make_grid("paper:30");
  for (const char* name : {"hex_rot", "oct_rot", "cub_fix"}) {
    const Airframe af = load_airframe(test::geometry(name));
    EfficiencyOptions ls, mm;
    ls.progress = mm.progress = false;
    mm.objective = HoverObjective::MinMax;
    const EfficiencyMap a = compute_efficiency(af, grid, ls), b = compute_efficiency(af, grid, mm);
    for (std::size_t k = 0; k < grid.points.size(); ++k) {
      ASSERT_EQ(b.points[k].status, HoverStatus::Optimal);
      EXPECT_GE(b.points[k].X2, a.points[k].X2 * (1 - 1e-9)) << name << " " << k;
    }
  }
  // hex_rot: the least-squares worst case X2 = 0.5 is not the best achievable.
  EfficiencyOptions mm;
  mm.progress = false;
  mm.objective = HoverObjective::MinMax;
  const EfficiencySummary s = summarize(compute_efficiency(load_airframe(test::geometry("hex_rot")), grid, mm));
  EXPECT_GT(s.X2.min, 0.55);
}

TEST(Objective, MinMaxFeasibilityAgreesOnTheDecision) {
  // Feasibility does not depend on the objective (both find an allocation
  // within the limits exactly when one exists).
  const Airframe af = load_airframe(test::geometry("hex_rot"));
  FeasibilityOptions o;
  o.mass_kg = 1;
  o.max_thrust_N = af.gravity_m_s2 / 4 * 1.01;
  o.margins = false;
  o.progress = false;
  const OrientationGrid grid = make_grid("paper:30");
  const FeasibilityMap a = compute_feasibility(af, grid, o);
  o.objective = HoverObjective::MinMax;
  const FeasibilityMap b = compute_feasibility(af, grid, o);
  for (std::size_t k = 0; k < grid.points.size(); ++k) {
    EXPECT_EQ(a.points[k].status, b.points[k].status) << k;
    if (b.points[k].status == HoverStatus::Optimal)
      EXPECT_LE(b.points[k].thrust_N.maxCoeff(), a.points[k].thrust_N.maxCoeff() + 1e-9);
  }
}

TEST(ObjectiveCli, EfficiencyAcceptsMinMaxAndRejectsOthers) {
  auto r = test::run_momav("-q efficiency hex_rot --grid paper:30 --no-csv --json --objective minmax");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j[0]["X2"]["min"].get<double>(), 0.55);
  EXPECT_EQ(test::run_momav("-q efficiency hex_rot --grid paper:30 --no-csv --objective best").status, 2);
}

}  // namespace
}  // namespace momav
