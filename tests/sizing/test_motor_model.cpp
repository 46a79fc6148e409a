#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "sizing/motor_model.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::sizing;

namespace {
double T_true(double u) { return 20 * u * u; }
double I_true(double T) { return 0.1 * std::pow(T, 1.5); }

MotorModel known(double V = 20.0) {
  std::vector<double> u, T, I;
  for (int k = 0; k <= 12; ++k) {
    u.push_back(0.2 + 0.05 * k);
    T.push_back(T_true(u.back()));
    I.push_back(I_true(T.back()));
  }
  return MotorModel("known", V, u, T, I);
}
}  // namespace

TEST(MotorModel, CurvesFollowTheTable) {
  const MotorModel m = known();
  EXPECT_NEAR(m.thrust(0.4), T_true(0.4), 1e-12);
  EXPECT_NEAR(m.thrust(0.43), T_true(0.43), 0.002 * T_true(0.43));
  EXPECT_NEAR(m.throttle_for_thrust(T_true(0.57)), 0.57, 1e-3);
  EXPECT_NEAR(m.current(5.0), I_true(5.0), 0.003 * I_true(5.0));
  EXPECT_NEAR(m.power(5.0), 20.0 * m.current(5.0), 1e-9);
  EXPECT_NEAR(m.thrust_range().min, T_true(0.2), 1e-12);
  EXPECT_NEAR(m.thrust_range().max, T_true(0.8), 1e-12);
}

TEST(MotorModel, OutsideTheFittedRangeIsAnErrorUnlessExtrapolationIsAsked) {
  const MotorModel m = known();
  EXPECT_THROW(m.thrust(0.9), MotorRangeError);
  EXPECT_THROW(m.thrust(0.1), MotorRangeError);
  EXPECT_THROW(m.current(T_true(0.8) + 0.5), MotorRangeError);
  EXPECT_THROW(m.throttle_for_thrust(0.1), MotorRangeError);
  try {
    m.power(100);
  } catch (const MotorRangeError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("outside the fitted range"));
  }
  // End tangent: T(0.8) + T'(0.8) * 0.2, T' ~ 40 u.
  EXPECT_NEAR(m.thrust_extrapolated(1.0), T_true(0.8) + 40 * 0.8 * 0.2, 0.3);
  EXPECT_GE(m.thrust_extrapolated(0.0), 0.0);
  EXPECT_TRUE(m.thrust_constant_extrapolated());
  EXPECT_DOUBLE_EQ(m.thrust_constant_N(), m.thrust_extrapolated(1.0));
}

// Throttle u at voltage V acts like u V / V_ref on the stand; equal thrust needs equal power.
TEST(MotorModel, VoltageScaling) {
  const MotorModel ref = known(20.0);
  const MotorModel hi = ref.at_voltage(25.0);
  EXPECT_NEAR(hi.thrust(0.4), ref.thrust(0.5), 1e-12);
  EXPECT_NEAR(hi.throttle_for_thrust(6.0), ref.throttle_for_thrust(6.0) * 20.0 / 25.0, 1e-12);
  EXPECT_NEAR(hi.current(6.0), ref.current(6.0) * 20.0 / 25.0, 1e-12);
  EXPECT_NEAR(hi.power(6.0), ref.power(6.0), 1e-9);
  EXPECT_NEAR(hi.throttle_range().min, 0.16, 1e-12);
  EXPECT_NEAR(hi.throttle_range().max, 0.64, 1e-12);
  // Lower voltage: full throttle reaches only u_ref = 15/20 = 0.75.
  const MotorModel lo = ref.at_voltage(15.0);
  EXPECT_NEAR(lo.thrust_range().max, ref.thrust(0.75), 1e-12);
  EXPECT_DOUBLE_EQ(lo.throttle_range().max, 1.0);
  EXPECT_THROW(ref.at_voltage(3.0), MotorRangeError);  // 0.2 x 20 V needs 4 V
}

