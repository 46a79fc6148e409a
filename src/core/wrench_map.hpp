#pragma once
// The actuator effectiveness of an airframe: what each actuator does to the
// body wrench (force; torque about the body origin). One place for this
// physics, used by the hover analysis, feasibility, sizing, the flight
// allocators and the simulator.
//
// Two views of the same map:
//  * linear, over "force coordinates" w: each arm's force is
//    f_i = sum_k w_ik b_ik with orthonormal b_ik (Arm::basis), so |f_i| = |w_i|;
//    the 6 x dof matrix A gives wrench = A w (body frame, N and Nm).
//  * actuator level, for rotating arms: throttle u_i in [0,1] and arm angle a_i,
//    f_i = mu u_i n_i(a_i), m_i = mu u_i (r_i x n_i) + tau s_i u_i n_i
//    (paper Eq. G), with first and second derivatives (paper appendix).
#include <Eigen/Core>

#include "core/airframe.hpp"

namespace momav::core {

using Wrench = Eigen::Matrix<double, 6, 1>;  // (force N; torque Nm), body frame
using DofVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
using ArmVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxArms, 1>;
using EffectivenessMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxDof>;

class WrenchMap {
 public:
  struct Options {
    // Include the propeller drag torque tau/mu * s_i * f_i. Needs the file's
    // torque and thrust constants and spin directions; ignored otherwise.
    bool drag_torque = false;
  };
  WrenchMap(const Airframe& airframe, Options options);

  const Airframe& airframe() const { return *airframe_; }
  int dof() const { return dof_; }
  int arms() const { return airframe_->arm_count(); }
  bool drag_torque() const { return drag_; }
  // A: wrench = A w.
  const EffectivenessMatrix& matrix() const { return A_; }
  // First force coordinate of arm i inside w.
  int offset(int arm) const { return offset_[arm]; }
  // Force vector (body) of arm i for force coordinates w.
  Eigen::Vector3d arm_force(const DofVector& w, int arm) const;
  // Thrust magnitudes |f_i| for force coordinates w.
  ArmVector thrust_magnitudes(const DofVector& w) const;
  Wrench wrench(const DofVector& w) const { return A_ * w; }
  // Drag torque per newton of thrust for arm i (Nm/N), 0 when not modelled.
  double drag_per_newton(int arm) const { return drag_ratio_[arm]; }

  // Actuator level (all arms rotating or fixed; fixed arms ignore a_i):
  // wrench for throttles u and arm angles a, using the file's mu and tau.
  Wrench actuator_wrench(const ArmVector& u, const ArmVector& a) const;

 private:
  const Airframe* airframe_;
  bool drag_;
  int dof_;
  EffectivenessMatrix A_;
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxArms, 1> offset_;
  ArmVector drag_ratio_;
};

}  // namespace momav::core
