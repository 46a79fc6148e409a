#pragma once
// The paper's SQP control allocation (Section IV, Alg. 1): Newton steps on the
// first-order optimality conditions of flight/allocation/allocation_model.hpp's problem,
//   H [du; da; dl] = -K,  K = [O_u + G_u^T l; O_a + G_a^T l; G],
// step scaled by alpha = min(1, da_max / max|da|, du_max / max|du|), warm start
// from the previous solution, stop when |O - O_prev| / O < tol_O and
// ||G|| < tol_G, at most max_iter iterations. A failed solve (no convergence,
// NaN, a throttle outside [0, 1]) is answered by the pseudoinverse
// allocation; after max_fail consecutive failures the throttles are zero and
// the fault is latched until reset(). A set-point the motors cannot
// produce is first brought back inside (flight/allocation/wrench_limiter.hpp, torque
// kept first); the guarded variant answers a solve that runs out of
// iterations with its best valid iterate; and only non-finite values or an
// unproducible wrench count towards max_fail (a fallback to the exact
// pseudoinverse allocation of a producible wrench is valid and does not).
//
// settings.variant selects the iteration:
//   * Paper: Alg. 1 as written (full KKT matrix, PartialPivLU, alpha only);
//   * Guarded (default): the same fixed point, with the safeguards described
//     in docs/allocator.md (convexified per-arm Hessian blocks, an l1-merit
//     backtracking line search inside alpha, a Schur-complement solve).
#include <Eigen/LU>

#include "flight/allocation/allocation_model.hpp"
#include "flight/allocation/allocator.hpp"

namespace momav::flight {

class SqpAllocator final : public Allocator {
 public:
  SqpAllocator(const core::Airframe& airframe, const AllocatorSettings& settings = {});
  const AllocatorOutput& allocate(const AllocatorInput& in) override;
  void reset() override;
  void reset(const core::ArmVector& arm_angle_rad) override;
  const AllocatorOutput& last() const override { return out_; }
  const AllocatorStats& stats() const override { return stats_; }
  void set_failures(const core::ActuatorFailures& failures) override;
  const core::ActuatorFailures& failures() const override { return model_.failures(); }
  const char* name() const override {
    return model_.settings().variant == SqpVariant::Paper ? "sqp-paper" : "sqp";
  }
  const AllocationModel& model() const { return model_; }
  // Lagrange multipliers of the last solve (6).
  const Eigen::Matrix<double, 6, 1>& multipliers() const { return lambda_; }

  // Solves from the pseudoinverse start (no history: arm velocity terms zero
  // at the start), as `momav allocate` does. Same as reset() + allocate().
  const AllocatorOutput& solve_once(const AllocatorInput& in) {
    reset();
    return allocate(in);
  }
  // Makes (u, a) the previous solution (the next solve's start and arm
  // history), with least-squares multipliers; clears the fault latch but not
  // the counters. For validation and tests (e.g. perturbing a steady state).
  void warm_start(const core::ArmVector& throttle, const core::ArmVector& arm_angle_rad, double dt_s);

 private:
  using Kkt = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2 * core::kMaxArms + 6, 2 * core::kMaxArms + 6>;
  using KktVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2 * core::kMaxArms + 6, 1>;

  // One Newton direction at (u_, a_, lambda_); returns false on a singular system.
  bool direction_paper(const core::Wrench& t, double dt, core::ArmVector& du, core::ArmVector& da, Eigen::Matrix<double, 6, 1>& dl);
  bool direction_guarded(const core::Wrench& t, double dt, core::ArmVector& du, core::ArmVector& da,
                         Eigen::Matrix<double, 6, 1>& dl);
  void estimate_multipliers(double dt);
  bool restore_feasibility(const core::Wrench& t);
  void initialize_from_pinv(const core::Wrench& t);
  double merit(const core::ArmVector& u, const core::ArmVector& a, const core::Wrench& t, double dt, double rho) const;
  // The steps of allocate() (sqp_allocator.cpp).
  const AllocatorOutput& latched_fault_output();
  bool limit_setpoint_wrench(const AllocatorInput& in, core::Wrench& t);
  bool solve(const core::Wrench& t, double dt, int& iterations);
  bool iterate(const core::Wrench& t, double dt, int& iterations, bool& converged, double& best_O);
  double backtrack(const core::Wrench& t, double dt, const core::ArmVector& du, const core::ArmVector& da,
                   const Eigen::Matrix<double, 6, 1>& dl, double alpha);
  bool recover(const core::Wrench& t, double dt, bool finite, double best_O);
  void fall_back(const core::Wrench& t, double dt, bool input_ok, bool unproducible);
  const AllocatorOutput& publish(const core::Wrench& t, double dt, bool input_ok);

  AllocationModel model_;
  AllocatorOutput out_;
  AllocatorStats stats_;
  core::ArmVector u_, a_, a_prev_;
  Eigen::Matrix<double, 6, 1> lambda_ = Eigen::Matrix<double, 6, 1>::Zero();
  bool have_prev_ = false;      // a previous solution exists (warm start)
  bool have_history_ = false;   // a_prev_ holds angles to unwrap against
  bool fault_ = false;
  int consecutive_failures_ = 0;
  double rho_ = 0;  // l1 merit penalty parameter (guarded)
  double hover_force_N_ = 0;  // m g: the reference force of wrench limiting (flight/allocation/wrench_limiter.hpp)
  core::ArmVector u_start_, a_start_, u_best_, a_best_;  // start of the solve, best valid iterate
  Eigen::Matrix<double, 6, 1> lambda_best_ = Eigen::Matrix<double, 6, 1>::Zero();
  // Work space (members, so a solve allocates nothing).
  ObjectiveDerivatives od_;
  ArmJacobian Gu_, Ga_, Gua_, Gaa_;
  Kkt H_;
  KktVector K_, step_;
  Eigen::PartialPivLU<Kkt> lu_;
};

}  // namespace momav::flight
