#pragma once
// The min-max hover allocation: the allocation that minimizes the largest
// motor thrust, max_i |f_i|, subject to the hover wrench and the limits
// (what a designer sizing motors cares about; the paper's X2 uses the
// least-squares allocation instead, so the min-max X2 is >= the paper's).
// The min-max optimum is not unique in general (the motors below the maximum
// can trade thrust); the returned allocation is the least-norm one among the
// min-max optima (stage 2: least squares with every |f_i| capped at the
// optimal maximum), so X1 is well defined too.
//  * Ipopt, epigraph form (hover_minmax_ipopt.cpp):
//      minimize s  subject to  A w = t,  |w_i|^2 <= s,  limits.
//  * Fast path (solve_hover_minmax_fast): the second-order cone program
//    solved by an interior-point method, then one capped least-squares solve
//    (hover_minmax_socp.hpp), certified by weak duality to 1e-7 relative;
//    where it cannot certify, the bisection below (counted,
//    minmax_fast_counts()).
//  * Bisection (solve_hover_minmax_bisection): on the common cap c, each step
//    an exact feasibility decision by the dual Newton solver
//    (hover_dual_newton.hpp); the final cap is within 1e-10 (relative) of the
//    optimum and feasible.
#include "core/hover_problem.hpp"

namespace momav::core {

HoverResult solve_hover_minmax_ipopt(const WrenchMap& map, const HoverLimits& limits, const Wrench& target,
                                     const DofVector* warm_start = nullptr);
// The cone program, else the bisection (Socp), or the bisection alone (Bisection).
HoverResult solve_hover_minmax_fast(const WrenchMap& map, const HoverLimits& limits, const Wrench& target,
                                    MinMaxFastMethod method = MinMaxFastMethod::Socp);
// Falls back to Ipopt when the dual solver cannot decide.
HoverResult solve_hover_minmax_bisection(const WrenchMap& map, const HoverLimits& limits, const Wrench& target);

}  // namespace momav::core
