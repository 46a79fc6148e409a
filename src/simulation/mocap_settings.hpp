#pragma once
// Simulated motion-capture settings as a user gives them: an optional mocap
// file (configs/mocap/*.yaml, sim/mocap_model.hpp's parse_mocap_yaml) and
// command-line values that override it, each checked and named in the error.
#include <string>
#include <vector>

#include "plant/mocap_model.hpp"

namespace momav::simulation {

struct MocapFlag {
  std::string flag;  // --mocap-rate-hz, --pose-latency-ms, --pose-jitter-ms, --pose-noise-mm,
                     // --pose-noise-deg, --pose-drop-fraction, --pose-occlusion-ms
  bool given = false;
  double value = 0;  // in the flag's unit (Hz, ms, mm, deg, fraction)
};

// Throws InputError naming the flag (negative, non-finite, out of range) or the file and field.
plant::MocapOptions mocap_options_from_cli(const std::string& file, const std::vector<MocapFlag>& flags,
                                         bool seed_given, unsigned seed);

}  // namespace momav::simulation
