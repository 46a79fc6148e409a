#include <gtest/gtest.h>

#include <cmath>

#include "sizing/motor_compare.hpp"
#include "sizing/motor_fit.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::sizing;

namespace {
MotorModel table(double current_scale, double thrust_scale = 1.0) {
  std::vector<double> u, T, I;
  for (int k = 0; k <= 12; ++k) {
    u.push_back(0.2 + 0.05 * k);
    T.push_back(thrust_scale * 20 * u.back() * u.back());
    I.push_back(current_scale * 0.1 * std::pow(T.back(), 1.5));
  }
  return MotorModel("m", 23.1, u, T, I);
}
}  // namespace

TEST(MotorCompare, KnownPowerRatioIsRecovered) {
  // B needs 1/0.9 of A's power at every thrust (and reaches it at other throttles).
  const MotorComparison c = compare_motors(table(1.0), table(1.0 / 0.9, 0.95), {4.8, 5.9});
  // The two tables have knots at different thrusts: interpolation error ~1e-4.
  EXPECT_NEAR(c.band_relative, 0.9, 5e-4);
  EXPECT_NEAR(c.band_min, 0.9, 5e-4);
  EXPECT_NEAR(c.band_max, 0.9, 5e-4);
  EXPECT_NEAR(c.common_thrust_N.max, 0.95 * 20 * 0.64, 1e-9);
}

TEST(MotorCompare, BandOutsideTheCommonRangeIsAnError) {
  EXPECT_THROW(compare_motors(table(1.0), table(1.0), {0.1, 5.0}), MotorRangeError);
  EXPECT_THROW(compare_motors(table(1.0), table(1.0), {5.0, 50.0}), MotorRangeError);
}

// Paper Fig. 7D: about 90 % with the rings after the ESC, about 100 % before it, in the hover range.
TEST(MotorCompare, PaperSlipRingEfficiencies) {
  MOMAV_REQUIRE_SHARED(ref);
  MotorFitOptions opt;
  opt.voltage_V = 23.1;
  const std::string d = ref + "/thrust-stand/";
  const MotorModel none = motor_from_file(d + "no-slipring.csv", opt);
  EXPECT_NEAR(compare_motors(none, motor_from_file(d + "slipring-after-esc.csv", opt), {4.8, 5.9}).band_relative, 0.90,
              0.03);
  EXPECT_NEAR(compare_motors(none, motor_from_file(d + "slipring-before-esc.csv", opt), {4.8, 5.9}).band_relative, 1.00,
              0.03);
}
