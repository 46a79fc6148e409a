#include "sizing/failure_sizing.hpp"

#include <cmath>

#include "analysis/fault_analysis.hpp"
#include "io/errors.hpp"

namespace momav::sizing {
using namespace momav::core;
using namespace momav::analysis;

FailureThrust worst_single_failure_thrust(const Airframe& af, const std::string& grid_spec) {
  if (af.arm_count() < 2) throw InputError(af.source_file, "arms", "a single failure leaves no motor");
  FaultOptions opt;
  opt.mass_kg = 1.0;  // per-weight results do not depend on it
  opt.failures = 1;
  opt.margins = false;
  opt.progress = false;
  const OrientationGrid grid = make_grid(grid_spec);
  FailureThrust out;
  out.grid = grid.spec;
  for (const ActuatorFailures& f : motor_failure_sets(af.arm_count(), 1)) {
    const FaultCase c = analyze_fault_case(af, f, grid, opt);
    const double v = std::isnan(c.max_thrust_needed_per_weight) ? INFINITY : c.max_thrust_needed_per_weight;
    if (out.worst_case.empty() || v > out.thrust_per_weight) {
      out.thrust_per_weight = v;
      out.worst_case = c.label();
      out.roll_deg = grid.points[c.worst_index].roll_deg;
      out.pitch_deg = grid.points[c.worst_index].pitch_deg;
    }
  }
  return out;
}

}  // namespace momav::sizing
