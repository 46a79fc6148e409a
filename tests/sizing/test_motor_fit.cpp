#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "io/errors.hpp"
#include "sizing/motor_fit.hpp"
#include "synthetic_stand_log.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::sizing;

namespace {
std::string write_log(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}
}  // namespace

// A synthetic stand with known thrust and current curves: the fitted model
// reproduces them between and at the steps.
TEST(MotorFit, SyntheticLogRecoversKnownCurves) {
  const std::string dir = test::temp_dir("motor_fit");
  test::SyntheticStand s;
  MotorFitOptions opt;
  opt.voltage_V = 23.1;
  const auto steps = stand_steps({write_log(dir, "syn.csv", s.csv())}, opt);
  for (const auto& st : steps) EXPECT_TRUE(st.reliable) << st.throttle << " " << st.reason;
  const MotorModel m = fit_motor_model(steps, opt);
  EXPECT_DOUBLE_EQ(m.voltage_V(), 23.1);
  EXPECT_NEAR(m.throttle_range().min, 0.20, 1e-9);
  EXPECT_NEAR(m.throttle_range().max, 0.80, 1e-9);
  for (double u = 0.21; u < 0.8; u += 0.043) {
    const double T = s.thrust_of_throttle(u);
    EXPECT_NEAR(m.thrust(u), T, std::max(0.015 * T, 0.06)) << u;
  }
  for (double T = 2; T < 14; T += 1.3) EXPECT_NEAR(m.current(T), s.current_of_thrust(T), 0.02 * s.current_of_thrust(T));
  // Power = current x the given supply voltage (the paper's 23.1 V).
  EXPECT_NEAR(m.power(6.0), 23.1 * m.current(6.0), 1e-9);
}

TEST(MotorFit, MeasuredVoltageIsTheDefaultReference) {
  const std::string dir = test::temp_dir("motor_fit_v");
  test::SyntheticStand s;
  s.volt_drop_per_A = 0;
  s.voltage_V = 16.8;
  const MotorModel m = motor_from_file(write_log(dir, "syn16.csv", s.csv()), {});
  EXPECT_NEAR(m.voltage_V(), 16.8, 0.01);
  EXPECT_EQ(m.name(), "syn16");
}

// Two runs of the same motor: steps at equal throttles are averaged into one table point.
TEST(MotorFit, SeveralRunsAreAveraged) {
  const std::string dir = test::temp_dir("motor_fit_runs");
  test::SyntheticStand a, b;
  b.seed = 99;
  b.current_of_thrust = [](double T) { return 0.14 * std::pow(T, 1.6); };
  MotorFitOptions opt;
  opt.voltage_V = 23.1;
  const auto steps = stand_steps({write_log(dir, "a.csv", a.csv()), write_log(dir, "b.csv", b.csv())}, opt);
  ASSERT_EQ(steps.size(), 26u);
  const MotorModel m = fit_motor_model(steps, opt);
  ASSERT_EQ(m.table_throttle().size(), 13u);
  const double T = a.thrust_of_throttle(0.5);
  EXPECT_NEAR(m.current(m.thrust(0.5)), 0.13 * std::pow(T, 1.6), 0.015 * 0.13 * std::pow(T, 1.6));
}

TEST(MotorFit, TooFewReliableStepsIsAnError) {
  const std::string dir = test::temp_dir("motor_fit_few");
  test::SyntheticStand s;
  s.throttles = {0.3, 0.5, 0.7};
  MotorFitOptions opt;
  EXPECT_THROW(fit_motor_model(stand_steps({write_log(dir, "few.csv", s.csv())}, opt), opt), InputError);
}

// The paper's figure: 27.2 A through the rings after the ESC at 80 % throttle
// (phase current = input current / throttle).
TEST(MotorFit, PaperAfterEscPhaseCurrentAt80Percent) {
  MOMAV_REQUIRE_SHARED(ref);
  MotorFitOptions opt;
  opt.voltage_V = 23.1;
  const MotorModel m = motor_from_file(ref + "/thrust-stand/slipring-after-esc.csv", opt);
  EXPECT_NEAR(m.current(m.thrust(0.8)) / 0.8, 27.2, 0.03 * 27.2);
}

// ... versus 22.8 A direct current before the ESC. That run's 80 % step is the
// one where the motor broke (not fitted), so the run without rings (relative
// efficiency ~1 to the before-ESC placement) stands in for it.
TEST(MotorFit, PaperBeforeEscDirectCurrentAt80Percent) {
  MOMAV_REQUIRE_SHARED(ref);
  MotorFitOptions opt;
  opt.voltage_V = 23.1;
  const MotorModel before = motor_from_file(ref + "/thrust-stand/slipring-before-esc.csv", opt);
  EXPECT_LT(before.throttle_range().max, 0.8 - 1e-9);
  EXPECT_THROW(before.thrust(0.8), MotorRangeError);
  const MotorModel none = motor_from_file(ref + "/thrust-stand/no-slipring.csv", opt);
  EXPECT_NEAR(none.current(none.thrust(0.8)), 22.8, 0.05 * 22.8);
}

TEST(MotorFit, PaperMotorFileMatchesAFreshFit) {
  MOMAV_REQUIRE_SHARED(ref);
  MotorFitOptions opt;
  opt.voltage_V = 23.1;
  const MotorModel fresh = motor_from_file(ref + "/thrust-stand/no-slipring.csv", opt);
  const MotorModel shipped = load_motor_model(test::repo_dir() + "/configs/motors/tmotor_f100_8331.yaml");
  for (double u = 0.2; u <= 0.8; u += 0.05) EXPECT_NEAR(shipped.thrust(u), fresh.thrust(u), 1e-3);
  EXPECT_EQ(fresh.table_throttle().size(), 12u);  // 13 steps, 65 % not fitted
}
