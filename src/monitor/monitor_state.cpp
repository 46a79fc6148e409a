#include "monitor/monitor_state.hpp"

#include <algorithm>
#include <cmath>

#include "monitor/telemetry_json.hpp"

namespace momav::monitor {
using namespace momav::flight;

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
  const TelemetryFrame& f = d.frame;
  if (!following_) {
    following_ = true;
    session_ = f.session_id;
  }
  if (f.session_id != session_) {
    ++c_.other_session;
    auto it = std::find_if(others_.begin(), others_.end(),
                           [&](const OtherSession& o) { return o.session_id == f.session_id; });
    if (it == others_.end() && others_.size() < kMaxOtherSessions) it = others_.insert(others_.end(), {f.session_id});
    if (it != others_.end()) {
      ++it->datagrams;
      it->last_arrival_s = now_s;
      it->last_t_s = f.t_s;
    }
    return;
  }
  if (have_ && f.sequence <= latest_.sequence) {
    ++c_.out_of_order;
    return;
  }
  ++c_.accepted;
  push_locked(f, now_s);
}

void MonitorState::push(const TelemetryFrame& f, double now_s) {
  std::lock_guard<std::mutex> lock(m_);
  push_locked(f, now_s);
}

void MonitorState::push_locked(const TelemetryFrame& f, double now_s) {
  // A new event: a higher event count than any before (a lower one never removes events).
  if (f.event_count > events_seen_ && f.last_event[0] != 0) {
    events_missed_ += f.event_count - events_seen_ - 1;
    events_seen_ = f.event_count;
    if (events_.size() < kMaxEvents)
      events_.push_back({f.t_s, std::string(f.last_event.data())});
    else
      ++events_missed_;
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
  events_seen_ = 0;
  events_missed_ = 0;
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
                   {"bad_field", c_.bad_field},       {"other_session", c_.other_session},
                   {"out_of_order", c_.out_of_order}};
  // Live: the followed session and the others heard (datagrams, seconds since the last, its flight time).
  if (replay_ || !following_)
    j["session"] = nullptr;
  else
    j["session"] = format_session_id(session_);
  nlohmann::json others = nlohmann::json::array();
  for (const OtherSession& o : others_)
    others.push_back({{"session", format_session_id(o.session_id)},
                      {"datagrams", o.datagrams},
                      {"age_s", now_s - o.last_arrival_s},
                      {"t_s", o.last_t_s}});
  j["other_sessions"] = others;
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

std::optional<std::uint64_t> MonitorState::session() const {
  std::lock_guard<std::mutex> lock(m_);
  if (!following_) return std::nullopt;
  return session_;
}

std::vector<OtherSession> MonitorState::other_sessions() const {
  std::lock_guard<std::mutex> lock(m_);
  return others_;
}

std::optional<TelemetryFrame> MonitorState::latest() const {
  std::lock_guard<std::mutex> lock(m_);
  if (!have_) return std::nullopt;
  return latest_;
}

}  // namespace momav::monitor
