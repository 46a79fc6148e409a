#pragma once
// Drives an allocator along a set-point trajectory at a fixed loop rate, at
// hover (world force m g up, zero torque, the set-point orientation as the body
// orientation: a perfectly tracking drone), and measures:
// arm-angle steps per tick, arm speed against the bound, wrench error,
// iterations, fallbacks, and the solve time. Used by `momav allocate --sweep`,
// `momav bench allocator` and the tests.
#include <string>
#include <vector>

#include "core/airframe.hpp"
#include "flight/allocation/allocator.hpp"
#include "flight/setpoint_trajectory.hpp"

namespace momav::flight {

struct AllocatorSweepOptions {
  double rate_hz = 250.0;
  TrajectoryKind trajectory = TrajectoryKind::OrientationSweep;
  SetpointTrajectoryOptions trajectory_options{};
  bool time_solves = true;  // measure each allocate() call with steady_clock
  double arm_speed_bound_rad_s = 3.14;  // aph: ticks faster than this are counted
};

struct AllocatorSweepReport {
  std::string allocator;
  double rate_hz = 0;
  long ticks = 0;
  double arm_speed_bound_rad_s = 0;   // aph of the settings
  double max_arm_step_rad = 0;        // largest |a_i(k) - a_i(k-1)|
  double max_arm_speed_rad_s = 0;     // the same divided by dt
  double max_arm_step_time_s = 0;     // where
  int max_arm_step_arm = -1;
  long ticks_over_bound = 0;          // ticks with some arm faster than the bound
  long ticks_over_1_5_bound = 0;      // ... faster than 1.5 times the bound
  double max_wrench_error = 0;        // largest ||G|| of the output (N, Nm stacked)
  double max_wrench_error_time_s = 0;
  double iterations_mean = 0;
  int iterations_max = 0;
  long fallbacks = 0, max_iter_hits = 0, faults = 0;
  double solve_p50_us = 0, solve_p99_us = 0, solve_max_us = 0, solve_mean_us = 0;
};

// `allocator` is reset() first. Polls io::interrupted() (throws Interrupted).
AllocatorSweepReport run_allocator_sweep(Allocator& allocator, const core::Airframe& airframe,
                                         const AllocatorSweepOptions& options);

}  // namespace momav::flight
