#include "core/actuator_failures.hpp"

#include <stdexcept>

namespace momav::core {

const char* to_string(FailureKind k) { return k == FailureKind::MotorOut ? "motor" : "arm_jam"; }

int ActuatorFailures::count() const {
  int c = 0;
  for (std::uint32_t m = motor_out | arm_jammed; m; m &= m - 1) ++c;
  return c;
}

bool ActuatorFailures::operator==(const ActuatorFailures& o) const {
  if (motor_out != o.motor_out || arm_jammed != o.arm_jammed) return false;
  for (int i = 0; i < kMaxArms; ++i)
    if (jammed(i) && jam_angle_rad[std::size_t(i)] != o.jam_angle_rad[std::size_t(i)]) return false;
  return true;
}

DegradedAirframe apply_failures(const Airframe& intact, const ActuatorFailures& f) {
  DegradedAirframe d;
  d.airframe = intact;
  d.original_arm.reserve(intact.arms.size());
  apply_failures(intact, f, d);
  return d;
}

void apply_failures(const Airframe& intact, const ActuatorFailures& f, DegradedAirframe& d) {
  const int n = intact.arm_count();
  if (n < 32 && ((f.motor_out | f.arm_jammed) >> n) != 0)
    throw std::invalid_argument("apply_failures: failed arm index outside the airframe");
  d.airframe.motor = intact.motor;
  d.airframe.mass_kg = intact.mass_kg;
  d.airframe.inertia_kg_m2 = intact.inertia_kg_m2;
  d.airframe.gravity_m_s2 = intact.gravity_m_s2;
  d.airframe.arms.clear();  // keeps the capacity
  d.original_arm.clear();
  d.push_only = 0;
  for (int i = 0; i < n; ++i) {
    if (f.motor_failed(i)) continue;
    Arm arm = intact.arms[std::size_t(i)];
    if (f.jammed(i) && arm.kind == ArmKind::Rotating) {
      arm.thrust_direction = arm.thrust_at_angle(f.jam_angle_rad[std::size_t(i)]).normalized();
      arm.kind = ArmKind::Fixed;
      d.push_only |= 1u << d.airframe.arms.size();
    }
    d.original_arm.push_back(i);
    d.airframe.arms.push_back(arm);
  }
  d.rank = actuation_rank(d.airframe);
}

HoverLimits degraded_limits(const DegradedAirframe& d, const HoverLimits& intact) {
  HoverLimits lim;
  lim.unidirectional = intact.unidirectional;
  lim.push_only_arms = d.push_only;
  if (intact.has_max_thrust()) {
    lim.max_thrust.resize(d.airframe.arm_count());
    for (int k = 0; k < d.airframe.arm_count(); ++k) lim.max_thrust(k) = intact.max_thrust(d.original_arm[std::size_t(k)]);
  }
  return lim;
}

std::vector<ActuatorFailures> motor_failure_sets(int arms, int k) {
  if (k < 1 || k > 2) throw std::invalid_argument("motor_failure_sets: k must be 1 or 2");
  std::vector<ActuatorFailures> out;
  for (int i = 0; i < arms; ++i) {
    if (k == 1) {
      ActuatorFailures f;
      f.fail_motor(i);
      out.push_back(f);
      continue;
    }
    for (int j = i + 1; j < arms; ++j) {
      ActuatorFailures f;
      f.fail_motor(i);
      f.fail_motor(j);
      out.push_back(f);
    }
  }
  return out;
}

}  // namespace momav::core
