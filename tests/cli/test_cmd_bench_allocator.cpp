// `momav bench allocator`: the JSON rows and the sweep figures that do not
// depend on timing (the paper sweep at 1 kHz: SQP within the arm speed bound,
// the pseudoinverse flipping an arm by 180 degrees in one tick).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace momav {
namespace {

TEST(BenchAllocatorCli, JsonRowsPerRateAndAllocator) {
  const auto r = test::run_momav("bench allocator --rates 1000 --allocators sqp,pinv --repeat 1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  for (const auto& row : j)
    for (const char* k : {"solve_p50_us", "solve_p99_us", "solve_max_us", "iterations_mean", "iterations_max",
                          "fallbacks", "max_iter_hits", "max_arm_speed_rad_s", "ticks_over_bound"})
      EXPECT_TRUE(row.contains(k)) << k;
  EXPECT_EQ(j[0]["allocator"], "sqp");
  EXPECT_EQ(j[0]["fallbacks"].get<int>(), 0);
  EXPECT_LE(j[0]["max_arm_speed_rad_s"].get<double>(), 3.14);
  EXPECT_EQ(j[0]["ticks"].get<int>(), 72001);  // 72 s at 1 kHz, both ends
  EXPECT_NEAR(j[1]["max_arm_step_rad"].get<double>(), 3.14159, 0.05);
}

TEST(BenchAllocatorCli, BadOptionsAreExit2) {
  EXPECT_EQ(test::run_momav("bench allocator --allocators magic").status, 2);
  EXPECT_EQ(test::run_momav("bench allocator --rates -5").status, 2);
  EXPECT_EQ(test::run_momav("bench allocator --geometry geometries/hex_fix.yaml").status, 2);
}

}  // namespace
}  // namespace momav
