#include "analysis/worst_case.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/orientation_grid.hpp"
#include "core/rotation.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"

namespace momav::analysis {
using namespace momav::core;

const char* to_string(WorstMetric m) { return m == WorstMetric::X1 ? "X1" : "X2"; }

WorstMetric parse_worst_metric(const std::string& name, const std::string& option) {
  if (name == "X1" || name == "x1") return WorstMetric::X1;
  if (name == "X2" || name == "x2") return WorstMetric::X2;
  throw InputError("", option, "expected X1 or X2, got '" + name + "'");
}

double metric_at(const HoverProblem& problem, WorstMetric metric, const Eigen::Vector3d& up_body, HoverSolver solver) {
  const HoverResult r = problem.solve(problem.hover_wrench(up_body.normalized(), 1.0), solver);
  if (!r.ok()) return std::numeric_limits<double>::quiet_NaN();
  const EfficiencyMetrics m = efficiency_metrics(r.thrust, 1.0);
  return metric == WorstMetric::X1 ? m.X1 : m.X2;
}

namespace {

struct Search {
  const HoverProblem* problem;
  const WorstCaseOptions* opt;
  WorstCaseResult best;
  bool have = false;
  double eval(const Eigen::Vector3d& up) {
    if (io::interrupted()) throw nlopt::forced_stop();
    ++best.evaluations;
    const double v = metric_at(*problem, opt->metric, up, opt->solver);
    if (!std::isfinite(v)) {
      ++best.failures;
      return 1e3;  // failed allocations are never the answer
    }
    if (!have || v < best.min) {
      have = true;
      best.min = v;
      best.up_body = up.normalized();
    }
    return v;
  }
};

Eigen::Vector3d from_lon_z(double lon, double z) {
  const double s = std::sqrt(std::max(0.0, 1 - z * z));
  return {s * std::cos(lon), s * std::sin(lon), z};
}

struct Chart {
  Search* search;
  Eigen::Vector3d u0, e1, e2;
};

double chart_f(unsigned, const double* x, double*, void* data) {
  Chart* c = static_cast<Chart*>(data);
  return c->search->eval(c->u0 + x[0] * c->e1 + x[1] * c->e2);
}

double lonz_f(unsigned, const double* x, double*, void* data) {
  return static_cast<Search*>(data)->eval(from_lon_z(x[0], x[1]));
}

void polish(Search& s, const Eigen::Vector3d& start, int evals) {
  Chart c{&s, start.normalized(), {}, {}};
  const Eigen::Vector3d a = std::abs(c.u0.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  c.e1 = c.u0.cross(a).normalized();
  c.e2 = c.u0.cross(c.e1);
  nlopt::opt local(nlopt::LN_NELDERMEAD, 2);
  local.set_min_objective(chart_f, &c);
  local.set_lower_bounds({-0.6, -0.6});
  local.set_upper_bounds({0.6, 0.6});
  local.set_initial_step({0.02, 0.02});
  local.set_xtol_abs(1e-11);
  local.set_ftol_abs(1e-15);
  local.set_maxeval(evals);
  std::vector<double> x = {0, 0};
  double f = 0;
  try {
    local.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace

WorstCaseResult find_worst_case(const Airframe& af, const WorstCaseOptions& opt) {
  const WrenchMap map(af, WrenchMap::Options{false});
  const HoverProblem problem(map, HoverLimits{}, opt.objective, opt.minmax_method);
  Search s{&problem, &opt, {}, false};

  // 1. Seed grid.
  const OrientationGrid grid = make_grid(opt.seed_grid);
  std::vector<std::pair<double, Eigen::Vector3d>> seeds;
  seeds.reserve(grid.points.size());
  for (const auto& o : grid.points) {
    const double v = s.eval(o.up_body);
    if (std::isfinite(v) && v < 1e3) seeds.emplace_back(v, o.up_body);
    io::throw_if_interrupted();
  }
  s.best.grid_min = s.best.min;
  std::sort(seeds.begin(), seeds.end(), [](const auto& a, const auto& b) { return a.first < b.first; });

  // 2. Global DIRECT-L over (longitude, z).
  Eigen::Vector3d direct_up = s.best.up_body;
  {
    nlopt::opt global(nlopt::GN_DIRECT_L, 2);
    global.set_min_objective(lonz_f, &s);
    global.set_lower_bounds({-kPi, -1.0});
    global.set_upper_bounds({kPi, 1.0});
    global.set_maxeval(opt.direct_evaluations);
    std::vector<double> x = {0.1, 0.05};
    double f = 0;
    try {
      global.optimize(x, f);
      direct_up = from_lon_z(x[0], x[1]);
    } catch (const nlopt::forced_stop&) {
      io::throw_if_interrupted();
    } catch (const std::exception&) {
    }
  }
  io::throw_if_interrupted();

  // 3. Local polish of distinct best seeds and of the DIRECT-L point.
  std::vector<Eigen::Vector3d> starts = {direct_up, s.best.up_body};
  for (const auto& [v, up] : seeds) {
    if (int(starts.size()) >= opt.polish_starts + 2) break;
    bool distinct = true;
    for (const auto& q : starts) distinct = distinct && q.dot(up) < std::cos(deg2rad(5));
    if (distinct) starts.push_back(up);
  }
  for (const auto& st : starts) {
    try {
      polish(s, st, opt.polish_evaluations);
    } catch (const nlopt::forced_stop&) {
    }
    io::throw_if_interrupted();
  }
  // Polish the best once more from where it ended.
  polish(s, s.best.up_body, opt.polish_evaluations);

  double roll = 0, pitch = 0;
  roll_pitch_from_up(s.best.up_body, roll, pitch);
  s.best.roll_deg = rad2deg(roll);
  s.best.pitch_deg = rad2deg(pitch);
  return s.best;
}

}  // namespace momav::analysis
