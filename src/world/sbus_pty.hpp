#pragma once
// The transmitter as the ground computer sees it: SBUS frames (25 bytes,
// operator-interface.md) written to a pseudo-terminal, whose slave path the
// flight command opens as its --remote device. The frames carry a remote
// script's channel values (flight/operator/remote_script.hpp: t_s, ch0..ch15 in
// [0, 1], link); while the script's link is 0 nothing is written (the
// receiver's link is lost). One frame every frame_period_s.
// The world starts the script's clock when a flight command connects, and
// starts it again from its first row when another one connects (a restart).
#include <string>

#include "flight/operator/remote_script.hpp"

namespace momav::world {

class SbusPty {
 public:
  // Opens the pseudo-terminal (InputError when it cannot). raw_min/raw_max:
  // the raw SBUS values of channel value 0 and 1 (the remote file's).
  SbusPty(const flight::RemoteScript& script, double raw_min, double raw_max, double frame_period_s = 0.014);
  ~SbusPty();
  SbusPty(const SbusPty&) = delete;
  SbusPty& operator=(const SbusPty&) = delete;
  const std::string& slave_path() const { return slave_; }
  // Writes the frames due by now_s (one every frame period), with the
  // script's values at script_s.
  void advance(double now_s, double script_s);
  // Back to the script's first row (its clock restarts at 0).
  void restart() { row_ = 0; }
  long frames() const { return frames_; }

 private:
  const flight::RemoteScript& s_;
  double raw_min_, raw_max_, period_;
  int master_ = -1;
  std::string slave_;
  double next_s_ = 0;
  std::size_t row_ = 0;
  long frames_ = 0;
};

}  // namespace momav::world
