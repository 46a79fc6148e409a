#include "flight/operator/operator_arming.hpp"

#include <cmath>
#include <cstdio>

namespace momav::flight {

const char* to_string(ArmingRejection r) {
  switch (r) {
    case ArmingRejection::None: return "none";
    case ArmingRejection::RadioLink: return "radio_link_lost";
    case ArmingRejection::FaultLatched: return "fault_latched";
    case ArmingRejection::PoseNotFresh: return "pose_not_fresh";
    case ArmingRejection::BatteryLow: return "battery_low";
    case ArmingRejection::SticksNotNominal: return "sticks_not_nominal";
    case ArmingRejection::WrenchSetpoint: return "wrench_setpoint_too_large";
  }
  return "?";
}

ArmingRejection first_failing_check(const ArmingChecks& c, char* d, int n) {
  auto say = [&](ArmingRejection r, const char* fmt, auto... args) {
    if (d && n > 0) std::snprintf(d, std::size_t(n), fmt, args...);
    return r;
  };
  if (!c.link_ok) return say(ArmingRejection::RadioLink, "no valid radio frame (link lost or receiver failsafe)");
  if (c.fault_latched) return say(ArmingRejection::FaultLatched, "a fault is latched (restart needed)");
  if (!c.pose_fresh) return say(ArmingRejection::PoseNotFresh, "no fresh pose from motion capture");
  if (!(c.battery_V >= c.min_battery_V))
    return say(ArmingRejection::BatteryLow, "battery %.2f V below %.2f V", c.battery_V, c.min_battery_V);
  const char* names[5] = {"x", "y", "yaw", "pitch", "roll"};
  const double v[5] = {c.x, c.y, c.yaw, c.pitch, c.roll};
  for (int k = 0; k < 5; ++k)
    if (!(v[k] >= c.centre_min && v[k] <= c.centre_max))
      return say(ArmingRejection::SticksNotNominal, "%s stick %.3f not within %.2f..%.2f", names[k], v[k], c.centre_min,
                 c.centre_max);
  if (!(c.z < c.z_max)) return say(ArmingRejection::SticksNotNominal, "z stick %.3f not below %.2f", c.z, c.z_max);
  const Eigen::Vector3d& F = c.force_N;
  const Eigen::Vector3d& M = c.torque_Nm;
  if (!(std::abs(F.x()) < c.max_force_xy_N) || !(std::abs(F.y()) < c.max_force_xy_N) || !(F.z() < c.max_force_up_N))
    return say(ArmingRejection::WrenchSetpoint, "force set-point (%.2f, %.2f, %.2f) N beyond |Fx|,|Fy| < %.1f, Fz < %.1f",
               F.x(), F.y(), F.z(), c.max_force_xy_N, c.max_force_up_N);
  if (!(M.cwiseAbs().maxCoeff() < c.max_torque_Nm))
    return say(ArmingRejection::WrenchSetpoint, "torque set-point (%.3f, %.3f, %.3f) N m beyond %.2f per axis", M.x(),
               M.y(), M.z(), c.max_torque_Nm);
  return say(ArmingRejection::None, "ok");
}

ArmingGate::Action ArmingGate::update(bool up, const ArmingChecks& c) {
  switch (state_) {
    case State::WaitSwitchDown:
      if (!up && c.link_ok) state_ = State::Ready;
      return Action::None;
    case State::Rejected:
      if (!up) state_ = State::Ready;
      return Action::None;
    case State::Armed:
      if (!up) {
        state_ = State::Ready;
        return Action::Disarm;
      }
      return Action::None;
    case State::Ready:
      if (!up) return Action::None;
      rejection_ = first_failing_check(c, detail_, int(sizeof detail_));
      if (rejection_ == ArmingRejection::None) {
        state_ = State::Armed;
        return Action::Arm;
      }
      state_ = State::Rejected;
      return Action::Reject;
  }
  return Action::None;
}

}  // namespace momav::flight
