#pragma once
// The hover allocation problem (paper Eq. 1):
//   minimize sum_i |f_i|^2  subject to  sum f_i = F,  sum r_i x f_i (+ drag) = M
// over the force coordinates w of core/wrench_map.hpp, with optional bounds:
//   * per-motor maximum thrust |f_i| <= fmax_i (a disk for a rotating arm,
//     an interval for a fixed arm);
//   * unidirectional fixed-tilt thrust (non-reversible propellers): w_i >= 0.
// Without active bounds the optimum is the least-norm solution
// w = A^T (A A^T)^-1 t (closed form, the fast path); otherwise Ipopt
// (core/hover_ipopt.cpp). Rotating arms turn through 360 degrees, so
// "unidirectional" does not restrict them.
// Auto with active bounds uses the exact dual Newton solver
// (core/hover_dual_newton.hpp) and falls back to Ipopt only when it cannot
// decide. Objective MinMax minimizes the largest thrust instead
// (core/hover_minmax.hpp); Ipopt forces its Ipopt epigraph form.
#include <cstdint>
#include <string>

#include "core/wrench_map.hpp"

namespace momav::core {

struct HoverLimits {
  bool unidirectional = false;  // every fixed-tilt arm pushes only (w_i >= 0)
  // Bit i: fixed-tilt arm i pushes only, whatever `unidirectional` says (a
  // jammed rotating arm, core/actuator_failures.hpp).
  std::uint32_t push_only_arms = 0;
  bool push_only(int arm) const { return unidirectional || ((push_only_arms >> arm) & 1u); }
  // Per-arm thrust limit in the units of the target force (infinite = none).
  ArmVector max_thrust;  // empty = no limit
  bool has_max_thrust() const { return max_thrust.size() > 0; }
  bool any() const { return unidirectional || push_only_arms != 0 || has_max_thrust(); }
};

enum class HoverStatus { Optimal, Infeasible, SolverFailed };
enum class HoverSolver { Auto, ClosedForm, Ipopt };
// LeastSquares: the paper's sum |f_i|^2. MinMax: minimize max_i |f_i| (the
// least-norm allocation among the min-max optima).
enum class HoverObjective { LeastSquares, MinMax };
// How the min-max objective is solved outside Ipopt (core/hover_minmax.hpp):
// the cone program, certified, else the bisection (Socp; the default), or the
// bisection alone (the former method, for timing it). Names: hover_option_names.hpp.
enum class MinMaxFastMethod { Socp, Bisection };

const char* to_string(HoverStatus s);

struct HoverResult {
  HoverStatus status = HoverStatus::SolverFailed;
  DofVector w;       // force coordinates (see WrenchMap)
  ArmVector thrust;  // |f_i|
  bool used_ipopt = false;
  int iterations = 0;
  std::string message;  // solver message when not optimal
  bool ok() const { return status == HoverStatus::Optimal; }
};

class HoverProblem {
 public:
  HoverProblem(const WrenchMap& map, HoverLimits limits = {},
               HoverObjective objective = HoverObjective::LeastSquares,
               MinMaxFastMethod minmax_method = MinMaxFastMethod::Socp);

  const WrenchMap& map() const { return *map_; }
  const HoverLimits& limits() const { return limits_; }
  HoverObjective objective() const { return objective_; }

  // Unconstrained least-norm allocation of a wrench (closed form).
  DofVector least_norm(const Wrench& target) const { return P_ * target; }
  // Hover: total force weight * up_body, zero torque.
  Wrench hover_wrench(const Eigen::Vector3d& up_body, double weight) const;
  bool within_limits(const DofVector& w, double tol = 1e-9) const;

  // Solves for a target wrench. Auto: the closed form when it satisfies the
  // limits (it is then optimal), else the exact dual Newton solver, Ipopt
  // where that cannot decide. ClosedForm: the paper's unbounded problem,
  // limits ignored. Ipopt: Ipopt always. With MinMax: Auto/ClosedForm use the
  // fast bisection (ClosedForm without the limits), Ipopt the epigraph form.
  HoverResult solve(const Wrench& target, HoverSolver solver = HoverSolver::Auto,
                    const DofVector* warm_start = nullptr) const;

 private:
  const WrenchMap* map_;
  HoverLimits limits_;
  HoverObjective objective_ = HoverObjective::LeastSquares;
  MinMaxFastMethod minmax_method_ = MinMaxFastMethod::Socp;
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxDof, 6> P_;  // pseudoinverse of A
};

// X1 and X2 (paper Eqs. 2-3) of a hover allocation with total force `weight`
// along up: X1 = weight / sum |f_i|, X2 = weight / (N max |f_i|).
struct EfficiencyMetrics {
  double X1 = 0, X2 = 0;
};
EfficiencyMetrics efficiency_metrics(const ArmVector& thrust, double weight);

// Ipopt solve of the bounded problem (core/hover_ipopt.cpp). Serialized by a
// process-wide mutex: Ipopt 3.11 with Debian's sequential MUMPS keeps global
// solver state and is not safe to call from several threads at once.
HoverResult solve_hover_ipopt(const WrenchMap& map, const HoverLimits& limits, const Wrench& target,
                              const DofVector* warm_start = nullptr);

}  // namespace momav::core
