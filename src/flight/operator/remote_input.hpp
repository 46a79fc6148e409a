#pragma once
// What the operator logic sees of the transmitter: per channel the value in
// [0, 1] after the real setup's two-speed smoothing, and the link state.
// A frame with the receiver's failsafe flag ends the link at once; a frame
// marked "frame lost" carries held values and does not refresh the link.
// The link is lost when no valid frame came for link_timeout_s, or while the
// receiver's latest link statistics (CRSF) report link quality 0.
//
// Radio sources (RadioSource) feed frames in: SerialRadio (a receiver on a
// serial port, SBUS or CRSF, remote_radio.hpp), ReplayRadio (a receiver's
// byte log, remote_replay.hpp) and ScriptedRadio (a CSV transmitter for
// simulated flights, remote_script.hpp). No allocation.
#include <array>

#include "flight/operator/remote_config.hpp"

namespace momav::flight {

struct RadioFrame {
  std::array<double, 16> value{};  // normalised to [0, 1]
  bool frame_lost = false, failsafe = false;
};

class RemoteInput {
 public:
  explicit RemoteInput(const RemoteConfig& c) : c_(c) {}
  void on_frame(double now_s, const RadioFrame& f);
  // The receiver's uplink link quality in percent (CRSF link statistics).
  void on_link_quality(int link_quality_pct) { link_quality_ = link_quality_pct; }
  bool link_ok(double now_s) const {
    return have_ && !failsafe_ && link_quality_ != 0 && now_s - last_valid_t_ <= c_.link_timeout_s + 1e-9;
  }
  // -1 until a receiver reported one (SBUS never does).
  int link_quality_pct() const { return link_quality_; }
  bool link_quality_zero() const { return link_quality_ == 0; }
  bool receiver_failsafe() const { return failsafe_; }
  // The latest frame was marked "frame lost" by the receiver (values held).
  bool last_frame_lost() const { return last_lost_; }
  bool has_values() const { return have_; }
  double channel(int ch) const { return filtered_[ch]; }
  double function(int f) const { return filtered_[c_.channel[f]]; }
  double last_valid_s() const { return last_valid_t_; }
  long frames() const { return frames_; }
  long lost_frames() const { return lost_; }
  const RemoteConfig& config() const { return c_; }

 private:
  const RemoteConfig& c_;
  std::array<double, 16> filtered_{};
  bool have_ = false, failsafe_ = false, last_lost_ = false;
  int link_quality_ = -1;
  double last_valid_t_ = -1e9;
  long frames_ = 0, lost_ = 0;
};

class RadioSource {
 public:
  virtual ~RadioSource() = default;
  // Hands every frame that arrived since the last call to `in`. Never blocks.
  virtual void poll(double now_s, RemoteInput& in) = 0;
  virtual const char* name() const = 0;
};

}  // namespace momav::flight
