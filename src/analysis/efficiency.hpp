#pragma once
// Efficiency maps: X1 and X2 (paper Eqs. 2-3) of the hover allocation at each
// orientation of a grid, and their summary (min, max, where).
#include <string>
#include <vector>

#include "core/hover_problem.hpp"
#include "core/orientation_grid.hpp"

namespace momav::analysis {

struct EfficiencyOptions {
  core::HoverSolver solver = core::HoverSolver::Auto;
  // least-squares (paper) or min-max allocation (analysis/feasibility.md)
  core::HoverObjective objective = core::HoverObjective::LeastSquares;
  bool unidirectional = false;  // fixed-tilt thrust >= 0
  double max_thrust_N = 0;      // per-motor limit, 0 = none (needs mass_kg)
  double mass_kg = 0;           // needed with max_thrust_N or file_limits
  bool file_limits = false;     // per-arm limits from the file (arms[i].max_thrust_N / motor.max_thrust_N)
  bool drag_torque = false;     // include propeller drag torque (needs motor constants)
  int threads = 0;              // 0 = hardware concurrency
  bool progress = true;
};

struct EfficiencyPoint {
  core::HoverStatus status = core::HoverStatus::SolverFailed;
  double X1 = 0, X2 = 0;
  core::ArmVector thrust;  // |f_i| in units of the weight (m g = 1)
  bool used_ipopt = false;
};

struct EfficiencyMap {
  std::string name;
  core::OrientationGrid grid;
  std::vector<EfficiencyPoint> points;  // same order as grid.points
  std::size_t ipopt_solves = 0;
};

struct MetricExtremes {
  double min = 0, max = 0;
  std::size_t argmin = 0, argmax = 0;  // index into the grid
  std::size_t count = 0;               // values seen
  // Takes value v of grid point k; ties keep the first point.
  void add(double v, std::size_t k) {
    if (count == 0 || v < min) min = v, argmin = k;
    if (count == 0 || v > max) max = v, argmax = k;
    ++count;
  }
};

struct EfficiencySummary {
  std::string name;
  std::size_t orientations = 0, feasible = 0, infeasible = 0, failed = 0;
  bool any_feasible() const { return feasible > 0; }
  MetricExtremes X1, X2;
};

// Normalized per-motor limit (units of weight) from options; empty if none.
core::HoverLimits efficiency_limits(const core::Airframe& af, const EfficiencyOptions& opt);

EfficiencyMap compute_efficiency(const core::Airframe& af, const core::OrientationGrid& grid, const EfficiencyOptions& opt);
EfficiencySummary summarize(const EfficiencyMap& map);

// CSV of the map (docs/file-formats.md), written atomically.
void write_efficiency_csv(const EfficiencyMap& map, const std::string& path);

}  // namespace momav::analysis
