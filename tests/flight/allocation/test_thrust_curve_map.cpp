// The flight's thrust-to-throttle map against the motor file's own forward
// curve (sizing::MotorModel, monotone cubics: a second implementation of
// T(u, V)), closed forms of a linear curve, and its edges.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "flight/allocation/thrust_curve_map.hpp"
#include "heap_counter.hpp"
#include "io/errors.hpp"
#include "sizing/motor_model.hpp"
#include "test_support.hpp"

using namespace momav::flight;

namespace momav {
namespace {

const std::string kMotor = test::repo_dir() + "/configs/motors/tmotor_f100_8331.yaml";

ThrustCurveMap map_of(const sizing::MotorModel& m) {
  return ThrustCurveMap([&m](double x) { return m.thrust_extrapolated(x); }, m.reference_voltage_V(),
                        m.voltage_dependence().thrust_exponent, m.name());
}

TEST(ThrustCurveMap, InverseOfTheFittedCurveAtSeveralVoltages) {
  const sizing::MotorModel ref = sizing::load_motor_model(kMotor);
  const ThrustCurveMap map = map_of(ref);
  for (double V : {21.0, 22.2, 23.1, 25.0, 25.2}) {
    const sizing::MotorModel m = ref.at_voltage(V);
    // Where the motor gives thrust: the dead band ends where the fitted curve reaches 0.
    const double u0 = m.throttle_for_thrust_extrapolated(0.0);
    EXPECT_NEAR(map.spin_throttle(V), u0, 1.5e-3) << V << " V";
    EXPECT_NEAR(map.max_thrust_N(V), m.thrust_extrapolated(1.0), 1e-3) << V << " V";
    double worst_u = 0, worst_T = 0;
    for (double u = u0 + 0.002; u <= 1.0; u += 0.0005) {
      const double T = m.thrust_extrapolated(u);
      const double back = map.throttle(T, V);
      worst_u = std::max(worst_u, std::abs(back - u));
      // The thrust the real curve gives at the map's throttle: what the motor would produce.
      worst_T = std::max(worst_T, std::abs(m.thrust_extrapolated(back) - T));
    }
    // Within a tenth of a DShot step (1/2000) and a milligram-force-scale thrust error.
    EXPECT_LT(worst_u, 5e-5) << V << " V";
    EXPECT_LT(worst_T, 1e-3) << V << " V";
    // The map's own forward curve is what it inverts: exact up to rounding.
    for (double T = 0.01; T < map.max_thrust_N(V); T += 0.0137)
      ASSERT_NEAR(map.thrust_N(map.throttle(T, V), V), T, 1e-9) << T << " N at " << V << " V";
  }
}

TEST(ThrustCurveMap, MonotoneInThrustAndVoltage) {
  const ThrustCurveMap map = map_of(sizing::load_motor_model(kMotor));
  for (double V : {21.0, 25.0}) {
    double prev = map.throttle(0.0, V);
    for (double T = 1e-4; T < map.max_thrust_N(V) + 1; T += 1e-3) {
      const double u = map.throttle(T, V);
      ASSERT_GE(u, prev) << T << " N at " << V << " V";
      if (T < map.max_thrust_N(V) - 1e-3) ASSERT_GT(u, prev) << "strictly above 0 N: " << T << " N";
      prev = u;
    }
  }
  // A higher voltage spins the motor faster: less throttle for the same thrust.
  for (double T : {0.5, 4.0, 12.0}) EXPECT_LT(map.throttle(T, 25.0), map.throttle(T, 22.0)) << T << " N";
}

TEST(ThrustCurveMap, EdgesZeroFullAndNotANumber) {
  const ThrustCurveMap map = map_of(sizing::load_motor_model(kMotor));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(map.throttle(0.0, 25.0), 0.0);
  EXPECT_EQ(map.throttle(-3.0, 25.0), 0.0);
  EXPECT_EQ(map.throttle(nan, 25.0), 0.0);
  EXPECT_EQ(map.throttle(-inf, 25.0), 0.0);
  EXPECT_EQ(map.throttle(inf, 25.0), 1.0);
  EXPECT_EQ(map.throttle(map.max_thrust_N(25.0), 25.0), 1.0);
  EXPECT_EQ(map.throttle(100.0, 25.0), 1.0);
  // Just above 0 N: the end of the dead band (the motor's first thrust), not 0.
  EXPECT_NEAR(map.throttle(1e-6, 25.0), map.spin_throttle(25.0), 1e-6);
  EXPECT_GT(map.spin_throttle(25.0), 0.05);
  EXPECT_EQ(map.thrust_N(0.0, 25.0), 0.0);
  EXPECT_EQ(map.thrust_N(nan, 25.0), 0.0);
  EXPECT_EQ(map.thrust_N(2.0, 25.0), map.max_thrust_N(25.0));
  // Implausible or missing voltage readings use the fallback (the stand's voltage).
  for (double v : {nan, 0.0, -5.0, 5.0, 100.0, inf}) {
    EXPECT_EQ(map.supply_V(v), map.reference_V()) << v;
    EXPECT_EQ(map.throttle(6.0, v), map.throttle(6.0, map.reference_V())) << v;
  }
}

TEST(ThrustCurveMap, LinearCurveClosedFormWithVoltageExponent) {
  // T_ref(x) = 10 x at 20 V, exponent 2: T(u, V) = 10 u (V / 20)^2, so u = T / (10 (V / 20)^2).
  const ThrustCurveMap map([](double x) { return 10.0 * x; }, 20.0, 2.0, "linear10");
  for (double V : {15.0, 20.0, 24.0})
    for (double T : {0.3, 2.0, 7.5}) {
      const double u = T / (10.0 * (V / 20.0) * (V / 20.0));
      if (u < 1) EXPECT_NEAR(map.throttle(T, V), u, 1e-12) << T << " N at " << V << " V";
    }
  EXPECT_NEAR(map.max_thrust_N(24.0), 10.0 * 1.44, 1e-12);
  EXPECT_EQ(map.spin_throttle(20.0), 0.0);
}

TEST(ThrustCurveMap, RejectsCurvesThatCannotBeInverted) {
  EXPECT_THROW(ThrustCurveMap([](double x) { return 5.0 - x; }, 23.0, 1.0, "falling"), InputError);
  EXPECT_THROW(ThrustCurveMap([](double) { return std::nan(""); }, 23.0, 1.0, "nan"), InputError);
  EXPECT_THROW(ThrustCurveMap([](double x) { return x > 1.2 ? x : 0.0; }, 23.0, 1.0, "dead"), InputError);
  EXPECT_THROW(ThrustCurveMap([](double x) { return x; }, 0.0, 1.0, "no voltage"), InputError);
  EXPECT_THROW(ThrustCurveMap([](double x) { return x; }, 23.0, 0.0, "no exponent"), InputError);
  ThrustCurveMap ok([](double x) { return x; }, 23.0, 1.0, "ok");
  EXPECT_THROW(ok.set_fallback_V(3.0), InputError);
  ok.set_fallback_V(25.0);
  EXPECT_EQ(ok.supply_V(std::nan("")), 25.0);
}

TEST(ThrustCurveMap, NoHeapAllocationPerCall) {
  const ThrustCurveMap map = map_of(sizing::load_motor_model(kMotor));
  double sum = 0;
  const long before = test::heap_allocations();
  for (int k = 0; k < 1000; ++k) sum += map.throttle(0.013 * k, 21.0 + 0.004 * k) + map.thrust_N(0.001 * k, 24.0);
  EXPECT_EQ(test::heap_allocations() - before, 0);
  EXPECT_GT(sum, 0);
}

}  // namespace
}  // namespace momav
