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
#include <string>

#include "core/wrench_map.hpp"

namespace momav {

struct HoverLimits {
  bool unidirectional = false;
  // Per-arm thrust limit in the units of the target force (infinite = none).
  ArmVector max_thrust;  // empty = no limit
  bool has_max_thrust() const { return max_thrust.size() > 0; }
  bool any() const { return unidirectional || has_max_thrust(); }
};

enum class HoverStatus { Optimal, Infeasible, SolverFailed };
enum class HoverSolver { Auto, ClosedForm, Ipopt };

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
  HoverProblem(const WrenchMap& map, HoverLimits limits = {});

  const WrenchMap& map() const { return *map_; }
  const HoverLimits& limits() const { return limits_; }

  // Unconstrained least-norm allocation of a wrench (closed form).
  DofVector least_norm(const Wrench& target) const { return P_ * target; }
  // Hover: total force weight * up_body, zero torque.
  Wrench hover_wrench(const Eigen::Vector3d& up_body, double weight) const;
  bool within_limits(const DofVector& w, double tol = 1e-9) const;

  // Solves for a target wrench. Auto: the closed form when it satisfies the
  // limits (it is then optimal), Ipopt otherwise. ClosedForm: the paper's
  // unbounded problem, limits ignored. Ipopt: Ipopt always.
  HoverResult solve(const Wrench& target, HoverSolver solver = HoverSolver::Auto,
                    const DofVector* warm_start = nullptr) const;

 private:
  const WrenchMap* map_;
  HoverLimits limits_;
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

}  // namespace momav
