#include "hardware/momav_link.hpp"

#include <cstdio>
#include <cstring>

namespace momav::hw {

void LinkError::describe(char* buf, int size) const {
  if (!failed) {
    std::snprintf(buf, std::size_t(size), "ok");
  } else if (result < 0) {
    std::snprintf(buf, std::size_t(size), "I2C %s 0x%02x failed: %s", write ? "write to" : "read from", address,
                  std::strerror(-result));
  } else {
    std::snprintf(buf, std::size_t(size), "I2C short %s 0x%02x: %d of %d bytes", write ? "write to" : "read from",
                  address, result, expected);
  }
}

LinkError MomavLink::check(std::uint8_t addr, bool write, int result, int expected) const {
  LinkError e;
  if (result == expected) return e;
  e.failed = true;
  e.address = addr;
  e.write = write;
  e.result = result;
  e.expected = expected;
  return e;
}

int MomavLink::probe_all() {
  const auto& c = codec_.config();
  if (!bus_.probe(c.motor_address)) return c.motor_address;
  for (int k = 0; k < c.arm_controller_count; ++k)
    if (!bus_.probe(c.arm_controllers[std::size_t(k)].address)) return c.arm_controllers[std::size_t(k)].address;
  return -1;
}

LinkError MomavLink::write_throttles(const ArmArray& throttle) {
  const ThrottlePacket p = codec_.encode_throttles(throttle);
  const auto addr = codec_.config().motor_address;
  const int n = codec_.throttle_bytes();
  return check(addr, true, bus_.write(addr, p.data(), n), n);
}

LinkError MomavLink::write_arm_setpoints(int k, const ArmArray& angle, std::array<double, 2>* sent) {
  const ArmSetpointPacket p = codec_.encode_arm_setpoints(k, angle);
  if (sent) *sent = codec_.decode_arm_setpoints(p);
  const auto addr = codec_.config().arm_controllers[std::size_t(k)].address;
  return check(addr, true, bus_.write(addr, p.data(), int(p.size())), int(p.size()));
}

LinkError MomavLink::write_arm_setpoints(const ArmArray& angle) {
  for (int k = 0; k < codec_.config().arm_controller_count; ++k) {
    const LinkError e = write_arm_setpoints(k, angle);
    if (e.failed) return e;
  }
  return {};
}

LinkError MomavLink::read_motor_state(HardwareState& out) {
  const auto& c = codec_.config();
  TelemetryPacket t{};
  const int n = codec_.telemetry_bytes();
  const LinkError e = check(c.motor_address, false, bus_.read(c.motor_address, t.data(), n), n);
  if (!e.failed) out.motor = codec_.decode_telemetry(t);
  return e;
}

LinkError MomavLink::read_arm_state(int k, HardwareState& out) {
  const auto& c = codec_.config();
  ArmStatePacket p{};
  const auto addr = c.arm_controllers[std::size_t(k)].address;
  const LinkError e = check(addr, false, bus_.read(addr, p.data(), int(p.size())), int(p.size()));
  if (e.failed) return e;
  const ArmControllerState s = codec_.decode_arm_state(p);
  for (int slot = 0; slot < 2; ++slot) {
    const int arm = c.arm_controllers[std::size_t(k)].slot_arms[std::size_t(slot)];
    if (arm < 0) continue;
    out.arm_position_rad[std::size_t(arm)] = s.position_rad[slot];
    out.arm_output[std::size_t(arm)] = s.output[slot];
  }
  out.arm_watchdog[k] = s.watchdog;
  return e;
}

LinkError MomavLink::read_state(HardwareState& out) {
  LinkError e = read_motor_state(out);
  if (e.failed) return e;
  for (int k = 0; k < codec_.config().arm_controller_count; ++k) {
    e = read_arm_state(k, out);
    if (e.failed) return e;
  }
  return {};
}

}  // namespace momav::hw
