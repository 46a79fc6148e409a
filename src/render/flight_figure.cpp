// The flight figure (render/flight_figure.hpp).
#include "render/flight_figure.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <sstream>

#include "io/errors.hpp"
#include "io/text_file.hpp"
#include "render/flight_series.hpp"
#include "render/line_plot.hpp"

namespace momav::render {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

const Rgb kAxis[3] = {{0.80, 0.15, 0.15}, {0.15, 0.55, 0.15}, {0.15, 0.30, 0.80}};
const Rgb kArm[12] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                      {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50},
                      {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}, {0.00, 0.00, 0.50}, {0.60, 0.90, 0.60}};
}  // namespace

std::string flight_log_meta_path(const std::string& log_path) {
  std::filesystem::path p(log_path);
  return (p.parent_path() / (p.stem().string() + ".meta.json")).string();
}

std::string flight_title(const FlightRecord& r, const std::string& stem) {
  std::vector<std::string> parts;
  for (const std::string* s : {&r.trajectory, &r.source, &r.mocap})
    if (!s->empty()) parts.push_back(*s);
  if (r.airframe.empty() && parts.empty()) return "Flight: " + stem;
  std::string t = "Flight of " + (r.airframe.empty() ? stem : r.airframe);
  for (std::size_t k = 0; k < parts.size(); ++k) t += (k == 0 ? ": " : ", ") + parts[k];
  return t;
}

bool is_flight_log_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  return in && std::getline(in, line) && line.rfind("t_s,state,", 0) == 0;
}

FlightRecord read_flight_log_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot read the flight log");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "", "empty file");
  const auto header = split(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t k = 0; k < header.size(); ++k) col[header[k]] = k;
  auto need = [&](const std::string& name) {
    auto it = col.find(name);
    if (it == col.end()) throw InputError(path, name, "column missing (not a flight log?)");
    return it->second;
  };
  const std::size_t c_t = need("t_s"), c_state = need("state");
  const char* P[3] = {"x_m", "y_m", "z_m"};
  const char* SP[3] = {"sp_x_m", "sp_y_m", "sp_z_m"};
  const char* Q[4] = {"qw", "qx", "qy", "qz"};
  const char* SQ[4] = {"sp_qw", "sp_qx", "sp_qy", "sp_qz"};
  std::size_t c_p[3], c_sp[3], c_q[4], c_sq[4], c_u[12], c_as[12], c_a[12];
  for (int i = 0; i < 3; ++i) c_p[i] = need(P[i]), c_sp[i] = need(SP[i]);
  for (int i = 0; i < 4; ++i) c_q[i] = need(Q[i]), c_sq[i] = need(SQ[i]);
  // As many arms as throttle_i columns (the real drone's logs: six).
  int arms = 0;
  while (arms < 12 && col.count(fmt::format("throttle_{}", arms))) ++arms;
  if (arms == 0) need("throttle_0");
  for (int i = 0; i < arms; ++i) {
    c_u[i] = need(fmt::format("throttle_{}", i));
    c_as[i] = need(fmt::format("arm_setpoint_rad_{}", i));
    c_a[i] = need(fmt::format("arm_angle_rad_{}", i));
  }
  const std::size_t c_pe = need("position_error_mm"), c_oe = need("orientation_error_deg"),
                    c_v = need("max_axis_vertical"), c_st = need("allocator_status"), c_it = need("iterations");
  FlightRecord r;
  r.arm_count = arms;
  long row = 1;
  while (std::getline(in, line)) {
    ++row;
    // Rows end in '\n': a last line without one was cut while the log was written (a killed flight).
    if (in.eof()) {
      if (!line.empty()) io::report_cut_last_line(path, row, "flight log");
      break;
    }
    if (line.empty()) continue;
    const auto c = split(line);
    if (c.size() < header.size()) throw InputError(path, fmt::format("line {}", row), "fewer cells than the header");
    auto num = [&](std::size_t k) {
      char* end = nullptr;
      const double v = std::strtod(c[k].c_str(), &end);
      if (end == c[k].c_str() || *end != 0 || !std::isfinite(v))
        throw InputError(path, fmt::format("line {}, {}", row, header[k]), "not a finite number: '" + c[k] + "'");
      return v;
    };
    r.t_s.push_back(num(c_t));
    r.armed.push_back(c[c_state] == "armed");
    for (int i = 0; i < 3; ++i) {
      r.pos[i].push_back(num(c_p[i]));
      r.sp_pos[i].push_back(num(c_sp[i]));
    }
    auto quat = [&](const std::size_t* c) {
      Eigen::Quaterniond q(num(c[0]), num(c[1]), num(c[2]), num(c[3]));
      if (!(q.norm() > 1e-6)) throw InputError(path, fmt::format("line {}, {}", row, header[c[0]]), "zero quaternion");
      return q.normalized();
    };
    r.q.push_back(quat(c_q));
    r.sp_q.push_back(quat(c_sq));
    r.position_error_mm.push_back(num(c_pe));
    r.orientation_error_deg.push_back(num(c_oe));
    r.max_axis_vertical.push_back(num(c_v));
    for (int i = 0; i < arms; ++i) {
      r.throttle[i].push_back(num(c_u[i]));
      r.arm_setpoint_rad[i].push_back(num(c_as[i]));
      r.arm_angle_rad[i].push_back(num(c_a[i]));
    }
    r.allocator_status.push_back(num(c_st));
    r.iterations.push_back(num(c_it));
  }
  if (r.t_s.empty()) throw InputError(path, "", "no rows");
  const std::string meta = flight_log_meta_path(path);
  if (std::filesystem::exists(meta)) {
    std::ifstream m(meta);
    nlohmann::json j;
    try {
      m >> j;
    } catch (const std::exception& e) {
      throw InputError(meta, "", std::string("not valid JSON: ") + e.what());
    }
    auto text = [&](const char* key) {
      if (!j.is_object() || !j.contains(key)) return std::string();
      if (!j[key].is_string()) throw InputError(meta, key, "must be a string");
      return j[key].get<std::string>();
    };
    r.airframe = text("airframe");
    r.trajectory = text("trajectory");
    r.mocap = text("mocap");
    r.source = text("source");
  }
  return r;
}

