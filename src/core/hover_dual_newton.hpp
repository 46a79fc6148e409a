#pragma once
// Exact fast solver of the bounded hover QP
//   minimize sum_i |w_i|^2  subject to  A w = t,  w_i in C_i
// where C_i is a disk |w_i| <= c_i for a rotating arm and an interval
// [lo_i, hi_i] for a fixed arm (lo_i = 0 with unidirectional thrust).
// Method: semismooth Newton on the Lagrange dual
//   g(lambda) = lambda^T t + sum_i min_{w_i in C_i} (|w_i|^2 - lambda^T A_i w_i),
// whose inner minimizer is the projection w_i = P_Ci(A_i^T lambda / 2); at the
// dual optimum that projection is the primal optimum (KKT holds exactly up to
// the residual |A w - t|). Infeasibility is certified by weak duality: g(lambda)
// above the largest possible objective sum_i max_Ci |w_i|^2, or a separating
// lambda (lambda^T t > sum_i max_{C_i} lambda^T A_i w_i).
// Unbounded thrust (no max-thrust limit) is treated as capped at 1e6 times
// the target force, so that infeasibility always has a finite certificate.
// Six dual unknowns whatever the arm count: a few microseconds per solve.
#include <Eigen/Core>

#include "core/hover_problem.hpp"

namespace momav::core {

struct DualNewtonOptions {
  // Extra common cap on every |f_i| (min-max bisection); infinite = none.
  double cap = std::numeric_limits<double>::infinity();
  int max_iterations = 200;
  double tolerance = 1e-12;  // on |A w - t| relative to max(1, |t|)
  // Fill HoverResult::message when not optimal. false: no heap allocation at
  // all (the flight module's feasibility checks, flight/setpoint_relaxation.hpp).
  bool messages = true;
  // When given and the result is Infeasible: the dual point that certifies it
  // (the min-max bisection turns it into a lower bound, core/hover_minmax.cpp).
  Eigen::Matrix<double, 6, 1>* certificate = nullptr;
};

// status Optimal (w, thrust filled), Infeasible (certified) or SolverFailed
// (no certificate within max_iterations: the caller falls back to Ipopt).
// `lambda` (6) warm-starts the dual and returns its final value when given.
HoverResult solve_hover_dual_newton(const WrenchMap& map, const HoverLimits& limits, const Wrench& target,
                                    const DualNewtonOptions& opt = {}, Eigen::Matrix<double, 6, 1>* lambda = nullptr);

}  // namespace momav::core
