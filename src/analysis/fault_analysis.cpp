// Fault analysis: hover feasibility, efficiency, needed thrust and control
// margins of degraded airframes (analysis/fault_analysis.hpp).
#include "analysis/fault_analysis.hpp"

#include <Eigen/QR>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "analysis/attainable_set.hpp"
#include "core/hover_dual_newton.hpp"
#include "core/hover_minmax.hpp"
#include "core/rotation.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "io/worker_threads.hpp"
#include "io/parallel_chunks.hpp"
#include "io/progress.hpp"

namespace momav::analysis {
using namespace momav::core;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Everything needed to solve hover problems on one degraded airframe. Not
// movable: the wrench map points into `d.airframe`.
class CaseSolver {
 public:
  CaseSolver(const Airframe& intact, const ActuatorFailures& f, const FaultOptions& opt, const HoverLimits& intact_lim)
      : d_(apply_failures(intact, f)),
        map_(d_.airframe, WrenchMap::Options{opt.drag_torque}),
        limited_(degraded_limits(d_, intact_lim)),
        unlimited_(limited_),
        objective_(opt.objective),
        minmax_method_(opt.minmax_method) {
    unlimited_.max_thrust.resize(0);
    if (d_.airframe.arm_count() > 0) {
      lim_problem_ = std::make_unique<HoverProblem>(map_, limited_, objective_, minmax_method_);
      unl_problem_ = std::make_unique<HoverProblem>(map_, unlimited_, objective_, minmax_method_);
      const Eigen::MatrixXd A = map_.matrix();
      pinv_ = A.completeOrthogonalDecomposition().pseudoInverse();
    }
  }
  CaseSolver(const CaseSolver&) = delete;
  CaseSolver& operator=(const CaseSolver&) = delete;

  const DegradedAirframe& degraded() const { return d_; }
  const WrenchMap& map() const { return map_; }
  const HoverLimits& limits() const { return limited_; }
  bool limited() const { return limited_.has_max_thrust(); }

  // Limited (L) and unlimited (U, push-only kept) allocations of target t.
  void solve(const Wrench& t, HoverResult& L, HoverResult& U) const {
    L = HoverResult{};
    U = HoverResult{};
    if (!lim_problem_) {  // every motor out
      L.status = U.status = HoverStatus::Infeasible;
      return;
    }
    if (!d_.fully_actuated()) {
      // t must lie in the range of A (certified by the least-squares residual).
      const DofVector w = pinv_ * t;
      if ((map_.matrix() * w - t).norm() > 1e-9 * std::max(1.0, t.norm())) {
        L.status = U.status = HoverStatus::Infeasible;
        return;
      }
      U = solve_rank_deficient(unlimited_, t, w);
      L = limited() ? solve_rank_deficient(limited_, t, w) : U;
      return;
    }
    if (objective_ == HoverObjective::LeastSquares) {
      U.w = unl_problem_->least_norm(t);
      if (unl_problem_->within_limits(U.w)) {
        U.status = HoverStatus::Optimal;
        U.thrust = map_.thrust_magnitudes(U.w);
      } else {
        U = unl_problem_->solve(t);
      }
    } else {
      U = unl_problem_->solve(t);
    }
    // The unlimited optimum within the limits is the limited optimum too.
    if (!limited() || (U.ok() && lim_problem_->within_limits(U.w))) {
      L = U;
      return;
    }
    L = lim_problem_->solve(t);
  }

 private:
  HoverResult solve_rank_deficient(const HoverLimits& lim, const Wrench& t, const DofVector& w) const {
    const HoverProblem p(map_, lim, objective_, minmax_method_);
    if (objective_ == HoverObjective::LeastSquares && p.within_limits(w)) {
      HoverResult r;
      r.status = HoverStatus::Optimal;
      r.w = w;
      r.thrust = map_.thrust_magnitudes(w);
      return r;
    }
    if (objective_ == HoverObjective::MinMax) return solve_hover_minmax_fast(map_, lim, t, minmax_method_);
    HoverResult r = solve_hover_dual_newton(map_, lim, t);
    if (r.status == HoverStatus::SolverFailed) r = solve_hover_ipopt(map_, lim, t);
    return r;
  }

