#pragma once
// Synthetic maps with known values for the plot tests.
#include <cmath>
#include <limits>
#include <string>

#include "analysis/efficiency_csv.hpp"
#include "core/rotation.hpp"

namespace momav::test {

// Roll x pitch grid with step `step` degrees: X1 = 0.6 + 0.4 (roll + 180) / 360
// (0.6 at roll -180 to 1.0 at roll 180), X2 = 0.3 + 0.7 (pitch + 180) / 360;
// points with roll > infeasible_above are infeasible.
inline analysis::OrientationMap linear_grid_map(double step, double infeasible_above = 1e9) {
  analysis::OrientationMap m;
  m.name = "linear";
  m.metric_names = {"X1", "X2"};
  const int n = int(std::lround(360 / step)) + 1;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      analysis::MapSample s;
      s.roll_deg = -180 + i * step;
      s.pitch_deg = -180 + j * step;
      s.up_body = core::up_in_body(core::deg2rad(s.roll_deg), core::deg2rad(s.pitch_deg));
      s.status = s.roll_deg > infeasible_above ? analysis::PointStatus::Infeasible : analysis::PointStatus::Feasible;
      const bool ok = s.status == analysis::PointStatus::Feasible;
      m.metrics["X1"].push_back(ok ? 0.6 + 0.4 * (s.roll_deg + 180) / 360 : nan);
      m.metrics["X2"].push_back(ok ? 0.3 + 0.7 * (s.pitch_deg + 180) / 360 : nan);
      m.samples.push_back(s);
    }
  m.is_grid = true;
  for (int i = 0; i < n; ++i) m.roll_values.push_back(-180 + i * step);
  m.pitch_values = m.roll_values;
  return m;
}

}  // namespace momav::test
