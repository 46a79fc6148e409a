#pragma once
// The robustness benchmark behind `momav bench robustness`:
// seeded simulated flights through the realistic motion capture
// (plant/mocap_model.hpp) at a grid of imperfection levels, with position and
// orientation errors measured against the TRUE state of the simulated drone
// (not the measured pose), and the state estimator's velocity errors.
#include <map>
#include <string>
#include <vector>

#include "flight/flight_log.hpp"
#include "simulation/sim_flight.hpp"

namespace momav::simulation {

struct RobustnessLevel {
  std::string trajectory = "orientation-sweep";
  double noise_position_mm = 0, noise_orientation_deg = 0, latency_ms = 0;
  double drop_fraction = 0, occlusion_ms = 0;
};

// The default grid: noise 0 / 0.2 / 0.5 / 1.0 mm with 0 / 0.1 / 0.2 / 0.3 deg
// at 4 / 8 / 12 ms latency; 1.0 mm, 0.2 deg, 12 ms with 1 % dropped frames;
// 0.2 mm, 0.1 deg, 8 ms with 1 % dropped frames; the same with one 50 ms
// occlusion; for each trajectory given.
std::vector<RobustnessLevel> default_robustness_grid(const std::vector<std::string>& trajectories);

struct RobustnessOutcome {
  bool fault = false;
  std::string fault_name;
  std::string outcome;  // flight_outcome.hpp: completed, landed, failsafe_landed, crashed, lost_control, aborted
  std::vector<double> position_error_mm, orientation_error_deg;  // armed ticks, vs the true state
  double velocity_se = 0, angular_velocity_se = 0;               // sums of squared estimator errors
  long velocity_samples = 0;
  flight::SingularityPeaks peaks;
  long fallbacks = 0, limited = 0;
  double wall_s = 0;
};

struct RobustnessSettings {
  std::string airframe = "momav", hardware = "configs/hardware/momav.yaml", motor = "tmotor_f100_8331";
  flight::AllocatorKind allocator = flight::AllocatorKind::Sqp;
  flight::EstimatorKind estimator = flight::EstimatorKind::PolynomialFit;
  double rest_s = 2.0;
  double mocap_rate_hz = 240;
};

// One seeded flight at a level (thread-safe: each call owns its simulation).
RobustnessOutcome fly_robustness(const RobustnessLevel& level, const RobustnessSettings& s, unsigned seed);

// A level's flights summed up.
struct RobustnessLevelResult {
  RobustnessLevel level;
  int flights = 0, faults = 0;
  std::vector<std::string> fault_names;
  std::map<std::string, int> outcomes;  // outcome -> flights
  flight::ErrorStats pos, ori;
  double velocity_rms = 0, angular_velocity_rms = 0;  // m/s, deg/s
  int peaks = 0;
  double peak_mm = 0;
  long fallbacks = 0, limited = 0;
  double wall_s = 0;  // summed over the level's flights
};

// `flights` seeded flights per level (flight k: seed + k), one job per
// (level, flight) handed out to `jobs` worker threads, progress on stderr;
// an interruption throws io::Interrupted, a flight's error InputError.
std::vector<RobustnessLevelResult> run_robustness_bench(const std::vector<RobustnessLevel>& grid,
                                                        const RobustnessSettings& s, int flights, unsigned seed,
                                                        int jobs);

}  // namespace momav::simulation
