#pragma once
// Relative thrust efficiency of run B against run A at equal thrust (the
// paper's Fig. 7D): eta_B(T) / eta_A(T) with eta = T / P(T), i.e.
// P_A(T) / P_B(T) from the two fitted power curves, over the thrusts both
// runs cover.
#include <vector>

#include "sizing/motor_model.hpp"

namespace momav::sizing {

struct RelativeEfficiencyPoint {
  double thrust_N = 0, power_A_W = 0, power_B_W = 0, relative = 0;
};

struct MotorComparison {
  Interval common_thrust_N;                      // where both fits are valid
  std::vector<RelativeEfficiencyPoint> curve;    // on a grid over common_thrust_N
  Interval band_N;                               // the band averaged below
  double band_relative = 0;                      // mean relative efficiency over band_N
  double band_min = 0, band_max = 0;
};

// `band` (e.g. the hover range 4.8..5.9 N) must lie inside the common range;
// throws MotorRangeError otherwise.
MotorComparison compare_motors(const MotorModel& a, const MotorModel& b, Interval band, int points = 41);

}  // namespace momav::sizing
