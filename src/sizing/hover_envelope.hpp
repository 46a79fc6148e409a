#pragma once
// The hover envelope of an airframe for sizing: worst- and best-case X2 over
// all orientations (paper Eq. 3) and the per-motor thrust distribution at each
// sampled orientation (for hover power).
//
// hover_envelope() is the one place that decides where X2 extremes come from:
// the extremes of compute_efficiency over the paper grid (2 degree roll x
// pitch) plus a Fibonacci sphere of gravity directions ("grid:..." source);
// when analysis/worst_case.hpp is in the build and exact_worst_case is set,
// the minimum comes from its NLopt search (never above the grid minimum) and
// the source says "min: worst-case (NLopt search); max: grid:...". The
// maximum stays the grid's (the search only minimizes).
#include <string>
#include <vector>

#include "core/airframe.hpp"

namespace momav::sizing {

struct X2Range {
  double min = 0, max = 0;
  double min_roll_deg = 0, min_pitch_deg = 0, max_roll_deg = 0, max_pitch_deg = 0;
  std::string source;  // e.g. "grid:paper+sphere:2000"
};

struct HoverEnvelope {
  X2Range x2;
  // Per orientation: thrust of each motor in units of the weight (sum of
  // vectors = m g = 1), feasible orientations only.
  std::vector<std::vector<double>> thrust_per_weight;
  // Entries from sphere_begin on come from the Fibonacci sphere (even over
  // all gravity directions: means are taken over them); before it the paper grid.
  std::size_t sphere_begin = 0;
  std::size_t orientations = 0, infeasible = 0;
};

struct EnvelopeOptions {
  int sphere_points = 2000;
  bool paper_grid = true;
  bool progress = true;
  bool exact_worst_case = true;  // use analysis/worst_case.hpp for the minimum when available
};

// Throws InputError when no sampled orientation can hover.
HoverEnvelope hover_envelope(const core::Airframe& af, const EnvelopeOptions& opt = {});
X2Range x2_range(const core::Airframe& af, const EnvelopeOptions& opt = {});

}  // namespace momav::sizing