  DegradedAirframe d_;
  WrenchMap map_;
  HoverLimits limited_, unlimited_;
  HoverObjective objective_;
  MinMaxFastMethod minmax_method_;
  std::unique_ptr<HoverProblem> lim_problem_, unl_problem_;
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxDof, 6> pinv_;
};

HoverLimits intact_limits(const Airframe& af, const FaultOptions& opt) {
  EfficiencyOptions eo;
  eo.mass_kg = opt.mass_kg;
  eo.max_thrust_N = opt.max_thrust_N;
  eo.file_limits = opt.file_limits;
  eo.unidirectional = opt.unidirectional;
  return efficiency_limits(af, eo);
}

void validate(const Airframe& af, const FaultOptions& opt) {
  if (!(opt.mass_kg > 0) || !std::isfinite(opt.mass_kg))
    throw InputError(af.source_file, "FaultOptions.mass_kg", "needed (a positive number of kg; the file has no mass_kg)");
  if (opt.max_thrust_N < 0 || !std::isfinite(opt.max_thrust_N))
    throw InputError("", "FaultOptions.max_thrust_N", "must be a positive number of N");
  if (opt.failures != 1 && opt.failures != 2) throw InputError("", "FaultOptions.failures", "must be 1 or 2");
  if (opt.failures >= af.arm_count()) throw InputError("", "FaultOptions.failures", "must be below the number of arms");
  if (opt.margins && (opt.polygon_sides < 4 || opt.polygon_sides > 64 || opt.polygon_sides % 2))
    throw InputError("", "FaultOptions.polygon_sides", "must be an even number from 4 to 64");
  if (opt.jam_angle_steps < 4 || opt.jam_angle_steps > 720)
    throw InputError("", "FaultOptions.jam_angle_steps", "must be from 4 to 720");
}

// Lower is worse: (feasible share, -needed thrust).
bool worse(const FaultCase& a, const FaultCase& b) {
  if (a.feasible_fraction != b.feasible_fraction) return a.feasible_fraction < b.feasible_fraction;
  return a.max_thrust_needed_per_weight > b.max_thrust_needed_per_weight;
}

}  // namespace

std::string FaultCase::label() const {
  if (failed.empty()) return "intact";
  if (kind == FailureKind::ArmJam)
    return fmt::format("arm {} jammed at {:.0f} deg", failed[0], jam_angle_rad * 180.0 / kPi);
  if (failed.size() == 1) return fmt::format("motor {}", failed[0]);
  std::string s = "motors ";
  for (std::size_t k = 0; k < failed.size(); ++k) s += (k ? "+" : "") + std::to_string(failed[k]);
  return s;
}

int FaultReport::pair_cases() const {
  int n = 0;
  for (const FaultCase& c : cases) n += c.kind == FailureKind::MotorOut && c.failed.size() == 2;
  return n;
}

int FaultReport::pairs_surviving() const {
  int n = 0;
  for (const FaultCase& c : cases)
    n += c.kind == FailureKind::MotorOut && c.failed.size() == 2 && c.feasible == c.orientations && c.solver_failures == 0;
  return n;
}

bool FaultReport::survives_single_failures() const {
  for (const FaultCase& c : cases)
    if (c.failed.size() == 1 && (c.feasible < c.orientations || c.solver_failures > 0)) return false;
  return true;
}

FaultCase analyze_fault_case(const Airframe& af, const ActuatorFailures& f, const OrientationGrid& grid,
                             const FaultOptions& opt) {
  validate(af, opt);
  const HoverLimits intact_lim = intact_limits(af, opt);
  const double weight = opt.mass_kg * af.gravity_m_s2;
  const CaseSolver solver(af, f, opt, intact_lim);
  FaultCase c;
  c.failures = f;
  for (int i = 0; i < af.arm_count(); ++i)
    if (f.motor_failed(i) || f.jammed(i)) c.failed.push_back(i);
  c.kind = (f.arm_jammed & ~f.motor_out) ? FailureKind::ArmJam : FailureKind::MotorOut;
  if (c.kind == FailureKind::ArmJam) c.jam_angle_rad = f.jam_angle_rad[std::size_t(c.failed[0])];
  c.rank = solver.degraded().rank;
  c.fully_actuated = solver.degraded().fully_actuated();
  const std::size_t n = grid.points.size();
  c.orientations = n;
  c.status.assign(n, HoverStatus::SolverFailed);
  c.X1.assign(n, kNaN);
  c.X2.assign(n, kNaN);
  std::vector<double> needed(n, kNaN);
  std::vector<char> unl_failed(n, 0);

  io::Progress quiet("", n, false);
  io::parallel_chunks(n, opt.threads, 512, quiet, [&](std::size_t begin, std::size_t end) {
    HoverResult L, U;
    for (std::size_t k = begin; k < end; ++k) {
      Wrench t;
      t << grid.points[k].up_body, Eigen::Vector3d::Zero();
      solver.solve(t, L, U);
      c.status[k] = L.status;
      if (L.ok()) {
        const EfficiencyMetrics m = efficiency_metrics(L.thrust, 1.0);
        c.X1[k] = m.X1;
        c.X2[k] = m.X2;
      }
      if (U.ok()) needed[k] = U.thrust.maxCoeff();
      else if (U.status == HoverStatus::Infeasible) needed[k] = kInf;
      else unl_failed[k] = 1;
    }
  });

  c.X1_min = c.X2_min = kNaN;
  double worst = -1;
  for (std::size_t k = 0; k < n; ++k) {
    if (c.status[k] == HoverStatus::Optimal) {
      ++c.feasible;
      if (!(c.X1[k] >= c.X1_min)) c.X1_min = c.X1[k];
      if (!(c.X2[k] >= c.X2_min)) c.X2_min = c.X2[k];
    } else if (c.status[k] == HoverStatus::SolverFailed) {
      ++c.solver_failures;
    }
    if (unl_failed[k]) {
      ++c.solver_failures;
      continue;
    }
    if (needed[k] > worst) worst = needed[k], c.worst_index = k;
  }
  c.feasible_fraction = n ? double(c.feasible) / double(n) : 0.0;
  c.max_thrust_needed_per_weight = worst < 0 ? kNaN : worst;
  c.max_thrust_needed_N = c.max_thrust_needed_per_weight * weight;

  c.force_margin_N = c.torque_margin_Nm = kNaN;
  if (opt.margins && solver.limited() && n) {
    c.has_margins = true;
    if (!c.fully_actuated) {
      c.force_margin_N = c.torque_margin_Nm = 0;  // the attainable set is flat: no margin in some direction
    } else {
      AttainableSetOptions ao;
      ao.polygon_sides = opt.polygon_sides;
      const AttainableSet set = compute_attainable_set(solver.map(), solver.limits(), ao);
      const MarginEvaluator ev(set, 1.0);
      Wrench t;
      t << grid.points[c.worst_index].up_body, Eigen::Vector3d::Zero();
      const ControlMargins m = ev.evaluate(t, false);
      c.force_margin_N = m.force * weight;
      c.torque_margin_Nm = m.torque * weight;
    }
  }
  return c;
}

