#include "sizing/sizing_report.hpp"

#include <fmt/format.h>
#include <sstream>

namespace momav::sizing {
namespace {

nlohmann::json range(const std::optional<Interval>& i) {
  if (!i) return {{"min", nullptr}, {"max", nullptr}};
  return {{"min", i->min}, {"max", i->max}};
}
nlohmann::json opt(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); }
std::string num(const std::optional<double>& x, const char* f) { return x ? fmt::format(fmt::runtime(f), *x) : "n/a"; }

}  // namespace

nlohmann::json sizing_json(const SizingResult& r, const SizingInput& in) {
  nlohmann::json j;
  j["geometry"] = r.airframe;
  j["motor"] = r.motor;
  j["mass_kg"] = r.mass_kg;
  j["motors"] = r.motors;
  j["voltage_V"] = r.voltage_V;
  j["x2"] = {{"min", r.x2.min}, {"max", r.x2.max}};
  j["x2_source"] = r.x2.source;
  j["x2_min_at_deg"] = {{"roll", r.x2.min_roll_deg}, {"pitch", r.x2.min_pitch_deg}};
  j["x2_max_at_deg"] = {{"roll", r.x2.max_roll_deg}, {"pitch", r.x2.max_pitch_deg}};
  j["hover_thrust_per_motor_N"] = range(r.hover_thrust_N);
  j["margin"] = in.margin;
  j["required_max_thrust_per_motor_N"] = r.required_max_thrust_N;
  if (r.failure_hover_thrust_N) {
    j["survive_failures"] = 1;
    j["failure_case"] = in.failure_case;
    j["failure_hover_thrust_per_motor_N"] = opt(r.failure_hover_thrust_N);
  }
  j["motor_thrust_range_N"] = range(r.motor_thrust_N);
  j["can_hover"] = r.can_hover;
  j["motor_ok"] = r.motor_ok;
  j["hover_throttle"] = range(r.hover_throttle);
  j["hover_current_per_motor_A"] = range(r.hover_current_A);
  j["max_thrust_throttle"] = opt(r.max_throttle);
  j["max_thrust_current_per_motor_A"] = opt(r.max_current_A);
  j["slipring"] = to_string(in.slipring);
  j["slipring_relative_efficiency"] = r.slipring_efficiency;
  j["slipring_current_kind"] = in.slipring == SlipRingPlacement::AfterEsc    ? "phase"
                               : in.slipring == SlipRingPlacement::BeforeEsc ? "dc"
                                                                             : "none";
  // The design current of a ring: at the required maximum thrust.
  j["slipring_current_A"] = opt(r.slipring_max_A);
  j["slipring_current_hover_A"] = opt(r.slipring_hover_A);
  j["slipring_rating_A"] = opt(r.slipring_rating_A);
  j["slipring_rating_exceeded"] = r.slipring_rating_exceeded;
  // Conservative figures: the orientation needing the most power.
  j["hover_power_W"] = r.hover_power_W ? nlohmann::json(r.hover_power_W->max) : nlohmann::json(nullptr);
  j["hover_power_range_W"] = range(r.hover_power_W);
  j["other_power_W"] = in.other_power_W;
  j["battery"] = in.battery ? nlohmann::json(r.battery) : nlohmann::json(nullptr);
  j["flight_time_min"] = r.flight_time_min ? nlohmann::json(r.flight_time_min->min) : nlohmann::json(nullptr);
  j["flight_time_range_min"] = range(r.flight_time_min);
  j["warnings"] = r.warnings;
  return j;
}

std::string sizing_text(const SizingResult& r, const SizingInput& in) {
  std::ostringstream o;
  o << fmt::format("{} with {} x {}, {:.3f} kg, at {:.1f} V{}\n", r.airframe, r.motors, r.motor, r.mass_kg, r.voltage_V,
                   r.battery.empty() ? " (stand voltage)" : " (" + r.battery + ")");
  o << fmt::format("  X2 {:.3f} (worst, roll {:.0f} pitch {:.0f} deg) .. {:.3f} (best)   [{}]\n", r.x2.min,
                   r.x2.min_roll_deg, r.x2.min_pitch_deg, r.x2.max, r.x2.source);
  o << fmt::format("  hover thrust per motor   {:.2f} .. {:.2f} N\n", r.hover_thrust_N.min, r.hover_thrust_N.max);
  o << fmt::format("  required max thrust      {:.2f} N (margin {:.2f}); motor gives {:.2f} .. {:.2f} N -> {}\n",
                   r.required_max_thrust_N, in.margin, r.motor_thrust_N.min, r.motor_thrust_N.max,
                   r.motor_ok ? "OK" : "NOT OK");
  if (r.failure_hover_thrust_N)
    o << fmt::format("  worst single failure     {} needs {} N per motor to hover (required max thrust includes it)\n",
                     in.failure_case, num(r.failure_hover_thrust_N, "{:.2f}"));
  if (r.hover_throttle)
    o << fmt::format("  hover throttle           {:.3f} .. {:.3f}\n", r.hover_throttle->min, r.hover_throttle->max);
  if (r.hover_current_A)
    o << fmt::format("  hover current per motor  {:.2f} .. {:.2f} A\n", r.hover_current_A->min, r.hover_current_A->max);
  o << fmt::format("  at max thrust            throttle {}, current {} A\n", num(r.max_throttle, "{:.3f}"),
                   num(r.max_current_A, "{:.2f}"));
  if (in.slipring != SlipRingPlacement::None)
    o << fmt::format("  slip rings {} ({} per motor, {} current, efficiency {:.3f}): {} A at hover, {} A at max\n",
                     to_string(in.slipring), r.rings_per_motor,
                     in.slipring == SlipRingPlacement::AfterEsc ? "phase" : "DC", r.slipring_efficiency,
                     num(r.slipring_hover_A, "{:.1f}"), num(r.slipring_max_A, "{:.1f}"));
  if (r.hover_power_W)
    o << fmt::format("  hover power              {:.0f} .. {:.0f} W over orientations\n", r.hover_power_W->min,
                     r.hover_power_W->max);
  if (r.flight_time_min)
    o << fmt::format("  hover flight time        {:.1f} .. {:.1f} min\n", r.flight_time_min->min, r.flight_time_min->max);
  return o.str();
}

}  // namespace momav::sizing
