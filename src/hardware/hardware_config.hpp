#pragma once
// The hardware file (configs/hardware/momav.yaml): which I2C address each
// controller has and which arm sits on which slot. docs/flight.md.
#include <array>
#include <cstdint>
#include <string>

namespace momav::hw {

constexpr int kMomavArms = 6;
constexpr int kArmControllers = 3;

struct ArmControllerConfig {
  std::uint8_t address = 0;
  std::array<int, 2> slot_arms{};  // slot 1, slot 2 -> arm index
};

// Actuator failure detection from telemetry (flight/failure_detector.hpp),
// section `failure_detection:` of the hardware file (all optional).
struct FailureDetectionConfig {
  // A motor has failed when, while commanded at least motor_min_throttle,
  // both its rpm and its current stay below their per-throttle floors
  // (rpm < motor_min_rpm_per_throttle x u, current <
  // motor_min_current_per_throttle_A x u) for motor_hold_s.
  double motor_min_throttle = 0.10;
  double motor_min_rpm_per_throttle = 8000;
  double motor_min_current_per_throttle_A = 8.0;
  double motor_hold_s = 0.02;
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
  std::array<int, kMomavArms> motor_slot_arms{};  // wire slot -> arm index
  double failsafe_timeout_s = 0.25;
  std::array<ArmControllerConfig, kArmControllers> arm_controllers{};
  double watchdog_hold_s = 0.2;
  FailureDetectionConfig failure_detection;
};

// Loads and validates (7-bit addresses, distinct; each permutation uses every
// arm exactly once). Throws InputError naming the file and field.
HardwareConfig load_hardware_config(const std::string& path);
HardwareConfig parse_hardware_config(const std::string& yaml_text, const std::string& origin);

}  // namespace momav::hw
