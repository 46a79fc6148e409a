#pragma once
// What the monitor knows: the latest telemetry frame, a short history for the
// page's plots, the events seen, and counts of rejected datagrams. Fed by the
// UDP receiver (live) or the replay player; read by the HTTP handlers. All
// methods are thread-safe.
#include <chrono>
#include <cstdint>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "flight/telemetry/telemetry_codec.hpp"

namespace momav::monitor {

// Seconds on the steady clock (arrival times, "no data" ages).
inline double steady_now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct MonitorCounters {
  long datagrams = 0;  // everything received
  long accepted = 0;
  long foreign = 0, wrong_version = 0, bad_length = 0, bad_field = 0;
  long rejected() const { return foreign + wrong_version + bad_length + bad_field; }
};

class MonitorState {
 public:
  // A live stream with no datagram for no_data_s shows as "no_data".
  static constexpr double kNoDataS = 0.4;
  static constexpr double kHistoryS = 6.0;       // plots show the last 5 s
  static constexpr double kHistoryStepS = 0.01;  // history keeps at most 100 frames per flight second

  explicit MonitorState(bool replay = false) : replay_(replay) {}

  // Live: one datagram as received (decoded here; rejects are counted and ignored).
  void on_datagram(const std::uint8_t* data, std::size_t n, double now_s);
  // A decoded frame (live or replay).
  void push(const flight::TelemetryFrame& f, double now_s);
  // Forget history and events (a new flight, a replay seek); the page redraws.
  void reset();
  // Replay transport, shown in /state.json as "replay".
  void set_replay_info(nlohmann::json info);

  nlohmann::json state_json(double now_s) const;
  // /frames.json: the state plus the history frames with index > after.
  nlohmann::json frames_json(long after, double now_s) const;
  MonitorCounters counters() const;
  std::optional<flight::TelemetryFrame> latest() const;

 private:
  void push_locked(const flight::TelemetryFrame& f, double now_s);
  nlohmann::json state_locked(double now_s) const;

  mutable std::mutex m_;
  bool replay_;
  MonitorCounters c_;
  bool have_ = false;
  flight::TelemetryFrame latest_;
  double latest_arrival_s_ = 0;
  long epoch_ = 0, next_index_ = 0;
  struct Stored {
    long index;
    flight::TelemetryFrame frame;
  };
  std::deque<Stored> history_;
  struct Event {
    double t_s;
    std::string text;
  };
  std::deque<Event> events_;
  long events_missed_ = 0;
  nlohmann::json replay_info_;
};

}  // namespace momav::monitor
