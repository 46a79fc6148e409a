#pragma once
// Talking to the MOMAV controllers (the real drone: four) over an I2cBus: one cycle writes the
// throttles and arm set-points and reads telemetry and arm states. Every
// transfer is checked for errors and exact length. The per-board calls talk to one
// board each, so the flight loop can go on with the others when one fails; the
// all-board calls stop at the first failure and report it. No allocation.
#include <array>
#include <cstdint>

#include "hardware/i2c_bus.hpp"
#include "hardware/momav_codec.hpp"

namespace momav::hw {

struct LinkError {
  bool failed = false;
  std::uint8_t address = 0;
  bool write = false;  // write or read
  int result = 0;      // -errno, or the byte count of a short transfer
  int expected = 0;
  // "write to 0x09 failed: Input/output error" / "short read from 0x10: 19 of 20 bytes"
  void describe(char* buf, int size) const;
};

struct HardwareState {
  MotorTelemetry motor;
  ArmArray arm_position_rad{};  // arm order
  ArmArray arm_output{};        // arm order
  bool arm_watchdog[kMaxArmControllers] = {};  // first arm_controller_count used
  bool any_watchdog() const {
    bool any = motor.watchdog;
    for (bool w : arm_watchdog) any = any || w;
    return any;
  }
};

class MomavLink {
 public:
  MomavLink(I2cBus& bus, const HardwareConfig& config) : bus_(bus), codec_(config) {}
  const MomavCodec& codec() const { return codec_; }

  // Probes the controllers; returns the address of the first that did
  // not answer, or -1 when all did.
  int probe_all();
  // Throttles (clamped to [0, 1] by the codec) to the motor controller.
  LinkError write_throttles(const ArmArray& throttle);
  LinkError write_arm_setpoints(const ArmArray& angle_rad);
  LinkError read_state(HardwareState& out);
  // One board: arm controller k (0 .. arm_controller_count - 1) gets its two slots'
  // angles of angle_rad (`sent`, if given: the two angles as they went on the wire,
  // float32); a read fills only that board's arms (or the motor telemetry), and
  // nothing when it fails.
  LinkError write_arm_setpoints(int controller, const ArmArray& angle_rad, std::array<double, 2>* sent = nullptr);
  LinkError read_motor_state(HardwareState& out);
  LinkError read_arm_state(int controller, HardwareState& out);

 private:
  LinkError check(std::uint8_t addr, bool write, int result, int expected) const;
  I2cBus& bus_;
  MomavCodec codec_;
};

}  // namespace momav::hw
