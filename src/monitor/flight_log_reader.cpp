#include "monitor/flight_log_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "io/errors.hpp"
#include "io/text_file.hpp"

namespace momav::monitor {
using namespace momav::flight;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

std::vector<TelemetryFrame> read_flight_log_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open flight log");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "", "empty file (expected a flight log with a header line)");
  const std::vector<std::string> header = split(line);
  std::map<std::string, int> col;
  for (int k = 0; k < int(header.size()); ++k) col[header[k]] = k;
  auto need = [&](const std::string& name) {
    const auto it = col.find(name);
    if (it == col.end()) throw InputError(path, name, "missing column (not a momav flight log?)");
    return it->second;
  };
  auto need_n = [&](const std::string& stem, int n) {
    std::vector<int> c;
    for (int k = 0; k < n; ++k) c.push_back(need(stem + std::to_string(k)));
    return c;
  };
  const int c_t = need("t_s"), c_state = need("state");
  const std::vector<int> c_pos = {need("x_m"), need("y_m"), need("z_m")};
  const std::vector<int> c_q = {need("qw"), need("qx"), need("qy"), need("qz")};
  const std::vector<int> c_sp = {need("sp_x_m"), need("sp_y_m"), need("sp_z_m")};
  const std::vector<int> c_spq = {need("sp_qw"), need("sp_qx"), need("sp_qy"), need("sp_qz")};
  const std::vector<int> c_f = {need("force_x_N"), need("force_y_N"), need("force_z_N")};
  const std::vector<int> c_m = {need("torque_x_Nm"), need("torque_y_Nm"), need("torque_z_Nm")};
  // The arm count is the number of throttle_i columns (six in logs of the real drone).
  int arms = 0;
  while (arms < TelemetryFrame::kArms && col.count("throttle_" + std::to_string(arms))) ++arms;
  if (arms == 0) need("throttle_0");
  if (col.count("throttle_" + std::to_string(arms)))
    throw InputError(path, "throttle_" + std::to_string(arms),
                     "more than " + std::to_string(TelemetryFrame::kArms) + " arms (throttle_i columns)");
  const auto c_thr = need_n("throttle_", arms), c_asp = need_n("arm_setpoint_rad_", arms),
             c_ang = need_n("arm_angle_rad_", arms), c_cur = need_n("current_A_", arms), c_rpm = need_n("rpm_", arms);
  const int c_v = need("voltage_V"), c_pe = need("position_error_mm"), c_oe = need("orientation_error_deg");
  const int c_as = need("allocator_status"), c_it = need("iterations"), c_us = need("compute_us");
  // Optional: logs written before the radio_link column was added show "not_used".
  const int c_rl = col.count("radio_link") ? col["radio_link"] : -1;
  // Optional as well: the receiver's link quality (empty when not reported).
  const int c_lq = col.count("radio_link_quality_pct") ? col["radio_link_quality_pct"] : -1;

  std::vector<TelemetryFrame> frames;
  int line_no = 1;
  std::uint8_t prev_state = 0;
  std::uint16_t events = 0;
  while (std::getline(in, line)) {
    ++line_no;
    // Rows end in '\n': a last line without one was cut while the log was written (a killed flight).
    if (in.eof()) {
      if (!line.empty()) io::report_cut_last_line(path, line_no, "flight log");
      break;
    }
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = split(line);
    const std::string where = "line " + std::to_string(line_no);
    if (cells.size() != header.size())
      throw InputError(path, where,
                       std::to_string(cells.size()) + " fields, the header has " + std::to_string(header.size()));
    auto num = [&](int c) {
      const std::string& s = cells[std::size_t(c)];
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || end == s.c_str() || *end != 0)
        throw InputError(path, where + ", column " + header[std::size_t(c)], "not a number: '" + s + "'");
      return v;
    };
    TelemetryFrame f;
    f.t_s = num(c_t);
    if (!std::isfinite(f.t_s)) throw InputError(path, where + ", column t_s", "not finite");
    if (!frames.empty() && f.t_s < frames.back().t_s)
      throw InputError(path, where + ", column t_s", "time goes back");
    const std::string& st = cells[std::size_t(c_state)];
    if (st == "disarmed")
      f.arm_state = 0;
    else if (st == "armed")
      f.arm_state = 1;
    else if (st == "faulted")
      f.arm_state = 2;
    else
      throw InputError(path, where + ", column state", "expected disarmed, armed or faulted, got '" + st + "'");
    for (int k = 0; k < 3; ++k) {
      f.position_m[k] = float(num(c_pos[k]));
      f.setpoint_position_m[k] = float(num(c_sp[k]));
      f.force_world_N[k] = float(num(c_f[k]));
      f.torque_world_Nm[k] = float(num(c_m[k]));
    }
    for (int k = 0; k < 4; ++k) {
      f.orientation_wxyz[k] = float(num(c_q[k]));
      f.setpoint_orientation_wxyz[k] = float(num(c_spq[k]));
    }
    f.arm_count = std::uint8_t(arms);
    for (int k = 0; k < arms; ++k) {
      f.throttle[k] = float(num(c_thr[k]));
      f.arm_setpoint_rad[k] = float(num(c_asp[k]));
      f.arm_angle_rad[k] = float(num(c_ang[k]));
      f.current_A[k] = float(num(c_cur[k]));
      f.rpm[k] = float(num(c_rpm[k]));
    }
    f.voltage_V = float(num(c_v));
    f.position_error_mm = float(num(c_pe));
    f.orientation_error_deg = float(num(c_oe));
    const double as = num(c_as), it = num(c_it);
    if (!(as >= 0 && as <= 2)) throw InputError(path, where + ", column allocator_status", "expected 0, 1 or 2");
    f.allocator_status = std::uint8_t(as);
    f.iterations = std::uint8_t(std::clamp(it, 0.0, 255.0));
    f.compute_us = float(num(c_us));
    if (c_rl >= 0) {
      const std::string& rl = cells[std::size_t(c_rl)];
      bool known = false;
      for (std::uint8_t k = 0; k <= std::uint8_t(TelemetryRadioLink::NoLinkQuality); ++k)
        if (rl == to_string(TelemetryRadioLink(k))) {
          f.radio_link = k;
          known = true;
        }
      if (!known)
        throw InputError(path, where + ", column radio_link",
                         "expected not_used, ok, frame_lost, failsafe, timed_out or no_link_quality, got '" + rl + "'");
    }
    f.radio_link_quality_pct = -1;
    if (c_lq >= 0 && !cells[std::size_t(c_lq)].empty()) {
      const double lq = num(c_lq);
      if (!(lq >= 0 && lq <= 254 && lq == std::floor(lq)))
        throw InputError(path, where + ", column radio_link_quality_pct", "expected an integer 0..254 or empty");
      f.radio_link_quality_pct = std::int16_t(lq);
    }
    f.sequence = std::uint32_t(frames.size() + 1);
    if (frames.empty() || f.arm_state != prev_state) {
      if (!frames.empty() || f.arm_state != 0) {
        ++events;
        std::snprintf(f.last_event.data(), f.last_event.size(), "t=%.3f s: %s (state column of the log)", f.t_s,
                      st.c_str());
      }
    } else {
      f.last_event = frames.back().last_event;
    }
    f.event_count = events;
    prev_state = f.arm_state;
    frames.push_back(f);
  }
  if (frames.empty()) throw InputError(path, "", "no rows (a flight log with a header only)");
  return frames;
}

}  // namespace momav::monitor
