#pragma once
// Reading one section of the airframe file's `flight:` part whose keys are
// `enabled` (true/false) and positive numbers (flight/setpoint_shaper.hpp,
// flight/stale_pose_descent.hpp). InputError naming the file and field.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>

#include "io/errors.hpp"
#include "io/yaml_keys.hpp"

namespace momav::flight {

inline void read_flight_section(const YAML::Node& s, const std::string& file, const std::string& where, bool& enabled,
                                std::initializer_list<std::pair<const char*, double*>> keys) {
  if (!s || s.IsNull()) return;
  if (!s.IsMap()) throw InputError(file, where, "expected a mapping");
  for (const auto& kv : s) {
    const std::string key = io::yaml_key(kv.first, file, where);
    const std::string field = where + "." + key;
    try {
      if (key == "enabled") {
        enabled = kv.second.as<bool>();
        continue;
      }
      bool known = false;
      for (const auto& [name, ptr] : keys) {
        if (key != name) continue;
        known = true;
        const double v = kv.second.as<double>();
        if (!std::isfinite(v) || !(v > 0) || v > 1e6) throw InputError(file, field, "must be a positive number");
        *ptr = v;
      }
      if (!known) throw InputError(file, field, "unknown key");
    } catch (const YAML::Exception&) {
      throw InputError(file, field, key == "enabled" ? "expected true or false" : "expected a number");
    }
  }
}

}  // namespace momav::flight
