#include "analysis/efficiency_csv.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

#include "core/rotation.hpp"
#include "io/errors.hpp"

namespace momav::analysis {
using namespace momav::core;
namespace {

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// Regular grid check: roll outer, pitch inner, both evenly spaced and ascending.
void detect_grid(OrientationMap& m) {
  m.is_grid = false;
  const std::size_t n = m.samples.size();
  if (n < 4) return;
  std::size_t np = 1;
  while (np < n && m.samples[np].roll_deg == m.samples[0].roll_deg) ++np;
  if (np < 2 || n % np != 0) return;
  const std::size_t nr = n / np;
  if (nr < 2) return;
  std::vector<double> rolls(nr), pitches(np);
  for (std::size_t j = 0; j < np; ++j) pitches[j] = m.samples[j].pitch_deg;
  for (std::size_t i = 0; i < nr; ++i) rolls[i] = m.samples[i * np].roll_deg;
  auto uniform = [](const std::vector<double>& v) {
    const double step = v[1] - v[0];
    if (!(step > 0)) return false;
    for (std::size_t k = 1; k < v.size(); ++k)
      if (std::abs(v[k] - v[k - 1] - step) > 1e-6 * std::max(1.0, std::abs(step))) return false;
    return true;
  };
  if (!uniform(rolls) || !uniform(pitches)) return;
  for (std::size_t i = 0; i < nr; ++i)
    for (std::size_t j = 0; j < np; ++j) {
      const MapSample& s = m.samples[i * np + j];
      if (std::abs(s.roll_deg - rolls[i]) > 1e-9 || std::abs(s.pitch_deg - pitches[j]) > 1e-9) return;
    }
  m.is_grid = true;
  m.roll_values = std::move(rolls);
  m.pitch_values = std::move(pitches);
}

}  // namespace

const std::vector<double>& OrientationMap::metric(const std::string& m) const {
  auto it = metrics.find(m);
  if (it == metrics.end()) {
    std::string have;
    for (const auto& n : metric_names) have += (have.empty() ? "" : ", ") + n;
    throw InputError(source, m, "no such column (columns with values: " + (have.empty() ? "none" : have) + ")");
  }
  return it->second;
}

std::size_t OrientationMap::count(PointStatus s) const {
  return std::size_t(std::count_if(samples.begin(), samples.end(), [&](const MapSample& x) { return x.status == s; }));
}

std::optional<PointStatus> parse_point_status(const std::string& s) {
  if (s == "optimal" || s == "feasible") return PointStatus::Feasible;
  if (s == "infeasible") return PointStatus::Infeasible;
  if (s == "solver_failed" || s == "failed") return PointStatus::Failed;
  return std::nullopt;
}

OrientationMap parse_orientation_csv(const std::string& text, const std::string& origin) {
  OrientationMap m;
  m.source = origin;
  m.name = map_name_from_path(origin);
  std::istringstream is(text);
  std::string line;
  std::size_t lineno = 0;
  std::vector<std::string> header;
  while (std::getline(is, line)) {
    ++lineno;
    if (!trim(line).empty()) break;
  }
  if (trim(line).empty()) throw InputError(origin, "", "empty file (expected a CSV header with roll_deg,pitch_deg,status)");
  header = split(line);
  auto find = [&](const std::string& name) -> int {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (header[k] == name) return int(k);
    return -1;
  };
  const int c_roll = find("roll_deg"), c_pitch = find("pitch_deg"), c_status = find("status");
  const int c_yaw = find("yaw_deg");
  const int c_up[3] = {find("up_x"), find("up_y"), find("up_z")};
  for (auto [c, n] : {std::pair{c_roll, "roll_deg"}, {c_pitch, "pitch_deg"}, {c_status, "status"}})
    if (c < 0) throw InputError(origin, fmt::format("line {}", lineno), fmt::format("header has no '{}' column", n));
  const bool has_up = c_up[0] >= 0 && c_up[1] >= 0 && c_up[2] >= 0;
  std::vector<int> metric_cols;
  for (std::size_t k = 0; k < header.size(); ++k) {
    const int c = int(k);
    if (header[k].empty()) throw InputError(origin, fmt::format("line {}, column {}", lineno, k + 1), "empty column name");
    if (c == c_roll || c == c_pitch || c == c_status || c == c_yaw || (has_up && (c == c_up[0] || c == c_up[1] || c == c_up[2])))
      continue;
    if (m.metrics.count(header[k]))
      throw InputError(origin, fmt::format("line {}, column {}", lineno, k + 1), "duplicate column '" + header[k] + "'");
    metric_cols.push_back(c);
    m.metric_names.push_back(header[k]);
    m.metrics[header[k]];
  }
  auto where = [&](std::size_t col) { return fmt::format("line {}, column {} ({})", lineno, col + 1, header[col]); };
  auto number = [&](const std::vector<std::string>& cells, int col, bool allow_empty) {
    const std::string& s = cells[col];
    if (s.empty()) {
      if (allow_empty) return std::numeric_limits<double>::quiet_NaN();
      throw InputError(origin, where(col), "empty cell (a number is needed)");
    }
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (*end != '\0' || !std::isfinite(v)) throw InputError(origin, where(col), "'" + s + "' is not a finite number");
    return v;
  };
  while (std::getline(is, line)) {
    ++lineno;
    if (trim(line).empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != header.size())
      throw InputError(origin, fmt::format("line {}", lineno),
                       fmt::format("{} cells, the header has {} columns", cells.size(), header.size()));
    MapSample s;
    s.roll_deg = number(cells, c_roll, false);
    s.pitch_deg = number(cells, c_pitch, false);
    if (c_yaw >= 0) s.yaw_deg = number(cells, c_yaw, false);
    const auto st = parse_point_status(cells[c_status]);
    if (!st)
      throw InputError(origin, where(c_status),
                       "'" + cells[c_status] + "' is not a status (optimal, feasible, infeasible, solver_failed)");
    s.status = *st;
    if (has_up) {
      Eigen::Vector3d u(number(cells, c_up[0], false), number(cells, c_up[1], false), number(cells, c_up[2], false));
      if (std::abs(u.norm() - 1.0) > 1e-3)
        throw InputError(origin, where(c_up[0]), fmt::format("up_x,up_y,up_z is not a unit vector (norm {:.6g})", u.norm()));
      s.up_body = u.normalized();
    } else {
      s.up_body = up_in_body(deg2rad(s.roll_deg), deg2rad(s.pitch_deg));
    }
    for (std::size_t k = 0; k < metric_cols.size(); ++k)
      m.metrics[m.metric_names[k]].push_back(number(cells, metric_cols[k], true));
    m.samples.push_back(s);
  }
  if (m.samples.empty()) throw InputError(origin, "", "no data rows after the header");
  // Columns that are never numeric in any row are not metrics (e.g. all empty is kept: a map of no values).
  detect_grid(m);
  return m;
}

OrientationMap read_orientation_csv(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    const bool exists = std::filesystem::exists(path);
    throw InputError(path, "", exists ? "cannot be read" : "no such file");
  }
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_orientation_csv(ss.str(), path);
}

