// size --survive-failures 1 (sizing/failure_sizing.hpp): the worst single
// failure's hover thrust, against a rank argument and the symmetric closed
// form of the intact case.
#include <gtest/gtest.h>

#include <cmath>

#include "sizing/failure_sizing.hpp"
#include "test_support.hpp"

namespace momav::sizing {
using namespace momav::core;
namespace {

TEST(FailureSizing, SixDofAirframeCannotSurviveAFailureWithAnyMotor) {
  // hex_fix has exactly 6 force coordinates: one fewer cannot span the wrenches.
  const FailureThrust f = worst_single_failure_thrust(load_airframe(test::geometry("hex_fix")), "sphere:200");
  EXPECT_TRUE(std::isinf(f.thrust_per_weight));
}

TEST(FailureSizing, MomavNeedsMoreThanItsIntactWorstCase) {
  // Intact, the paper's X2 min 2/3 gives 1 / (6 x 2/3) = 0.25 of the weight per
  // motor; five motors must carry more than 1/5 each at the worst orientation.
  const FailureThrust f = worst_single_failure_thrust(load_airframe(test::geometry("momav")), "paper:10");
  EXPECT_GT(f.thrust_per_weight, 0.25);
  EXPECT_GT(f.thrust_per_weight, 0.2);
  EXPECT_LT(f.thrust_per_weight, 0.5);
  EXPECT_EQ(f.worst_case.rfind("motor ", 0), 0u);
}

}  // namespace
}  // namespace momav::sizing
