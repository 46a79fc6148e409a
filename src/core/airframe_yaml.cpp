// Airframe files (YAML): parsing and validation. Format: docs/airframe-format.md.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <set>
#include <sstream>

#include "core/airframe.hpp"
#include "core/airframe_file.hpp"
#include "io/errors.hpp"
#include "io/yaml_keys.hpp"
#include "io/text_file.hpp"

namespace momav::core {
namespace {

struct Ctx {
  std::string file;
};

Eigen::Vector3d read_vec3(const Ctx& c, const YAML::Node& node, const std::string& field) {
  if (!node.IsSequence()) throw InputError(c.file, field, "expected a list of 3 numbers");
  if (node.size() != 3)
    throw InputError(c.file, field, fmt::format("expected 3 numbers, got {}", node.size()));
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    try {
      v(k) = node[k].as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(c.file, field, fmt::format("element {} is not a number", k));
    }
    if (!std::isfinite(v(k))) throw InputError(c.file, field, fmt::format("element {} is not finite", k));
  }
  return v;
}

Eigen::Vector3d read_direction(const Ctx& c, const YAML::Node& node, const std::string& field) {
  Eigen::Vector3d v = read_vec3(c, node, field);
  if (v.cwiseAbs().maxCoeff() == 0.0) throw InputError(c.file, field, "zero vector");
  v = v.stableNormalized();
  if (!v.allFinite()) throw InputError(c.file, field, "cannot be normalized");
  return v;
}

std::string read_string(const Ctx& c, const YAML::Node& node, const std::string& field) {
  if (!node.IsScalar()) throw InputError(c.file, field, "expected a text value");
  return node.as<std::string>();
}

double read_number(const Ctx& c, const YAML::Node& node, const std::string& field) {
  double x;
  try {
    x = node.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(c.file, field, "not a number");
  }
  if (!std::isfinite(x)) throw InputError(c.file, field, "not finite");
  return x;
}

double read_positive(const Ctx& c, const YAML::Node& node, const std::string& field) {
  const double x = read_number(c, node, field);
  if (!(x > 0)) throw InputError(c.file, field, "must be > 0");
  return x;
}

void check_keys(const Ctx& c, const YAML::Node& map, const std::set<std::string>& allowed,
                const std::string& where) {
  io::check_yaml_keys(map, allowed, c.file, where);
}

// A unit vector orthogonal to the unit vector x (for rotating arms whose file
// gives no zero-angle thrust direction).
Eigen::Vector3d any_orthogonal(const Eigen::Vector3d& x) {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  int k;
  x.cwiseAbs().minCoeff(&k);
  e(k) = 1.0;
  return (e - e.dot(x) * x).normalized();
}

Arm read_arm(const Ctx& c, const YAML::Node& node, int i, double default_max) {
  const std::string f = fmt::format("arms[{}]", i);
  if (!node.IsMap()) throw InputError(c.file, f, "expected a map");
  check_keys(c, node, {"position_m", "rotation_axis", "thrust_at_zero", "thrust_direction", "spin", "max_thrust_N"},
             f);
  Arm arm;
  if (!node["position_m"]) throw InputError(c.file, f + ".position_m", "missing");
  arm.position_m = read_vec3(c, node["position_m"], f + ".position_m");
  const bool rot = bool(node["rotation_axis"]);
  const bool fix = bool(node["thrust_direction"]);
  if (rot && fix)
    throw InputError(c.file, f, "give either rotation_axis (rotating arm) or thrust_direction (fixed arm), not both");
  if (!rot && !fix)
    throw InputError(c.file, f + ".rotation_axis", "missing (or thrust_direction for a fixed arm)");
  if (rot) {
    arm.kind = ArmKind::Rotating;
    arm.rotation_axis = read_direction(c, node["rotation_axis"], f + ".rotation_axis");
    if (node["thrust_at_zero"]) {
      Eigen::Vector3d z = read_direction(c, node["thrust_at_zero"], f + ".thrust_at_zero");
      const double d = z.dot(arm.rotation_axis);
      if (std::abs(d) > 1e-3)
        throw InputError(c.file, f + ".thrust_at_zero",
                         fmt::format("not orthogonal to rotation_axis (cosine {:.4f}, at most 0.001)", d));
      arm.thrust_at_zero = (z - d * arm.rotation_axis).normalized();  // exact orthogonality
    } else {
      arm.thrust_at_zero = any_orthogonal(arm.rotation_axis);
    }
  } else {
    if (node["thrust_at_zero"]) throw InputError(c.file, f + ".thrust_at_zero", "only for rotating arms");
    arm.kind = ArmKind::Fixed;
    arm.thrust_direction = read_direction(c, node["thrust_direction"], f + ".thrust_direction");
  }
  if (node["spin"]) {
    const double s = read_number(c, node["spin"], f + ".spin");
    if (s != 1.0 && s != -1.0) throw InputError(c.file, f + ".spin", "must be +1 or -1");
    arm.spin = int(s);
  }
  arm.max_thrust_N = node["max_thrust_N"] ? read_positive(c, node["max_thrust_N"], f + ".max_thrust_N") : default_max;
  return arm;
}

}  // namespace

