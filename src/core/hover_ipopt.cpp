// The bounded hover QP solved with Ipopt through its C++ TNLP interface.
//   variables  w (force coordinates, dof of them)
//   objective  sum w^2
//   equalities A w = t (6 rows)
//   inequalities |w_i|^2 <= fmax_i^2 for each rotating arm with a limit;
//   variable bounds for fixed arms: [0 or -fmax, fmax].
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <IpSolveStatistics.hpp>
#include <cmath>
#include <mutex>

#include "core/hover_problem.hpp"
#include "core/ipopt_app.hpp"

namespace momav::core {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class HoverTNLP : public Ipopt::TNLP {
 public:
  HoverTNLP(const WrenchMap& map, const HoverLimits& limits, const Wrench& target, const DofVector* start)
      : map_(map), limits_(limits), target_(target) {
    const Airframe& af = map.airframe();
    for (int i = 0; i < af.arm_count(); ++i)
      if (af.arms[i].kind == ArmKind::Rotating && limits.has_max_thrust() && std::isfinite(limits.max_thrust(i)))
        disks_.push_back(i);
    start_ = start ? *start : DofVector::Zero(map.dof());
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = map_.dof();
    m = 6 + Index(disks_.size());
    nnz_jac_g = 6 * n + 2 * Index(disks_.size());
    nnz_h_lag = n;  // diagonal
    style = TNLP::C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    const Airframe& af = map_.airframe();
    for (Index k = 0; k < n; ++k) {
      x_l[k] = -kInf;
      x_u[k] = kInf;
    }
    for (int i = 0; i < af.arm_count(); ++i) {
      if (af.arms[i].kind != ArmKind::Fixed) continue;
      const int o = map_.offset(i);
      const double fmax = limits_.has_max_thrust() ? limits_.max_thrust(i) : INFINITY;
      x_u[o] = std::isfinite(fmax) ? fmax : kInf;
      x_l[o] = limits_.push_only(i) ? 0.0 : (std::isfinite(fmax) ? -fmax : -kInf);
    }
    for (int r = 0; r < 6; ++r) g_l[r] = g_u[r] = target_(r);
    for (std::size_t d = 0; d < disks_.size(); ++d) {
      const double fmax = limits_.max_thrust(disks_[d]);
      g_l[6 + d] = -kInf;
      g_u[6 + d] = fmax * fmax;
    }
    (void)m;
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (init_x)
      for (Index k = 0; k < n; ++k) x[k] = start_(k);
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = 0;
    for (Index k = 0; k < n; ++k) f += x[k] * x[k];
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    for (Index k = 0; k < n; ++k) g[k] = 2 * x[k];
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index, Number* g) override {
    const auto& A = map_.matrix();
    for (int r = 0; r < 6; ++r) {
      double s = 0;
      for (Index k = 0; k < n; ++k) s += A(r, k) * x[k];
      g[r] = s;
    }
    for (std::size_t d = 0; d < disks_.size(); ++d) {
      const int o = map_.offset(disks_[d]);
      g[6 + d] = x[o] * x[o] + x[o + 1] * x[o + 1];
    }
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index, Index* iRow, Index* jCol, Number* values) override {
    const auto& A = map_.matrix();
    if (!values) {
      Index e = 0;
      for (int r = 0; r < 6; ++r)
        for (Index k = 0; k < n; ++k, ++e) iRow[e] = r, jCol[e] = k;
      for (std::size_t d = 0; d < disks_.size(); ++d) {
        const int o = map_.offset(disks_[d]);
        iRow[e] = Index(6 + d), jCol[e] = o, ++e;
        iRow[e] = Index(6 + d), jCol[e] = o + 1, ++e;
      }
      return true;
    }
    Index e = 0;
    for (int r = 0; r < 6; ++r)
      for (Index k = 0; k < n; ++k) values[e++] = A(r, k);
    for (std::size_t d = 0; d < disks_.size(); ++d) {
      const int o = map_.offset(disks_[d]);
      values[e++] = 2 * x[o];
      values[e++] = 2 * x[o + 1];
    }
    return true;
  }
  bool eval_h(Index n, const Number*, bool, Number obj_factor, Index, const Number* lambda, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    if (!values) {
      for (Index k = 0; k < n; ++k) iRow[k] = jCol[k] = k;
      return true;
    }
    for (Index k = 0; k < n; ++k) values[k] = 2 * obj_factor;
    for (std::size_t d = 0; d < disks_.size(); ++d) {
      const int o = map_.offset(disks_[d]);
      values[o] += 2 * lambda[6 + d];
      values[o + 1] += 2 * lambda[6 + d];
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    solution_.resize(n);
    for (Index k = 0; k < n; ++k) solution_(k) = x[k];
  }

  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  DofVector solution_;

 private:
  static constexpr double kInf = 1e20;
  const WrenchMap& map_;
  const HoverLimits& limits_;
  Wrench target_;
  std::vector<int> disks_;
  DofVector start_;
};

}  // namespace

std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

Ipopt::SmartPtr<Ipopt::IpoptApplication> make_ipopt_app(bool linear_constraints) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", 1e-11);
  app->Options()->SetIntegerValue("max_iter", 500);
  app->Options()->SetStringValue("jac_c_constant", linear_constraints ? "yes" : "no");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetStringValue("print_timing_statistics", "no");
  return app;
}

HoverResult solve_hover_ipopt(const WrenchMap& map, const HoverLimits& limits, const Wrench& target,
                              const DofVector* warm_start) {
  HoverResult r;
  r.used_ipopt = true;
  Ipopt::SmartPtr<HoverTNLP> nlp = new HoverTNLP(map, limits, target, warm_start);
  std::lock_guard<std::mutex> lock(ipopt_mutex());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = make_ipopt_app(true);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    r.status = HoverStatus::SolverFailed;
    r.message = "Ipopt initialization failed";
    return r;
  }
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  if (Ipopt::IsValid(stats)) r.iterations = stats->IterationCount();
  r.w = nlp->solution_;
  if (st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level) {
    // Trust but verify: residual and bounds.
    HoverProblem check(map, limits);
    const double res = (map.matrix() * r.w - target).norm();
    if (r.w.allFinite() && res <= 1e-7 * std::max(1.0, target.norm()) && check.within_limits(r.w, 1e-7)) {
      r.status = HoverStatus::Optimal;
      r.thrust = map.thrust_magnitudes(r.w);
      return r;
    }
    r.status = HoverStatus::SolverFailed;
    r.message = "Ipopt reported success but the solution violates the hover wrench or the limits";
    return r;
  }
  if (st == Ipopt::Infeasible_Problem_Detected) {
    r.status = HoverStatus::Infeasible;
    r.message = "no allocation within the limits";
    return r;
  }
  r.status = HoverStatus::SolverFailed;
  r.message = "Ipopt status " + std::to_string(int(st));
  return r;
}

}  // namespace momav::core
