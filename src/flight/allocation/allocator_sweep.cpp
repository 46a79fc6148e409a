// Allocator sweep along set-points (flight/allocation/allocator_sweep.hpp).
#include "flight/allocation/allocator_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "io/errors.hpp"
#include "io/interrupt.hpp"

namespace momav::flight {
using namespace momav::core;

AllocatorSweepReport run_allocator_sweep(Allocator& allocator, const Airframe& airframe,
                                         const AllocatorSweepOptions& options) {
  if (!(options.rate_hz > 0) || !std::isfinite(options.rate_hz))
    throw InputError("", "AllocatorSweepOptions.rate_hz", "must be a finite number > 0");
  if (!airframe.mass_kg) throw InputError(airframe.source_file, "mass_kg", "missing (needed for the hover wrench)");
  const SetpointTrajectory traj(options.trajectory, options.trajectory_options);
  const double dt = 1.0 / options.rate_hz;
  const long ticks = long(std::floor(traj.duration_s() / dt)) + 1;
  const double weight = *airframe.mass_kg * airframe.gravity_m_s2;

  AllocatorSweepReport r;
  r.allocator = allocator.name();
  r.rate_hz = options.rate_hz;
  r.ticks = ticks;
  r.arm_speed_bound_rad_s = options.arm_speed_bound_rad_s;
  allocator.reset();
  std::vector<double> times_us;
  if (options.time_solves) times_us.reserve(std::size_t(ticks));

  ArmVector prev;
  double iter_sum = 0;
  for (long k = 0; k < ticks; ++k) {
    if ((k & 1023) == 0) io::throw_if_interrupted();
    const double t = k * dt;
    const Setpoint sp = traj.at(t);
    AllocatorInput in;
    in.orientation = sp.orientation;
    in.force_world_N = Eigen::Vector3d(0, 0, weight);
    in.torque_world_Nm.setZero();
    in.dt_s = dt;
    const auto t0 = std::chrono::steady_clock::now();
    const AllocatorOutput& out = allocator.allocate(in);
    const auto t1 = std::chrono::steady_clock::now();
    if (options.time_solves) times_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    iter_sum += out.iterations;
    r.iterations_max = std::max(r.iterations_max, out.iterations);
    if (out.residual > r.max_wrench_error) {
      r.max_wrench_error = out.residual;
      r.max_wrench_error_time_s = t;
    }
    if (k > 0) {
      int arm;
      const double step = (out.arm_angle_rad - prev).cwiseAbs().maxCoeff(&arm);
      if (step > r.max_arm_step_rad) {
        r.max_arm_step_rad = step;
        r.max_arm_step_time_s = t;
        r.max_arm_step_arm = arm;
      }
      if (step / dt > r.arm_speed_bound_rad_s) ++r.ticks_over_bound;
      if (step / dt > 1.5 * r.arm_speed_bound_rad_s) ++r.ticks_over_1_5_bound;
    }
    prev = out.arm_angle_rad;
  }
  r.max_arm_speed_rad_s = r.max_arm_step_rad / dt;
  r.iterations_mean = iter_sum / double(ticks);
  const AllocatorStats& st = allocator.stats();
  r.fallbacks = st.fallbacks;
  r.max_iter_hits = st.max_iter_hits;
  r.faults = st.faults;
  if (!times_us.empty()) {
    double sum = 0;
    for (double x : times_us) sum += x;
    r.solve_mean_us = sum / double(times_us.size());
    auto quantile = [&](double q) {
      const std::size_t idx = std::min(times_us.size() - 1, std::size_t(q * double(times_us.size() - 1) + 0.5));
      std::nth_element(times_us.begin(), times_us.begin() + long(idx), times_us.end());
      return times_us[idx];
    };
    r.solve_p50_us = quantile(0.50);
    r.solve_p99_us = quantile(0.99);
    r.solve_max_us = *std::max_element(times_us.begin(), times_us.end());
  }
  return r;
}

}  // namespace momav::flight
