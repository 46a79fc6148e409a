#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/airframe.hpp"
#include "io/errors.hpp"
#include "sizing/sizing.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::sizing;

namespace {
const HoverEnvelope& momav_envelope() {
  static const HoverEnvelope env = [] {
    EnvelopeOptions opt;
    opt.progress = false;
    return hover_envelope(load_airframe(test::geometry("momav")), opt);
  }();
  return env;
}
const Airframe& momav_frame() {
  static const Airframe af = load_airframe(test::geometry("momav"));
  return af;
}
MotorModel paper_motor() { return load_motor_model(test::repo_dir() + "/configs/motors/tmotor_f100_8331.yaml"); }
Battery paper_battery() { return load_battery(test::repo_dir() + "/configs/batteries/swaytronic_6s_2800_x2.yaml"); }

// Power exactly proportional to thrust (P = 10 W/N at 20 V) over 0.2 .. 20 N.
MotorModel linear_motor() {
  std::vector<double> u, T, I;
  for (int k = 1; k <= 100; ++k) {
    u.push_back(0.01 * k);
    T.push_back(20 * u.back());
    I.push_back(0.5 * T.back());
  }
  return MotorModel("linear", 20.0, u, T, I);
}
}  // namespace

TEST(Sizing, SlipRingCurrentByPowerConservation) {
  // The paper's after-ESC run draws 21.8 A at 80 % throttle: 27.2 A phase current.
  EXPECT_NEAR(slipring_current(SlipRingPlacement::AfterEsc, 21.76, 0.8), 27.2, 1e-9);
  EXPECT_DOUBLE_EQ(slipring_current(SlipRingPlacement::BeforeEsc, 22.8, 0.8), 22.8);
  EXPECT_EQ(parse_slipring_placement("after-esc"), SlipRingPlacement::AfterEsc);
  EXPECT_THROW(parse_slipring_placement("middle"), InputError);
}

// The paper's drone: 2.4 kg octahedron, hover thrust per motor 4.8 N (X2 max
// 0.816) to 5.9 N (X2 min 0.667); two 6S 2800 mAh packs: 11 min hover.
TEST(Sizing, PaperDroneEndToEnd) {
  SizingInput in;
  in.mass_kg = 2.4;
  in.battery = paper_battery();
  in.slipring = SlipRingPlacement::AfterEsc;
  const SizingResult r = size_airframe(momav_frame(), momav_envelope(), paper_motor(), in);
  EXPECT_NEAR(r.hover_thrust_N.min, 4.8, 0.05);
  EXPECT_NEAR(r.hover_thrust_N.max, 5.9, 0.05);
  EXPECT_NEAR(r.required_max_thrust_N, 1.5 * r.hover_thrust_N.max, 1e-12);
  EXPECT_TRUE(r.can_hover);
  EXPECT_TRUE(r.motor_ok);
  ASSERT_TRUE(r.hover_throttle && r.hover_current_A && r.hover_power_W && r.flight_time_min);
  EXPECT_LT(r.hover_throttle->min, r.hover_throttle->max);
  EXPECT_NEAR(r.slipring_efficiency, 0.90, 0.02);
  ASSERT_TRUE(r.slipring_hover_A.has_value());
  EXPECT_NEAR(*r.slipring_hover_A, r.hover_current_A->max / r.hover_throttle->max, 1e-9);
  // Flight time within 15 % of the paper's 11 minutes (avionics not included).
  EXPECT_NEAR(r.flight_time_min->min, 11.0, 0.15 * 11.0);
  EXPECT_GT(r.flight_time_min->max, r.flight_time_min->min);
}

// Two routes to the as-built drone's hover power: the ring-less motor with the
// fitted after-ESC loss factor, and the motor measured with the rings in place.
TEST(Sizing, SlipRingLossFactorAgreesWithTheRingRun) {
  SizingInput in;
  in.mass_kg = 2.4;
  in.battery = paper_battery();
  in.slipring = SlipRingPlacement::AfterEsc;
  const SizingResult via_factor = size_airframe(momav_frame(), momav_envelope(), paper_motor(), in);
  in.slipring_efficiency = 1.0;  // the loss is in the table
  const SizingResult measured = size_airframe(
      momav_frame(), momav_envelope(),
      load_motor_model(test::repo_dir() + "/configs/motors/tmotor_f100_8331_rings_after_esc.yaml"), in);
  ASSERT_TRUE(via_factor.hover_power_W && measured.hover_power_W);
  EXPECT_NEAR(via_factor.hover_power_W->max, measured.hover_power_W->max, 0.02 * measured.hover_power_W->max);
  EXPECT_NEAR(via_factor.hover_power_W->min, measured.hover_power_W->min, 0.02 * measured.hover_power_W->min);
  // With the rings the same thrust needs more throttle.
  EXPECT_GT(measured.hover_throttle->min, via_factor.hover_throttle->min);
}

