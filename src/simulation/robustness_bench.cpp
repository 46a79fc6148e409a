// Robustness benchmark flights (simulation/robustness_bench.hpp).
#include "simulation/robustness_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "flight/pose_controller.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "simulation/flight_queue.hpp"

namespace momav::simulation {
using namespace momav::flight;

std::vector<RobustnessLevel> default_robustness_grid(const std::vector<std::string>& trajectories) {
  std::vector<RobustnessLevel> g;
  const double noise[4][2] = {{0, 0}, {0.2, 0.1}, {0.5, 0.2}, {1.0, 0.3}};
  for (const auto& t : trajectories) {
    for (double lat : {4.0, 8.0, 12.0})
      for (const auto& n : noise) g.push_back({t, n[0], n[1], lat, 0, 0});
    g.push_back({t, 1.0, 0.2, 12.0, 0.01, 0});
    g.push_back({t, 0.2, 0.1, 8.0, 0.01, 0});
    g.push_back({t, 0.2, 0.1, 8.0, 0.01, 50});
  }
  return g;
}

RobustnessOutcome fly_robustness(const RobustnessLevel& L, const RobustnessSettings& s, unsigned seed) {
  const auto w0 = std::chrono::steady_clock::now();
  SetpointTrajectoryOptions to;
  to.rest_s = s.rest_s;
  to.origin_m = Eigen::Vector3d(0, 0, 1);
  TrajectorySetpoints sp{SetpointTrajectory(parse_trajectory_kind(L.trajectory, "--trajectory"), to)};
  SimFlightOptions o;
  o.airframe = s.airframe;
  o.hardware = s.hardware;
  o.allocator = s.allocator;
  o.plant.motor_file = s.motor;
  o.loop.estimator.kind = s.estimator;
  o.use_mocap = true;
  o.mocap.rate_hz = s.mocap_rate_hz;
  o.mocap.noise_position_m = L.noise_position_mm * 1e-3;
  o.mocap.noise_angle_rad = L.noise_orientation_deg * M_PI / 180;
  o.mocap.latency_s = L.latency_ms * 1e-3;
  o.mocap.drop_fraction = L.drop_fraction;
  o.mocap.occlusion_s = L.occlusion_ms * 1e-3;
  o.mocap.seed = seed;
  SimFlight f(o, sp);
  // True state at every tick (on_tick runs before the tick, at its time).
  struct True {
    Eigen::Vector3d p, v, w;
    Eigen::Quaterniond q;
  };
  std::vector<True> truth;
  truth.reserve(std::size_t((sp.duration_s() + 2) * o.loop.rate_hz) + 16);
  RobustnessOutcome out;
  f.run([&](double) {
    const auto& st = f.plant().state();
    // The estimate of the previous tick against the truth at that tick.
    if (!truth.empty() && f.loop().arming().armed() && f.loop().estimator().samples() >= 3) {
      const StateEstimate& e = f.loop().estimator().estimate();
      out.velocity_se += (e.velocity_m_s - truth.back().v).squaredNorm();
      out.angular_velocity_se += (e.angular_velocity_rad_s - truth.back().w).squaredNorm();
      ++out.velocity_samples;
    }
    truth.push_back({st.position_m, st.velocity_m_s, st.orientation * st.angular_velocity_body_rad_s, st.orientation});
  });
  const auto& rows = f.log().rows();
  for (std::size_t k = 0; k < rows.size() && k < truth.size(); ++k) {
    if (rows[k].state != std::uint8_t(ArmState::Armed)) continue;
    const auto& r = rows[k];
    const Eigen::Vector3d spp(r.setpoint_position_m[0], r.setpoint_position_m[1], r.setpoint_position_m[2]);
    const Eigen::Quaterniond spq(r.setpoint_orientation_wxyz[0], r.setpoint_orientation_wxyz[1],
                                 r.setpoint_orientation_wxyz[2], r.setpoint_orientation_wxyz[3]);
    out.position_error_mm.push_back(1e3 * (spp - truth[k].p).norm());
    out.orientation_error_deg.push_back(rotation_vector(spq.normalized() * truth[k].q.conjugate()).norm() * 180 / M_PI);
  }
  out.fault = f.loop().fault() != Fault::None;
  out.fault_name = to_string(f.loop().fault());
  out.outcome = f.outcome().outcome;
  out.peaks = f.log().singularity_peaks();
  out.fallbacks = f.allocator().stats().fallbacks;
  out.limited = f.allocator().stats().limited;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return out;
}

namespace {
RobustnessLevelResult sum_level(const RobustnessLevel& level, const RobustnessOutcome* outcomes, int flights) {
  RobustnessLevelResult r;
  r.level = level;
  std::vector<double> pe, oe;
  double vse = 0, wse = 0;
  long vn = 0;
  double peak_sum = 0;
  for (int k = 0; k < flights; ++k) {
    const RobustnessOutcome& o = outcomes[k];
    ++r.flights;
    ++r.outcomes[o.outcome];
    if (o.fault) {
      ++r.faults;
      r.fault_names.push_back(o.fault_name);
    }
    pe.insert(pe.end(), o.position_error_mm.begin(), o.position_error_mm.end());
    oe.insert(oe.end(), o.orientation_error_deg.begin(), o.orientation_error_deg.end());
    vse += o.velocity_se;
    wse += o.angular_velocity_se;
    vn += o.velocity_samples;
    r.peaks += o.peaks.count;
    peak_sum += o.peaks.mean_peak_mm * o.peaks.count;
    r.fallbacks += o.fallbacks;
    r.limited += o.limited;
    r.wall_s += o.wall_s;
  }
  r.pos = error_stats(pe);
  r.ori = error_stats(oe);
  if (vn) {
    r.velocity_rms = std::sqrt(vse / vn);
    r.angular_velocity_rms = std::sqrt(wse / vn) * 180 / M_PI;
  }
  if (r.peaks) r.peak_mm = peak_sum / r.peaks;
  return r;
}
}  // namespace

std::vector<RobustnessLevelResult> run_robustness_bench(const std::vector<RobustnessLevel>& grid,
                                                        const RobustnessSettings& s, int flights, unsigned seed,
                                                        int jobs) {
  const std::size_t n_jobs = grid.size() * std::size_t(flights);
  std::vector<RobustnessOutcome> outcomes(n_jobs);
  run_flight_queue(n_jobs, jobs, "bench robustness: flights", [&](std::size_t j) {
    outcomes[j] = fly_robustness(grid[j / flights], s, seed + unsigned(j % flights));
  });
  io::throw_if_interrupted();
  std::vector<RobustnessLevelResult> res;
  for (std::size_t L = 0; L < grid.size(); ++L) res.push_back(sum_level(grid[L], &outcomes[L * flights], flights));
  return res;
}

}  // namespace momav::simulation