double worst_jam_angle(const Airframe& af, int arm, const FaultOptions& opt) {
  const OrientationGrid g = make_grid(opt.jam_search_grid);
  FaultOptions o = opt;
  o.margins = false;
  const auto eval = [&](double a) {
    ActuatorFailures f;
    f.jam_arm(arm, a);
    return analyze_fault_case(af, f, g, o);
  };
  const double step = 2 * kPi / opt.jam_angle_steps;
  double best_a = 0;
  FaultCase best = eval(0.0);
  for (int k = 1; k < opt.jam_angle_steps; ++k) {
    const double a = k * step;
    FaultCase c = eval(a);
    if (worse(c, best)) best = std::move(c), best_a = a;
  }
  // Refine: try half steps either side, then quarter steps, ...
  for (double h = step / 2; h > step / 17; h /= 2) {
    for (double a : {best_a - h, best_a + h}) {
      FaultCase c = eval(a);
      if (worse(c, best)) best = std::move(c), best_a = a;
    }
  }
  best_a = std::fmod(best_a, 2 * kPi);
  return best_a < 0 ? best_a + 2 * kPi : best_a;
}

FaultReport analyze_faults(const Airframe& af, const OrientationGrid& grid, const FaultOptions& opt) {
  validate(af, opt);
  const auto t0 = std::chrono::steady_clock::now();
  FaultReport r;
  r.name = af.name;
  r.grid = grid;
  r.options = opt;
  r.weight_N = opt.mass_kg * af.gravity_m_s2;
  r.limited = intact_limits(af, opt).has_max_thrust();
  std::vector<ActuatorFailures> sets{ActuatorFailures{}};
  for (int k = 1; k <= opt.failures; ++k) {
    const auto s = motor_failure_sets(af.arm_count(), k);
    sets.insert(sets.end(), s.begin(), s.end());
  }
  std::vector<int> jam_arms;
  if (opt.arm_jam)
    for (int i = 0; i < af.arm_count(); ++i)
      if (af.arms[std::size_t(i)].kind == ArmKind::Rotating) jam_arms.push_back(i);
  // Cases in parallel (one per worker at a time, each on one thread): the
  // attainable set of each case is built serially, so this keeps both cores
  // busy. Results land in their slot: the order does not depend on timing.
  const std::size_t total = sets.size() + jam_arms.size();
  r.cases.resize(total);
  FaultOptions one = opt;
  one.threads = 1;
  io::Progress progress("faults " + af.name, total, opt.progress);
  int threads = opt.threads > 0 ? opt.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  threads = int(std::min<std::size_t>(std::size_t(threads), total));
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto worker = [&] {
    for (;;) {
      if (io::interrupted()) return;
      const std::size_t k = next.fetch_add(1);
      if (k >= total) return;
      try {
        if (k < sets.size()) {
          r.cases[k] = analyze_fault_case(af, sets[k], grid, one);
        } else {
          const int arm = jam_arms[k - sets.size()];
          ActuatorFailures f;
          f.jam_arm(arm, worst_jam_angle(af, arm, one));
          r.cases[k] = analyze_fault_case(af, f, grid, one);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        return;
      }
      progress.advance();
    }
  };
  io::run_workers(threads, worker);
  if (error) std::rethrow_exception(error);
  io::throw_if_interrupted();
  progress.finish();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace momav::analysis
