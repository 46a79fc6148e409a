#pragma once
// An airframe file read once (docs/airframe-format.md). The file is parsed
// into one YAML document; the airframe model (core/airframe.hpp) is built
// from it here, and every other layer takes its own section from the same
// document instead of reading the file again:
//
//   section            read by
//   (top level, arms)  airframe_from_yaml (core)
//   allocator          parse_allocator_section (flight/allocation/allocator_settings.hpp)
//   pose_controller    parse_pose_controller_section (flight/pose_controller.hpp)
//   flight             parse_flight_section (flight/setpoint_relaxation.hpp)
//   ground_contact     parse_ground_geometry (core/ground_geometry.hpp: legs, propellers, hull),
//                      plant::parse_ground_contact_section (plant/ground_contact.hpp: the contact model)
//
// The parser stays apart from the model: Airframe holds no YAML. The writer
// (airframe_yaml) is the reader's inverse for every field of the model.
#include <yaml-cpp/yaml.h>

#include <string>

#include "core/airframe.hpp"

namespace momav::core {

struct AirframeFile {
  std::string origin;  // the path (or name) messages name
  YAML::Node root;     // the parsed document: a map
  Airframe airframe;   // built from root and validated

  // The top-level section `key`: an undefined node (`!node`) when absent.
  YAML::Node section(const std::string& key) const {
    const YAML::Node& r = root;
    return r[key];
  }
};

// Reads the file at `path` once and builds the model. InputError naming the
// file (and the field) on any problem, as load_airframe.
AirframeFile read_airframe_file(const std::string& path);
// Same from YAML text already in memory; `origin` names it in messages.
AirframeFile parse_airframe_file(const std::string& yaml_text, const std::string& origin);

// The airframe model from a parsed document (its top-level map); InputError
// naming `origin` and the field.
Airframe airframe_from_yaml(const YAML::Node& root, const std::string& origin);

// An airframe file of `af` (comment lines first, "# "-prefixed): name,
// description, mass_kg, inertia_kg_m2, gravity_m_s2 (when not standard),
// motor constants and model, and each arm's position, rotation axis and
// zero-angle thrust (or fixed thrust direction), spin and max_thrust_N when
// given. Reading it back gives the same model (numbers to 12 significant digits).
std::string airframe_yaml(const Airframe& af, const std::string& comment = "");

}  // namespace momav::core