namespace {

YAML::Node load_document(const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(origin, "", fmt::format("YAML syntax error at line {}: {}", e.mark.line + 1, e.msg));
  }
  return root;
}

}  // namespace

Airframe airframe_from_yaml(const YAML::Node& root, const std::string& origin) {
  Ctx c{origin};
  if (!root.IsMap()) throw InputError(origin, "", "expected a YAML map at the top level");
  // Sections read by other layers (flight allocator, pose controller, rendering) are allowed here.
  check_keys(c, root,
             {"name", "description", "mass_kg", "inertia_kg_m2", "gravity_m_s2", "motor", "arms", "allocator",
              "pose_controller", "flight", "render", "ground_contact"},
             "");
  Airframe a;
  a.source_file = origin;
  a.name = std::filesystem::path(origin).stem().string();
  if (root["name"]) a.title = read_string(c, root["name"], "name");
  if (root["description"]) a.description = read_string(c, root["description"], "description");
  if (root["mass_kg"]) a.mass_kg = read_positive(c, root["mass_kg"], "mass_kg");
  if (root["inertia_kg_m2"]) {
    Eigen::Vector3d I = read_vec3(c, root["inertia_kg_m2"], "inertia_kg_m2");
    if (!(I.minCoeff() > 0)) throw InputError(origin, "inertia_kg_m2", "every element must be > 0");
    a.inertia_kg_m2 = I;
  }
  if (root["gravity_m_s2"]) a.gravity_m_s2 = read_positive(c, root["gravity_m_s2"], "gravity_m_s2");
  double default_max = std::numeric_limits<double>::infinity();
  if (root["motor"]) {
    const YAML::Node m = root["motor"];
    if (!m.IsMap()) throw InputError(origin, "motor", "expected a map");
    check_keys(c, m, {"thrust_constant_N", "torque_constant_Nm", "max_thrust_N", "model"}, "motor");
    if (m["thrust_constant_N"]) a.motor.thrust_constant_N = read_positive(c, m["thrust_constant_N"], "motor.thrust_constant_N");
    if (m["torque_constant_Nm"]) a.motor.torque_constant_Nm = read_number(c, m["torque_constant_Nm"], "motor.torque_constant_Nm");
    if (m["max_thrust_N"]) default_max = read_positive(c, m["max_thrust_N"], "motor.max_thrust_N");
    if (const YAML::Node model = m["model"]) {
      if (!model.IsScalar() || model.Scalar().empty())
        throw InputError(origin, "motor.model", "expected the name or path of a motor-model file");
      a.motor.model = model.Scalar();
    }
    if (a.motor.has_torque() && !a.motor.has_thrust())
      throw InputError(origin, "motor.thrust_constant_N", "missing (needed with torque_constant_Nm)");
  }
  if (!root["arms"]) throw InputError(origin, "arms", "missing");
  const YAML::Node arms = root["arms"];
  if (!arms.IsSequence()) throw InputError(origin, "arms", "expected a list of arms");
  if (arms.size() > std::size_t(kMaxArms))
    throw InputError(origin, "arms", fmt::format("{} arms, at most {} supported", arms.size(), kMaxArms));
  for (std::size_t i = 0; i < arms.size(); ++i) a.arms.push_back(read_arm(c, arms[i], int(i), default_max));
  if (a.motor.has_torque())
    for (int i = 0; i < a.arm_count(); ++i)
      if (a.arms[i].spin == 0)
        throw InputError(origin, fmt::format("arms[{}].spin", i), "missing (needed with motor.torque_constant_Nm)");
  validate_airframe(a);
  return a;
}

Airframe parse_airframe(const std::string& text, const std::string& origin) {
  return airframe_from_yaml(load_document(text, origin), origin);
}

AirframeFile parse_airframe_file(const std::string& text, const std::string& origin) {
  AirframeFile f;
  f.origin = origin;
  f.root = load_document(text, origin);
  try {
    f.airframe = airframe_from_yaml(f.root, origin);
  } catch (const YAML::Exception& e) {
    throw InputError(origin, "", std::string("malformed YAML: ") + e.what());
  }
  return f;
}

AirframeFile read_airframe_file(const std::string& path) {
  return parse_airframe_file(io::read_text_file(path, "airframe file"), path);
}

Airframe load_airframe(const std::string& path) { return read_airframe_file(path).airframe; }

}  // namespace momav::core
