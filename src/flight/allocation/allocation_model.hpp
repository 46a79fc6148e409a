#pragma once
// The paper's control-allocation problem for one airframe (Section IV,
// Eqs. O and G, appendix "Derivatives used in control allocation"), shared by
// the SQP and pseudoinverse allocators:
//   minimize O(u, a) = sum p_u(u_i) + sum p_v((a_i - a_prev,i) / dt)
//   subject to G(u, a) = sum_i u_i e_i(a_i) - t = 0,
// with t the desired body wrench and e_i(a) the wrench of arm i per unit
// throttle at arm angle a (thrust mu n_i(a), torque mu r_i x n_i + tau s_i n_i).
// e_i is built from core/wrench_map.hpp (drag torque on): its columns for the
// force coordinates along z_i and y_i = x_i x z_i, times mu, are E_zi and E_yi, and
//   e_i(a) = cos a E_zi + sin a E_yi,      de_i/da = -sin a E_zi + cos a E_yi,
//   d2e_i/da2 = -e_i  (the paper's x_i x (x_i x n_i) = -n_i).
// Penalties: p_u(u) = uw u^2 + upw (max(0, upl - u)^2 + max(0, u - uph)^2),
//            p_v(v) = aw v^2 + apw max(0, |v| - aph)^2.
// Fixed-capacity Eigen types; nothing here allocates.
#include <Eigen/Core>

#include "core/actuator_failures.hpp"
#include "core/airframe.hpp"
#include "core/wrench_map.hpp"
#include "flight/allocation/allocator_settings.hpp"

namespace momav::flight {

using ArmJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, core::kMaxArms>;  // 6 x N

struct ObjectiveDerivatives {
  double O = 0;
  core::ArmVector Ou, Oa, Ouu, Oaa;  // gradient and (diagonal) Hessian; O_ua = 0
};

class AllocationModel {
 public:
  // Throws InputError unless every arm rotates and the file gives the motor's
  // thrust and torque constants and every arm's spin.
  AllocationModel(const core::Airframe& airframe, const AllocatorSettings& settings);

  int arms() const { return n_; }
  double mu() const { return mu_; }
  const AllocatorSettings& settings() const { return settings_; }
  AllocatorSettings& settings() { return settings_; }
  const core::WrenchMap& wrench_map() const { return map_; }
  // Wrench per unit throttle along z_i and y_i (6-vectors).
  core::Wrench Ez(int i) const { return Ez_.col(i); }
  core::Wrench Ey(int i) const { return Ey_.col(i); }

  // Throttle and arm-velocity penalties and their first two derivatives.
  void throttle_penalty(double u, double& p, double& dp, double& ddp) const;
  void velocity_penalty(double v, double& p, double& dp, double& ddp) const;

  double objective(const core::ArmVector& u, const core::ArmVector& a, const core::ArmVector& a_prev, double dt) const;
  void objective_derivatives(const core::ArmVector& u, const core::ArmVector& a, const core::ArmVector& a_prev, double dt,
                             ObjectiveDerivatives& d) const;
  // Wrench of throttles u and angles a (body frame), and G = wrench - target.
  core::Wrench wrench(const core::ArmVector& u, const core::ArmVector& a) const;
  core::Wrench constraint(const core::ArmVector& u, const core::ArmVector& a, const core::Wrench& target) const {
    return wrench(u, a) - target;
  }
  // G_u and G_a (6 x N); optionally also dG_a/du and d2G/da2 columnwise
  // (the only nonzero second derivatives: both are "diagonal" per arm).
  void constraint_jacobian(const core::ArmVector& u, const core::ArmVector& a, ArmJacobian& Gu, ArmJacobian& Ga,
                           ArmJacobian* Gua = nullptr, ArmJacobian* Gaa = nullptr) const;

  // Least-norm (c, s) allocation (the pseudoinverse initializer): throttles
  // u = hypot(c, s) and angles atan2(s, c), unwrapped to lie within pi of
  // a_ref when given.
  void pseudoinverse(const core::Wrench& target, const core::ArmVector* a_ref, core::ArmVector& u, core::ArmVector& a) const;
  // The least-norm (c, s) solution itself, interleaved (c_0, s_0, c_1, ...):
  // linear in the wrench (flight/allocation/wrench_limiter.hpp uses that).
  core::DofVector least_norm_cs(const core::Wrench& target) const { return P_ * target; }

  // Failed actuators (core/actuator_failures.hpp), the allocator's view:
  // a failed motor's columns E_zi, E_yi are zero (its throttle has no
  // effect and no throttle band; the allocator holds it at 0); a jammed arm's
  // angle is fixed at its jam angle (G_a, G_ua, G_aa columns zero, e_i at the
  // jam angle whatever a_i says), its motor a push-only fixed thruster. The
  // pseudoinverse returns u = 0 and the reference angle for a failed motor,
  // u = max(0, c) and the jam angle for a jammed arm. Does not allocate.
  void set_failures(const core::ActuatorFailures& f);
  const core::ActuatorFailures& failures() const { return failures_; }
  bool motor_failed(int i) const { return failures_.motor_failed(i); }
  bool arm_jammed(int i) const { return failures_.jammed(i) && !failures_.motor_failed(i); }
  double jam_angle(int i) const { return failures_.jam_angle_rad[std::size_t(i)]; }

 private:
  void build_pseudoinverse();
  double angle(const core::ArmVector& a, int i) const { return arm_jammed(i) ? jam_angle(i) : a(i); }
  core::ActuatorFailures failures_;
  ArmJacobian Ez0_, Ey0_;  // intact columns
  const core::Airframe* airframe_;
  AllocatorSettings settings_;
  core::WrenchMap map_;
  int n_ = 0;
  double mu_ = 0;
  ArmJacobian Ez_, Ey_;
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, core::kMaxDof, 6> P_;  // pseudoinverse of [Ez Ey] (interleaved)
};

// a + 2 pi k closest to ref.
double unwrap_near(double a, double ref);

}  // namespace momav::flight
