#include "sizing/hover_envelope.hpp"

#include <cmath>
#include <fmt/format.h>

#include "analysis/efficiency.hpp"
#include "core/orientation_grid.hpp"
#include "io/errors.hpp"

// The exact worst case (NLopt search, another engineer's analysis/worst_case.hpp)
// is used for the X2 minimum when it is part of the build.
#if __has_include("analysis/worst_case.hpp")
#include "analysis/worst_case.hpp"
#define MOMAV_SIZING_HAVE_WORST_CASE 1
#else
#define MOMAV_SIZING_HAVE_WORST_CASE 0
#endif

namespace momav::sizing {
using namespace momav::core;
using namespace momav::analysis;

HoverEnvelope hover_envelope(const Airframe& af, const EnvelopeOptions& opt) {
  HoverEnvelope env;
  EfficiencyOptions eo;
  eo.progress = opt.progress;
  std::vector<OrientationGrid> grids;
  std::string source = "grid:";
  if (opt.paper_grid) {
    grids.push_back(make_grid("paper"));
    source += "paper";
  }
  if (opt.sphere_points > 0) {
    grids.push_back(sphere_grid(opt.sphere_points));
    source += fmt::format("{}sphere:{}", opt.paper_grid ? "+" : "", opt.sphere_points);
  }
  env.x2.source = source;
  env.x2.min = 1e300;
  env.x2.max = -1e300;
  for (std::size_t gi = 0; gi < grids.size(); ++gi) {
    const OrientationGrid& g = grids[gi];
    if (opt.sphere_points > 0 && gi + 1 == grids.size()) env.sphere_begin = env.thrust_per_weight.size();
    const EfficiencyMap map = compute_efficiency(af, g, eo);
    for (std::size_t k = 0; k < map.points.size(); ++k) {
      ++env.orientations;
      const EfficiencyPoint& p = map.points[k];
      if (p.status != HoverStatus::Optimal) {
        ++env.infeasible;
        continue;
      }
      env.thrust_per_weight.emplace_back(p.thrust.data(), p.thrust.data() + p.thrust.size());
      const Orientation& o = g.points[k];
      if (p.X2 < env.x2.min) env.x2.min = p.X2, env.x2.min_roll_deg = o.roll_deg, env.x2.min_pitch_deg = o.pitch_deg;
      if (p.X2 > env.x2.max) env.x2.max = p.X2, env.x2.max_roll_deg = o.roll_deg, env.x2.max_pitch_deg = o.pitch_deg;
    }
  }
  if (env.thrust_per_weight.empty())
    throw InputError(af.source_file, "arms", "the airframe cannot hover at any sampled orientation");
#if MOMAV_SIZING_HAVE_WORST_CASE
  if (opt.exact_worst_case) {
    WorstCaseOptions wo;
    wo.metric = WorstMetric::X2;
    const WorstCaseResult w = find_worst_case(af, wo);
    if (std::isfinite(w.min) && w.min <= env.x2.min) {
      env.x2.min = w.min;
      env.x2.min_roll_deg = w.roll_deg;
      env.x2.min_pitch_deg = w.pitch_deg;
    }
    env.x2.source = "min: worst-case (NLopt search); max: " + source;
  }
#endif
  return env;
}

X2Range x2_range(const Airframe& af, const EnvelopeOptions& opt) { return hover_envelope(af, opt).x2; }

}  // namespace momav::sizing
