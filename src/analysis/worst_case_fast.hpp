#pragma once
// The fast worst case of one airframe: the inner loop of design searches and
// sweeps (src/design), also the default method of `momav worst-case`. Same
// question as find_worst_case (analysis/worst_case.hpp): the minimum of X1 or
// X2 over all gravity directions; answered from closed forms where they exist:
//
//  * least squares, X2, no bounds: the allocation is linear in the up
//    direction u, w_i = B_i u (B_i = arm i's rows of the pseudoinverse's
//    force columns), so max_u max_i |B_i u| = max_i sigma_max(B_i) and
//      X2_worst = 1 / (N max_i sigma_max(B_i))     (exact, one 2x2 eigenvalue per arm);
//  * least squares, X1, no bounds: maximize S(u) = sum_i |B_i u| over the
//    sphere (a convex function): Fibonacci seeds, then the monotone ascent
//    u <- grad S / |grad S| from the best distinct seeds;
//  * min-max, X2, no bounds: by duality the smallest common cap at u is
//    c(u) = max_lambda lambda_F.u / h(lambda), h(lambda) = sum_i |A_i^T lambda|
//    (the support function of the allocations with every |f_i| <= 1), so
//      X2_worst = min_{|v| = 1} min_mu h(v, mu) / N,
//    an outer search over v in 2D (Fibonacci seeds + Nelder-Mead) around an
//    inner convex 3D sum-of-norms problem in mu (smoothed Newton, the
//    smoothing error bounded by N eps = N 1e-10);
//  * anything else (unidirectional thrust, min-max X1): Fibonacci seeds and
//    Nelder-Mead polish of the per-orientation solver (HoverProblem::solve).
// Orientations with no allocation (e.g. unidirectional) count as metric 0:
// the airframe cannot hover there, which is the worst case.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "analysis/worst_case.hpp"
#include "core/airframe.hpp"
#include "core/hover_problem.hpp"
#include "core/wrench_map.hpp"

namespace momav::analysis {

// How the independent pieces of one worst-case search (the seeds, the polish
// starts) are run: split(n, width, f, out) must call f(i, &out[i * width])
// for every i in [0, n) on some worker and leave every worker with all of
// `out` (zero on entry; e.g. each worker fills its share, then a sum over
// workers). The result does not depend on the split: pieces are combined in
// index order. Used by the design search to spread one candidate over MPI
// ranks and threads (design/design_search.cpp).
using WorstCaseSplit =
    std::function<void(int n, int width, const std::function<void(int, double*)>& f, std::vector<double>& out)>;

struct FastWorstCaseOptions {
  WorstMetric metric = WorstMetric::X2;
  core::HoverObjective objective = core::HoverObjective::LeastSquares;
  core::MinMaxFastMethod minmax_method = core::MinMaxFastMethod::Socp;  // per-orientation min-max solves (seeded search)
  bool unidirectional = false;  // fixed-tilt thrust >= 0
  // Seeds of the searches (Fibonacci sphere); 0 = a default per method.
  int seeds = 0;
  int polish_starts = 4;
  int polish_evaluations = 300;
  // Maximum instead of minimum ("best orientation"), by the seeded search.
  bool maximize = false;
  // nullptr: one piece after the other in this thread. Only the seeded
  // methods split ("minmax-dual", "seeded-search": fast_worst_case_splits).
  const WorstCaseSplit* split = nullptr;
};

// True when fast_worst_case spreads its work through opt.split (the methods
// whose seeds and polish starts are independent pieces worth spreading).
bool fast_worst_case_splits(const FastWorstCaseOptions& opt);

// The method fast_worst_case uses for these options (for reports):
// "closed-form", "sphere-ascent", "minmax-dual" or "seeded-search".
const char* fast_worst_case_method(const FastWorstCaseOptions& opt);

// result.min is the minimum (the maximum with opt.maximize); grid_min is the
// best value among the seeds; failures counts orientations without an allocation.
WorstCaseResult fast_worst_case(const core::Airframe& af, const FastWorstCaseOptions& opt);

// The pieces, for tests and for callers with their own map:
// X2_worst (least squares, unbounded) and its up direction.
double least_squares_worst_X2(const core::WrenchMap& map, Eigen::Vector3d* up = nullptr);
// min_mu h(v, mu) for one unit v (min-max dual); mu warm-starts and returns the minimizer.
double minmax_dual_value(const core::WrenchMap& map, const Eigen::Vector3d& v, Eigen::Vector3d* mu = nullptr);

}  // namespace momav::analysis
