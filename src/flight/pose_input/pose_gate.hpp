#pragma once
// The pose input's plausibility gate, between every pose source and the
// flight loop's estimator and controllers. A motion-capture frame is a
// measurement only if
//   * every number is finite and the quaternion has a usable norm (0.5..2
//     before normalising; NatNet sends unit quaternions);
//   * the position lies inside the flight volume (the lab's capture volume,
//     `flight: safety:` of the airframe file);
//   * it advances: its frame time (the source's clock; else its sequence
//     number) is later than the last accepted frame's; a stream that repeats
//     a frame time is stale, not fresh;
//   * it is reachable: the position is within max_speed_m_s x (time since the
//     last accepted frame) + jump_margin_m of that frame, the orientation
//     within max_rate_rad_s x time + jump_margin_rad. The allowance grows with
//     the time since the last accepted frame, so after rejected frames (or an
//     occlusion) the true pose is accepted again once it is reachable.
// A rejected frame is counted by reason and never reaches the estimator or a
// controller state (the loop then sees no fresh pose: the stale-pose rule).
// No allocation.
#include <cstdint>

#include "flight/pose_input/pose_source.hpp"

namespace momav::flight {

struct PoseGateOptions {
  double volume_min_m[3] = {-10.0, -10.0, -1.0};
  double volume_max_m[3] = {10.0, 10.0, 10.0};
  double max_speed_m_s = 5.0;       // no faster than this: beyond the drone's reach
  // A tumble must stay visible: after a second motor failure (10 N copy, orientation sweep) the simulated
  // drone turned at 18.7 rad/s and a 12 rad/s gate rejected every frame of it, so the loop went
  // open-loop mid-tumble and fell. 40 rad/s (2300 deg/s) is twice that, and still rejects an
  // orientation glitch of more than 12 deg in one 240 Hz frame.
  double max_rate_rad_s = 40.0;
  double jump_margin_m = 0.02;      // noise allowance per frame
  double jump_margin_rad = 0.035;   // 2 deg
};

enum class PoseRejection : std::uint8_t { None = 0, NonFinite, OutsideVolume, NotAdvancing, Jump };
const char* to_string(PoseRejection r);

struct PoseRejectionCounts {
  long non_finite = 0, outside_volume = 0, not_advancing = 0, jump = 0;
  long total() const { return non_finite + outside_volume + not_advancing + jump; }
};

class PoseGate {
 public:
  explicit PoseGate(const PoseGateOptions& o = {}) : o_(o) {}
  // receive_time_s: the loop's clock (used when the frame has no time of its own).
  PoseRejection check(const PoseSample& s, double receive_time_s);
  const PoseRejectionCounts& counts() const { return n_; }
  PoseRejection last_rejection() const { return last_; }
  const PoseGateOptions& options() const { return o_; }

 private:
  PoseGateOptions o_;
  PoseRejectionCounts n_;
  PoseRejection last_ = PoseRejection::None;
  bool have_ = false;
  PoseSample last_ok_;
  double last_ok_arrival_ = 0;
};

}  // namespace momav::flight
