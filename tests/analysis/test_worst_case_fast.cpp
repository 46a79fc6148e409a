// The fast worst cases against independent evaluations: a dense Fibonacci
// sphere of per-orientation hover solves (the minimum of a sample can never
// be below the true minimum, and lies close above it), the older NLopt
// search, and closed forms (regular octahedron).
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/worst_case.hpp"
#include "analysis/worst_case_fast.hpp"
#include "core/hover_problem.hpp"
#include "core/orientation_grid.hpp"
#include "core/rotation.hpp"
#include "sanitizer_sizes.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::analysis;
namespace {

double sampled_min(const Airframe& af, WorstMetric m, HoverObjective obj, int n) {
  const WrenchMap map(af, WrenchMap::Options{false});
  const HoverProblem p(map, {}, obj);
  double best = 1e9;
  for (const auto& o : sphere_grid(n).points) {
    const double v = metric_at(p, m, o.up_body);
    if (std::isfinite(v)) best = std::min(best, v);
  }
  return best;
}

TEST(WorstCaseFast, LeastSquaresAgainstDenseSphere) {
  for (const char* name : {"tet_rot", "oct_rot", "cub_rot", "hex_rot", "sqr_rot", "oct_fix", "cub_fix", "odar_fix",
                           "o7p_fix", "hex_fix"}) {
    SCOPED_TRACE(name);
    const Airframe af = load_airframe(test::geometry(name));
    for (WorstMetric m : {WorstMetric::X2, WorstMetric::X1}) {
      FastWorstCaseOptions o;
      o.metric = m;
      const WorstCaseResult r = fast_worst_case(af, o);
      const double dense = sampled_min(af, m, HoverObjective::LeastSquares, 20000);
      EXPECT_LE(r.min, dense + 1e-12);
      EXPECT_GT(r.min, dense - 2e-3);
      // The reported direction gives the reported value.
      const WrenchMap map(af, WrenchMap::Options{false});
      EXPECT_NEAR(metric_at(HoverProblem(map), m, r.up_body), r.min, 1e-8);
    }
  }
}

TEST(WorstCaseFast, NeverAboveTheNloptSearch) {
  for (const char* name : {"oct_rot", "odar_fix", "o7p_fix"}) {
    SCOPED_TRACE(name);
    const Airframe af = load_airframe(test::geometry(name));
    WorstCaseOptions so;
    so.seed_grid = "paper:10";
    for (WorstMetric m : {WorstMetric::X2, WorstMetric::X1}) {
      so.metric = m;
      FastWorstCaseOptions o;
      o.metric = m;
      EXPECT_LE(fast_worst_case(af, o).min, find_worst_case(af, so).min + 1e-9);
    }
  }
}

TEST(WorstCaseFast, MinmaxDualAgainstDenseSphere) {
  // six/seven/eight_minmax_rot: the shipped min-max designs (docs/design.md),
  // better than the octahedron (2/3) and, seven and eight, than the cube (1/sqrt 2).
  // Under the sanitizers (sanitizer_sizes.hpp) three of them: rotating, fixed, a shipped min-max design.
  const std::vector<const char*> all = {"tet_rot", "oct_rot", "cub_rot", "hex_rot", "sqr_rot", "cub_fix", "hex_fix",
                                        "six_minmax_rot", "seven_minmax_rot", "eight_minmax_rot"};
  for (const char* name : test::sized<std::vector<const char*>>(all, {"tet_rot", "hex_fix", "six_minmax_rot"})) {
    SCOPED_TRACE(name);
    const Airframe af = load_airframe(test::geometry(name));
    FastWorstCaseOptions o;
    o.objective = HoverObjective::MinMax;
    const WorstCaseResult r = fast_worst_case(af, o);
    EXPECT_STREQ(fast_worst_case_method(o), "minmax-dual");
    const double dense = sampled_min(af, WorstMetric::X2, HoverObjective::MinMax, 1000);
    EXPECT_LE(r.min, dense + 1e-8);
    EXPECT_GT(r.min, dense - 5e-3);
    const WrenchMap map(af, WrenchMap::Options{false});
    EXPECT_NEAR(metric_at(HoverProblem(map, {}, HoverObjective::MinMax), WorstMetric::X2, r.up_body), r.min, 1e-7);
    if (std::string(name) == "six_minmax_rot") EXPECT_GT(r.min, 0.699);
    if (std::string(name) == "seven_minmax_rot" || std::string(name) == "eight_minmax_rot")
      EXPECT_GT(r.min, std::sqrt(0.5) + 0.015);
    // Min-max can only raise X2 over least squares.
    EXPECT_GE(r.min, fast_worst_case(af, {}).min - 1e-12);
  }
}

TEST(WorstCaseFast, UnidirectionalCountsNoHoverAsZero) {
  // Six push-only thrusters: the allocation is unique and odd in u, so half the
  // sphere cannot hover; eight (cub_fix) hover everywhere.
  FastWorstCaseOptions o;
  o.unidirectional = true;
  EXPECT_EQ(fast_worst_case(load_airframe(test::geometry("oct_fix")), o).min, 0.0);
  const Airframe cub = load_airframe(test::geometry("cub_fix"));
  const WorstCaseResult r = fast_worst_case(cub, o);
  EXPECT_GT(r.min, 0.05);
  HoverLimits lim;
  lim.unidirectional = true;
  const WrenchMap map(cub, WrenchMap::Options{false});
  const HoverProblem p(map, lim);
  double dense = 1e9;
  for (const auto& q : sphere_grid(4000).points) {
    const double v = metric_at(p, WorstMetric::X2, q.up_body);
    dense = std::min(dense, std::isfinite(v) ? v : 0.0);
  }
  EXPECT_LE(r.min, dense + 1e-9);
  EXPECT_GT(r.min, dense - 5e-3);
}

TEST(WorstCaseFast, SplitPiecesGiveTheSameResult) {
  // The design search spreads one candidate's seeds and polish starts over
  // ranks and threads (opt.split): a split that runs the pieces backwards,
  // each into a scratch row, must give the sequential result bit for bit.
  int calls = 0;
  const WorstCaseSplit backwards = [&](int n, int width, const std::function<void(int, double*)>& f,
                                       std::vector<double>& out) {
    ++calls;
    for (int i = n - 1; i >= 0; --i) {
      std::vector<double> row(std::size_t(width), 0.0);
      f(i, row.data());
      std::copy(row.begin(), row.end(), out.begin() + std::ptrdiff_t(i) * width);
    }
  };
  FastWorstCaseOptions mm, uni;
  mm.objective = HoverObjective::MinMax;
  uni.unidirectional = true;
  for (auto [name, opt] : {std::pair{"hex_rot", mm}, std::pair{"six_minmax_rot", mm}, std::pair{"cub_fix", uni}}) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(fast_worst_case_splits(opt));
    const Airframe af = load_airframe(test::geometry(name));
    const WorstCaseResult a = fast_worst_case(af, opt);
    opt.split = &backwards;
    calls = 0;
    const WorstCaseResult b = fast_worst_case(af, opt);
    EXPECT_EQ(calls, 2);  // seeds, then polish starts
    EXPECT_EQ(a.min, b.min);
    EXPECT_EQ(a.up_body, b.up_body);
    EXPECT_EQ(a.evaluations, b.evaluations);
    EXPECT_EQ(a.failures, b.failures);
    EXPECT_EQ(a.grid_min, b.grid_min);
  }
  EXPECT_FALSE(fast_worst_case_splits(FastWorstCaseOptions{}));  // the closed form has no pieces
}

}  // namespace
}  // namespace momav
