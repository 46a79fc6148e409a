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

struct HardwareConfig {
  std::string source_file;
  std::string bus = "/dev/i2c-8";
  std::uint8_t motor_address = 0x09;
  std::array<int, kMomavArms> motor_slot_arms{};  // wire slot -> arm index
  double failsafe_timeout_s = 0.25;
  std::array<ArmControllerConfig, kArmControllers> arm_controllers{};
  double watchdog_hold_s = 0.2;
};

// Loads and validates (7-bit addresses, distinct; each permutation uses every
// arm exactly once). Throws InputError naming the file and field.
HardwareConfig load_hardware_config(const std::string& path);
HardwareConfig parse_hardware_config(const std::string& yaml_text, const std::string& origin);

}  // namespace momav::hw
