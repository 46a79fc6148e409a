#pragma once
// Helpers shared by the simulated-flight tests.
#include <fstream>
#include <sstream>
#include <string>

#include "simulation/mocap_settings.hpp"
#include "simulation/sim_flight.hpp"
#include "test_support.hpp"

namespace momav::test {

// The simulated drone as `momav fly --sim` flies it: from the ground, the airframe's fitted motors
// (tmotor_f100_8331), OptiTrack-like motion capture through NatNet, the polyfit estimator.
inline simulation::SimFlightOptions as_momav_fly_sim(const std::string& airframe = geometry("momav")) {
  simulation::SimFlightOptions o;
  o.airframe = airframe;
  o.hardware = repo_dir() + "/configs/hardware/momav.yaml";
  o.plant.motor_file = repo_dir() + "/configs/motors/tmotor_f100_8331.yaml";
  o.use_mocap = true;
  o.mocap = simulation::mocap_options_from_cli(repo_dir() + "/configs/mocap/optitrack.yaml", {}, false, 1);
  o.loop.estimator.kind = flight::EstimatorKind::PolynomialFit;
  o.start_on_ground = true;
  return o;
}

// A copy of momav.yaml whose motors are rated `max_thrust_N` (the simulated motors still give their
// 13 N thrust constant); "" when the key is not found.
inline std::string momav_rated(double max_thrust_N, const std::string& tag) {
  std::ifstream in(geometry("momav"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string key = "max_thrust_N: 13.0";
  const auto at = text.find(key);
  if (at == std::string::npos) return "";
  text.replace(at, key.size(), "max_thrust_N: " + std::to_string(max_thrust_N));
  const std::string path = temp_dir(tag) + "/momav_rated.yaml";
  std::ofstream(path) << text;
  return path;
}

}  // namespace momav::test
