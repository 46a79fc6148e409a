// The names of the hover enums (core/hover_option_names.hpp): each value's
// name parses back to it, a bad name is an InputError naming the option, and
// the min-max method is an option of each problem, not a process-wide switch.
#include <gtest/gtest.h>

#include <string>

#include "core/hover_minmax.hpp"
#include "core/hover_minmax_socp.hpp"
#include "core/hover_option_names.hpp"
#include "core/orientation_grid.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav::core;

namespace momav {
namespace {

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "");
    return std::string(e.what());
  }
  return "(no error)";
}

TEST(HoverOptionNames, EveryNameParsesBackToItsValue) {
  for (const HoverObjective o : {HoverObjective::LeastSquares, HoverObjective::MinMax})
    EXPECT_EQ(parse_hover_objective(to_string(o), "--objective"), o);
  EXPECT_STREQ(to_string(HoverObjective::MinMax), "minmax");
  EXPECT_STREQ(to_string(HoverObjective::LeastSquares), "least-squares");
  for (const HoverSolver s : {HoverSolver::Auto, HoverSolver::ClosedForm, HoverSolver::Ipopt})
    EXPECT_EQ(parse_hover_solver(to_string(s), "--solver", true), s);
  for (const MinMaxFastMethod m : {MinMaxFastMethod::Socp, MinMaxFastMethod::Bisection})
    EXPECT_EQ(parse_minmax_method(to_string(m), "--minmax-solver"), m);
  EXPECT_STREQ(to_string(MinMaxFastMethod::Bisection), "bisection");
}

TEST(HoverOptionNames, BadNamesNameTheOptionAndTheAcceptedValues) {
  EXPECT_EQ(error_of([] { parse_hover_objective("l1", "--objective"); }),
            "--objective: expected least-squares or minmax, got 'l1'");
  EXPECT_EQ(error_of([] { parse_hover_solver("closed-form", "solver", false); }),
            "solver: expected auto or ipopt, got 'closed-form'");
  EXPECT_EQ(error_of([] { parse_hover_solver("newton", "--solver", true); }),
            "--solver: expected auto, closed-form or ipopt, got 'newton'");
  EXPECT_EQ(error_of([] { parse_minmax_method("simplex", "--minmax-solver"); }),
            "--minmax-solver: expected socp or bisection, got 'simplex'");
}

// Two problems with different min-max methods side by side: each solves by
// its own (the counts say which path ran), and both reach the same optimum.
TEST(HoverOptionNames, MinMaxMethodIsAnOptionOfEachProblem) {
  const Airframe af = load_airframe(test::geometry("oct_rot"));
  const WrenchMap map(af, {});
  const HoverProblem socp(map, {}, HoverObjective::MinMax, MinMaxFastMethod::Socp);
  const HoverProblem bisection(map, {}, HoverObjective::MinMax, MinMaxFastMethod::Bisection);
  const OrientationGrid grid = make_grid("sphere:40");
  for (const auto& o : grid.points) {
    const Wrench t = socp.hover_wrench(o.up_body, 1.0);
    reset_minmax_fast_counts();
    const HoverResult b = bisection.solve(t);
    MinMaxFastCounts c = minmax_fast_counts();
    EXPECT_EQ(c.socp, 0);
    EXPECT_EQ(c.bisection_fallbacks, 1);
    const HoverResult a = socp.solve(t);
    c = minmax_fast_counts();
    EXPECT_EQ(c.socp + c.bisection_fallbacks, 2);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_NEAR(a.thrust.maxCoeff(), b.thrust.maxCoeff(), 1e-7 * b.thrust.maxCoeff());
  }
  // The cone program certifies nearly everywhere on this airframe.
  reset_minmax_fast_counts();
  for (const auto& o : grid.points) socp.solve(socp.hover_wrench(o.up_body, 1.0));
  EXPECT_GE(minmax_fast_counts().socp, 36);
}

}  // namespace
}  // namespace momav
