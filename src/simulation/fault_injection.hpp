#pragma once
// Failures injected into a simulated flight at given times
// (`momav fly --sim --inject motor-out:ARM@T_S`, `--inject arm-jam:ARM@T_S`):
// the simulated motor stops or the simulated arm freezes (sim/momav_plant.hpp);
// the flight software has to notice it from the telemetry like on the drone
// (flight/failure_detector.hpp).
#include <string>
#include <vector>

#include "core/actuator_failures.hpp"

namespace momav::plant {
class MomavPlant;
}

namespace momav::simulation {

struct InjectedFailure {
  core::FailureKind kind = core::FailureKind::MotorOut;
  int arm = 0;
  double at_s = 0;  // simulated time (the flight starts at 0)
  bool applied = false;
};

// Parses "motor-out:ARM@T_S" or "arm-jam:ARM@T_S"; throws InputError naming
// `option` (ARM must be below `arms`, T_S finite and >= 0).
InjectedFailure parse_injected_failure(const std::string& text, int arms, const std::string& option = "--inject");

// Applies every not yet applied failure whose time has come (t >= at_s).
// Returns how many were applied now.
int apply_due_failures(std::vector<InjectedFailure>& failures, double t_s, plant::MomavPlant& plant);

}  // namespace momav::simulation
