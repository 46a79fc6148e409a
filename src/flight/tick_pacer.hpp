#pragma once
// The real drone's tick schedule (onboard_flight.cpp): tick k is due at
// start + k / rate on the steady clock. A tick that ends after the next
// tick's deadline is an overrun: the next tick then starts at once, and when
// the tick ended more than a whole period late the schedule restarts from
// that moment (the missed ticks are not run back to back).
#include <chrono>

namespace momav::flight {

class TickPacer {
 public:
  using clock = std::chrono::steady_clock;
  TickPacer(double rate_hz, clock::time_point start)
      : period_(std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / rate_hz))),
        next_(start) {}

  // After a tick that ended at `now`: the next tick's deadline (sleep until it). `late_s` is how
  // far after that deadline the tick ended (> 0: an overrun), else 0.
  clock::time_point next(clock::time_point now, double& late_s) {
    next_ += period_;
    late_s = 0;
    if (now > next_) {
      late_s = std::chrono::duration<double>(now - next_).count();
      if (now - next_ > period_) next_ = now;
    }
    return next_;
  }

 private:
  clock::duration period_;
  clock::time_point next_;
};

}  // namespace momav::flight
