#include "flight/operator/remote_input.hpp"

#include <cmath>

namespace momav::flight {

void RemoteInput::on_frame(double now, const RadioFrame& f) {
  ++frames_;
  failsafe_ = f.failsafe;
  last_lost_ = !f.failsafe && f.frame_lost;
  if (f.failsafe) return;
  if (f.frame_lost) {
    ++lost_;
    return;
  }
  for (int k = 0; k < 16; ++k) {
    const double v = f.value[k];
    if (!have_) {
      filtered_[k] = v;  // the first frame starts the filter
      continue;
    }
    const double e = v - filtered_[k];
    filtered_[k] += (std::abs(e) > c_.smooth_threshold ? c_.smooth_fast : c_.smooth_slow) * e;
  }
  have_ = true;
  last_valid_t_ = now;
}

}  // namespace momav::flight
