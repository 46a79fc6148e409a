#include "simulation/faulty_i2c_bus.hpp"

#include <cerrno>

namespace momav::simulation {

bool FaultyI2cBus::add_fault(int addr, int count, double at_s) {
  if (n_faults_ == kMaxFaults) return false;
  faults_[std::size_t(n_faults_++)] = Fault{addr, count, at_s};
  return true;
}

bool FaultyI2cBus::fail_now(std::uint8_t addr) {
  for (int k = 0; k < n_faults_; ++k) {
    Fault& f = faults_[std::size_t(k)];
    if (f.addr == addr && f.left > 0 && now_s_ + 1e-12 >= f.at_s) {
      --f.left;
      ++failed_;
      return true;
    }
  }
  return false;
}

long FaultyI2cBus::remaining(int addr) const {
  long n = 0;
  for (int k = 0; k < n_faults_; ++k)
    if (faults_[std::size_t(k)].addr == addr) n += faults_[std::size_t(k)].left;
  return n;
}

int FaultyI2cBus::write(std::uint8_t addr, const std::uint8_t* data, int n) {
  return fail_now(addr) ? -EIO : inner_.write(addr, data, n);
}

int FaultyI2cBus::read(std::uint8_t addr, std::uint8_t* data, int n) {
  return fail_now(addr) ? -EIO : inner_.read(addr, data, n);
}

bool FaultyI2cBus::probe(std::uint8_t addr) { return fail_now(addr) ? false : inner_.probe(addr); }

}  // namespace momav::simulation