void detect_orientation_grid(OrientationMap& map) { detect_grid(map); }

OrientationMap orientation_map_from(const EfficiencyMap& map) {
  OrientationMap m;
  m.name = map.name;
  m.metric_names = {"X1", "X2"};
  auto& x1 = m.metrics["X1"];
  auto& x2 = m.metrics["X2"];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < map.points.size(); ++k) {
    const Orientation& o = map.grid.points[k];
    const EfficiencyPoint& p = map.points[k];
    MapSample s{o.roll_deg, o.pitch_deg, o.yaw_deg, o.up_body, PointStatus::Feasible};
    s.status = p.status == HoverStatus::Optimal      ? PointStatus::Feasible
               : p.status == HoverStatus::Infeasible ? PointStatus::Infeasible
                                                     : PointStatus::Failed;
    x1.push_back(s.status == PointStatus::Feasible ? p.X1 : nan);
    x2.push_back(s.status == PointStatus::Feasible ? p.X2 : nan);
    m.samples.push_back(s);
  }
  detect_grid(m);
  return m;
}

std::string map_name_from_path(const std::string& path) {
  std::string stem = std::filesystem::path(path).stem().string();
  // efficiency_<name>[_unidirectional][_max<F>N] and
  // feasibility_<name>[_unidirectional]_m<M>kg_max<F>N[_minmax].
  static const std::regex re(
      "^(?:efficiency|feasibility)_(.+?)(?:_unidirectional)?(?:_m[0-9.eE+-]+kg)?(?:_max[0-9.eE+-]+N)?(?:_minmax)?$");
  std::smatch mt;
  if (std::regex_match(stem, mt, re)) return mt[1].str();
  return stem;
}

}  // namespace momav::analysis
