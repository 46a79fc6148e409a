#include "flight/allocation/thrust_curve_map.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "io/errors.hpp"

namespace momav::flight {

ThrustCurveMap::ThrustCurveMap(const std::function<double(double)>& thrust_ref, double reference_V,
                               double voltage_exponent, std::string name)
    : ref_V_(reference_V), a_(voltage_exponent), fallback_V_(reference_V), name_(std::move(name)) {
  const std::string who = "motor " + name_;
  if (!(reference_V > 0) || !std::isfinite(reference_V)) throw InputError(who, "voltage_V", "must be a positive number");
  if (!(voltage_exponent > 0 && voltage_exponent <= 3))
    throw InputError(who, "voltage_model.thrust_exponent", "must be in (0, 3]");
  const double x_max = std::pow(kMaxVoltageRatio, a_);
  dx_ = x_max / (kSamples - 1);
  T_[0] = 0;
  for (int k = 1; k < kSamples; ++k) {
    const double x = k * dx_;
    const double t = std::max(0.0, thrust_ref(x));
    if (!std::isfinite(t)) throw InputError(who, "table", fmt::format("thrust not finite at throttle {:.3f}", x));
    if (t < T_[k - 1])
      throw InputError(who, "table", fmt::format("thrust decreases at throttle {:.3f} (a thrust curve must not)", x));
    T_[k] = t;
  }
  first_positive_ = int(std::upper_bound(T_.begin(), T_.end(), 0.0) - T_.begin());
  if (first_positive_ >= kSamples || first_positive_ * dx_ >= 1.0)
    throw InputError(who, "table", "no thrust below full throttle at the stand voltage");
}

void ThrustCurveMap::set_fallback_V(double v) {
  if (!(v >= kMinVoltageRatio * ref_V_ && v <= kMaxVoltageRatio * ref_V_))
    throw InputError("motor " + name_, "fallback voltage",
                     fmt::format("{} V is outside {:.1f}..{:.1f} V (the curve's plausible range)", v,
                                 kMinVoltageRatio * ref_V_, kMaxVoltageRatio * ref_V_));
  fallback_V_ = v;
}

double ThrustCurveMap::supply_V(double v) const {
  return v >= kMinVoltageRatio * ref_V_ && v <= kMaxVoltageRatio * ref_V_ ? v : fallback_V_;
}

double ThrustCurveMap::scale(double v) const { return std::pow(supply_V(v) / ref_V_, a_); }

double ThrustCurveMap::ref_thrust(double x) const {
  if (!(x > 0)) return 0.0;
  const double f = x / dx_;
  const int k = std::min(int(f), kSamples - 2);
  const double t = std::min(f - k, 1.0);
  return T_[std::size_t(k)] + t * (T_[std::size_t(k) + 1] - T_[std::size_t(k)]);
}

double ThrustCurveMap::thrust_N(double u, double v) const {
  if (!(u > 0)) return 0.0;
  return ref_thrust(std::min(u, 1.0) * scale(v));
}

double ThrustCurveMap::throttle(double T, double v) const {
  if (!(T > 0)) return 0.0;  // also NaN
  const double s = scale(v);
  if (T >= ref_thrust(s)) return 1.0;
  // First sample at or above T: T_{k-1} < T <= T_k (k >= 1 since T_0 = 0 < T).
  const auto it = std::lower_bound(T_.begin() + first_positive_, T_.end(), T);
  const std::size_t k = std::size_t(it - T_.begin());
  const double x = (double(k) - 1.0 + (T - T_[k - 1]) / (T_[k] - T_[k - 1])) * dx_;
  return std::clamp(x / s, 0.0, 1.0);
}

double ThrustCurveMap::spin_throttle(double v) const {
  return std::min(1.0, (first_positive_ - 1) * dx_ / scale(v));
}

}  // namespace momav::flight
