#include <gtest/gtest.h>

#include "sizing/step_reliability.hpp"
#include "sizing/throttle_steps.hpp"
#include "synthetic_stand_log.hpp"
#include "test_support.hpp"

using namespace momav::sizing;

namespace {
// Steps obeying thrust = k rpm^2 with a smooth k, ripple 0.25 N.
std::vector<StepAverage> clean_steps() {
  std::vector<StepAverage> v;
  for (int i = 0; i <= 12; ++i) {
    StepAverage s;
    s.throttle = 0.2 + 0.05 * i;
    s.rpm = 4000 + 750 * i;
    s.min_rpm = s.rpm * 0.98;
    s.thrust_N = (8.5e-8 - 1.0e-9 * i) * s.rpm * s.rpm;
    s.thrust_ripple_N = 0.25 + 0.01 * i;
    s.current_A = 0.5 + 2.0 * i;
    v.push_back(s);
  }
  return v;
}
std::vector<double> flagged(const std::vector<StepAverage>& v) {
  std::vector<double> out;
  for (const auto& s : v)
    if (!s.reliable) out.push_back(s.throttle);
  return out;
}
}  // namespace

TEST(StepReliability, CleanStepsAreAllKept) {
  auto v = clean_steps();
  flag_unreliable_steps(v);
  EXPECT_TRUE(flagged(v).empty());
}

TEST(StepReliability, EachRuleFlagsItsStep) {
  auto v = clean_steps();
  v[3].thrust_ripple_N = 2.0;   // vibration
  v[6].thrust_N *= 0.92;        // force reading 8 % low, rpm normal
  v[12].rpm = v[11].rpm - 100;  // motor broke: rpm below the previous step
  v[12].min_rpm = 200;
  flag_unreliable_steps(v);
  ASSERT_EQ(flagged(v), (std::vector<double>{v[3].throttle, v[6].throttle, v[12].throttle}));
  EXPECT_NE(v[3].reason.find("vibration"), std::string::npos);
  EXPECT_NE(v[6].reason.find("force disturbed"), std::string::npos);
  EXPECT_NE(v[12].reason.find("motor fault"), std::string::npos);
}

TEST(StepReliability, ThrustNotIncreasingIsFlagged) {
  auto v = clean_steps();
  // Thrust and rpm both dip: consistent with each other, but thrust falls with throttle.
  v[5].rpm = v[4].rpm + 10;
  v[5].thrust_N = v[4].thrust_N * 0.999;
  flag_unreliable_steps(v);
  EXPECT_FALSE(v[5].reliable);
}

TEST(StepReliability, CurrentNotIncreasingIsFlagged) {
  auto v = clean_steps();
  v[2].current_A = v[1].current_A;
  flag_unreliable_steps(v);
  EXPECT_EQ(flagged(v), std::vector<double>{v[2].throttle});
  EXPECT_NE(v[2].reason.find("current"), std::string::npos);
}

TEST(StepReliability, SyntheticVibrationStepIsFoundInALog) {
  momav::test::SyntheticStand s;
  s.noise_N = 0.3;
  // A slow (0.6 Hz) force disturbance in one step passes partly through the 0.5 Hz filter: ripple.
  auto log = parse_thrust_stand_log(s.csv(), "syn.csv");
  const auto steps_idx = split_throttle_steps(log);
  const auto& st = steps_idx[8];
  for (std::size_t k = st.begin; k < st.end; ++k) log.fy_N[k] += 6.0 * std::sin(2 * M_PI * 0.6 * log.time_s[k]);
  auto steps = average_steps(log);
  flag_unreliable_steps(steps);
  EXPECT_EQ(flagged(steps), std::vector<double>{s.throttles[8]});
}

// The paper's runs: vibration at 65 % in two runs, the motor broke at 80 % in
// the before-ESC run; the after-ESC run is clean.
TEST(StepReliability, PaperLogs) {
  MOMAV_REQUIRE_SHARED(ref);
  const std::string dir = ref + "/thrust-stand/";
  auto run = [&](const char* f) {
    auto v = average_steps(read_thrust_stand_log(dir + f));
    flag_unreliable_steps(v);
    return flagged(v);
  };
  auto near = [](std::vector<double> got, std::vector<double> want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], want[k], 1e-6);
  };
  near(run("no-slipring.csv"), {0.65});
  near(run("slipring-after-esc.csv"), {});
  near(run("slipring-before-esc.csv"), {0.65, 0.80});
}
