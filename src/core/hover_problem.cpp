#include "core/hover_problem.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "core/hover_dual_newton.hpp"
#include "core/hover_minmax.hpp"

namespace momav::core {

const char* to_string(HoverStatus s) {
  switch (s) {
    case HoverStatus::Optimal: return "optimal";
    case HoverStatus::Infeasible: return "infeasible";
    case HoverStatus::SolverFailed: return "solver_failed";
  }
  return "?";
}

HoverProblem::HoverProblem(const WrenchMap& map, HoverLimits limits, HoverObjective objective,
                           MinMaxFastMethod minmax_method)
    : map_(&map), limits_(std::move(limits)), objective_(objective), minmax_method_(minmax_method) {
  const EffectivenessMatrix& A = map.matrix();  // fixed capacity: no heap allocation
  // P = A^T (A A^T)^-1; A has full row rank (validated airframe).
  const Eigen::Matrix<double, 6, 6> AAt = A * A.transpose();
  P_ = A.transpose() * AAt.ldlt().solve(Eigen::Matrix<double, 6, 6>::Identity());
}

Wrench HoverProblem::hover_wrench(const Eigen::Vector3d& up_body, double weight) const {
  Wrench t;
  t << weight * up_body, Eigen::Vector3d::Zero();
  return t;
}

bool HoverProblem::within_limits(const DofVector& w, double tol) const {
  const Airframe& af = map_->airframe();
  for (int i = 0; i < af.arm_count(); ++i) {
    const int o = map_->offset(i);
    if (af.arms[i].kind == ArmKind::Fixed) {
      if (limits_.push_only(i) && w(o) < -tol) return false;
      if (limits_.has_max_thrust() && std::abs(w(o)) > limits_.max_thrust(i) * (1 + tol) + tol) return false;
    } else if (limits_.has_max_thrust()) {
      if (std::hypot(w(o), w(o + 1)) > limits_.max_thrust(i) * (1 + tol) + tol) return false;
    }
  }
  return true;
}

HoverResult HoverProblem::solve(const Wrench& target, HoverSolver solver, const DofVector* warm_start) const {
  if (objective_ == HoverObjective::MinMax) {
    if (solver == HoverSolver::Ipopt) return solve_hover_minmax_ipopt(*map_, limits_, target, warm_start);
    return solve_hover_minmax_fast(*map_, solver == HoverSolver::ClosedForm ? HoverLimits{} : limits_, target,
                                   minmax_method_);
  }
  if (solver != HoverSolver::Ipopt) {
    HoverResult r;
    r.w = least_norm(target);
    if (solver == HoverSolver::ClosedForm || within_limits(r.w)) {
      r.status = HoverStatus::Optimal;
      r.thrust = map_->thrust_magnitudes(r.w);
      return r;
    }
    r = solve_hover_dual_newton(*map_, limits_, target);
    if (r.status != HoverStatus::SolverFailed) return r;
  }
  return solve_hover_ipopt(*map_, limits_, target, warm_start);
}

EfficiencyMetrics efficiency_metrics(const ArmVector& thrust, double weight) {
  EfficiencyMetrics m;
  m.X1 = weight / thrust.sum();
  m.X2 = weight / (double(thrust.size()) * thrust.maxCoeff());
  return m;
}

}  // namespace momav::core
