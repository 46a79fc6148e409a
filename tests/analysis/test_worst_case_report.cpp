// The worst case as `momav worst-case` and momav.worst_case report it
// (analysis/worst_case_report.hpp): the two methods agree, the JSON holds the
// result, names parse back, bad options name the option field, and the
// min-max method of the options is the one the solves use.
#include <gtest/gtest.h>

#include <string>

#include "analysis/worst_case_report.hpp"
#include "core/hover_minmax_socp.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav::core;
using namespace momav::analysis;

namespace momav {
namespace {

TEST(WorstCaseReport, NamesParseBackAndBadNamesNameTheOption) {
  for (const WorstMetric m : {WorstMetric::X1, WorstMetric::X2}) EXPECT_EQ(parse_worst_metric(to_string(m), "m"), m);
  EXPECT_EQ(parse_worst_metric("x1", "m"), WorstMetric::X1);  // lower case accepted
  for (const WorstCaseMethod m : {WorstCaseMethod::Fast, WorstCaseMethod::Search})
    EXPECT_EQ(parse_worst_case_method(to_string(m), "m"), m);
  try {
    parse_worst_metric("X3", "--metric");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--metric");
    EXPECT_STREQ(e.what(), "--metric: expected X1 or X2, got 'X3'");
  }
  EXPECT_THROW(parse_worst_case_method("exhaustive", "method"), InputError);
}

TEST(WorstCaseReport, OutOfRangeOptionsNameTheOptionField) {
  WorstCaseOptions o;
  o.direct_evaluations = 5;
  try {
    run_worst_case(load_airframe(test::geometry("oct_rot")), o, WorstCaseMethod::Search);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "WorstCaseOptions.direct_evaluations");
  }
}

TEST(WorstCaseReport, FastAndSearchAgreeAndTheJsonHoldsTheResult) {
  const Airframe af = load_airframe(test::geometry("hex_rot"));
  WorstCaseOptions o;
  o.metric = WorstMetric::X2;
  o.seed_grid = "paper:6";
  const WorstCaseRun fast = run_worst_case(af, o, WorstCaseMethod::Fast);
  const WorstCaseRun search = run_worst_case(af, o, WorstCaseMethod::Search);
  EXPECT_EQ(fast.seed_grid.rfind("fast:", 0), 0u) << fast.seed_grid;
  EXPECT_EQ(search.seed_grid, "paper:6");
  EXPECT_NEAR(fast.result.min, search.result.min, 1e-5);
  // The search is never worse than its seed grid.
  EXPECT_LE(search.result.min, search.result.grid_min + 1e-12);
  const nlohmann::json j = worst_case_json(af, o, fast);
  EXPECT_EQ(j["name"], "hex_rot");
  EXPECT_EQ(j["metric"], "X2");
  EXPECT_EQ(j["objective"], "least-squares");
  EXPECT_EQ(j["seed_grid"], fast.seed_grid);
  EXPECT_DOUBLE_EQ(j["min"].get<double>(), fast.result.min);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(j["gravity_body"][k].get<double>(), -fast.result.up_body(k));
  // Solver ipopt always searches (the seed grid is the one given).
  o.solver = HoverSolver::Ipopt;
  o.objective = HoverObjective::MinMax;
  o.direct_evaluations = 60;
  o.seed_grid = "paper:30";
  EXPECT_EQ(run_worst_case(af, o, WorstCaseMethod::Fast).seed_grid, "paper:30");
}

TEST(WorstCaseReport, TheMinMaxMethodOfTheOptionsIsTheOneUsed) {
  const Airframe af = load_airframe(test::geometry("oct_rot"));
  WorstCaseOptions o;
  o.metric = WorstMetric::X1;
  o.objective = HoverObjective::MinMax;
  o.seed_grid = "paper:30";
  o.direct_evaluations = 60;
  o.minmax_method = MinMaxFastMethod::Bisection;
  reset_minmax_fast_counts();
  const WorstCaseRun b = run_worst_case(af, o, WorstCaseMethod::Search);
  EXPECT_EQ(minmax_fast_counts().socp, 0);
  EXPECT_GT(minmax_fast_counts().bisection_fallbacks, 0);
  o.minmax_method = MinMaxFastMethod::Socp;
  reset_minmax_fast_counts();
  const WorstCaseRun s = run_worst_case(af, o, WorstCaseMethod::Search);
  EXPECT_GT(minmax_fast_counts().socp, 0);
  EXPECT_NEAR(b.result.min, s.result.min, 1e-4);
}

}  // namespace
}  // namespace momav
