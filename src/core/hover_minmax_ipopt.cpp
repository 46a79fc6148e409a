// The min-max hover allocation with Ipopt, epigraph form:
//   variables  w (force coordinates), s (squared largest thrust)
//   minimize   s
//   subject to A w = t, |w_i|^2 - s <= 0 for every arm,
//              |w_i|^2 <= fmax_i^2 (rotating arms with a limit),
//              bounds [0 or -fmax, fmax] on fixed arms.
// Then stage 2: least squares with every |f_i| capped just above sqrt(s*)
// (solve_hover_ipopt), the least-norm allocation among the min-max optima.
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <mutex>

#include "core/ipopt_app.hpp"

#include "core/hover_minmax.hpp"

namespace momav::core {
namespace {

using Ipopt::Index;
using Ipopt::Number;
constexpr double kBig = 1e20;

class MinMaxTNLP : public Ipopt::TNLP {
 public:
  MinMaxTNLP(const WrenchMap& map, const HoverLimits& limits, const Wrench& target, const DofVector& start)
      : map_(map), limits_(limits), target_(target), start_(start) {
    const Airframe& af = map.airframe();
    for (int i = 0; i < af.arm_count(); ++i)
      if (af.arms[i].kind == ArmKind::Rotating && limits.has_max_thrust() && std::isfinite(limits.max_thrust(i)))
        disks_.push_back(i);
  }

