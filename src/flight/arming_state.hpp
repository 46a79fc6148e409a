#pragma once
// The arming state machine and the fault latch of the flight loop.
//   Disarmed --arm (pose fresh, no fault latched)--> Armed --disarm--> Disarmed
//   any --fault--> Faulted (latched: throttle 0 from then on; only a restart clears it)
// Every transition is a log line (through the sink given to the flight loop).
#include <cstdint>

namespace momav::flight {

enum class ArmState { Disarmed, Armed, Faulted };
enum class Fault : std::uint8_t {
  None = 0,
  I2cFailure,      // failed or short I2C write/read
  StalePose,       // no pose update for the stale timeout (100 ms) while armed
  AllocatorFault,  // the allocator reached max_fail consecutive failures
  Watchdog,        // a controller raised its watchdog flag repeatedly
  LowBattery,      // battery below the set voltage
  Signal,          // SIGINT / SIGTERM
  RadioLinkLost,   // radio link lost with the link-loss reaction "cut" (operator_logic.hpp)
};
const char* to_string(ArmState s);
const char* to_string(Fault f);

class ArmingStateMachine {
 public:
  ArmState state() const { return state_; }
  bool armed() const { return state_ == ArmState::Armed; }
  Fault fault() const { return fault_; }
  // Returns true when armed after the call. Refused (false) when a fault is
  // latched or the pose is not fresh.
  bool request_arm(bool pose_fresh);
  void request_disarm();
  // Latches the first fault; later ones are ignored (the first cause is reported).
  // Returns true when this call latched it.
  bool latch(Fault f);

 private:
  ArmState state_ = ArmState::Disarmed;
  Fault fault_ = Fault::None;
};

}  // namespace momav::flight
