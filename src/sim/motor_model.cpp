#include "sim/motor_model.hpp"

#include <algorithm>
#include <cmath>

namespace momav::sim {

void MotorModel::step(double u, double dt) {
  u = std::isfinite(u) ? std::clamp(u, 0.0, 1.0) : 0.0;
  if (p_.time_constant_s <= 0) {
    u_eff_ = u;
  } else {
    u_eff_ += (u - u_eff_) * (1.0 - std::exp(-dt / p_.time_constant_s));
  }
}

double MotorModel::current_A() const { return p_.current_at_full_A * std::pow(std::max(u_eff_, 0.0), 1.5); }
double MotorModel::rpm() const { return p_.rpm_at_full * std::sqrt(std::max(u_eff_, 0.0)); }

}  // namespace momav::sim