// With power proportional to thrust, the hover power is c * sum |f_i| =
// c m g / X1, so over orientations it spans c m g / X1max .. c m g / X1min
// (paper: X1 in [0.82, 1.00] for the octahedron).
TEST(Sizing, HoverPowerMatchesX1ClosedForm) {
  SizingInput in;
  in.mass_kg = 2.0;
  const SizingResult r = size_airframe(momav_frame(), momav_envelope(), linear_motor(), in);
  ASSERT_TRUE(r.hover_power_W.has_value());
  const double c = 10.0, mg = 2.0 * momav_frame().gravity_m_s2;
  EXPECT_NEAR(r.hover_power_W->min, c * mg / 1.0, 0.005 * c * mg);
  EXPECT_NEAR(r.hover_power_W->max, c * mg / 0.82, 0.01 * c * mg / 0.82);
}

TEST(Sizing, OtherPowerAndBatteryGiveFlightTime) {
  SizingInput in;
  in.mass_kg = 2.0;
  in.other_power_W = 25;
  Battery b;
  b.cells_series = 6;
  b.capacity_mAh = 5000;
  in.battery = b;
  const SizingResult r = size_airframe(momav_frame(), momav_envelope(), linear_motor().at_voltage(b.voltage_V()), in);
  ASSERT_TRUE(r.hover_power_W && r.flight_time_min);
  EXPECT_NEAR(r.flight_time_min->min, b.usable_energy_Wh() / r.hover_power_W->max * 60, 1e-9);
  const double mg = 2.0 * momav_frame().gravity_m_s2;
  EXPECT_NEAR(r.hover_power_W->min, 10.0 * mg + 25, 0.005 * 10.0 * mg);
}

TEST(Sizing, UnliftableMassSaysSo) {
  SizingInput in;
  in.mass_kg = 10.0;
  const SizingResult r = size_airframe(momav_frame(), momav_envelope(), paper_motor(), in);
  EXPECT_FALSE(r.can_hover);
  EXPECT_FALSE(r.motor_ok);
  EXPECT_FALSE(r.hover_throttle.has_value());
  EXPECT_FALSE(r.hover_power_W.has_value());
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_THAT(r.warnings[0], ::testing::HasSubstr("cannot hover at any orientation"));
}

TEST(Sizing, MarginBeyondTheFittedRangeIsNotOk) {
  SizingInput in;
  in.mass_kg = 4.0;  // hovers (9.8 N worst case) but 1.5 x that exceeds the fitted 12.1 N
  const SizingResult r = size_airframe(momav_frame(), momav_envelope(), paper_motor(), in);
  EXPECT_TRUE(r.can_hover);
  EXPECT_FALSE(r.motor_ok);
  EXPECT_FALSE(r.max_throttle.has_value());
  EXPECT_THAT(r.warnings, ::testing::Contains(::testing::HasSubstr("margin 1.50 x")));
}

TEST(Sizing, HoverBelowTheFittedRangeIsNotExtrapolated) {
  SizingInput in;
  in.mass_kg = 0.5;  // ~1.0 .. 1.2 N per motor, below the stand's 1.46 N
  const SizingResult r = size_airframe(momav_frame(), momav_envelope(), paper_motor(), in);
  EXPECT_FALSE(r.hover_throttle.has_value());
  EXPECT_FALSE(r.hover_current_A.has_value());
  EXPECT_THAT(r.warnings, ::testing::Contains(::testing::HasSubstr("hover throttle and current not given")));
}

TEST(Sizing, MissingSlipRingEfficiencyIsAnInputError) {
  SizingInput in;
  in.mass_kg = 2.0;
  in.slipring = SlipRingPlacement::AfterEsc;
  EXPECT_THROW(size_airframe(momav_frame(), momav_envelope(), linear_motor(), in), InputError);
  in.slipring_efficiency = 0.8;
  in.slipring_rating_A = 5.0;
  const SizingResult r = size_airframe(momav_frame(), momav_envelope(), linear_motor(), in);
  EXPECT_DOUBLE_EQ(r.slipring_efficiency, 0.8);
  EXPECT_TRUE(r.slipring_rating_exceeded);
}
