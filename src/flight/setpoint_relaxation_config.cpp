// The `flight.setpoint_relaxation:` section of an airframe file
// (flight/setpoint_relaxation.hpp, docs/faults.md): its own file, apart from the
// relaxation itself, so the fuzz target fuzz_setpoint_relaxation links only the parser.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "core/airframe_file.hpp"
#include "flight/setpoint_relaxation.hpp"
#include "io/errors.hpp"
#include "io/text_file.hpp"
#include "io/yaml_keys.hpp"

namespace momav::flight {
using namespace momav::core;
namespace {

SetpointRelaxationConfig config_from(const YAML::Node& flight, const std::string& file) {
  SetpointRelaxationConfig c;
  if (!flight || flight.IsNull()) return c;
  if (!flight.IsMap()) throw InputError(file, "flight", "expected a mapping");
  // `flight:` holds only these sections (the others: setpoint_shaper.hpp, flight_loop.hpp): a misspelt
  // name must not mean the defaults.
  io::check_yaml_keys(flight, {"setpoint_relaxation", "setpoint_shaper", "stale_pose"}, file, "flight");
  const YAML::Node s = flight["setpoint_relaxation"];
  if (!s || s.IsNull()) return c;
  if (!s.IsMap()) throw InputError(file, "flight.setpoint_relaxation", "expected a mapping");
  const std::pair<const char*, double*> keys[] = {{"thrust_reserve", &c.thrust_reserve},
                                                  {"max_rate_rad_s", &c.max_rate_rad_s},
                                                  {"check_period_s", &c.check_period_s},
                                                  {"land_rate_m_s", &c.land_rate_m_s},
                                                  {"max_acceleration_m_s2", &c.max_acceleration_m_s2},
                                                  {"touchdown_gap_m", &c.touchdown_gap_m},
                                                  {"touchdown_speed_m_s", &c.touchdown_speed_m_s},
                                                  {"touchdown_hold_s", &c.touchdown_hold_s}};
  for (const auto& kv : s) {
    const std::string key = io::yaml_key(kv.first, file, "flight.setpoint_relaxation");
    const std::string field = "flight.setpoint_relaxation." + key;
    try {
      if (key == "enabled" || key == "level_first") {
        (key == "enabled" ? c.enabled : c.level_first.enabled) = kv.second.as<bool>();
        continue;
      }
      if (key == "level_tolerance_deg" || key == "turn_clearance_m") {
        const double v = kv.second.as<double>();
        const bool tol = key == "level_tolerance_deg";
        if (!std::isfinite(v) || (tol ? !(v > 0 && v <= 45) : !(v >= 0 && v <= 5)))
          throw InputError(file, field, tol ? "must be above 0 and at most 45 (degrees)" : "must be from 0 to 5 (m)");
        if (tol) c.level_first.level_tolerance_rad = v * M_PI / 180.0;
        else c.level_first.turn_clearance_m = v;
        continue;
      }
      if (key == "bisection_steps") {
        c.bisection_steps = kv.second.as<int>();
        if (c.bisection_steps < 1 || c.bisection_steps > 60) throw InputError(file, field, "must be from 1 to 60");
        continue;
      }
      if (key == "checks_per_tick") {
        c.checks_per_tick = kv.second.as<int>();
        if (c.checks_per_tick < 1 || c.checks_per_tick > SetpointRelaxation::kSphere)
          throw InputError(file, field, "must be from 1 to 128");
        continue;
      }
      bool known = false;
      for (const auto& [name, ptr] : keys) {
        if (key != name) continue;
        known = true;
        const double v = kv.second.as<double>();
        const bool reserve = ptr == &c.thrust_reserve;
        if (!std::isfinite(v) || (reserve ? (v < 0 || v >= 1) : !(v > 0)))
          throw InputError(file, field, reserve ? "must be from 0 to below 1" : "must be a positive number");
        *ptr = v;
      }
      if (!known) throw InputError(file, field, "unknown key");
    } catch (const YAML::Exception&) {
      throw InputError(file, field,
                       key == "enabled" || key == "level_first" ? "expected true or false" : "expected a number");
    }
  }
  return c;
}

}  // namespace

SetpointRelaxationConfig parse_flight_section(const YAML::Node& flight, const std::string& origin) {
  return config_from(flight, origin);
}

SetpointRelaxationConfig setpoint_relaxation_config(const AirframeFile& file) {
  return parse_flight_section(file.section("flight"), file.origin);
}

SetpointRelaxationConfig load_setpoint_relaxation_config(const std::string& path) {
  return parse_setpoint_relaxation_config(io::read_text_file(path, "airframe file"), path);
}

SetpointRelaxationConfig parse_setpoint_relaxation_config(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(origin, "", std::string("cannot read: ") + e.what());
  }
  if (!root || !root.IsMap()) return SetpointRelaxationConfig{};
  const YAML::Node& doc = root;
  return parse_flight_section(doc["flight"], origin);
}

}  // namespace momav::flight
