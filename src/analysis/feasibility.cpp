#include "analysis/feasibility.hpp"
#include "io/parallel_chunks.hpp"
#include "analysis/attainable_hull_cgal.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <thread>

#include "analysis/attainable_set.hpp"
#include "core/hover_dual_newton.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "io/progress.hpp"

namespace momav::analysis {
using namespace momav::core;

void validate_feasibility_options(const Airframe& af, const FeasibilityOptions& opt) {
  if (!(opt.mass_kg > 0) || !std::isfinite(opt.mass_kg)) throw InputError("", "FeasibilityOptions.mass_kg", "must be a positive number of kg");
  if (!(opt.max_thrust_N > 0) || !std::isfinite(opt.max_thrust_N))
    throw InputError("", "FeasibilityOptions.max_thrust_N", "must be a positive number of N");
  const double weight = opt.mass_kg * af.gravity_m_s2;
  const double total = opt.max_thrust_N * af.arm_count();
  if (total < weight)
    throw InputError("", "FeasibilityOptions.max_thrust_N",
                     fmt::format("impossible limit: {} motors x {:g} N = {:g} N is below the weight {:g} N "
                                 "({:g} kg x {:g} m/s^2)",
                                 af.arm_count(), opt.max_thrust_N, total, weight, opt.mass_kg, af.gravity_m_s2));
  if (opt.solver == HoverSolver::ClosedForm)
    throw InputError("", "FeasibilityOptions.solver", "closed-form ignores the thrust limits; use auto or ipopt");
  if (opt.margins && (opt.polygon_sides < 4 || opt.polygon_sides > 64 || opt.polygon_sides % 2))
    throw InputError("", "FeasibilityOptions.polygon_sides", "must be an even number from 4 to 64");
}

HoverLimits feasibility_limits(const Airframe& af, const FeasibilityOptions& opt) {
  HoverLimits lim;
  lim.unidirectional = opt.unidirectional;
  lim.max_thrust = ArmVector::Constant(af.arm_count(), opt.max_thrust_N / (opt.mass_kg * af.gravity_m_s2));
  return lim;
}

FeasibilityMap compute_feasibility(const Airframe& af, const OrientationGrid& grid, const FeasibilityOptions& opt) {
  validate_feasibility_options(af, opt);
  const WrenchMap wmap(af, WrenchMap::Options{false});
  const HoverLimits limits = feasibility_limits(af, opt);
  const HoverProblem problem(wmap, limits, opt.objective);
  FeasibilityMap out;
  out.name = af.name;
  out.grid = grid;
  out.options = opt;
  out.weight_N = opt.mass_kg * af.gravity_m_s2;
  const std::size_t n = grid.points.size();
  out.points.resize(n);

  using clock = std::chrono::steady_clock;
  auto t0 = clock::now();
  std::unique_ptr<MarginEvaluator> margins;
  if (opt.margins) {
    AttainableSetOptions ao;
    ao.polygon_sides = opt.polygon_sides;
    AttainableSet set;
    if (opt.cgal_hull) {
      if (!af.all_fixed()) throw InputError(af.source_file, "arms", "--hull cgal needs fixed-tilt arms only");
      const HullFacets h = cgal_zonotope_hull(wmap, limits);
      set.normal = h.normal;
      set.b = h.b;
      set.outer_b = h.b;
      set.generators = wmap.dof();
      set.exact = true;
      set.shrink = 1.0;
    } else {
      set = compute_attainable_set(wmap, limits, ao);
    }
    out.hull_generators = set.generators;
    out.hull_shrink = set.shrink;
    out.hull_facets = set.normal.size();
    out.hull_exact = set.exact;
    margins = std::make_unique<MarginEvaluator>(set, 1.0);
  }
  auto t1 = clock::now();
  out.hull_seconds = std::chrono::duration<double>(t1 - t0).count();

  io::Progress progress("feasibility " + af.name, n, opt.progress);
  std::atomic<std::size_t> ipopt{0};
  const bool fast_ls = opt.solver == HoverSolver::Auto && opt.objective == HoverObjective::LeastSquares;
  io::parallel_chunks(n, opt.threads, 256, progress, [&](std::size_t begin, std::size_t end) {
      // Warm start: the dual of the previous (neighbouring) orientation.
      Eigen::Matrix<double, 6, 1> lambda;
      lambda.setConstant(std::numeric_limits<double>::quiet_NaN());
      DofVector prev_w;
      for (std::size_t k = begin; k < end; ++k) {
        const Wrench t = problem.hover_wrench(grid.points[k].up_body, 1.0);
        HoverResult r;
        bool done = false;
        if (fast_ls) {
          r.w = problem.least_norm(t);
          if (problem.within_limits(r.w)) {
            r.status = HoverStatus::Optimal;
            r.thrust = wmap.thrust_magnitudes(r.w);
            done = true;
          } else {
            Eigen::Matrix<double, 6, 1> lam = lambda;
            r = solve_hover_dual_newton(wmap, limits, t, {}, &lam);
            if (r.status == HoverStatus::SolverFailed) {
              lam.setConstant(std::numeric_limits<double>::quiet_NaN());
              r = solve_hover_dual_newton(wmap, limits, t, {}, &lam);  // cold start
            }
            if (r.ok()) lambda = lam;
            done = r.status != HoverStatus::SolverFailed;
          }
          if (!done) r = solve_hover_ipopt(wmap, limits, t, prev_w.size() ? &prev_w : nullptr);
        } else {
          r = problem.solve(t, opt.solver, prev_w.size() ? &prev_w : nullptr);
        }
        FeasibilityPoint& p = out.points[k];
        p.status = r.status;
        p.used_ipopt = r.used_ipopt;
        p.message = r.message;
        if (r.used_ipopt) ipopt.fetch_add(1, std::memory_order_relaxed);
        if (!r.ok()) continue;
        prev_w = r.w;
        p.thrust_N = r.thrust * out.weight_N;
        const EfficiencyMetrics m = efficiency_metrics(r.thrust, 1.0);
        p.X1 = m.X1;
        p.X2 = m.X2;
        if (margins) {
          const ControlMargins cm = margins->evaluate(t, false);
          p.force_margin_N = cm.force * out.weight_N;
          p.torque_margin_Nm = cm.torque * out.weight_N;
        }
      }
  });
  out.ipopt_solves = ipopt.load();
  if (margins) {
    const FeasibilitySummary s = summarize(out);
    if (s.feasible) {
      const auto outer = [&](std::size_t k) {
        return margins->evaluate(problem.hover_wrench(grid.points[k].up_body, 1.0), true);
      };
      out.min_force_margin_outer_N = outer(s.argmin_force).force_outer * out.weight_N;
      out.min_torque_margin_outer_Nm = outer(s.argmin_torque).torque_outer * out.weight_N;
    }
  }
  out.solve_seconds = std::chrono::duration<double>(clock::now() - t1).count();
  return out;
}

FeasibilitySummary summarize(const FeasibilityMap& map) {
  FeasibilitySummary s;
  s.name = map.name;
  s.orientations = map.points.size();
  s.min_force_margin_N = s.min_torque_margin_Nm = std::numeric_limits<double>::quiet_NaN();
  bool first = true;
  for (std::size_t k = 0; k < map.points.size(); ++k) {
    const FeasibilityPoint& p = map.points[k];
    if (p.status == HoverStatus::Infeasible) ++s.infeasible;
    if (p.status == HoverStatus::SolverFailed) ++s.failed;
    if (p.status != HoverStatus::Optimal) continue;
    ++s.feasible;
    s.X1.add(p.X1, k);
    s.X2.add(p.X2, k);
    if (first || p.force_margin_N < s.min_force_margin_N) s.min_force_margin_N = p.force_margin_N, s.argmin_force = k;
    if (first || p.torque_margin_Nm < s.min_torque_margin_Nm)
      s.min_torque_margin_Nm = p.torque_margin_Nm, s.argmin_torque = k;
    first = false;
  }
  if (s.feasible) {
    s.force_margin_error_N = std::max(0.0, map.min_force_margin_outer_N - s.min_force_margin_N);
    s.torque_margin_error_Nm = std::max(0.0, map.min_torque_margin_outer_Nm - s.min_torque_margin_Nm);
  }
  s.feasible_fraction = s.orientations ? double(s.feasible) / double(s.orientations) : 0.0;
  return s;
}

void write_feasibility_csv(const FeasibilityMap& map, const std::string& path) {
  io::AtomicFile f(path);
  std::ostream& os = f.stream();
  const int arms = [&] {
    int a = 0;
    for (const auto& p : map.points) a = std::max(a, int(p.thrust_N.size()));
    return a;
  }();
  os << "roll_deg,pitch_deg,yaw_deg,up_x,up_y,up_z,status,X1,X2,force_margin_N,torque_margin_Nm";
  for (int i = 0; i < arms; ++i) os << ",thrust_N_" << i;
  os << "\n";
  std::string line;
  for (std::size_t k = 0; k < map.points.size(); ++k) {
    const Orientation& o = map.grid.points[k];
    const FeasibilityPoint& p = map.points[k];
    line = fmt::format("{:.6g},{:.6g},{:.6g},{:.9f},{:.9f},{:.9f},{}", o.roll_deg, o.pitch_deg, o.yaw_deg,
                       o.up_body.x(), o.up_body.y(), o.up_body.z(), to_string(p.status));
    if (p.status == HoverStatus::Optimal) {
      line += fmt::format(",{:.9f},{:.9f},{:.9g},{:.9g}", p.X1, p.X2, p.force_margin_N, p.torque_margin_Nm);
      for (int i = 0; i < arms; ++i) line += fmt::format(",{:.9g}", p.thrust_N(i));
    } else {
      line += ",,,,";
      for (int i = 0; i < arms; ++i) line += ",";
    }
    line += '\n';
    os << line;
  }
  f.commit();
}

}  // namespace momav::analysis
