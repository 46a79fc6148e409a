#include "flight/flight_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>

#include "flight/arming_state.hpp"
#include "flight/telemetry/telemetry_codec.hpp"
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

bool FlightLog::append(const FlightLogRow& r) {
  if (rows_.size() >= rows_.capacity()) {
    ++dropped_;
    return false;
  }
  rows_.push_back(r);
  return true;
}

void FlightLog::event(double t, const char* text) {
  char line[kEventChars];
  std::snprintf(line, sizeof line, "t=%.3f s: %s", t, text);
  if (n_events_ < kMaxEvents) {
    std::snprintf(events_[n_events_].data(), kEventChars, "%s", line);
    ++n_events_;
  }
  if (sink_) sink_(line, sink_user_);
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
  o << "t_s,state,x_m,y_m,z_m,qw,qx,qy,qz,sp_x_m,sp_y_m,sp_z_m,sp_qw,sp_qx,sp_qy,sp_qz,"
       "force_x_N,force_y_N,force_z_N,torque_x_Nm,torque_y_Nm,torque_z_Nm";
  const int n = arm_count_;
  for (int i = 0; i < n; ++i) o << ",throttle_" << i;
  for (int i = 0; i < n; ++i) o << ",arm_setpoint_rad_" << i;
  for (int i = 0; i < n; ++i) o << ",arm_angle_rad_" << i;
  o << ",voltage_V";
  for (int i = 0; i < n; ++i) o << ",current_A_" << i;
  for (int i = 0; i < n; ++i) o << ",rpm_" << i;
  o << ",position_error_mm,orientation_error_deg,max_axis_vertical,allocator_status,iterations,compute_us,radio_link,radio_link_quality_pct\n";
  std::string line;
  for (const auto& r : rows_) {
    line.clear();
    auto add = [&](double x) { fmt::format_to(std::back_inserter(line), ",{:.6g}", x); };
    auto add_arms = [&](const std::array<float, kFlightLogMaxArms>& a) {
      for (int i = 0; i < n; ++i) add(a[std::size_t(i)]);
    };
    fmt::format_to(std::back_inserter(line), "{:.4f},{}", r.t_s, to_string(ArmState(r.state)));
    for (float x : r.position_m) add(x);
    for (float x : r.orientation_wxyz) add(x);
    for (float x : r.setpoint_position_m) add(x);
    for (float x : r.setpoint_orientation_wxyz) add(x);
    for (float x : r.force_world_N) add(x);
    for (float x : r.torque_world_Nm) add(x);
    add_arms(r.throttle);
    add_arms(r.arm_setpoint_rad);
    add_arms(r.arm_angle_rad);
    add(r.voltage_V);
    add_arms(r.current_A);
    add_arms(r.rpm);
    add(r.position_error_mm);
    add(r.orientation_error_deg);
    add(r.max_axis_vertical);
    add(r.allocator_status);
    add(r.iterations);
    add(r.compute_us);
    line += ',';
    line += to_string(TelemetryRadioLink(r.radio_link));
    line += ',';  // empty: not reported
    if (r.radio_link_quality_pct >= 0) line += std::to_string(r.radio_link_quality_pct);
    line += '\n';
    o << line;
  }
  f.commit();
}

}  // namespace momav::flight
