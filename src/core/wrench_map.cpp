#include "core/wrench_map.hpp"

#include <cmath>

namespace momav::core {

WrenchMap::WrenchMap(const Airframe& airframe, Options options) : airframe_(&airframe) {
  const int n = airframe.arm_count();
  drag_ = options.drag_torque && airframe.motor.has_thrust() && airframe.motor.has_torque();
  dof_ = airframe.dof();
  A_.setZero(6, dof_);
  offset_.resize(n);
  drag_ratio_.setZero(n);
  int col = 0;
  for (int i = 0; i < n; ++i) {
    const Arm& arm = airframe.arms[i];
    offset_(i) = col;
    if (drag_ && arm.spin != 0)
      drag_ratio_(i) = arm.spin * airframe.motor.torque_constant_Nm / airframe.motor.thrust_constant_N;
    for (int k = 0; k < arm.dof(); ++k, ++col) {
      const Eigen::Vector3d b = arm.basis(k);
      A_.block<3, 1>(0, col) = b;
      A_.block<3, 1>(3, col) = arm.position_m.cross(b) + drag_ratio_(i) * b;
    }
  }
}

Eigen::Vector3d WrenchMap::arm_force(const DofVector& w, int i) const {
  const Arm& arm = airframe_->arms[i];
  Eigen::Vector3d f = w(offset_(i)) * arm.basis(0);
  if (arm.dof() == 2) f += w(offset_(i) + 1) * arm.basis(1);
  return f;
}

ArmVector WrenchMap::thrust_magnitudes(const DofVector& w) const {
  const int n = arms();
  ArmVector m(n);
  for (int i = 0; i < n; ++i) {
    const int o = offset_(i);
    m(i) = airframe_->arms[i].dof() == 2 ? std::hypot(w(o), w(o + 1)) : std::abs(w(o));
  }
  return m;
}

Wrench WrenchMap::actuator_wrench(const ArmVector& u, const ArmVector& a) const {
  Wrench wr = Wrench::Zero();
  const double mu = airframe_->motor.thrust_constant_N;
  for (int i = 0; i < arms(); ++i) {
    const Arm& arm = airframe_->arms[i];
    const Eigen::Vector3d n = arm.thrust_at_angle(a(i));
    const Eigen::Vector3d f = mu * u(i) * n;
    wr.head<3>() += f;
    wr.tail<3>() += arm.position_m.cross(f) + drag_ratio_(i) * f;
  }
  return wr;
}

}  // namespace momav::core
