#pragma once
// The exact worst orientation for X1 or X2: the global minimum over all
// gravity directions (the metrics depend on the orientation only through the
// gravity direction in the body frame). Grid minima depend on the grid; this
// search does not:
//  1. a seed grid (default: the paper's 2-degree grid) is evaluated, so the
//     result can never be worse than that grid;
//  2. NLopt DIRECT-L (global) over the sphere in equal-area coordinates
//     (longitude, z);
//  3. Nelder-Mead (NLopt, local, in a tangent-plane chart so that no pole is
//     special) polishes the best seeds and the DIRECT-L point.
#include <Eigen/Core>
#include <string>

#include "core/airframe.hpp"
#include "core/hover_problem.hpp"

namespace momav::analysis {

enum class WorstMetric { X1, X2 };
// The names on the command line, in Python and in reports: "X1" | "X2".
const char* to_string(WorstMetric m);
// "X1" / "x1" / "X2" / "x2"; InputError(option, "expected X1 or X2, got '...'") otherwise.
WorstMetric parse_worst_metric(const std::string& name, const std::string& option);

struct WorstCaseOptions {
  WorstMetric metric = WorstMetric::X2;
  core::HoverObjective objective = core::HoverObjective::LeastSquares;
  core::HoverSolver solver = core::HoverSolver::Auto;
  core::MinMaxFastMethod minmax_method = core::MinMaxFastMethod::Socp;  // with the min-max objective
  std::string seed_grid = "paper";
  int direct_evaluations = 4000;
  int polish_starts = 8;
  int polish_evaluations = 600;
};

struct WorstCaseResult {
  double min = 0;
  Eigen::Vector3d up_body = Eigen::Vector3d::UnitZ();
  double roll_deg = 0, pitch_deg = 0;  // yaw 0
  long evaluations = 0;
  double grid_min = 0;  // best value on the seed grid
  long failures = 0;    // evaluations where the allocation failed (ignored)
};

// Value of the metric at one gravity direction (up = -gravity, body frame);
// NaN when the allocation fails.
double metric_at(const core::HoverProblem& problem, WorstMetric metric, const Eigen::Vector3d& up_body,
                 core::HoverSolver solver = core::HoverSolver::Auto);

WorstCaseResult find_worst_case(const core::Airframe& af, const WorstCaseOptions& opt);

}  // namespace momav::analysis
