// Airframe files (YAML) written from the model: the inverse of the reader in
// airframe_yaml.cpp (core/airframe_file.hpp, docs/airframe-format.md).
#include <fmt/format.h>

#include <cmath>
#include <string>

#include "core/airframe_file.hpp"

namespace momav::core {
namespace {

std::string vec(const Eigen::Vector3d& v) { return fmt::format("[{:.12g}, {:.12g}, {:.12g}]", v.x(), v.y(), v.z()); }

std::string quoted(const std::string& t) {
  std::string q = "\"";
  for (char c : t) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

std::string comment_lines(const std::string& comment) {
  std::string s;
  if (comment.empty()) return s;
  std::size_t start = 0;
  while (start <= comment.size()) {
    const std::size_t end = comment.find('\n', start);
    s += "# " + comment.substr(start, end == std::string::npos ? std::string::npos : end - start) + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return s;
}

std::string motor_section(const MotorConstants& m) {
  if (!m.has_thrust() && !m.has_torque() && m.model.empty()) return "";
  std::string s = "motor:\n";
  if (m.has_thrust()) s += fmt::format("  thrust_constant_N: {:.12g}\n", m.thrust_constant_N);
  if (m.has_torque()) s += fmt::format("  torque_constant_Nm: {:.12g}\n", m.torque_constant_Nm);
  if (!m.model.empty()) s += "  model: " + quoted(m.model) + "\n";
  return s;
}

std::string arm_entry(const Arm& a) {
  std::string s = "  - position_m: " + vec(a.position_m) + "\n";
  if (a.kind == ArmKind::Rotating) {
    s += "    rotation_axis: " + vec(a.rotation_axis) + "\n";
    s += "    thrust_at_zero: " + vec(a.thrust_at_zero) + "\n";
  } else {
    s += "    thrust_direction: " + vec(a.thrust_direction) + "\n";
  }
  if (a.spin != 0) s += fmt::format("    spin: {}\n", a.spin);
  if (std::isfinite(a.max_thrust_N)) s += fmt::format("    max_thrust_N: {:.12g}\n", a.max_thrust_N);
  return s;
}

}  // namespace

std::string airframe_yaml(const Airframe& af, const std::string& comment) {
  std::string s = comment_lines(comment);
  s += "name: " + quoted(af.title.empty() ? af.name : af.title) + "\n";
  if (!af.description.empty()) s += "description: " + quoted(af.description) + "\n";
  if (af.mass_kg) s += fmt::format("mass_kg: {:.12g}\n", *af.mass_kg);
  if (af.inertia_kg_m2) s += "inertia_kg_m2: " + vec(*af.inertia_kg_m2) + "\n";
  if (af.gravity_m_s2 != Airframe{}.gravity_m_s2) s += fmt::format("gravity_m_s2: {:.12g}\n", af.gravity_m_s2);
  s += motor_section(af.motor);
  s += "arms:\n";
  for (const Arm& a : af.arms) s += arm_entry(a);
  return s;
}

}  // namespace momav::core
