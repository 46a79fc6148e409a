#pragma once
// Motor sizing that survives a failure (`momav size --survive-failures 1`):
// the largest per-motor hover thrust over every single motor failure
// (analysis/fault_analysis.hpp, no thrust limit, least squares as the
// paper's X2), maximised over the orientation grid. The sizing then requires
// max thrust >= max(margin x intact worst hover thrust, this).
#include <string>

#include "core/airframe.hpp"

namespace momav::sizing {

struct FailureThrust {
  double thrust_per_weight = 0;  // infinite when some single failure cannot hover at some orientation
  std::string worst_case;        // e.g. "motor 3"
  double roll_deg = 0, pitch_deg = 0;
  std::string grid;
};

// Throws InputError for an airframe of one arm.
FailureThrust worst_single_failure_thrust(const core::Airframe& af, const std::string& grid = "paper");

}  // namespace momav::sizing
