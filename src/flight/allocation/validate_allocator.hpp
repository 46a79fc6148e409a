#pragma once
// Does the flight allocator reach the analysis optimum? (`momav validate`)
// At each orientation of a grid the SQP allocator is run to steady state at
// hover (repeated solves at a fixed orientation, so the arm-velocity terms
// vanish) and its motor forces are compared with the hover optimum of the
// efficiency analysis for the same airframe with drag torque:
// HoverProblem(WrenchMap(af, {drag_torque = true})).least_norm -> X1, X2.
//   run (a) "matched":       the throttle band's lower penalty off, so the
//                            flight problem is the analysis problem: must match;
//   run (b) "as_configured": the settings of the file; an idle arm is held at
//                            the band's lower edge and the allocator departs
//                            from the optimum on purpose: what it costs.
#include <string>
#include <vector>

#include "core/airframe.hpp"
#include "core/orientation_grid.hpp"
#include "flight/allocation/allocator_settings.hpp"

namespace momav::flight {

enum class ValidateStart {
  Previous,  // warm start from the previous grid orientation's steady state (grid walked in snake order)
  Pinv,      // every orientation from the pseudoinverse start
};

struct ValidateOptions {
  double dt_s = 1.0;            // loop period of the repeated solves (steady state is independent of it)
  int max_ticks = 3000;         // solves per orientation before "not settled"
  double settle_tol = 1e-8;     // steady state: max |change| of u and a (rad) per tick below this
  double force_tol_N = 0.01;    // per-motor force difference above this is a mismatch
  double objective_tol = 1e-4;  // relative: O worse than the optimum's by more is a mismatch
  double perturbation_rad = 0.01;  // nudge of every arm after settling, then settle again (0 = off)
  ValidateStart start = ValidateStart::Previous;
  bool progress = true;
};

struct ValidatePoint {
  core::Orientation orientation;
  double X1_opt = 0, X2_opt = 0, X1 = 0, X2 = 0;
  double max_force_error_N = 0;  // max_i |f_i - f_i*| (vectors)
  int worst_arm = -1;
  double objective = 0, objective_opt = 0;  // sum p_u at the steady state and at the optimum
  int ticks = 0;
  bool settled = false;
  bool fallback = false;   // some solve fell back to the pseudoinverse (reported; not a mismatch by itself)
  bool wound = false;      // an arm ended a full revolution (or more) from the optimum's angle near its start
  bool mismatch = false;
  std::string reason;      // why it is a mismatch ("" when not)
};

struct ValidateRun {
  std::string label;  // "matched" or "as_configured"
  AllocatorSettings settings;
  int orientations = 0;
  int mismatches = 0;
  double max_abs_dX1 = 0, max_abs_dX2 = 0, max_force_error_N = 0;
  double mean_abs_dX1 = 0, mean_abs_dX2 = 0;
  int at_dX1 = -1, at_dX2 = -1, at_force = -1;  // indices into points
  int not_settled = 0, fallbacks = 0, wound = 0;
  std::vector<ValidatePoint> points;  // in grid order
};

// One run over the grid with the given settings (settings.variant is used).
// Polls io::interrupted() (throws Interrupted).
ValidateRun validate_allocator(const core::Airframe& airframe, const AllocatorSettings& settings,
                               const core::OrientationGrid& grid, const ValidateOptions& options,
                               const std::string& label);

// CSV of the points of a run (one line per orientation), written atomically.
void write_validate_csv(const ValidateRun& run, const std::string& path);

}  // namespace momav::flight
