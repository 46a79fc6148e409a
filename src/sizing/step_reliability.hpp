#pragma once
// Detecting thrust-stand steps that must not be fitted (the paper discarded
// force readings disturbed by vibration, and the step in which a motor broke).
// Rules, applied in this order to the steps of one run sorted by throttle:
//  1. motor fault: the step's rpm is not above that of every lower-throttle
//     step, or the filtered rpm drops below half its step mean (motor stopped).
//  2. vibration: the filtered thrust's ripple (std within the window) is more
//     than `ripple_factor` times the run's median ripple.
//  3. force inconsistent with rpm: thrust/rpm^2 (a property of the propeller,
//     smooth in throttle; rpm is measured by the ESC, independently of the
//     force sensor) deviates more than `k_tolerance` from the value
//     interpolated from the nearest reliable neighbours (nearest one at the
//     ends). Worst offender first, repeated until none is left.
//  4. thrust not increasing with throttle against the previous reliable step;
//  5. ESC current not increasing likewise.
// Each flagged step gets reliable = false and a one-line reason.
#include <vector>

#include "sizing/throttle_steps.hpp"

namespace momav::sizing {

struct ReliabilityOptions {
  double ripple_factor = 4.0;
  double k_tolerance = 0.05;
};

void flag_unreliable_steps(std::vector<StepAverage>& steps, const ReliabilityOptions& opt = {});

}  // namespace momav::sizing