void write_flight_figure(const FlightRecord& r, const std::string& title, const std::string& path, FigureFormat f) {
  const int n_panels = 8;
  const int W = 1200, panel_h = 140, gap = 48, top = 60, left = 80, legend_w = 190;
  const int H = top + n_panels * (panel_h + gap) + 10;
  FigureCanvas canvas(path, f, W, H);
  cairo_t* cr = canvas.cr();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  set_font(cr, 15, true);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  draw_text(cr, title, W / 2.0, 22, Align::Center);

  // Singularities: armed stretches with an arm axis within ~11 deg of vertical.
  std::vector<std::pair<double, double>> sing;
  for (std::size_t k = 0; k < r.t_s.size(); ++k) {
    if (!(r.armed[k] && r.max_axis_vertical[k] >= 0.98)) continue;
    std::size_t j = k;
    while (j + 1 < r.t_s.size() && r.max_axis_vertical[j + 1] >= 0.98) ++j;
    sing.emplace_back(r.t_s[k], r.t_s[j]);
    k = j;
  }
  const double t0 = r.t_s.front(), t1 = r.t_s.back() > t0 ? r.t_s.back() : t0 + 1;
  int idx = 0;
  auto panel = [&](const std::string& ttl, const std::string& ylabel) {
    Panel p;
    p.left = left;
    p.width = W - left - legend_w;
    p.top = top + idx * (panel_h + gap);
    p.height = panel_h;
    p.title = ttl;
    p.y_label = ylabel;
    p.x_min = t0;
    p.x_max = t1;
    p.x_label = idx == n_panels - 1 ? "time (s)" : "";
    p.shaded = sing;
    ++idx;
    return p;
  };
  auto series = [&](const std::vector<double>& y, const std::string& label, Rgb c, bool dashed = false) {
    Series s;
    s.x = r.t_s;
    s.y = y;
    s.label = label;
    s.color = c;
    s.dashed = dashed;
    return s;
  };
  auto line = [&](const Polyline& pl, const std::string& label, Rgb c, bool dashed = false) {
    Series s;
    s.x = pl.x;
    s.y = pl.y;
    s.label = label;
    s.color = c;
    s.dashed = dashed;
    return s;
  };
  const Rgb kSet{0.15, 0.30, 0.80}, kAct{0.80, 0.15, 0.15};
  const char* axis[3] = {"x", "y", "z"};
  {
    Panel p = panel("Position: set-point (dashed) and actual", "m");
    for (int i = 0; i < 3; ++i) {
      p.series.push_back(series(r.sp_pos[i], std::string(axis[i]) + " set-point", kAxis[i], true));
      p.series.push_back(series(r.pos[i], axis[i], kAxis[i]));
    }
    draw_panel(cr, p);
  }
  {
    Panel p = panel("Tilt: angle of the body z axis from the world's up", "deg");
    p.y_min = -5;
    p.y_max = 185;
    p.y_ticks = {0, 45, 90, 135, 180};
    p.series.push_back(line(tilt_series(r.t_s, r.sp_q), "set-point", kSet, true));
    p.series.push_back(line(tilt_series(r.t_s, r.q), "actual", kAct));
    draw_panel(cr, p);
  }
  {
    Panel p = panel(fmt::format("Heading: compass direction of the body x axis (gaps: body x over {:g} deg from level)",
                                kHeadingMaxElevationDeg),
                    "deg");
    p.y_min = -190;
    p.y_max = 190;
    p.y_ticks = {-180, -90, 0, 90, 180};
    p.series.push_back(line(heading_series(r.t_s, r.sp_q), "set-point", kSet, true));
    p.series.push_back(line(heading_series(r.t_s, r.q), "actual", kAct));
    draw_panel(cr, p);
  }
  {
    Panel p = panel("Position error (shaded: an arm axis within 11 deg of vertical)", "mm");
    p.series.push_back(series(r.position_error_mm, "", {0.1, 0.1, 0.1}));
    draw_panel(cr, p);
  }
  {
    Panel p = panel("Orientation error: rotation angle from the set-point", "deg");
    p.series.push_back(series(r.orientation_error_deg, "", {0.1, 0.1, 0.1}));
    draw_panel(cr, p);
  }
  {
    Panel p = panel("Throttle per arm", "throttle");
    p.y_min = 0;
    p.y_max = 1;
    for (int i = 0; i < r.arm_count; ++i) p.series.push_back(series(r.throttle[i], fmt::format("arm {}", i), kArm[i]));
    draw_panel(cr, p);
  }
  {
    Panel p = panel("Arm angle per arm, wrapped to (-180, 180]: commanded (dashed) and measured", "deg");
    p.y_min = -190;
    p.y_max = 190;
    p.y_ticks = {-180, -90, 0, 90, 180};
    for (int i = 0; i < r.arm_count; ++i) {
      p.series.push_back(line(wrapped_angle_series_deg(r.t_s, r.arm_setpoint_rad[i]), "", kArm[i], true));
      p.series.push_back(line(wrapped_angle_series_deg(r.t_s, r.arm_angle_rad[i]), fmt::format("arm {}", i), kArm[i]));
    }
    draw_panel(cr, p);
  }
  {
    Panel p = panel("Allocator status (0 converged, 1 fallback, 2 fault) and SQP iterations / 10", "");
    p.y_min = -0.2;
    p.y_max = 2.2;
    Series s = series(r.allocator_status, "status", {0.8, 0.1, 0.1});
    s.steps = true;
    std::vector<double> it(r.iterations);
    for (double& v : it) v /= 10.0;
    p.series.push_back(series(it, "iterations / 10", {0.5, 0.5, 0.5}));
    p.series.push_back(s);
    draw_panel(cr, p);
  }
  canvas.commit();
}

}  // namespace momav::render
