#pragma once
// The world's I2C devices on a local socket (i2c_world_protocol.hpp): a
// thread accepts clients (a flight process through libmomav_i2c_world.so;
// a restarted one reconnects) and answers each transfer at once from the
// bus, under the caller's mutex (the simulation thread holds it while it
// steps; it calls yield_to_transfers() before taking it again, so a
// transfer waits for at most the step in progress, also when the simulation
// runs behind and steps back to back). Keeps per-address counts, the time
// of the last write to each, and how long transfers waited for the mutex.
#include <array>
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "hardware/i2c_bus.hpp"

namespace momav::world {

class I2cSocketServer {
 public:
  // Listens on `path` (an existing socket file there is replaced). Throws
  // InputError naming the path when it cannot. now_s: the simulation clock
  // (read under the mutex).
  I2cSocketServer(const std::string& path, hw::I2cBus& bus, std::mutex& mutex, std::function<double()> now_s);
  ~I2cSocketServer();
  I2cSocketServer(const I2cSocketServer&) = delete;
  I2cSocketServer& operator=(const I2cSocketServer&) = delete;

  long transfers() const { return transfers_; }
  long clients() const { return clients_; }
  // Under the mutex: when the last successful write of `bytes` bytes to addr
  // happened (simulation time; < 0: never).
  double last_write_s(int addr) const { return last_write_s_[std::size_t(addr & 0x7F)]; }
  // The simulation thread, before it takes the mutex: lets a transfer that is
  // waiting for it go first (yields for at most max_s).
  void yield_to_transfers(double max_s = 0.002) const;
  // Under the mutex: the wait of the transfers so far for the mutex, s
  // (quantile q in [0, 1], resolution 10 us, capped at 0.1 s).
  double lock_wait_quantile_s(double q) const;
  double max_lock_wait_s() const { return max_wait_s_; }

 private:
  void serve();
  std::string path_;
  hw::I2cBus& bus_;
  std::mutex& mutex_;
  std::function<double()> now_;
  int listen_fd_ = -1;
  std::atomic<bool> stop_{false};
  std::atomic<long> transfers_{0}, clients_{0};
  std::array<double, 128> last_write_s_;
  std::atomic<int> waiting_{0};
  static constexpr int kWaitBins = 10001;  // 10 us each
  std::array<long, kWaitBins> wait_hist_{};
  long waits_ = 0;
  double max_wait_s_ = 0;
  std::thread thread_;
};

}  // namespace momav::world
