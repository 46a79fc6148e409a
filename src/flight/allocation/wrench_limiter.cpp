// Wrench set-point limiting (flight/allocation/wrench_limiter.hpp).
#include "flight/allocation/wrench_limiter.hpp"

#include <algorithm>
#include <cmath>

namespace momav::flight {
using namespace momav::core;

const char* to_string(WrenchLimit l) {
  switch (l) {
    case WrenchLimit::Inside: return "inside";
    case WrenchLimit::ForceScaled: return "force_scaled";
    case WrenchLimit::TorqueScaled: return "torque_scaled";
    case WrenchLimit::Unproducible: return "unproducible";
  }
  return "?";
}

namespace {
double max_throttle(const DofVector& x, int n) {
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::hypot(x(2 * i), x(2 * i + 1)));
  return m;
}
}  // namespace

double largest_inside_scale(const DofVector& x0, const DofVector& x1, int n, double u_max) {
  double k = 1.0;
  const double u2 = u_max * u_max;
  for (int i = 0; i < n; ++i) {
    const double ax = x0(2 * i), ay = x0(2 * i + 1);
    const double dx = x1(2 * i) - ax, dy = x1(2 * i + 1) - ay;
    const double dd = dx * dx + dy * dy;
    if (dd <= 0) continue;
    const double ad = ax * dx + ay * dy;
    const double c = std::min(0.0, ax * ax + ay * ay - u2);  // <= 0: x0 inside
    // |a + k d|^2 = u^2: dd k^2 + 2 ad k + c = 0, the root >= 0.
    const double disc = std::max(0.0, ad * ad - dd * c);
    const double root = (-ad + std::sqrt(disc)) / dd;
    k = std::min(k, std::max(0.0, root));
  }
  // A hair inside, so rounding never puts a throttle above u_max.
  return k >= 1.0 ? 1.0 : std::max(0.0, k * (1.0 - 1e-9));
}

LimitedWrench limit_wrench(const AllocationModel& model, const Wrench& t, const Eigen::Vector3d& Fref, double u_max) {
  const int n = model.arms();
  LimitedWrench r;
  r.wrench = t;
  const DofVector xt = model.least_norm_cs(t);
  if (max_throttle(xt, n) <= u_max) return r;
  Wrench wm;  // (F_ref, M)
  wm << Fref, t.tail<3>();
  const DofVector xm = model.least_norm_cs(wm);
  if (max_throttle(xm, n) <= u_max) {
    r.scale = largest_inside_scale(xm, xt, n, u_max);
    r.wrench = wm + r.scale * (t - wm);
    r.limit = WrenchLimit::ForceScaled;
    return r;
  }
  Wrench wr;  // (F_ref, 0)
  wr << Fref, Eigen::Vector3d::Zero();
  const DofVector xr = model.least_norm_cs(wr);
  if (max_throttle(xr, n) <= u_max) {
    r.scale = largest_inside_scale(xr, xm, n, u_max);
    r.wrench = wr + r.scale * (wm - wr);
    r.limit = WrenchLimit::TorqueScaled;
    return r;
  }
  const DofVector x0 = DofVector::Zero(2 * n);
  r.scale = largest_inside_scale(x0, xt, n, u_max);
  r.wrench = r.scale * t;
  r.limit = WrenchLimit::Unproducible;
  return r;
}

}  // namespace momav::flight
