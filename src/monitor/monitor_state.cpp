#include "monitor/monitor_state.hpp"

#include <cmath>

#include "monitor/telemetry_json.hpp"

namespace momav::monitor {
using namespace momav::flight;

namespace {
constexpr std::size_t kMaxEvents = 200;
}

void MonitorState::on_datagram(const std::uint8_t* data, std::size_t n, double now_s) {
  const TelemetryDecoded d = decode_telemetry(data, n);
  std::lock_guard<std::mutex> lock(m_);
  ++c_.datagrams;
  switch (d.error) {
    case TelemetryError::None: break;
    case TelemetryError::Foreign: ++c_.foreign; return;
    case TelemetryError::WrongVersion: ++c_.wrong_version; return;
    case TelemetryError::BadLength: ++c_.bad_length; return;
    case TelemetryError::BadField: ++c_.bad_field; return;
  }
  ++c_.accepted;
  push_locked(d.frame, now_s);
}

void MonitorState::push(const TelemetryFrame& f, double now_s) {
  std::lock_guard<std::mutex> lock(m_);
  push_locked(f, now_s);
}

void MonitorState::push_locked(const TelemetryFrame& f, double now_s) {
  // A sender that restarted (sequence or flight time went back): a new flight.
  if (have_ && !replay_ && (f.sequence < latest_.sequence || f.t_s < latest_.t_s - 1.0)) {
    history_.clear();
    events_.clear();
    ++epoch_;
    have_ = false;
  }
  const std::uint16_t prev_events = have_ ? latest_.event_count : 0;
  if (f.event_count != prev_events && f.last_event[0] != 0) {
    if (f.event_count > prev_events + 1) events_missed_ += f.event_count - prev_events - 1;
    events_.push_back({f.t_s, std::string(f.last_event.data())});
    if (events_.size() > kMaxEvents) events_.pop_front();
  }
  // At most one frame per kHistoryStepS cell of flight time.
  auto cell = [](double t) { return std::floor(t / kHistoryStepS + 1e-6); };
  const bool keep = history_.empty() || cell(f.t_s) > cell(history_.back().frame.t_s);
  have_ = true;
  latest_ = f;
  latest_arrival_s_ = now_s;
  if (keep) {
    history_.push_back({next_index_++, f});
    while (!history_.empty() && history_.front().frame.t_s < f.t_s - kHistoryS) history_.pop_front();
  }
}

void MonitorState::reset() {
  std::lock_guard<std::mutex> lock(m_);
  history_.clear();
  events_.clear();
  ++epoch_;
  have_ = false;
}

void MonitorState::set_replay_info(nlohmann::json info) {
  std::lock_guard<std::mutex> lock(m_);
  replay_info_ = std::move(info);
}

nlohmann::json MonitorState::state_locked(double now_s) const {
  nlohmann::json j = have_ ? frame_to_json(latest_) : nlohmann::json::object();
  if (!have_) j["t_s"] = nullptr;
  const double age = now_s - latest_arrival_s_;
  j["mode"] = replay_ ? "replay" : "live";
  if (replay_)
    j["status"] = have_ ? "replay" : "no_data";
  else
    j["status"] = have_ && age <= kNoDataS ? "live" : "no_data";
  j["age_s"] = have_ ? nlohmann::json(age) : nlohmann::json(nullptr);
  j["epoch"] = epoch_;
  j["counters"] = {{"datagrams", c_.datagrams},       {"accepted", c_.accepted},
                   {"rejected", c_.rejected()},       {"foreign", c_.foreign},
                   {"wrong_version", c_.wrong_version}, {"bad_length", c_.bad_length},
                   {"bad_field", c_.bad_field}};
  nlohmann::json ev = nlohmann::json::array();
  for (const Event& e : events_) ev.push_back({{"t_s", e.t_s}, {"text", e.text}});
  j["events"] = ev;
  j["events_missed"] = events_missed_;
  j["replay"] = replay_ ? replay_info_ : nlohmann::json(nullptr);
  return j;
}

nlohmann::json MonitorState::state_json(double now_s) const {
  std::lock_guard<std::mutex> lock(m_);
  return state_locked(now_s);
}

nlohmann::json MonitorState::frames_json(long after, double now_s) const {
  std::lock_guard<std::mutex> lock(m_);
  nlohmann::json j;
  j["state"] = state_locked(now_s);
  nlohmann::json frames = nlohmann::json::array();
  for (const Stored& s : history_)
    if (s.index > after) {
      nlohmann::json f = frame_to_json(s.frame);
      f["index"] = s.index;
      frames.push_back(std::move(f));
    }
  j["frames"] = std::move(frames);
  j["last_index"] = history_.empty() ? after : history_.back().index;
  return j;
}

MonitorCounters MonitorState::counters() const {
  std::lock_guard<std::mutex> lock(m_);
  return c_;
}

std::optional<TelemetryFrame> MonitorState::latest() const {
  std::lock_guard<std::mutex> lock(m_);
  if (!have_) return std::nullopt;
  return latest_;
}

}  // namespace momav::monitor
