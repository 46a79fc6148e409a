#pragma once
// Helpers shared by the simulated-flight tests.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "core/actuator_failures.hpp"
#include "core/hover_problem.hpp"
#include "core/wrench_map.hpp"
#include "flight/operator/remote_script.hpp"
#include "flight/setpoint_relaxation.hpp"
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

// Feasible directions of the set-point relaxation's sphere (128 gravity directions, a Fibonacci lattice) by
// Ipopt, an independent solver, on the airframe degraded by `failures` (the relaxation's thrust reserve).
inline int ipopt_feasible_directions(const std::string& airframe, const core::ActuatorFailures& failures) {
  const core::Airframe af = core::load_airframe(airframe);
  flight::HoverFeasibility feas(af, 1.0 - flight::SetpointRelaxationConfig{}.thrust_reserve);
  feas.set_failures(failures);
  const core::WrenchMap map(feas.degraded().airframe, core::WrenchMap::Options{true});
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  const int n = flight::SetpointRelaxation::kSphere;
  int ok = 0;
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / n, r = std::sqrt(std::max(0.0, 1.0 - z * z));
    core::Wrench t;
    t << r * std::cos(golden * k), r * std::sin(golden * k), z, 0, 0, 0;
    if (core::solve_hover_ipopt(map, feas.limits(), t).ok()) ++ok;
  }
  return ok;
}

// A remote-script row of a transmitter at rest but for the z stick (channel 0) and the arm switch (9).
inline flight::RemoteScriptRow stick_row(double t_s, double z, double arm) {
  flight::RemoteScriptRow r;
  r.t_s = t_s;
  r.ch.fill(0.5);
  r.ch[0] = z;
  r.ch[9] = arm;
  r.ch[11] = 0;
  return r;
}

}  // namespace momav::test
