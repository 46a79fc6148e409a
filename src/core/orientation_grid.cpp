#include "core/orientation_grid.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/rotation.hpp"
#include "io/errors.hpp"

namespace momav::core {

OrientationGrid roll_pitch_grid(double step_deg) {
  OrientationGrid g;
  g.kind = OrientationGrid::Kind::RollPitch;
  const int n = int(std::lround(360.0 / step_deg)) + 1;
  g.rows = g.cols = n;
  g.points.reserve(std::size_t(n) * n);
  for (int i = 0; i < n; ++i) {
    const double roll = -180.0 + i * step_deg;
    for (int j = 0; j < n; ++j) {
      const double pitch = -180.0 + j * step_deg;
      g.points.push_back({roll, pitch, 0.0, up_in_body(deg2rad(roll), deg2rad(pitch))});
    }
  }
  return g;
}

OrientationGrid sphere_grid(int n) {
  OrientationGrid g;
  g.kind = OrientationGrid::Kind::Sphere;
  g.rows = n;
  g.cols = 1;
  g.points.reserve(n);
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / n;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * k;
    Eigen::Vector3d up(r * std::cos(phi), r * std::sin(phi), z);
    double roll, pitch;
    roll_pitch_from_up(up, roll, pitch);
    g.points.push_back({rad2deg(roll), rad2deg(pitch), 0.0, up});
  }
  return g;
}

OrientationGrid make_grid(const std::string& spec) {
  OrientationGrid g;
  auto bad = [&](const std::string& why) { return InputError("", "grid", fmt::format("'{}': {}", spec, why)); };
  if (spec == "paper") {
    g = roll_pitch_grid(2.0);
  } else if (spec.rfind("paper:", 0) == 0 || spec.rfind("sphere:", 0) == 0) {
    const bool sphere = spec[0] == 's';
    const std::string num = spec.substr(sphere ? 7 : 6);
    char* end = nullptr;
    const double v = std::strtod(num.c_str(), &end);
    if (num.empty() || *end != '\0' || !std::isfinite(v)) throw bad("expected a number after ':'");
    if (sphere) {
      if (v < 1 || v > 4e6 || v != std::floor(v)) throw bad("N must be an integer in 1..4000000");
      g = sphere_grid(int(v));
    } else {
      // At most 3601 x 3601 orientations (0.1 degree): larger grids are a typo, not a study.
      if (!(v >= 0.1) || v > 180) throw bad("step must be in [0.1, 180] degrees");
      const double n = 360.0 / v;
      if (std::abs(n - std::round(n)) > 1e-9) throw bad("step must divide 360 degrees");
      g = roll_pitch_grid(v);
    }
  } else {
    throw bad("expected paper, paper:STEP_DEG or sphere:N");
  }
  g.spec = spec;
  return g;
}

}  // namespace momav::core
