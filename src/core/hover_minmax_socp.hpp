#pragma once
// The min-max hover allocation as one small second-order cone program,
// solved directly (no bisection over capped least-squares problems):
//   minimize s  subject to  A w = t,
//                          |w_i| <= s          (a disk for a rotating arm,
//                                                an interval for a fixed one,
//                                                0 <= w_i <= s when it pushes only),
//                          |w_i| <= fmax_i     (the per-arm limits).
// Method: primal-dual interior point (Mehrotra predictor-corrector,
// Nesterov-Todd scaling) on 1 + dof unknowns; the Newton system collapses to a
// 6x6 Cholesky per iteration after eliminating the per-arm 1x1/2x2 blocks and
// the cap. Fixed-size storage: no heap allocation per solve.
//
// solve_hover_minmax_socp() is the whole fast min-max path (used by
// solve_hover_minmax_fast, core/hover_minmax.hpp):
//  1. the cone program without the limits gives the cap s_u, an allocation and
//     a dual point lambda;
//  2. where a limit is below s_u the limited problem is decided first by the
//     exact dual Newton solver with the limits (infeasible exactly as before),
//     then the cone program is solved again with the limit cones;
//  3. stage 2: ONE capped least-squares solve (dual Newton) at the cap 5e-8
//     above the optimum (once more at 1.5e-7 when it does not converge): the
//     least-norm allocation among the min-max optima (it moves like the square
//     root of that distance: X1 good to ~2e-4, as with the bisection);
//  4. certificate: the stage-2 allocation meets the hover wrench exactly (dual
//     Newton tolerance) and its largest thrust is within kMinMaxSocpGap
//     (relative, 2e-7) of a lower bound: the weak-duality bound of lambda
//     (lambda^T t / sum_i max_{unit set of arm i} (A_i^T lambda)^T w_i) without
//     binding limits, the cone program's dual objective with them.
// When any step fails (no convergence, no certificate) the result is
// SolverFailed and solve_hover_minmax_fast falls back to the bisection
// (which itself falls back to Ipopt).
#include <Eigen/Core>
#include <atomic>

#include "core/hover_problem.hpp"

namespace momav::core {

// Relative gap between the returned largest thrust and the certified lower bound.
constexpr double kMinMaxSocpGap = 2e-7;

struct MinMaxSocpOptions {
  bool with_limits = true;  // include the per-arm max-thrust cones
  int max_iterations = 60;
  double tolerance = 1e-10;  // relative residuals and duality gap
  // Also stop, with the best iterate, once two iterations bring no progress
  // and the relative gap is below this (the numerical floor of degenerate
  // optima is about 1e-8).
  double stall_gap = 1e-7;
  double stall_residual = 1e-7;  // largest relative residuals of such an iterate
};

// Stage 1 only: the optimal common cap.
struct MinMaxCapResult {
  bool converged = false;
  double cap = 0;            // primal objective s (>= max_i |w_i| up to the residual)
  double dual_objective = 0; // lower bound on the optimum (exact up to the dual residual)
  DofVector w;               // allocation, A w = t up to the residual
  Eigen::Matrix<double, 6, 1> lambda = Eigen::Matrix<double, 6, 1>::Zero();  // dual of A w = t (lambda^T t = dual objective without limits)
  int iterations = 0;
};
MinMaxCapResult solve_minmax_cap_socp(const WrenchMap& map, const HoverLimits& limits, const Wrench& target,
                                      const MinMaxSocpOptions& opt = {});

// Weak-duality lower bound on the min-max cap from any dual point (valid with
// or without limits; 0 when lambda says nothing).
double minmax_cap_lower_bound(const WrenchMap& map, const HoverLimits& limits, const Wrench& target,
                              const Eigen::Matrix<double, 6, 1>& lambda);

// The full fast path (stages 1-3 and the certificate above). Optimal,
// Infeasible (certified by dual Newton) or SolverFailed (not certified: the
// caller falls back). `iterations` = interior-point + dual Newton iterations.
HoverResult solve_hover_minmax_socp(const WrenchMap& map, const HoverLimits& limits, const Wrench& target);

// Process-wide counts of solve_hover_minmax_fast (relaxed atomics, for the
// benches and reports): how often the cone path was certified, fell back to
// the bisection, and ended in Ipopt.
struct MinMaxFastCounts {
  long long socp = 0, bisection_fallbacks = 0, ipopt_fallbacks = 0;
};
MinMaxFastCounts minmax_fast_counts();
void reset_minmax_fast_counts();
void count_minmax_fast(bool socp_certified, bool used_ipopt);

}  // namespace momav::core
