#pragma once
// The hardware file (configs/hardware/momav.yaml): which I2C address each
// controller has and which arm sits on which slot. docs/flight.md.
#include <array>
#include <cstdint>
#include <string>

namespace momav::hw {

// The real MOMAV drone: six motor slots on one motor controller, three arm
// controllers with two slots each (hardware-protocol.md).
constexpr int kMomavArms = 6;
constexpr int kArmControllers = 3;
// What a hardware file may describe (a simulated airframe of 4-12 arms, see
// simulation_layout): fixed-capacity arrays, the first arm_count entries used.
constexpr int kMaxArmSlots = 12;
constexpr int kMaxArmControllers = kMaxArmSlots / 2;
constexpr int kMinArmSlots = 4;

struct ArmControllerConfig {
  std::uint8_t address = 0;
  std::array<int, 2> slot_arms{};  // slot 1, slot 2 -> arm index; -1 = slot unused
};

// Actuator failure detection from telemetry (flight/failure_detector.hpp),
// section `failure_detection:` of the hardware file (all optional).
struct FailureDetectionConfig {
  // A motor has failed when, while commanded at least motor_min_throttle,
  // both its rpm and its current stay below their per-throttle floors
  // (rpm < motor_min_rpm_per_throttle x u, current <
  // motor_min_current_per_throttle_A x u) for motor_hold_s. A motor that
  // has just come up from below motor_min_throttle is not checked for
  // motor_spinup_s: from idle (below its dead band) it needs about three
  // spin-up time constants (~20 ms each) before its rpm reaches the floor,
  // and the ESC telemetry the motor board relays is up to ~8 ms old
  // (docs/sitl.md: without this a healthy motor leaving idle was declared out).
  double motor_min_throttle = 0.10;
  double motor_min_rpm_per_throttle = 8000;
  double motor_min_current_per_throttle_A = 8.0;
  double motor_hold_s = 0.02;
  double motor_spinup_s = 0.06;
  // An arm has jammed when its measured angle stays more than
  // arm_max_error_rad from its set-point while it moves slower than
  // arm_stalled_speed_rad_s, for arm_hold_s (a healthy arm that far from its
  // set-point turns at full speed once its ~18 ms delay has passed).
  double arm_max_error_rad = 0.25;
  double arm_stalled_speed_rad_s = 0.5;
  double arm_hold_s = 0.04;
  double grace_after_arming_s = 0.3;  // no checks right after arming (motors spinning up)
  bool enabled = true;
};

struct HardwareConfig {
  std::string source_file;
  std::string bus = "/dev/i2c-8";
  std::uint8_t motor_address = 0x09;
  int arm_count = kMomavArms;                         // motor slots = arms (the length of slot_arms)
  std::array<int, kMaxArmSlots> motor_slot_arms{};    // wire slot -> arm index (first arm_count)
  double failsafe_timeout_s = 0.25;
  int arm_controller_count = kArmControllers;
  std::array<ArmControllerConfig, kMaxArmControllers> arm_controllers{};  // first arm_controller_count
  double watchdog_hold_s = 0.2;
  FailureDetectionConfig failure_detection;
};

// Loads and validates (7-bit addresses, distinct; motor_controller.slot_arms
// names each of its 4-12 arms exactly once; arm controllers' slots name each
// arm at most once, -1 = unused slot). Throws InputError naming the file and field.
HardwareConfig load_hardware_config(const std::string& path);
HardwareConfig parse_hardware_config(const std::string& yaml_text, const std::string& origin);

// The board layout a simulated airframe of `arm_count` arms flies on when the
// hardware file has another slot count: one motor controller at the file's
// address with arm_count slots in arm order (throttle[arm_count] written,
// volt, curr[arm_count], rpm[arm_count], watchdog read), and ceil(R/2) arm
// controllers for the R rotating arms (rotating[i]), two slots each in arm
// order, at consecutive addresses from the file's first arm controller
// (skipping the motor controller's). Timing and failure detection are the
// file's. The real drone's file stays as it is.
HardwareConfig simulation_layout(const HardwareConfig& file, int arm_count, const std::array<bool, kMaxArmSlots>& rotating);

}  // namespace momav::hw
