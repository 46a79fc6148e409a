#pragma once
// Arming by the transmitter's arm switch (operator-interface.md, the
// commander node), as a plain state machine:
//   WaitSwitchDown --switch seen down--> Ready
//   Ready --switch up, every check holds--> Armed
//   Ready --switch up, a check fails--> Rejected (logged with the reason)
//   Rejected --switch down--> Ready        (a rejected request stays rejected until then)
//   Armed --switch down--> Ready (disarm)
//   Armed --disarmed by the flight loop (fault, touchdown)--> WaitSwitchDown
// Checks, in this order (the first that fails is the reason): radio link,
// no latched fault, fresh pose, battery above its limit, sticks nominal,
// wrench set-point within the arming limits.
#include <cstdint>

#include <Eigen/Core>

namespace momav::flight {

enum class ArmingRejection : std::uint8_t {
  None = 0,
  RadioLink,        // "radio_link_lost"
  FaultLatched,     // "fault_latched"
  PoseNotFresh,     // "pose_not_fresh"
  BatteryLow,       // "battery_low"
  SticksNotNominal, // "sticks_not_nominal"
  WrenchSetpoint,   // "wrench_setpoint_too_large"
};
const char* to_string(ArmingRejection r);

struct ArmingChecks {
  bool link_ok = false, fault_latched = false, pose_fresh = false;
  double battery_V = 0, min_battery_V = 0;
  // Smoothed stick values in [0, 1].
  double x = 0.5, y = 0.5, z = 0, yaw = 0.5, pitch = 0.5, roll = 0.5;
  double centre_min = 0.45, centre_max = 0.55, z_max = 0.05;
  // PID output without the weight for the set-point the drone would get now.
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero(), torque_Nm = Eigen::Vector3d::Zero();
  double max_force_xy_N = 5.0, max_force_up_N = 5.0, max_torque_Nm = 0.5;
};

// The first failing check (None when all hold); `detail` (may be null) gets a
// human line with the numbers.
ArmingRejection first_failing_check(const ArmingChecks& c, char* detail, int detail_size);

class ArmingGate {
 public:
  enum class State : std::uint8_t { WaitSwitchDown, Ready, Armed, Rejected };
  enum class Action : std::uint8_t { None, Arm, Disarm, Reject };
  // One step with the arm switch position; for Reject, rejection() holds the reason.
  Action update(bool switch_up, const ArmingChecks& checks);
  // The flight loop disarmed (fault, touchdown, end): arming needs the switch down first.
  void disarmed_externally() {
    if (state_ == State::Armed) state_ = State::WaitSwitchDown;
  }
  State state() const { return state_; }
  ArmingRejection rejection() const { return rejection_; }
  const char* detail() const { return detail_; }

 private:
  State state_ = State::WaitSwitchDown;
  ArmingRejection rejection_ = ArmingRejection::None;
  char detail_[160] = {};
};

}  // namespace momav::flight
