#include "flight/flight_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>

#include "flight/arming_state.hpp"
#include "flight/flight_log_writer.hpp"
#include "io/atomic_file.hpp"

namespace momav::flight {

ErrorStats error_stats(std::vector<double> v) {
  ErrorStats s;
  s.samples = long(v.size());
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / double(v.size());
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.sigma = std::sqrt(ss / double(v.size()));
  std::sort(v.begin(), v.end());
  s.max = v.back();
  // P90 by linear interpolation between order statistics.
  const double pos = 0.9 * double(v.size() - 1);
  const std::size_t lo = std::size_t(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  s.p90 = v[lo] + (pos - double(lo)) * (v[hi] - v[lo]);
  return s;
}

FlightLog::FlightLog() = default;

FlightLog::~FlightLog() { close_stream(); }

void FlightLog::reserve(std::size_t rows) {
  // The stream writer reads rows_ on its own thread: the buffer must never move once it runs.
  if (!writer_) rows_.reserve(rows);
}

bool FlightLog::append(const FlightLogRow& r) {
  if (rows_.size() >= rows_.capacity()) {
    ++dropped_;
    return false;
  }
  rows_.push_back(r);
  rows_.back().tick_overruns = std::uint32_t(tick_overruns_);
  published_.store(rows_.size(), std::memory_order_release);
  if (wake_writer_ && writer_) writer_->wake();
  wake_writer_ = false;
  return true;
}

void FlightLog::event(double t, const char* text) {
  char line[kEventChars];
  std::snprintf(line, sizeof line, "t=%.3f s: %s", t, text);
  const int n = n_events_.load(std::memory_order_relaxed);
  if (n < kMaxEvents) {
    std::snprintf(events_[std::size_t(n)].data(), kEventChars, "%s", line);
    n_events_.store(n + 1, std::memory_order_release);
  }
  // Flushed with the row of this tick (the next append), so the file shows what led to the event.
  wake_writer_ = true;
  if (sink_) sink_(line, sink_user_);
}

void FlightLog::note_overrun(double t_s, double late_s) {
  ++tick_overruns_;
  if (late_s > max_overrun_s_) max_overrun_s_ = late_s;
  if (tick_overruns_ == 1) {
    char line[kEventChars];
    std::snprintf(line, sizeof line,
                  "tick overrun: the tick ended %.3f ms after the next tick's deadline (all counted in tick_overruns)",
                  late_s * 1e3);
    event(t_s, line);
  }
}

void FlightLog::stream_to(const std::string& path) {
  close_stream();
  writer_ = std::make_unique<FlightLogWriter>(path, *this);
}

std::string FlightLog::close_stream() {
  if (!writer_) return "";
  std::string e = writer_->close();
  writer_.reset();
  return e;
}

ErrorStats FlightLog::position_error() const {
  std::vector<double> v;
  for (const auto& r : rows_)
    if (r.state == std::uint8_t(ArmState::Armed) && r.t_s >= window_from_s_ && r.t_s <= window_to_s_)
      v.push_back(r.position_error_mm);
  return error_stats(std::move(v));
}

ErrorStats FlightLog::orientation_error() const {
  std::vector<double> v;
  for (const auto& r : rows_)
    if (r.state == std::uint8_t(ArmState::Armed) && r.t_s >= window_from_s_ && r.t_s <= window_to_s_)
      v.push_back(r.orientation_error_deg);
  return error_stats(std::move(v));
}

SingularityPeaks FlightLog::singularity_peaks(double threshold, double window) const {
  SingularityPeaks out;
  double sum = 0;
  const std::size_t n = rows_.size();
  std::size_t i = 0;
  while (i < n) {
    if (rows_[i].state != std::uint8_t(ArmState::Armed) || rows_[i].max_axis_vertical < threshold) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && rows_[j].max_axis_vertical >= threshold) ++j;
    const double t0 = rows_[i].t_s - window, t1 = rows_[j - 1].t_s + window;
    double peak = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (rows_[k].t_s >= t0 && rows_[k].t_s <= t1 && rows_[k].state == std::uint8_t(ArmState::Armed))
        peak = std::max(peak, double(rows_[k].position_error_mm));
    sum += peak;
    ++out.count;
    i = j;
  }
  if (out.count) out.mean_peak_mm = sum / out.count;
  return out;
}

void FlightLog::write_csv(const std::string& path) const {
  io::AtomicFile f(path);
  auto& o = f.stream();
  o << flight_log_csv_header(arm_count_);
  char line[kFlightLogMaxRowChars];
  for (const auto& r : rows_) o.write(line, std::streamsize(format_flight_log_row(r, arm_count_, line, sizeof line)));
  f.commit();
}

}  // namespace momav::flight
