#pragma once
// What an airframe can still do with actuators failed (`momav faults`): for
// the intact airframe and every single (and double) motor failure, and every
// single arm jammed at its worst angle, the hover analysis of
// analysis/feasibility.hpp on the degraded wrench map of
// core/actuator_failures.hpp:
//  * fully actuated or not (rank of the remaining effectiveness);
//  * the share of orientations where hover is feasible within the limits
//    (0..max thrust per motor; jammed arms push only);
//  * X1 and X2 minima over the feasible orientations (X2 counts the working
//    motors: N = remaining arms);
//  * the largest per-motor thrust the allocation needs without the
//    max-thrust limit (push-only kept), maximised over the grid: the motor a
//    design needs to survive this failure, and where (the worst orientation);
//  * the force and torque control margins (analysis/attainable_set.hpp) at
//    that orientation: the distance from the hover wrench to the boundary of
//    the attainable set within the limits.
// An arm jam's worst angle is searched (coarse sweep of the jam angle on a
// coarse sphere grid, then refined); worst = the lowest feasible share, ties
// broken by the largest thrust needed.
#include <string>
#include <vector>

#include "analysis/efficiency.hpp"
#include "core/actuator_failures.hpp"

namespace momav::analysis {

struct FaultOptions {
  double mass_kg = 0;        // > 0 (file's mass_kg by default, set by the caller)
  double max_thrust_N = 0;   // per motor, 0 = none (unless file_limits)
  bool file_limits = false;  // per-arm limits from the file
  int failures = 1;          // 1: single motor failures; 2: also every double
  bool arm_jam = false;      // also every single arm jammed (rotating arms)
  core::HoverObjective objective = core::HoverObjective::LeastSquares;
  core::MinMaxFastMethod minmax_method = core::MinMaxFastMethod::Socp;  // with the min-max objective
  bool drag_torque = false;
  bool unidirectional = false;  // every fixed-tilt arm pushes only
  bool margins = true;
  int polygon_sides = 16;     // attainable set (analysis/attainable_set.hpp)
  int jam_angle_steps = 36;   // coarse jam-angle sweep (then refined)
  std::string jam_search_grid = "sphere:400";  // grid of the jam-angle search
  int threads = 0;
  bool progress = true;
};

struct FaultCase {
  core::FailureKind kind = core::FailureKind::MotorOut;  // MotorOut also for the intact case (failed empty)
  std::vector<int> failed;                   // arms (intact indexing)
  core::ActuatorFailures failures;
  double jam_angle_rad = 0;  // arm jam: the worst angle found
  int rank = 6;
  bool fully_actuated = true;
  std::size_t orientations = 0, feasible = 0, solver_failures = 0;
  double feasible_fraction = 0;
  double X1_min = 0, X2_min = 0;  // NaN when no orientation is feasible
  // Largest per-motor thrust needed (no max-thrust limit), over the grid;
  // infinite when some orientation cannot hover even then.
  double max_thrust_needed_N = 0, max_thrust_needed_per_weight = 0;
  std::size_t worst_index = 0;  // grid index of the worst orientation
  double force_margin_N = 0, torque_margin_Nm = 0;  // at the worst orientation; NaN without limits
  bool has_margins = false;
  // Per orientation (grid order), for maps and figures (analysis/fault_maps.hpp):
  // status and the limited allocation's X1 and X2 (NaN where not feasible).
  std::vector<core::HoverStatus> status;
  std::vector<double> X1, X2;
  bool intact() const { return failed.empty(); }
  // "intact", "motor 2", "motors 1+4", "arm 3 jammed at 40 deg"
  std::string label() const;
};

struct FaultReport {
  std::string name;
  core::OrientationGrid grid;
  FaultOptions options;
  double weight_N = 0;
  bool limited = false;  // a max-thrust limit applies
  std::vector<FaultCase> cases;  // intact first, then singles, doubles, jams
  double seconds = 0;
  // Every single failure (motor, and arm jam when analysed) hovers at every
  // orientation within the limits.
  bool survives_single_failures() const;
  // The same for the double motor failures (failures = 2): how many pairs were
  // analysed and how many hover at every orientation within the limits.
  int pair_cases() const;
  int pairs_surviving() const;
};

// Throws InputError for bad options (mass, limits, failures count).
FaultReport analyze_faults(const core::Airframe& af, const core::OrientationGrid& grid, const FaultOptions& opt);

// One case on its own (the building block; tests, sizing, design search).
FaultCase analyze_fault_case(const core::Airframe& af, const core::ActuatorFailures& failures, const core::OrientationGrid& grid,
                             const FaultOptions& opt);

// The worst jam angle of `arm` (rad) by the rule above, on opt.jam_search_grid.
double worst_jam_angle(const core::Airframe& af, int arm, const FaultOptions& opt);

}  // namespace momav::analysis
