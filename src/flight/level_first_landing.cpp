// Level first, then down (flight/level_first_landing.hpp).
#include "flight/level_first_landing.hpp"

#include <algorithm>
#include <cmath>

namespace momav::flight {

double tilt_between_rad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const double c = (a * Eigen::Vector3d::UnitZ()).dot(b * Eigen::Vector3d::UnitZ());
  return std::acos(std::clamp(c, -1.0, 1.0));
}

Eigen::Quaterniond nearest_level(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d z = q.normalized() * Eigen::Vector3d::UnitZ();
  return (Eigen::Quaterniond::FromTwoVectors(z, Eigen::Vector3d::UnitZ()) * q).normalized();
}

void LevelFirstLanding::begin(double z_sp, double rest_z, double tilt) {
  rest_z_ = rest_z;
  hold_z_ = z_sp;
  if (!c_.enabled || tilt <= c_.level_tolerance_rad) {
    phase_ = Phase::Descending;
    return;
  }
  phase_ = Phase::Leveling;
  hold_z_ = std::max(z_sp, rest_z + c_.turn_clearance_m);
}

bool LevelFirstLanding::step(double z_sp, bool setpoint_level, double tilt) {
  if (!c_.enabled) return true;
  if (phase_ == Phase::Leveling) {
    if (setpoint_level && tilt <= c_.level_tolerance_rad) phase_ = Phase::Descending;
  } else if (tilt > 2.0 * c_.level_tolerance_rad) {
    phase_ = Phase::Leveling;
    hold_z_ = std::max(z_sp, rest_z_ + c_.turn_clearance_m);
  }
  return phase_ == Phase::Descending;
}

}  // namespace momav::flight
