#pragma once
// Sizing motors, slip rings and battery for an airframe (momav size,
// docs/sizing.md). From the hover envelope (X2 extremes, per-motor thrust
// distributions) and a motor model:
//  * per-motor hover thrust m g / (N X2): from X2 max (best) to X2 min (worst);
//  * required maximum thrust per motor = margin x worst hover thrust, and
//    whether the motor gives it inside its fitted range;
//  * hover throttle and ESC input current at those thrusts;
//  * slip-ring current per ring: the ESC input current (DC) with the rings
//    before the ESC, the phase current ~ input current / throttle (power
//    conservation) with the rings after it;
//  * hover power over all sampled orientations (sum of the motors' power at
//    their thrusts, divided by the slip-ring relative efficiency, plus other
//    loads) and flight time from a battery.
// Nothing is extrapolated: values the motor model cannot give are left out
// (std::nullopt) with a warning.
#include <optional>
#include <string>
#include <vector>

#include "core/airframe.hpp"
#include "sizing/battery.hpp"
#include "sizing/hover_envelope.hpp"
#include "sizing/motor_model.hpp"

namespace momav::sizing {

enum class SlipRingPlacement { None, AfterEsc, BeforeEsc };
SlipRingPlacement parse_slipring_placement(const std::string& s);  // none | after-esc | before-esc
const char* to_string(SlipRingPlacement p);

// Current through one slip ring: DC input current before the ESC, phase
// current input / throttle after it (the ESC's output voltage ~ throttle x
// supply voltage, same power).
double slipring_current(SlipRingPlacement p, double esc_input_current_A, double throttle);

struct SizingInput {
  double mass_kg = 0;
  double margin = 1.5;  // required max thrust = margin x worst-case hover thrust
  SlipRingPlacement slipring = SlipRingPlacement::None;
  std::optional<double> slipring_efficiency;  // overrides the motor file's value
  std::optional<double> slipring_rating_A;
  std::optional<Battery> battery;
  double other_power_W = 0;  // avionics, servos: added to the hover power
  // --survive-failures 1 (sizing/failure_sizing.hpp): the worst single
  // failure's per-motor hover thrust in units of the weight; the required
  // max thrust is then at least that.
  std::optional<double> failure_thrust_per_weight;
  std::string failure_case;  // which failure, for the report
};

struct SizingResult {
  std::string airframe, motor;
  int motors = 0;
  double mass_kg = 0, weight_N = 0, voltage_V = 0;
  X2Range x2;
  Interval hover_thrust_N;  // per motor
  double required_max_thrust_N = 0;
  std::optional<double> failure_hover_thrust_N;  // with --survive-failures
  Interval motor_thrust_N;  // fitted range at voltage_V
  bool can_hover = false, motor_ok = false;
  std::optional<Interval> hover_throttle, hover_current_A;
  std::optional<double> max_throttle, max_current_A;
  double slipring_efficiency = 1;
  int rings_per_motor = 0;
  std::optional<double> slipring_hover_A, slipring_max_A;
  std::optional<double> slipring_rating_A;
  bool slipring_rating_exceeded = false;
  std::optional<Interval> hover_power_W;  // over the sampled orientations
  std::size_t motors_below_range = 0;     // (orientation, motor) pairs below the fitted thrust range
  std::optional<Interval> flight_time_min;
  std::string battery;
  std::vector<std::string> warnings;
};

SizingResult size_airframe(const core::Airframe& af, const HoverEnvelope& env, const MotorModel& motor_at_stand,
                           const SizingInput& in);

}  // namespace momav::sizing
