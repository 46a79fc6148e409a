#pragma once
// Allocation feasibility over orientations: can the airframe hover within its
// motor limits (0..max thrust per motor; thrust >= 0 for fixed-tilt arms with
// unidirectional propellers), and with what control margin?
//  * feasibility: the bounded hover QP of core/hover_problem.hpp at each grid
//    orientation (closed form where no bound is active, the exact dual Newton
//    solver otherwise, Ipopt where that cannot decide or with --solver ipopt);
//    solver failures are reported per orientation and never count as feasible;
//  * control margins (analysis/attainable_set.hpp): the largest extra force
//    that can be produced in the worst direction while hovering with zero
//    torque, and the largest extra torque at the hover force.
#include <string>
#include <vector>

#include "analysis/efficiency.hpp"

namespace momav::analysis {

struct FeasibilityOptions {
  double mass_kg = 0;       // > 0
  double max_thrust_N = 0;  // > 0, per motor
  bool unidirectional = false;
  core::HoverSolver solver = core::HoverSolver::Auto;
  core::HoverObjective objective = core::HoverObjective::LeastSquares;
  bool margins = true;
  int polygon_sides = 16;  // vertices sampled on each rotating arm's disk boundary (attainable set)
  bool cgal_hull = false;  // attainable set from CGAL's exact hull of the thrust-box corners (fixed-tilt arms)
  int threads = 0;
  bool progress = true;
};

struct FeasibilityPoint {
  core::HoverStatus status = core::HoverStatus::SolverFailed;
  double X1 = 0, X2 = 0;
  core::ArmVector thrust_N;                          // per motor
  double force_margin_N = 0, torque_margin_Nm = 0;  // conservative (inner polytope)
  bool used_ipopt = false;
  std::string message;  // solver message when not optimal
};

struct FeasibilityMap {
  std::string name;
  core::OrientationGrid grid;
  FeasibilityOptions options;
  double weight_N = 0;
  std::vector<FeasibilityPoint> points;
  std::size_t ipopt_solves = 0;
  // Attainable set
  int hull_generators = 0;
  double hull_shrink = 1.0;  // cos(pi / polygon_sides), 1 when exact
  std::size_t hull_facets = 0;
  bool hull_exact = false;
  double hull_seconds = 0, solve_seconds = 0;
  // Outer bounds (>= true margin) at the orientations of the smallest margins.
  double min_force_margin_outer_N = 0, min_torque_margin_outer_Nm = 0;
};

struct FeasibilitySummary {
  std::string name;
  std::size_t orientations = 0, feasible = 0, infeasible = 0, failed = 0;
  double feasible_fraction = 0;
  bool all_feasible() const { return feasible == orientations; }
  // Over feasible orientations (argmin = grid index); NaN when none.
  double min_force_margin_N = 0, min_torque_margin_Nm = 0;
  std::size_t argmin_force = 0, argmin_torque = 0;
  // Gap between the outer bound and the reported (inner) minimum margin.
  double force_margin_error_N = 0, torque_margin_error_Nm = 0;
  MetricExtremes X1, X2;
};

// Validates the options against the airframe (mass, limits, total thrust
// below the weight); throws InputError naming the option.
void validate_feasibility_options(const core::Airframe& af, const FeasibilityOptions& opt);
core::HoverLimits feasibility_limits(const core::Airframe& af, const FeasibilityOptions& opt);  // units of the weight

FeasibilityMap compute_feasibility(const core::Airframe& af, const core::OrientationGrid& grid, const FeasibilityOptions& opt);
FeasibilitySummary summarize(const FeasibilityMap& map);
// CSV: roll_deg,pitch_deg,yaw_deg,up_x,up_y,up_z,status,X1,X2,force_margin_N,
// torque_margin_Nm,thrust_N_0..
void write_feasibility_csv(const FeasibilityMap& map, const std::string& path);

}  // namespace momav::analysis
