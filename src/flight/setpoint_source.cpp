#include "flight/setpoint_source.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "core/rotation.hpp"
#include "flight/pose_controller.hpp"
#include "io/errors.hpp"

namespace momav::flight {
using namespace momav::core;

SetpointFile::SetpointFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open set-point file");
  read(in, path);
}

SetpointFile SetpointFile::from_text(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  SetpointFile f;
  f.read(in, origin);
  return f;
}

void SetpointFile::read(std::istream& in, const std::string& path) {
  std::string line;
  int row = 0;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty() || line[0] == '#') continue;
    if (row == 1 && line.find("t_s") != std::string::npos) continue;  // header
    std::stringstream ss(line);
    std::string cell;
    double v[7];
    int k = 0;
    while (std::getline(ss, cell, ',') && k < 8) {
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || !std::isfinite(x))
        throw InputError(path, fmt::format("row {}", row), fmt::format("column {} is not a number", k + 1));
      if (k < 7) v[k] = x;
      ++k;
    }
    if (k != 7) throw InputError(path, fmt::format("row {}", row), "expected 7 columns t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg");
    // Bounds that keep positions, angles (deg -> rad) and the interpolated
    // velocities finite (fuzz_setpoint_csv, docs/reliability.md).
    static const char* const kNames[7] = {"t_s", "x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"};
    for (int c = 1; c < 7; ++c)
      if (!(std::abs(v[c]) <= 1e6))
        throw InputError(path, fmt::format("row {}", row), fmt::format("{} = {} is out of range (at most 1e6 in magnitude)", kNames[c], v[c]));
    if (!t_.empty() && !(v[0] > t_.back()))
      throw InputError(path, fmt::format("row {}", row), "times must increase");
    if (!t_.empty() && !(v[0] - t_.back() >= 1e-6))
      throw InputError(path, fmt::format("row {}", row), "times must increase by at least 1 microsecond");
    t_.push_back(v[0]);
    p_.emplace_back(v[1], v[2], v[3]);
    q_.push_back(quaternion_zyx(deg2rad(v[4]), deg2rad(v[5]), deg2rad(v[6])));
  }
  if (t_.empty()) throw InputError(path, "", "no set-points");
}

Setpoint SetpointFile::at(double t) const {
  Setpoint s;
  const std::size_t n = t_.size();
  if (n == 1 || t <= t_.front()) {
    s.position_m = p_.front();
    s.orientation = q_.front();
  } else if (t >= t_.back()) {
    s.position_m = p_.back();
    s.orientation = q_.back();
  } else {
    const std::size_t i = std::size_t(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
    const double h = t_[i + 1] - t_[i], f = (t - t_[i]) / h;
    s.position_m = p_[i] + f * (p_[i + 1] - p_[i]);
    s.orientation = q_[i].slerp(f, q_[i + 1]);
    s.velocity_m_s = (p_[i + 1] - p_[i]) / h;
    s.angular_velocity_rad_s = rotation_vector(q_[i + 1] * q_[i].conjugate()) / h;
  }
  s.rpy_deg = euler_zyx(s.orientation.toRotationMatrix()) * (180.0 / kPi);
  return s;
}

}  // namespace momav::flight
