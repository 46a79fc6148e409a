#pragma once
// The airframe model: where each motor sits and which thrust directions it
// can take. Loaded from a YAML file (docs/airframe-format.md). This is the one
// description of a drone used by every command.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace momav::core {

constexpr int kMaxArms = 12;
constexpr int kMaxDof = 2 * kMaxArms;

enum class ArmKind { Rotating, Fixed };

struct Arm {
  ArmKind kind = ArmKind::Fixed;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // r_i, body frame
  // Rotating arm: the thrust lies in the plane orthogonal to rotation_axis;
  // at arm angle a it is n(a) = rot(x, a) z with z = thrust_at_zero.
  Eigen::Vector3d rotation_axis = Eigen::Vector3d::UnitX();  // x_i (unit)
  Eigen::Vector3d thrust_at_zero = Eigen::Vector3d::UnitZ();  // z_i (unit, orthogonal to x_i)
  // Fixed-tilt arm: thrust along thrust_direction (unit).
  Eigen::Vector3d thrust_direction = Eigen::Vector3d::UnitZ();
  int spin = 0;  // s_i: +1 / -1 (propeller drag torque sign along n_i); 0 = not given
  double max_thrust_N = std::numeric_limits<double>::infinity();

  int dof() const { return kind == ArmKind::Rotating ? 2 : 1; }
  // Orthonormal directions the arm's force is a combination of:
  // rotating: z_i and y_i = x_i x z_i; fixed: the thrust direction.
  Eigen::Vector3d basis(int k) const {
    if (kind == ArmKind::Fixed) return thrust_direction;
    return k == 0 ? thrust_at_zero : Eigen::Vector3d(rotation_axis.cross(thrust_at_zero));
  }
  // Rotating arm thrust direction at angle a: n = cos(a) z + sin(a) (x cross z).
  Eigen::Vector3d thrust_at_angle(double a) const;
};

struct MotorConstants {
  double thrust_constant_N = std::numeric_limits<double>::quiet_NaN();   // mu: thrust at throttle 1
  double torque_constant_Nm = std::numeric_limits<double>::quiet_NaN();  // tau: drag torque at throttle 1
  // Optional: the fitted motor model of the real motors (a motor-model file
  // name, configs/motors/NAME.yaml, or path; momav motor fit): what
  // `momav fly --sim` simulates by default. Empty: none known.
  std::string model;
  bool has_thrust() const { return thrust_constant_N == thrust_constant_N; }
  bool has_torque() const { return torque_constant_Nm == torque_constant_Nm; }
};

struct Airframe {
  std::string name;         // file stem (the name results are filed under)
  std::string title;        // the file's optional "name:" field, for display
  std::string source_file;  // path it was loaded from
  std::string description;
  std::vector<Arm> arms;
  MotorConstants motor;
  std::optional<double> mass_kg;
  std::optional<Eigen::Vector3d> inertia_kg_m2;  // diagonal Ixx, Iyy, Izz
  double gravity_m_s2 = 9.80665;

  int arm_count() const { return int(arms.size()); }
  int dof() const;
  bool all_rotating() const;
  bool all_fixed() const;
};

// Loads and validates an airframe file. Throws InputError naming the file and
// the field on any problem (missing field, bad vector, not fully actuated...).
Airframe load_airframe(const std::string& path);
// Same, from YAML text (for tests); `origin` is used in messages.
Airframe parse_airframe(const std::string& yaml_text, const std::string& origin);
// Structural checks shared by the loader and programmatic construction:
// unit vectors, orthogonality, full actuation. Throws InputError.
void validate_airframe(const Airframe& a);
// Number of independent wrench directions the arms span (6 = fully actuated):
// singular values of the 6 x dof effectiveness (torque rows over the mean arm
// length) above 1e-6 of the largest. No validation, works on any arm list.
int actuation_rank(const Airframe& a);

}  // namespace momav::core
