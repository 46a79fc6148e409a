#pragma once
// A decorator over the simulated I2C bus that fails transfers, as a real bus
// does with a loose connector or a board that stops answering: from the given
// simulated time on, the next N transfers (writes, reads, probes) to an
// address return -EIO (`--inject i2c-error:ADDR:N@T_S`). The flight software
// talks through it unchanged (hardware/momav_link.hpp). No allocation.
#include <array>

#include "hardware/i2c_bus.hpp"

namespace momav::simulation {

class FaultyI2cBus final : public hw::I2cBus {
 public:
  static constexpr int kMaxFaults = 16;
  explicit FaultyI2cBus(hw::I2cBus& inner) : inner_(inner) {}
  // Schedules N failing transfers to addr from at_s on; false when kMaxFaults are scheduled.
  bool add_fault(int addr, int count, double at_s);
  // The simulated time (called before every tick).
  void set_time(double t_s) { now_s_ = t_s; }
  int write(std::uint8_t addr, const std::uint8_t* data, int n) override;
  int read(std::uint8_t addr, std::uint8_t* data, int n) override;
  bool probe(std::uint8_t addr) override;
  std::string name() const override { return inner_.name(); }
  long failed_transfers() const { return failed_; }
  // Failing transfers still to come for addr (those already due and those scheduled later).
  long remaining(int addr) const;

 private:
  bool fail_now(std::uint8_t addr);  // consumes one failing transfer when one is due
  struct Fault {
    int addr = 0;
    long left = 0;
    double at_s = 0;
  };
  hw::I2cBus& inner_;
  std::array<Fault, kMaxFaults> faults_{};
  int n_faults_ = 0;
  double now_s_ = 0;
  long failed_ = 0;
};

}  // namespace momav::simulation
