#pragma once
// Plays recorded frames (a flight log) into the monitor state as if they
// were arriving live, at `speed` times real time, with pause, play and seek
// (the page's button and time slider, through POST /replay). At the end it
// pauses on the last frame; play then starts again from the beginning.
#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

#include "flight/telemetry/telemetry_codec.hpp"
#include "monitor/monitor_state.hpp"

namespace momav::monitor {

class ReplayPlayer {
 public:
  static constexpr double kStepS = 0.02;  // pushes a frame every 20 ms of wall time (50 Hz)

  // frames: non-empty, time non-decreasing. speed > 0.
  ReplayPlayer(std::vector<flight::TelemetryFrame> frames, double speed, MonitorState& state);
  ~ReplayPlayer();
  void start();
  void stop();

  void pause();
  void play();
  void seek(double t_s);  // clamped to the recording
  // One step of `wall_dt_s` (the thread calls this; tests call it directly).
  void step(double wall_dt_s);
  nlohmann::json info() const;
  double position_s() const;
  bool paused() const;

 private:
  void show_locked(bool refill);
  std::size_t index_at(double t) const;

  std::vector<flight::TelemetryFrame> frames_;
  double speed_;
  MonitorState& state_;
  mutable std::mutex m_;
  double t_ = 0;
  bool paused_ = false;
  std::size_t shown_ = std::size_t(-1);
  std::atomic<bool> run_{false};
  std::thread thread_;
};

}  // namespace momav::monitor
