#include "core/airframe.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <fmt/format.h>

#include "core/wrench_map.hpp"
#include "io/errors.hpp"

namespace momav::core {

Eigen::Vector3d Arm::thrust_at_angle(double a) const {
  if (kind == ArmKind::Fixed) return thrust_direction;
  return std::cos(a) * thrust_at_zero + std::sin(a) * rotation_axis.cross(thrust_at_zero);
}

int Airframe::dof() const {
  int d = 0;
  for (const auto& a : arms) d += a.dof();
  return d;
}
bool Airframe::all_rotating() const {
  for (const auto& a : arms)
    if (a.kind != ArmKind::Rotating) return false;
  return !arms.empty();
}
bool Airframe::all_fixed() const {
  for (const auto& a : arms)
    if (a.kind != ArmKind::Fixed) return false;
  return !arms.empty();
}

namespace {
bool is_unit(const Eigen::Vector3d& v) { return std::abs(v.norm() - 1.0) < 1e-9; }
}  // namespace

int actuation_rank(const Airframe& a) {
  // The effectiveness (force per unit thrust, torque per unit thrust with
  // positions scaled to unit mean arm length); rank 6 = fully actuated.
  if (a.arms.empty()) return 0;
  double mean_r = 0;
  for (const auto& arm : a.arms) mean_r += arm.position_m.norm();
  mean_r /= a.arm_count();
  if (!(mean_r > 0)) mean_r = 1;
  WrenchMap map(a, WrenchMap::Options{false});
  // Fixed-capacity types: no heap allocation (the flight module calls this
  // in the tick a failure is detected, core/actuator_failures.hpp).
  EffectivenessMatrix A = map.matrix();
  A.bottomRows<3>() /= mean_r;
  Eigen::JacobiSVD<EffectivenessMatrix> svd(A);
  const auto& s = svd.singularValues();
  int rank = 0;
  for (int k = 0; k < s.size(); ++k)
    if (s(k) > 1e-6 * s(0)) ++rank;
  return rank;
}

void validate_airframe(const Airframe& a) {
  const std::string& file = a.source_file.empty() ? a.name : a.source_file;
  if (a.arms.empty()) throw InputError(file, "arms", "no arms");
  if (a.arm_count() > kMaxArms)
    throw InputError(file, "arms", fmt::format("{} arms, at most {} supported", a.arm_count(), kMaxArms));
  for (int i = 0; i < a.arm_count(); ++i) {
    const Arm& arm = a.arms[i];
    const std::string f = fmt::format("arms[{}]", i);
    if (!arm.position_m.allFinite()) throw InputError(file, f + ".position_m", "not finite");
    if (arm.kind == ArmKind::Rotating) {
      if (!is_unit(arm.rotation_axis)) throw InputError(file, f + ".rotation_axis", "not a unit vector");
      if (!is_unit(arm.thrust_at_zero)) throw InputError(file, f + ".thrust_at_zero", "not a unit vector");
      if (std::abs(arm.rotation_axis.dot(arm.thrust_at_zero)) > 1e-3)
        throw InputError(file, f + ".thrust_at_zero", "not orthogonal to rotation_axis");
    } else if (!is_unit(arm.thrust_direction)) {
      throw InputError(file, f + ".thrust_direction", "not a unit vector");
    }
    if (!(arm.max_thrust_N > 0)) throw InputError(file, f + ".max_thrust_N", "must be > 0");
  }
  double mean_r = 0;
  for (const auto& arm : a.arms) mean_r += arm.position_m.norm();
  if (!(mean_r > 0)) throw InputError(file, "arms", "all arm positions are at the centre");
  const int rank = actuation_rank(a);
  if (rank < 6)
    throw InputError(file, "arms",
                     fmt::format("not fully actuated: only {} independent wrench directions (6 needed)", rank));
}

}  // namespace momav::core
