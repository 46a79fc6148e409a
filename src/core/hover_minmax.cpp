// Min-max hover allocation by bisection on the common thrust cap with exact
// dual-Newton feasibility decisions (see hover_minmax.hpp).
#include "core/hover_minmax.hpp"

#include <algorithm>
#include <cmath>

#include "core/hover_dual_newton.hpp"

namespace momav {

HoverResult solve_hover_minmax_fast(const WrenchMap& map, const HoverLimits& limits, const Wrench& target) {
  // Upper bound: the least-squares allocation within the limits.
  HoverResult best;
  Eigen::Matrix<double, 6, 1> lambda;
  lambda.setConstant(std::numeric_limits<double>::quiet_NaN());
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
  // Lower bound: |sum f_i| <= sum |f_i| <= N max |f_i|.
  double lo = target.head<3>().norm() / double(map.arms());
  Eigen::Matrix<double, 6, 1> lam_hi = lambda;
  DualNewtonOptions opt;
  for (int k = 0; k < 200 && hi - lo > 1e-10 * hi; ++k) {
    opt.cap = 0.5 * (lo + hi);
    Eigen::Matrix<double, 6, 1> lam = lam_hi;
    const HoverResult r = solve_hover_dual_newton(map, limits, target, opt, &lam);
    iterations += r.iterations;
    if (r.ok()) {
      hi = std::min(opt.cap, r.thrust.maxCoeff());
      best = r;
      lam_hi = lam;
    } else {
      lo = opt.cap;  // infeasible, or undecided: conservative (best stays feasible)
    }
  }
  best.iterations = iterations;
  best.used_ipopt = false;
  return best;
}

}  // namespace momav
