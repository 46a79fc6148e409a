// Min-max hover allocation: the fast path (the cone program of
// hover_minmax_socp.hpp, falling back to the bisection) and the bisection on
// the common thrust cap with exact dual-Newton feasibility decisions (see
// hover_minmax.hpp).
#include "core/hover_minmax.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/hover_dual_newton.hpp"
#include "core/hover_minmax_socp.hpp"

namespace momav::core {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

}  // namespace

HoverResult solve_hover_minmax_fast(const WrenchMap& map, const HoverLimits& limits, const Wrench& target,
                                    MinMaxFastMethod method) {
  if (method == MinMaxFastMethod::Socp) {
    HoverResult r = solve_hover_minmax_socp(map, limits, target);
    if (r.status != HoverStatus::SolverFailed) {
      count_minmax_fast(true, false);
      return r;
    }
  }
  HoverResult r = solve_hover_minmax_bisection(map, limits, target);
  count_minmax_fast(false, r.used_ipopt);
  return r;
}

HoverResult solve_hover_minmax_bisection(const WrenchMap& map, const HoverLimits& limits, const Wrench& target) {
  // Upper bound: the least-squares allocation within the limits.
  HoverResult best;
  Vec6 lambda;
  lambda.setConstant(std::numeric_limits<double>::quiet_NaN());
  const Eigen::Matrix<double, 6, 6> AAt = map.matrix() * map.matrix().transpose();
  const Vec6 lambda_ls = 2.0 * AAt.ldlt().solve(target);  // dual of the least-norm allocation
  {
    HoverProblem ls(map, limits);
    DofVector w = ls.least_norm(target);
    if (ls.within_limits(w)) {
      best.status = HoverStatus::Optimal;
      best.w = w;
      best.thrust = map.thrust_magnitudes(w);
    } else {
      best = solve_hover_dual_newton(map, limits, target, {}, &lambda);
      if (best.status == HoverStatus::Infeasible) return best;
      if (!best.ok()) return solve_hover_minmax_ipopt(map, limits, target);
    }
  }
  int iterations = best.iterations;
  double hi = best.thrust.maxCoeff();
  // Lower bounds: |sum f_i| <= sum |f_i| <= N max |f_i|, and weak duality.
  double lo = std::max({target.head<3>().norm() / double(map.arms()),
                        minmax_cap_lower_bound(map, limits, target, lambda_ls),
                        minmax_cap_lower_bound(map, limits, target, lambda)});
  lo = std::min(lo, hi);
  Vec6 lam_hi = lambda;
  DualNewtonOptions opt;
  opt.messages = false;
  Vec6 cert;
  opt.certificate = &cert;
  // Bisection on [lo, hi]; every decision also tightens the bounds: a
  // feasible cap gives the allocation's largest thrust (upper) and its dual's
  // weak-duality bound (lower), an infeasible one its certificate's bound.
  for (int k = 0; k < 200 && hi - lo > 1e-10 * hi; ++k) {
    opt.cap = 0.5 * (lo + hi);
    Vec6 lam = lam_hi;
    cert.setConstant(std::numeric_limits<double>::quiet_NaN());
    const HoverResult r = solve_hover_dual_newton(map, limits, target, opt, &lam);
    iterations += r.iterations;
    if (r.ok()) {
      hi = std::min(opt.cap, r.thrust.maxCoeff());
      best = r;
      lam_hi = lam;
      lo = std::max(lo, minmax_cap_lower_bound(map, limits, target, lam));
    } else {
      // Infeasible, or undecided: conservative (best stays feasible).
      lo = std::max(opt.cap, r.status == HoverStatus::Infeasible ? minmax_cap_lower_bound(map, limits, target, cert) : 0.0);
    }
    lo = std::min(lo, hi);
  }
  best.iterations = iterations;
  best.used_ipopt = false;
  best.message.clear();
  return best;
}

}  // namespace momav::core
