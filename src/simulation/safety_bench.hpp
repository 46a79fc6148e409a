#pragma once
// The safety campaign behind `momav bench safety`: seeded simulated flights of
// the paper's trajectories from the ground, as `momav fly --sim` flies them
// (fitted motors, OptiTrack-like motion capture: configs/mocap/optitrack.yaml),
// each with one or two faults (simulation/fault_injection.hpp) of random kind,
// magnitude and time. Flights with a radio fault fly the trajectory from a
// scripted transmitter (arm switch, z stick, run switch) heard through the
// receiver bytes. Each flight flies its trajectory to the end (then lands),
// unless a fault ends it earlier.
//
// Every outcome is checked against the plant's ground truth
// (SimFlight::ground_truth): a flight whose truth is a crash (or lost
// control) reported as anything else is `misreported`. Each flight carries the
// `momav fly --sim ...` command that reproduces it.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "flight/operator/remote_script.hpp"
#include "simulation/fault_injection.hpp"

namespace momav::simulation {

struct SafetySettings {
  std::string airframe = "momav";
  std::vector<std::string> trajectories{"orientation-sweep", "position-sweep", "roll-revolutions"};
  // Where the radio flights' transmitter scripts are (the commands name them):
  // safety_radio_script_path(dir, trajectory); write them with write_safety_radio_scripts.
  std::string script_dir = "results";
  double pair_fraction = 0.35;  // flights with two faults
};

struct SafetyFlightPlan {
  std::string trajectory;
  bool radio = false;  // flown from a scripted transmitter
  unsigned seed = 1;   // the motion capture's
  double duration_s = 0;  // 0: to the end of the set-points (radio: of the script)
  std::vector<Injection> faults;
  // No safe outcome exists (the arm switch read as down in the air is the operator's kill switch;
  // the motor board's own 250 ms failsafe after that many failed writes to it).
  bool unavoidable = false;
  std::string command;  // momav fly --sim ... that flies exactly this
};

struct SafetyFlightResult {
  SafetyFlightPlan plan;
  std::string outcome;  // flight_outcome.hpp
  std::string fault;    // the latched fault, "none"
  bool truth_crashed = false, truth_lost_control = false;
  bool misreported = false;  // the truth is unsafe, the outcome says otherwise
  bool throttle_out_of_range = false;  // a logged throttle outside [0, 1]
  // The motor board's last packet on the bus was not throttle 0 (while writes to it could get through:
  // with injected failures still pending the board's own 250 ms failsafe stops the ESCs).
  bool last_throttle_nonzero = false;
  double impact_speed_m_s = 0;       // truth: fastest touchdown after take-off (a cut drone falls on to the ground)
  double max_position_error_m = 0;   // truth, against the set-point flown
  double max_orientation_error_deg = 0;
  double motors_stopped_height_m = 0;
  double wall_s = 0;
};

// Flight k's plan (deterministic in seed and k).
SafetyFlightPlan plan_safety_flight(const SafetySettings& s, unsigned seed, int k);
// One flight (thread-safe unless it injects a signal: run_safety_bench runs those alone).
SafetyFlightResult fly_safety(const SafetyFlightPlan& plan, const SafetySettings& s);

// The transmitter script of a radio flight of `trajectory`: switch down, arm at 1 s, z stick full
// (0.8 m) at 2 s, the trajectory's run switch at 5 s, held to the trajectory's end.
flight::RemoteScript safety_radio_script(const std::string& trajectory);
std::string safety_radio_script_path(const std::string& dir, const std::string& trajectory);
// Writes every trajectory's script to script_dir (atomically).
void write_safety_radio_scripts(const SafetySettings& s);
// CSV text `t_s,ch0,...,ch15,link` that load_remote_script reads back.
std::string format_remote_script(const flight::RemoteScript& script);

struct SafetyKindSummary {
  int flights = 0;
  std::map<std::string, int> outcomes;
  int misreported = 0, unavoidable = 0;
  int worst = -1;        // index into the results: the worst flight with a fault of this kind
  int worst_alone = -1;  // ... of those where it was the only fault (-1: none)
};

struct SafetyBenchResult {
  std::vector<SafetyFlightResult> flights;  // those finished
  std::array<SafetyKindSummary, kInjectionKinds> kinds{};
  int planned = 0;
  bool interrupted = false;  // stopped early: partial results
  double wall_s = 0;
};

// How bad a flight went: crashed > lost_control > aborted > failsafe_landed > landed > completed,
// then by impact speed and position error.
bool worse_than(const SafetyFlightResult& a, const SafetyFlightResult& b);

// `flights` flights (plan k = 0..flights-1), on `jobs` threads (signal flights alone), progress on
// stderr; Ctrl-C stops with the finished flights (interrupted = true).
SafetyBenchResult run_safety_bench(const SafetySettings& s, int flights, unsigned seed, int jobs);

}  // namespace momav::simulation
