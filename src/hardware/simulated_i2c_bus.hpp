#pragma once
// An I2C bus in memory: slaves are I2cDevice objects at addresses; faults can
// be injected per address (failed or short writes/reads) and the last bytes
// written to each address are kept, so tests can look at "the wire".
#include <array>
#include <cstdint>

#include "hardware/i2c_bus.hpp"

namespace momav::hw {

enum class BusOp { Write, Read };
enum class FaultKind { None, Error, Short };

class SimulatedI2cBus final : public I2cBus {
 public:
  static constexpr int kMaxDevices = 8;
  static constexpr int kMaxPacket = 64;

  void attach(std::uint8_t addr, I2cDevice* device);
  // From the next transfer on, `count` transfers (-1 = all) of `op` to addr
  // fail (Error: -EIO) or transfer one byte fewer than asked (Short).
  void inject(std::uint8_t addr, BusOp op, FaultKind kind, int count = -1);
  void clear_faults();

  int write(std::uint8_t addr, const std::uint8_t* data, int n) override;
  int read(std::uint8_t addr, std::uint8_t* data, int n) override;
  bool probe(std::uint8_t addr) override;
  std::string name() const override { return "simulated"; }

  // The last bytes that reached the slave at addr (successful or short writes).
  int last_write(std::uint8_t addr, std::uint8_t* out) const;
  long writes(std::uint8_t addr) const;

 private:
  struct Slot {
    int addr = -1;
    I2cDevice* device = nullptr;
    FaultKind fault[2] = {FaultKind::None, FaultKind::None};
    int fault_count[2] = {0, 0};
    std::array<std::uint8_t, kMaxPacket> last{};
    int last_len = 0;
    long writes = 0;
  };
  Slot* find(std::uint8_t addr);
  const Slot* find(std::uint8_t addr) const;
  FaultKind take_fault(Slot& s, BusOp op);
  std::array<Slot, kMaxDevices> slots_{};
};

}  // namespace momav::hw