  int arms() const { return map_.arms(); }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    const int dof = map_.dof();
    n = dof + 1;
    m = 6 + arms() + Index(disks_.size());
    nnz_jac_g = 6 * dof;
    for (int i = 0; i < arms(); ++i) nnz_jac_g += map_.airframe().arms[i].dof() + 1;
    nnz_jac_g += 2 * Index(disks_.size());
    nnz_h_lag = dof;  // diagonal in w
    style = TNLP::C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    const Airframe& af = map_.airframe();
    for (Index k = 0; k < n; ++k) x_l[k] = -kBig, x_u[k] = kBig;
    x_l[n - 1] = 0;  // s >= 0
    for (int i = 0; i < af.arm_count(); ++i) {
      if (af.arms[i].kind != ArmKind::Fixed) continue;
      const int o = map_.offset(i);
      const double fmax = limits_.has_max_thrust() ? limits_.max_thrust(i) : INFINITY;
      x_u[o] = std::isfinite(fmax) ? fmax : kBig;
      x_l[o] = limits_.push_only(i) ? 0.0 : (std::isfinite(fmax) ? -fmax : -kBig);
    }
    for (int r = 0; r < 6; ++r) g_l[r] = g_u[r] = target_(r);
    for (int i = 0; i < arms(); ++i) g_l[6 + i] = -kBig, g_u[6 + i] = 0;
    for (std::size_t d = 0; d < disks_.size(); ++d) {
      const double fmax = limits_.max_thrust(disks_[d]);
      g_l[6 + arms() + d] = -kBig;
      g_u[6 + arms() + d] = fmax * fmax;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (!init_x) return true;
    double s = 0;
    for (Index k = 0; k + 1 < n; ++k) x[k] = start_(k);
    const ArmVector th = map_.thrust_magnitudes(start_);
    s = th.size() ? th.maxCoeff() : 0.0;
    x[n - 1] = 1.01 * s * s + 1e-6;
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = x[n - 1];
    return true;
  }
  bool eval_grad_f(Index n, const Number*, bool, Number* g) override {
    for (Index k = 0; k + 1 < n; ++k) g[k] = 0;
    g[n - 1] = 1;
    return true;
  }
  double sq(const Number* x, int arm) const {
    const int o = map_.offset(arm);
    return map_.airframe().arms[arm].dof() == 2 ? x[o] * x[o] + x[o + 1] * x[o + 1] : x[o] * x[o];
  }
  bool eval_g(Index n, const Number* x, bool, Index, Number* g) override {
    const auto& A = map_.matrix();
    const int dof = map_.dof();
    for (int r = 0; r < 6; ++r) {
      double s = 0;
      for (int k = 0; k < dof; ++k) s += A(r, k) * x[k];
      g[r] = s;
    }
    for (int i = 0; i < arms(); ++i) g[6 + i] = sq(x, i) - x[n - 1];
    for (std::size_t d = 0; d < disks_.size(); ++d) g[6 + arms() + d] = sq(x, disks_[d]);
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index, Index* iRow, Index* jCol, Number* values) override {
    const auto& A = map_.matrix();
    const int dof = map_.dof();
    Index e = 0;
    for (int r = 0; r < 6; ++r)
      for (int k = 0; k < dof; ++k, ++e) {
        if (values) values[e] = A(r, k);
        else iRow[e] = r, jCol[e] = k;
      }
    for (int i = 0; i < arms(); ++i) {
      const int o = map_.offset(i);
      for (int k = 0; k < map_.airframe().arms[i].dof(); ++k, ++e) {
        if (values) values[e] = 2 * x[o + k];
        else iRow[e] = 6 + i, jCol[e] = o + k;
      }
      if (values) values[e] = -1;
      else iRow[e] = 6 + i, jCol[e] = n - 1;
      ++e;
    }
    for (std::size_t d = 0; d < disks_.size(); ++d) {
      const int o = map_.offset(disks_[d]);
      for (int k = 0; k < 2; ++k, ++e) {
        if (values) values[e] = 2 * x[o + k];
        else iRow[e] = Index(6 + arms() + d), jCol[e] = o + k;
      }
    }
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number, Index, const Number* lambda, bool, Index, Index* iRow, Index* jCol,
              Number* values) override {
    const int dof = map_.dof();
    if (!values) {
      for (int k = 0; k < dof; ++k) iRow[k] = jCol[k] = k;
      return true;
    }
    for (int k = 0; k < dof; ++k) values[k] = 0;
    for (int i = 0; i < arms(); ++i) {
      const int o = map_.offset(i);
      for (int k = 0; k < map_.airframe().arms[i].dof(); ++k) values[o + k] += 2 * lambda[6 + i];
    }
    for (std::size_t d = 0; d < disks_.size(); ++d) {
      const int o = map_.offset(disks_[d]);
      values[o] += 2 * lambda[6 + arms() + d];
      values[o + 1] += 2 * lambda[6 + arms() + d];
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    solution_.resize(n - 1);
    for (Index k = 0; k + 1 < n; ++k) solution_(k) = x[k];
    s_ = x[n - 1];
  }

  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  DofVector solution_;
  double s_ = 0;

 private:
  const WrenchMap& map_;
  const HoverLimits& limits_;
  Wrench target_;
  DofVector start_;
  std::vector<int> disks_;
};

}  // namespace

HoverResult solve_hover_minmax_ipopt(const WrenchMap& map, const HoverLimits& limits, const Wrench& target,
                                     const DofVector* warm_start) {
  HoverResult r;
  r.used_ipopt = true;
  HoverProblem ls(map, limits);
  const DofVector start = warm_start ? *warm_start : ls.least_norm(target);
  Ipopt::SmartPtr<MinMaxTNLP> nlp = new MinMaxTNLP(map, limits, target, start);
  Ipopt::ApplicationReturnStatus st;
  {
    // Stage 1 under the process-wide Ipopt lock (core/ipopt_app.hpp); stage 2
    // (solve_hover_ipopt) takes the same lock itself, so it is released first.
    std::lock_guard<std::mutex> lock(ipopt_mutex());
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = make_ipopt_app(false);  // the epigraph constraints are quadratic
    if (app->Initialize() != Ipopt::Solve_Succeeded) {
      r.status = HoverStatus::SolverFailed;
      r.message = "Ipopt initialization failed";
      return r;
    }
    st = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
    Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
    if (Ipopt::IsValid(stats)) r.iterations = stats->IterationCount();
  }
  if (st == Ipopt::Infeasible_Problem_Detected) {
    r.status = HoverStatus::Infeasible;
    r.message = "no allocation within the limits";
    return r;
  }
  if (!(st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level) || !nlp->solution_.allFinite()) {
    r.status = HoverStatus::SolverFailed;
    r.message = "Ipopt status " + std::to_string(int(st)) + " (min-max epigraph)";
    return r;
  }
  const DofVector w_epi = nlp->solution_;
  const double fmax_opt = map.thrust_magnitudes(w_epi).maxCoeff();
  // Stage 2: least squares among the allocations with max |f_i| <= the optimum.
  HoverLimits capped = limits;
  const double cap = fmax_opt * (1 + 1e-8) + 1e-12;
  capped.max_thrust = limits.has_max_thrust() ? ArmVector(limits.max_thrust.cwiseMin(cap))
                                              : ArmVector(ArmVector::Constant(map.arms(), cap));
  HoverResult s2 = solve_hover_ipopt(map, capped, target, &w_epi);
  r.iterations += s2.iterations;
  const HoverProblem check(map, limits);
  const double res_tol = 1e-7 * std::max(1.0, target.norm());
  if (s2.ok() && check.within_limits(s2.w, 1e-7)) {
    r.status = HoverStatus::Optimal;
    r.w = s2.w;
  } else if ((map.matrix() * w_epi - target).norm() <= res_tol && check.within_limits(w_epi, 1e-7)) {
    r.status = HoverStatus::Optimal;
    r.w = w_epi;
  } else {
    r.status = HoverStatus::SolverFailed;
    r.message = "Ipopt min-max solution violates the hover wrench or the limits";
    return r;
  }
  r.thrust = map.thrust_magnitudes(r.w);
  return r;
}

}  // namespace momav::core
