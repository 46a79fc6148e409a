#include "analysis/efficiency.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fmt/format.h>
#include <thread>

#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "io/parallel_chunks.hpp"
#include "io/progress.hpp"

namespace momav::analysis {
using namespace momav::core;

HoverLimits efficiency_limits(const Airframe& af, const EfficiencyOptions& opt) {
  HoverLimits lim;
  lim.unidirectional = opt.unidirectional;
  if (opt.file_limits) {
    if (!(opt.mass_kg > 0)) throw InputError(af.source_file, "mass_kg", "needed with --file-limits (or give --mass)");
    const double weight_N = opt.mass_kg * af.gravity_m_s2;
    lim.max_thrust.resize(af.arm_count());
    for (int i = 0; i < af.arm_count(); ++i) {
      if (!std::isfinite(af.arms[i].max_thrust_N))
        throw InputError(af.source_file, fmt::format("arms[{}].max_thrust_N", i),
                         "missing (needed with --file-limits; or set motor.max_thrust_N)");
      lim.max_thrust(i) = af.arms[i].max_thrust_N / weight_N;
    }
    if (opt.max_thrust_N > 0) lim.max_thrust = lim.max_thrust.cwiseMin(opt.max_thrust_N / weight_N);
  } else if (opt.max_thrust_N > 0) {
    if (!(opt.mass_kg > 0)) throw InputError("", "EfficiencyOptions.mass_kg", "needed with --max-thrust (must be > 0)");
    const double weight_N = opt.mass_kg * af.gravity_m_s2;
    lim.max_thrust = ArmVector::Constant(af.arm_count(), opt.max_thrust_N / weight_N);
  }
  return lim;
}

EfficiencyMap compute_efficiency(const Airframe& af, const OrientationGrid& grid, const EfficiencyOptions& opt) {
  const WrenchMap wmap(af, WrenchMap::Options{opt.drag_torque});
  const HoverProblem problem(wmap, efficiency_limits(af, opt), opt.objective);
  EfficiencyMap out;
  out.name = af.name;
  out.grid = grid;
  const std::size_t n = grid.points.size();
  out.points.resize(n);

  io::Progress progress("efficiency " + af.name, n, opt.progress);
  std::atomic<std::size_t> ipopt{0};
  io::parallel_chunks(n, opt.threads, 512, progress, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      if (io::interrupted()) return;
      const HoverResult r = problem.solve(problem.hover_wrench(grid.points[k].up_body, 1.0), opt.solver);
      EfficiencyPoint& p = out.points[k];
      p.status = r.status;
      p.used_ipopt = r.used_ipopt;
      if (r.used_ipopt) ipopt.fetch_add(1, std::memory_order_relaxed);
      if (r.ok()) {
        p.thrust = r.thrust;
        const EfficiencyMetrics m = efficiency_metrics(r.thrust, 1.0);
        p.X1 = m.X1;
        p.X2 = m.X2;
      }
    }
  });
  out.ipopt_solves = ipopt.load();
  return out;
}

EfficiencySummary summarize(const EfficiencyMap& map) {
  EfficiencySummary s;
  s.name = map.name;
  s.orientations = map.points.size();
  for (std::size_t k = 0; k < map.points.size(); ++k) {
    const EfficiencyPoint& p = map.points[k];
    if (p.status == HoverStatus::Infeasible) ++s.infeasible;
    if (p.status == HoverStatus::SolverFailed) ++s.failed;
    if (p.status != HoverStatus::Optimal) continue;
    ++s.feasible;
    s.X1.add(p.X1, k);
    s.X2.add(p.X2, k);
  }
  return s;
}

namespace {
// Rounding noise below the printed precision is written as 0, not -0.000000000.
double clean(double x) { return std::abs(x) < 5e-10 ? 0.0 : x; }
}  // namespace

void write_efficiency_csv(const EfficiencyMap& map, const std::string& path) {
  io::AtomicFile f(path);
  std::ostream& os = f.stream();
  int arms = 0;
  for (const auto& p : map.points) arms = std::max(arms, int(p.thrust.size()));
  os << "roll_deg,pitch_deg,yaw_deg,up_x,up_y,up_z,status,X1,X2";
  for (int i = 0; i < arms; ++i) os << ",thrust_per_weight_" << i;
  os << "\n";
  std::string line;
  for (std::size_t k = 0; k < map.points.size(); ++k) {
    const Orientation& o = map.grid.points[k];
    const EfficiencyPoint& p = map.points[k];
    line = fmt::format("{:.6g},{:.6g},{:.6g},{:.9f},{:.9f},{:.9f},{}", o.roll_deg, o.pitch_deg, o.yaw_deg,
                       clean(o.up_body.x()), clean(o.up_body.y()), clean(o.up_body.z()), to_string(p.status));
    if (p.status == HoverStatus::Optimal) {
      line += fmt::format(",{:.9f},{:.9f}", p.X1, p.X2);
      for (int i = 0; i < arms; ++i) line += fmt::format(",{:.9f}", p.thrust(i));
    } else {
      line += ",,";
      for (int i = 0; i < arms; ++i) line += ",";
    }
    line += '\n';
    os << line;
  }
  f.commit();
}

}  // namespace momav::analysis
