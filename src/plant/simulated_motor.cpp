#include "plant/simulated_motor.hpp"

#include "sizing/motor_model.hpp"

#include <algorithm>
#include <cmath>

namespace momav::plant {

void SimulatedMotor::step(double u, double dt) {
  u = std::isfinite(u) && !failed_ ? std::clamp(u, 0.0, 1.0) : 0.0;
  if (p_.time_constant_s <= 0) {
    u_eff_ = u;
  } else {
    u_eff_ += (u - u_eff_) * (1.0 - std::exp(-dt / p_.time_constant_s));
  }
}

void SimulatedMotor::set_supply_V(double v) {
  if (!p_.fitted || !(v > 0) || !std::isfinite(v)) return;
  supply_scale_ = std::pow(v / p_.fitted->voltage_V(), p_.fitted->voltage_dependence().thrust_exponent);
}

double SimulatedMotor::thrust_N() const {
  if (p_.fitted) return u_eff_ > 0 ? std::max(0.0, p_.fitted->thrust_extrapolated(u_eff_ * supply_scale_)) : 0.0;
  return p_.thrust_constant_N * u_eff_;
}

double SimulatedMotor::torque_Nm() const {
  return p_.thrust_constant_N > 0 ? thrust_N() * p_.torque_constant_Nm / p_.thrust_constant_N : 0.0;
}

double SimulatedMotor::current_A() const {
  if (p_.fitted) {
    const double T = thrust_N();
    return T > 0 ? std::max(0.0, p_.fitted->current_extrapolated(T)) : 0.0;
  }
  return p_.current_at_full_A * std::pow(std::max(u_eff_, 0.0), 1.5);
}

double SimulatedMotor::rpm() const {
  const double full = p_.fitted ? p_.fitted->thrust_constant_N() : p_.thrust_constant_N;
  return full > 0 ? p_.rpm_at_full * std::sqrt(std::max(thrust_N(), 0.0) / full) : 0.0;
}

}  // namespace momav::plant