TEST(MotorModel, RejectsTablesThatDoNotIncrease) {
  EXPECT_THROW(MotorModel("m", 20, {0.2, 0.3, 0.4}, {1, 3, 2}, {1, 2, 3}), InputError);
  EXPECT_THROW(MotorModel("m", 20, {0.2, 0.3, 0.4}, {1, 2, 3}, {1, 3, 2}), InputError);
  EXPECT_THROW(MotorModel("m", 20, {0.2, 0.3, 1.4}, {1, 2, 3}, {1, 2, 3}), InputError);
  EXPECT_THROW(MotorModel("m", -1, {0.2, 0.3}, {1, 2}, {1, 2}), InputError);
}

TEST(MotorModelYaml, RoundTrip) {
  MotorModel m = known(23.1);
  m.slipring_after_esc = 0.9;
  m.description = "test \"motor\"";
  m.steps.push_back({0.65, 9.5, 13.9, 22.8, 11649, 317, false, "vibration"});
  const MotorModel back = parse_motor_model(motor_model_yaml(m), "mem.yaml");
  EXPECT_EQ(back.name(), "known");
  EXPECT_EQ(back.description, m.description);
  EXPECT_DOUBLE_EQ(back.voltage_V(), 23.1);
  ASSERT_TRUE(back.slipring_after_esc.has_value());
  EXPECT_DOUBLE_EQ(*back.slipring_after_esc, 0.9);
  EXPECT_FALSE(back.slipring_before_esc.has_value());
  ASSERT_EQ(back.steps.size(), 1u);
  EXPECT_FALSE(back.steps[0].reliable);
  for (double u = 0.2; u <= 0.8; u += 0.037) EXPECT_NEAR(back.thrust(u), m.thrust(u), 1e-4 * m.thrust(u));
  for (double T = 1; T < 12; T += 0.7) EXPECT_NEAR(back.current(T), m.current(T), 1e-4 * m.current(T));
}

TEST(MotorModelYaml, BadFilesNameTheField) {
  auto err = [](const std::string& y) {
    try {
      parse_motor_model(y, "bad.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string table = "table: {throttle: [0.2, 0.5], thrust_N: [1, 5], current_A: [0.5, 4]}\n";
  EXPECT_THAT(err(table), ::testing::HasSubstr("voltage_V"));
  EXPECT_THAT(err("voltage_V: 23\n"), ::testing::HasSubstr("table"));
  EXPECT_THAT(err("voltage_V: 23\n" + table + "colour: red\n"), ::testing::HasSubstr("colour"));
  EXPECT_THAT(err("voltage_V: 23\ntable: {throttle: [0.2, 0.5], thrust_N: [5, 1], current_A: [0.5, 4]}\n"),
              ::testing::HasSubstr("table.thrust_N[1]"));
  EXPECT_THAT(err("voltage_V: 23\n" + table + "slipring_relative_efficiency: {after_esc: -1}\n"),
              ::testing::HasSubstr("after_esc"));
  EXPECT_THAT(err("[1, 2"), ::testing::HasSubstr("YAML"));
  EXPECT_THAT(err("name: {a: 1}\nvoltage_V: 23\n" + table), ::testing::HasSubstr("bad.yaml"));
  EXPECT_THROW(load_motor_model("/nonexistent.yaml"), InputError);
}

TEST(MotorModelYaml, ShippedPaperMotorLoads) {
  const MotorModel m = load_motor_model(test::repo_dir() + "/configs/motors/tmotor_f100_8331.yaml");
  EXPECT_DOUBLE_EQ(m.voltage_V(), 23.1);
  // The hover range of the paper (4.8 .. 5.9 N) is inside the fitted range.
  EXPECT_TRUE(m.thrust_in_range(4.8));
  EXPECT_TRUE(m.thrust_in_range(5.9));
  ASSERT_TRUE(m.slipring_after_esc.has_value());
}
