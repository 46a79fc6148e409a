#include "monitor/replay_player.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "io/errors.hpp"

namespace momav::monitor {
using namespace momav::flight;

ReplayPlayer::ReplayPlayer(std::vector<TelemetryFrame> frames, double speed, MonitorState& state)
    : frames_(std::move(frames)), speed_(speed), state_(state) {
  if (frames_.empty()) throw InputError("", "ReplayPlayer.frames", "no frames to replay");
  if (!(speed > 0) || !std::isfinite(speed)) throw InputError("", "ReplayPlayer.speed", "must be > 0");
  t_ = frames_.front().t_s;
  std::lock_guard<std::mutex> lock(m_);
  show_locked(true);
}

ReplayPlayer::~ReplayPlayer() { stop(); }

void ReplayPlayer::start() {
  if (run_.exchange(true)) return;
  thread_ = std::thread([this] {
    auto last = std::chrono::steady_clock::now();
    while (run_) {
      std::this_thread::sleep_for(std::chrono::duration<double>(kStepS));
      const auto now = std::chrono::steady_clock::now();
      step(std::chrono::duration<double>(now - last).count());
      last = now;
    }
  });
}

void ReplayPlayer::stop() {
  if (!run_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
}

std::size_t ReplayPlayer::index_at(double t) const {
  // The last frame at or before t.
  const auto it = std::upper_bound(frames_.begin(), frames_.end(), t,
                                   [](double v, const TelemetryFrame& f) { return v < f.t_s; });
  return it == frames_.begin() ? 0 : std::size_t(it - frames_.begin() - 1);
}

void ReplayPlayer::show_locked(bool refill) {
  const std::size_t k = index_at(t_);
  const double now = steady_now_s();
  if (refill) {
    // After a seek: the plots' window before the new position, then the frame itself.
    state_.reset();
    const double from = frames_[k].t_s - MonitorState::kHistoryS;
    double next = from;
    for (std::size_t i = index_at(from); i < k; ++i)
      if (frames_[i].t_s >= next) {
        state_.push(frames_[i], now);
        next = frames_[i].t_s + kStepS;
      }
  }
  if (refill || k != shown_) state_.push(frames_[k], now);
  shown_ = k;
  state_.set_replay_info({{"t_s", t_},
                          {"start_s", frames_.front().t_s},
                          {"end_s", frames_.back().t_s},
                          {"speed", speed_},
                          {"paused", paused_},
                          {"frames", frames_.size()}});
}

void ReplayPlayer::step(double wall_dt_s) {
  std::lock_guard<std::mutex> lock(m_);
  if (!paused_) {
    t_ += wall_dt_s * speed_;
    if (t_ >= frames_.back().t_s) {
      t_ = frames_.back().t_s;
      paused_ = true;
    }
  }
  show_locked(false);
}

void ReplayPlayer::pause() {
  std::lock_guard<std::mutex> lock(m_);
  paused_ = true;
  show_locked(false);
}

void ReplayPlayer::play() {
  std::lock_guard<std::mutex> lock(m_);
  const bool at_end = t_ >= frames_.back().t_s;
  paused_ = false;
  if (at_end) t_ = frames_.front().t_s;
  show_locked(at_end);
}

void ReplayPlayer::seek(double t) {
  std::lock_guard<std::mutex> lock(m_);
  if (!std::isfinite(t)) return;
  t_ = std::clamp(t, frames_.front().t_s, frames_.back().t_s);
  show_locked(true);
}

nlohmann::json ReplayPlayer::info() const {
  return state_.state_json(steady_now_s())["replay"];
}

double ReplayPlayer::position_s() const {
  std::lock_guard<std::mutex> lock(m_);
  return t_;
}

bool ReplayPlayer::paused() const {
  std::lock_guard<std::mutex> lock(m_);
  return paused_;
}

}  // namespace momav::monitor
