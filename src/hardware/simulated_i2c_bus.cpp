#include "hardware/simulated_i2c_bus.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace momav::hw {

void SimulatedI2cBus::attach(std::uint8_t addr, I2cDevice* device) {
  for (auto& s : slots_)
    if (s.addr == addr || s.addr < 0) {
      s = Slot{};
      s.addr = addr;
      s.device = device;
      return;
    }
  throw std::runtime_error("simulated I2C bus: too many devices");
}

SimulatedI2cBus::Slot* SimulatedI2cBus::find(std::uint8_t addr) {
  for (auto& s : slots_)
    if (s.addr == addr) return &s;
  return nullptr;
}
const SimulatedI2cBus::Slot* SimulatedI2cBus::find(std::uint8_t addr) const {
  for (const auto& s : slots_)
    if (s.addr == addr) return &s;
  return nullptr;
}

void SimulatedI2cBus::inject(std::uint8_t addr, BusOp op, FaultKind kind, int count) {
  Slot* s = find(addr);
  if (!s) throw std::runtime_error("simulated I2C bus: no device at that address");
  s->fault[int(op)] = kind;
  s->fault_count[int(op)] = count;
}

void SimulatedI2cBus::clear_faults() {
  for (auto& s : slots_) s.fault[0] = s.fault[1] = FaultKind::None;
}

FaultKind SimulatedI2cBus::take_fault(Slot& s, BusOp op) {
  const int k = int(op);
  const FaultKind f = s.fault[k];
  if (f == FaultKind::None || s.fault_count[k] == 0) return FaultKind::None;
  if (s.fault_count[k] > 0 && --s.fault_count[k] == 0) s.fault[k] = FaultKind::None;
  return f;
}

int SimulatedI2cBus::write(std::uint8_t addr, const std::uint8_t* data, int n) {
  Slot* s = find(addr);
  if (!s || !s->device) return -ENXIO;
  const FaultKind f = take_fault(*s, BusOp::Write);
  if (f == FaultKind::Error) return -EIO;
  const int sent = f == FaultKind::Short ? std::max(0, n - 1) : n;
  s->last_len = std::min(sent, kMaxPacket);
  std::memcpy(s->last.data(), data, std::size_t(s->last_len));
  ++s->writes;
  if (!s->device->on_write(data, sent)) return -EIO;
  return sent;
}

int SimulatedI2cBus::read(std::uint8_t addr, std::uint8_t* data, int n) {
  Slot* s = find(addr);
  if (!s || !s->device) return -ENXIO;
  const FaultKind f = take_fault(*s, BusOp::Read);
  if (f == FaultKind::Error) return -EIO;
  const int got = s->device->on_read(data, n);
  return f == FaultKind::Short ? std::max(0, std::min(got, n - 1)) : got;
}

bool SimulatedI2cBus::probe(std::uint8_t addr) {
  const Slot* s = find(addr);
  return s && s->device;
}

int SimulatedI2cBus::last_write(std::uint8_t addr, std::uint8_t* out) const {
  const Slot* s = find(addr);
  if (!s) return 0;
  std::memcpy(out, s->last.data(), std::size_t(s->last_len));
  return s->last_len;
}

long SimulatedI2cBus::writes(std::uint8_t addr) const {
  const Slot* s = find(addr);
  return s ? s->writes : 0;
}

}  // namespace momav::hw
