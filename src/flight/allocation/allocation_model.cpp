// The paper's allocation problem: objective, constraint, derivatives
// (flight/allocation/allocation_model.hpp).
#include "flight/allocation/allocation_model.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/rotation.hpp"
#include "io/errors.hpp"

namespace momav::flight {
using namespace momav::core;
namespace {

const Airframe& checked(const Airframe& af) {
  for (int i = 0; i < af.arm_count(); ++i) {
    if (af.arms[i].kind != ArmKind::Rotating)
      throw InputError(af.source_file, fmt::format("arms[{}]", i), "the flight allocator needs rotating arms");
    if (af.arms[i].spin == 0)
      throw InputError(af.source_file, fmt::format("arms[{}].spin", i), "missing (needed by the flight allocator)");
  }
  if (!af.motor.has_thrust())
    throw InputError(af.source_file, "motor.thrust_constant_N", "missing (needed by the flight allocator)");
  if (!af.motor.has_torque())
    throw InputError(af.source_file, "motor.torque_constant_Nm", "missing (needed by the flight allocator)");
  if (af.arm_count() < 1 || af.arm_count() > kMaxArms)
    throw InputError(af.source_file, "arms", fmt::format("need 1..{} arms", kMaxArms));
  return af;
}

}  // namespace

double unwrap_near(double a, double ref) {
  const double two_pi = 2 * kPi;
  return a + two_pi * std::round((ref - a) / two_pi);
}

AllocationModel::AllocationModel(const Airframe& airframe, const AllocatorSettings& settings)
    : airframe_(&checked(airframe)), settings_(settings), map_(airframe, WrenchMap::Options{true}) {
  validate_allocator_settings(settings_, airframe.source_file);
  n_ = airframe.arm_count();
  mu_ = airframe.motor.thrust_constant_N;
  Ez_.resize(6, n_);
  Ey_.resize(6, n_);
  for (int i = 0; i < n_; ++i) {
    Ez_.col(i) = mu_ * map_.matrix().col(map_.offset(i));
    Ey_.col(i) = mu_ * map_.matrix().col(map_.offset(i) + 1);
  }
  Ez0_ = Ez_;
  Ey0_ = Ey_;
  build_pseudoinverse();
}

// Least norm over (c, s): target = M x with M = [..., Ez_i, Ey_i, ...]; a
// jammed arm has the single column e_i(jam angle). With failures the map
// may lose rank, so a tiny damping keeps the 6 x 6 solve regular.
void AllocationModel::build_pseudoinverse() {
  EffectivenessMatrix M(6, 2 * n_);
  for (int i = 0; i < n_; ++i) {
    if (arm_jammed(i)) {
      M.col(2 * i) = std::cos(jam_angle(i)) * Ez_.col(i) + std::sin(jam_angle(i)) * Ey_.col(i);
      M.col(2 * i + 1).setZero();
    } else {
      M.col(2 * i) = Ez_.col(i);
      M.col(2 * i + 1) = Ey_.col(i);
    }
  }
  Eigen::Matrix<double, 6, 6> MMt = M * M.transpose();
  if (failures_.any()) MMt.diagonal().array() += 1e-12 * MMt.trace();
  P_ = M.transpose() * MMt.ldlt().solve(Eigen::Matrix<double, 6, 6>::Identity());
}

void AllocationModel::set_failures(const ActuatorFailures& f) {
  failures_ = f;
  Ez_ = Ez0_;
  Ey_ = Ey0_;
  for (int i = 0; i < n_; ++i)
    if (f.motor_failed(i)) {
      Ez_.col(i).setZero();
      Ey_.col(i).setZero();
    }
  build_pseudoinverse();
}

void AllocationModel::throttle_penalty(double u, double& p, double& dp, double& ddp) const {
  const AllocatorSettings& s = settings_;
  p = s.uw * u * u;
  dp = 2 * s.uw * u;
  ddp = 2 * s.uw;
  if (s.lower_band_penalty && u < s.upl) {
    const double e = s.upl - u;
    p += s.upw * e * e;
    dp -= 2 * s.upw * e;
    ddp += 2 * s.upw;
  }
  if (u > s.uph) {
    const double e = u - s.uph;
    p += s.upw * e * e;
    dp += 2 * s.upw * e;
    ddp += 2 * s.upw;
  }
}

void AllocationModel::velocity_penalty(double v, double& p, double& dp, double& ddp) const {
  const AllocatorSettings& s = settings_;
  p = s.aw * v * v;
  dp = 2 * s.aw * v;
  ddp = 2 * s.aw;
  const double over = std::abs(v) - s.aph_rad_s;
  if (over > 0) {
    p += s.apw * over * over;
    dp += 2 * s.apw * over * (v > 0 ? 1.0 : -1.0);
    ddp += 2 * s.apw;
  }
}

double AllocationModel::objective(const ArmVector& u, const ArmVector& a, const ArmVector& a_prev,
                                  double dt) const {
  double O = 0, p, dp, ddp;
  for (int i = 0; i < n_; ++i) {
    if (motor_failed(i)) {
      O += settings_.uw * u(i) * u(i);
    } else {
      throttle_penalty(u(i), p, dp, ddp);
      O += p;
    }
    if (arm_jammed(i)) continue;
    velocity_penalty((a(i) - a_prev(i)) / dt, p, dp, ddp);
    O += p;
  }
  return O;
}

void AllocationModel::objective_derivatives(const ArmVector& u, const ArmVector& a, const ArmVector& a_prev,
                                            double dt, ObjectiveDerivatives& d) const {
  d.Ou.resize(n_);
  d.Oa.resize(n_);
  d.Ouu.resize(n_);
  d.Oaa.resize(n_);
  d.O = 0;
  double p, dp, ddp;
  for (int i = 0; i < n_; ++i) {
    if (motor_failed(i)) {  // no band: the throttle rests at 0
      p = settings_.uw * u(i) * u(i), dp = 2 * settings_.uw * u(i), ddp = 2 * settings_.uw;
    } else {
      throttle_penalty(u(i), p, dp, ddp);
    }
    d.O += p;
    d.Ou(i) = dp;
    d.Ouu(i) = ddp;
    if (arm_jammed(i)) {  // fixed angle: no gradient, unit curvature keeps the KKT matrix regular
      d.Oa(i) = 0;
      d.Oaa(i) = 1.0;
      continue;
    }
    velocity_penalty((a(i) - a_prev(i)) / dt, p, dp, ddp);
    d.O += p;
    d.Oa(i) = dp / dt;
    d.Oaa(i) = ddp / (dt * dt);
  }
}

Wrench AllocationModel::wrench(const ArmVector& u, const ArmVector& a) const {
  Wrench w = Wrench::Zero();
  for (int i = 0; i < n_; ++i) {
    const double ai = angle(a, i);
    w += u(i) * (std::cos(ai) * Ez_.col(i) + std::sin(ai) * Ey_.col(i));
  }
  return w;
}

void AllocationModel::constraint_jacobian(const ArmVector& u, const ArmVector& a, ArmJacobian& Gu,
                                          ArmJacobian& Ga, ArmJacobian* Gua, ArmJacobian* Gaa) const {
  Gu.resize(6, n_);
  Ga.resize(6, n_);
  if (Gua) Gua->resize(6, n_);
  if (Gaa) Gaa->resize(6, n_);
  for (int i = 0; i < n_; ++i) {
    const double ai = angle(a, i);
    const double c = std::cos(ai), s = std::sin(ai);
    const Wrench e = c * Ez_.col(i) + s * Ey_.col(i);
    const Wrench de = -s * Ez_.col(i) + c * Ey_.col(i);
    Gu.col(i) = e;
    if (arm_jammed(i)) {
      Ga.col(i).setZero();
      if (Gua) Gua->col(i).setZero();
      if (Gaa) Gaa->col(i).setZero();
      continue;
    }
    Ga.col(i) = u(i) * de;
    if (Gua) Gua->col(i) = de;
    if (Gaa) Gaa->col(i) = -u(i) * e;
  }
}

void AllocationModel::pseudoinverse(const Wrench& target, const ArmVector* a_ref, ArmVector& u,
                                    ArmVector& a) const {
  const DofVector x = P_ * target;
  u.resize(n_);
  a.resize(n_);
  for (int i = 0; i < n_; ++i) {
    if (motor_failed(i)) {
      u(i) = 0;
      a(i) = a_ref ? (*a_ref)(i) : (arm_jammed(i) ? jam_angle(i) : 0.0);
      continue;
    }
    if (arm_jammed(i)) {
      u(i) = std::max(0.0, x(2 * i));
      a(i) = jam_angle(i);
      continue;
    }
    u(i) = std::hypot(x(2 * i), x(2 * i + 1));
    const double ang = std::atan2(x(2 * i + 1), x(2 * i));
    a(i) = a_ref ? unwrap_near(ang, (*a_ref)(i)) : ang;
  }
}

}  // namespace momav::flight
