#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/errors.hpp"
#include "sizing/throttle_steps.hpp"
#include "synthetic_stand_log.hpp"

using namespace momav;
using namespace momav::sizing;

TEST(ThrottleSteps, SplitsSyntheticLogIntoItsSteps) {
  test::SyntheticStand s;
  const auto log = parse_thrust_stand_log(s.csv(), "syn.csv");
  const auto steps = split_throttle_steps(log);
  ASSERT_EQ(steps.size(), s.throttles.size());
  for (std::size_t k = 0; k < steps.size(); ++k) {
    EXPECT_NEAR(steps[k].throttle, s.throttles[k], 1e-9);
    EXPECT_NEAR(steps[k].t_end - steps[k].t_begin, s.step_s, 0.1);
  }
}

// Known thrust, current, voltage and rpm are recovered through vibration,
// noise and the rotating thrust direction.
TEST(ThrottleSteps, AveragesRecoverKnownParameters) {
  test::SyntheticStand s;
  const auto steps = average_steps(parse_thrust_stand_log(s.csv(), "syn.csv"));
  ASSERT_EQ(steps.size(), s.throttles.size());
  for (const auto& a : steps) {
    const double T = s.thrust_of_throttle(a.throttle), I = s.current_of_thrust(T);
    const double V = s.voltage_V - s.volt_drop_per_A * I;
    // Noise floor: 1 N white noise through the 0.5 Hz filter leaves ~0.12 N with
    // ~1 s correlation, so the 32 s mean carries ~0.02 N of noise.
    EXPECT_NEAR(a.thrust_N, T, std::max(0.01 * T, 0.06)) << a.throttle;
    EXPECT_NEAR(a.current_A, I, 0.01 * I) << a.throttle;
    EXPECT_NEAR(a.voltage_V, V, 0.01);
    EXPECT_NEAR(a.rpm, s.rpm_per_sqrt_N * std::sqrt(T), 0.005 * a.rpm);
    EXPECT_NEAR(a.power_W, I * V, 0.01 * I * V);
    EXPECT_NEAR(a.efficiency_N_per_W, T / (I * V), 0.02 * T / (I * V));
    EXPECT_NEAR(a.duration_s, s.step_s - 2.0, 0.2);  // first and last second dropped
  }
}

TEST(ThrottleSteps, NoStepsIsAnError) {
  std::string text = "com_ts,esc_setp,esc_volt,esc_curr,esc_rpm,bota_fy,bota_fz\n";
  for (int k = 0; k < 300; ++k) text += std::to_string(0.01 * k) + ",0.0,23,0.1,0,0,0\n";  // motor off
  for (int k = 0; k < 200; ++k) text += std::to_string(3 + 0.01 * k) + ",0.4,23,3,8000,5,0\n";  // only 2 s
  try {
    split_throttle_steps(parse_thrust_stand_log(text, "flat.csv"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("esc_setp"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("no throttle steps"));
  }
}
