#include "flight/arming_state.hpp"

namespace momav::flight {

const char* to_string(ArmState s) {
  switch (s) {
    case ArmState::Disarmed: return "disarmed";
    case ArmState::Armed: return "armed";
    case ArmState::Faulted: return "faulted";
  }
  return "?";
}

const char* to_string(Fault f) {
  switch (f) {
    case Fault::None: return "none";
    case Fault::I2cFailure: return "i2c_failure";
    case Fault::StalePose: return "stale_pose";
    case Fault::AllocatorFault: return "allocator_fault";
    case Fault::Watchdog: return "watchdog";
    case Fault::LowBattery: return "low_battery";
    case Fault::Signal: return "signal";
    case Fault::RadioLinkLost: return "radio_link_lost";
  }
  return "?";
}

bool ArmingStateMachine::request_arm(bool pose_fresh) {
  if (state_ == ArmState::Faulted || fault_ != Fault::None || !pose_fresh) return state_ == ArmState::Armed;
  state_ = ArmState::Armed;
  return true;
}

void ArmingStateMachine::request_disarm() {
  if (state_ == ArmState::Armed) state_ = ArmState::Disarmed;
}

bool ArmingStateMachine::latch(Fault f) {
  if (f == Fault::None || fault_ != Fault::None) return false;
  fault_ = f;
  state_ = ArmState::Faulted;
  return true;
}

}  // namespace momav::flight
