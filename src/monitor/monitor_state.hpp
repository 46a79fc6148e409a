#pragma once
// What the monitor knows: the latest telemetry frame, a short history for the
// page's plots, the events seen, and counts of rejected datagrams. Fed by the
// UDP receiver (live) or the replay player; read by the HTTP handlers. All
// methods are thread-safe.
//
// Sessions (live): the monitor follows one flight, the session of the first
// accepted datagram or the one it was given (--session). Datagrams of other
// sessions (another drone, a restarted flight) are counted per session and
// shown, never mixed into this flight's frames. Within the followed session a
// datagram whose sequence is not newer than the latest (reordered, repeated)
// is dropped and counted. Nothing a datagram says clears the history or the
// event list: events are kept in arrival order, the first kMaxEvents of them
// (a flight log holds at most 128), later ones only counted as missed.
#include <chrono>
#include <cstdint>
#include <deque>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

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
  long other_session = 0;  // well-formed datagrams of a session not followed
  long out_of_order = 0;   // followed session, sequence not newer than the latest
  long rejected() const { return foreign + wrong_version + bad_length + bad_field; }
};

// A session seen besides the followed one.
struct OtherSession {
  std::uint64_t session_id = 0;
  long datagrams = 0;
  double last_arrival_s = 0;
  double last_t_s = 0;
};

class MonitorState {
 public:
  // A live stream with no datagram for no_data_s shows as "no_data".
  static constexpr double kNoDataS = 0.4;
  static constexpr double kHistoryS = 6.0;       // plots show the last 5 s
  static constexpr double kHistoryStepS = 0.01;  // history keeps at most 100 frames per flight second

  static constexpr std::size_t kMaxEvents = 200;
  static constexpr std::size_t kMaxOtherSessions = 16;  // listed; more are only counted

  // `follow`: live, the session to follow (0: the first one that arrives).
  explicit MonitorState(bool replay = false, std::uint64_t follow = 0)
      : replay_(replay), following_(follow != 0), session_(follow) {}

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
  // The followed session (nullopt before the first datagram when none was given; 0 = a sender before version 3).
  std::optional<std::uint64_t> session() const;
  std::vector<OtherSession> other_sessions() const;

 private:
  void push_locked(const flight::TelemetryFrame& f, double now_s);
  nlohmann::json state_locked(double now_s) const;

  mutable std::mutex m_;
  bool replay_;
  bool following_;
  std::uint64_t session_;
  std::vector<OtherSession> others_;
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
  long events_seen_ = 0;  // the highest event_count taken (reset with the history)
  nlohmann::json replay_info_;
};

}  // namespace momav::monitor
