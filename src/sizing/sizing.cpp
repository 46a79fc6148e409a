#include "sizing/sizing.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "io/errors.hpp"

namespace momav::sizing {
using namespace momav::core;

SlipRingPlacement parse_slipring_placement(const std::string& s) {
  if (s == "none") return SlipRingPlacement::None;
  if (s == "after-esc") return SlipRingPlacement::AfterEsc;
  if (s == "before-esc") return SlipRingPlacement::BeforeEsc;
  throw InputError("", "SlipRingPlacement", "expected none, after-esc or before-esc, got '" + s + "'");
}

const char* to_string(SlipRingPlacement p) {
  switch (p) {
    case SlipRingPlacement::AfterEsc: return "after-esc";
    case SlipRingPlacement::BeforeEsc: return "before-esc";
    default: return "none";
  }
}

double slipring_current(SlipRingPlacement p, double input_A, double throttle) {
  if (p == SlipRingPlacement::AfterEsc) return input_A / throttle;
  if (p == SlipRingPlacement::BeforeEsc) return input_A;
  return 0;
}

SizingResult size_airframe(const Airframe& af, const HoverEnvelope& env, const MotorModel& stand,
                           const SizingInput& in) {
  SizingResult r;
  r.airframe = af.name;
  r.motor = stand.name();
  r.motors = af.arm_count();
  r.mass_kg = in.mass_kg;
  r.weight_N = in.mass_kg * af.gravity_m_s2;
  r.x2 = env.x2;
  if (!(in.margin >= 1)) throw InputError("", "SizingInput.margin", "must be >= 1");
  const MotorModel motor = in.battery ? stand.at_voltage(in.battery->voltage_V()) : stand;
  r.voltage_V = motor.voltage_V();
  if (in.battery) r.battery = in.battery->name;
  r.motor_thrust_N = motor.thrust_range();

  // Hover thrust per motor (paper Eq. 3 solved for the largest motor thrust).
  r.hover_thrust_N = {r.weight_N / (r.motors * env.x2.max), r.weight_N / (r.motors * env.x2.min)};
  r.required_max_thrust_N = in.margin * r.hover_thrust_N.max;
  if (in.failure_thrust_per_weight) {
    r.failure_hover_thrust_N = *in.failure_thrust_per_weight * r.weight_N;
    r.required_max_thrust_N = std::max(r.required_max_thrust_N, *r.failure_hover_thrust_N);
    if (!std::isfinite(*r.failure_hover_thrust_N))
      r.warnings.push_back(fmt::format("{} leaves the airframe unable to hover at some orientation with any motor",
                                       in.failure_case));
  }
  r.can_hover = r.hover_thrust_N.max <= r.motor_thrust_N.max;
  if (r.hover_thrust_N.min > r.motor_thrust_N.max)
    r.warnings.push_back(fmt::format("cannot hover at any orientation: {:.2f} kg needs {:.2f} N per motor even at best "
                                     "(X2 {:.3f}), the motor gives at most {:.2f} N in its fitted range at {:.1f} V",
                                     r.mass_kg, r.hover_thrust_N.min, env.x2.max, r.motor_thrust_N.max, r.voltage_V));
  else if (!r.can_hover)
    r.warnings.push_back(fmt::format("cannot hover at every orientation: the worst case (X2 {:.3f}) needs {:.2f} N per "
                                     "motor, the motor gives at most {:.2f} N in its fitted range at {:.1f} V",
                                     env.x2.min, r.hover_thrust_N.max, r.motor_thrust_N.max, r.voltage_V));
  r.motor_ok = r.can_hover && r.required_max_thrust_N <= r.motor_thrust_N.max;
  if (r.can_hover && !r.motor_ok)
    r.warnings.push_back(fmt::format("motor too weak: margin {:.2f} x {:.2f} N = {:.2f} N needed, the fitted range ends "
                                     "at {:.2f} N (throttle {:.2f} at {:.1f} V; not extrapolated)",
                                     in.margin, r.hover_thrust_N.max, r.required_max_thrust_N, r.motor_thrust_N.max,
                                     motor.throttle_range().max, r.voltage_V));

  // Slip-ring loss.
  if (in.slipring != SlipRingPlacement::None) {
    r.rings_per_motor = in.slipring == SlipRingPlacement::AfterEsc ? 3 : 2;
    std::optional<double> eta = in.slipring_efficiency;
    if (!eta) eta = in.slipring == SlipRingPlacement::AfterEsc ? stand.slipring_after_esc : stand.slipring_before_esc;
    if (!eta)
      throw InputError(stand.source_file.empty() ? "motor " + stand.name() : stand.source_file,
                       in.slipring == SlipRingPlacement::AfterEsc ? "slipring_relative_efficiency.after_esc"
                                                                  : "slipring_relative_efficiency.before_esc",
                       "missing (run motor fit with --compare-after-esc/--compare-before-esc, or give "
                       "--slipring-efficiency)");
    if (!(*eta > 0)) throw InputError("", "SizingInput.slipring_efficiency", "must be > 0");
    r.slipring_efficiency = std::min(1.0, *eta);  // a ring cannot make the motor more efficient
  }
  const double eta = r.slipring_efficiency;
  auto input_current = [&](double T) { return motor.current(T) / eta; };

  // Hover throttle and current per motor.
  if (motor.thrust_in_range(r.hover_thrust_N.min) && motor.thrust_in_range(r.hover_thrust_N.max)) {
    r.hover_throttle = Interval{motor.throttle_for_thrust(r.hover_thrust_N.min),
                                motor.throttle_for_thrust(r.hover_thrust_N.max)};
    r.hover_current_A = Interval{input_current(r.hover_thrust_N.min), input_current(r.hover_thrust_N.max)};
  } else if (r.can_hover) {
    r.warnings.push_back(fmt::format("hover thrust {:.2f}..{:.2f} N per motor is partly below the fitted range "
                                     "{:.2f}..{:.2f} N: hover throttle and current not given (not extrapolated)",
                                     r.hover_thrust_N.min, r.hover_thrust_N.max, r.motor_thrust_N.min,
                                     r.motor_thrust_N.max));
  }
  if (motor.thrust_in_range(r.required_max_thrust_N)) {
    r.max_throttle = motor.throttle_for_thrust(r.required_max_thrust_N);
    r.max_current_A = input_current(r.required_max_thrust_N);
  }
  if (in.slipring != SlipRingPlacement::None) {
    if (motor.thrust_in_range(r.hover_thrust_N.max))
      r.slipring_hover_A = slipring_current(in.slipring, input_current(r.hover_thrust_N.max),
                                            motor.throttle_for_thrust(r.hover_thrust_N.max));
    if (r.max_current_A) r.slipring_max_A = slipring_current(in.slipring, *r.max_current_A, *r.max_throttle);
    r.slipring_rating_A = in.slipring_rating_A;
    if (in.slipring_rating_A) {
      const double worst = r.slipring_max_A.value_or(r.slipring_hover_A.value_or(0));
      r.slipring_rating_exceeded = worst > *in.slipring_rating_A;
      if (r.slipring_rating_exceeded)
        r.warnings.push_back(fmt::format("slip-ring current {:.1f} A exceeds the rating {:.1f} A", worst,
                                         *in.slipring_rating_A));
    }
  }

  // Hover power over all sampled orientations. A motor below the fitted
  // thrust range (e.g. an arm whose axis is vertical, near 0 N) is taken on
  // the straight line from 0 W at 0 N to the first fitted point.
  if (r.can_hover) {
    const double t_lo = r.motor_thrust_N.min, p_lo = motor.power(t_lo);
    double pmin = 1e300, pmax = 0;
    for (const auto& dist : env.thrust_per_weight) {
      double p = 0;
      for (double t : dist) {
        const double T = t * r.weight_N;
        if (T < t_lo) {
          p += p_lo * T / t_lo;
          ++r.motors_below_range;
        } else {
          p += motor.power(std::min(T, r.motor_thrust_N.max));
        }
      }
      p = p / eta + in.other_power_W;
      pmin = std::min(pmin, p);
      pmax = std::max(pmax, p);
    }
    r.hover_power_W = Interval{pmin, pmax};
    if (r.motors_below_range > 0)
      r.warnings.push_back(fmt::format("{} motor thrusts over the sampled orientations lie below the fitted range "
                                       "({:.2f} N): their power is interpolated linearly to 0 W at 0 N",
                                       r.motors_below_range, t_lo));
    if (in.battery)
      r.flight_time_min = Interval{in.battery->flight_time_min(pmax), in.battery->flight_time_min(pmin)};
  }
  return r;
}

}  // namespace momav::sizing
