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

double force_cone_half_angle(const Airframe& af, double margin) {
  double g = M_PI / 2;
  for (const Arm& arm : af.arms)
    if (arm.kind == ArmKind::Rotating) g = std::min(g, std::acos(std::min(1.0, std::abs(arm.rotation_axis.z()))));
  return std::max(5.0 * M_PI / 180.0, g - margin);
}

Eigen::Vector3d project_into_force_cone(const Eigen::Vector3d& F, const Eigen::Vector3d& up, const ForceCone& c) {
  const double th = c.half_angle_rad, tn = std::tan(th), fmin = std::max(0.0, c.min_lift_N);
  const double z = F.dot(up);
  const Eigen::Vector3d hv = F - z * up;
  const double h = hv.norm();
  if (z >= fmin && h <= tn * z) return F;
  const Eigen::Vector3d dir = h > 1e-12 ? Eigen::Vector3d(hv / h) : Eigen::Vector3d::Zero();
  // In the (h, z) half-plane C is bounded by the bottom edge z = f_min, h <= f_min tan(theta), and the
  // lateral ray from its corner along (sin theta, cos theta); the nearer of the two edges' closest points.
  const double h_bottom = std::min(h, fmin * tn);
  double best_h = h_bottom, best_z = fmin;
  double best_d = (h - h_bottom) * (h - h_bottom) + (z - fmin) * (z - fmin);
  const double t = h * std::sin(th) + z * std::cos(th);  // along the lateral ray's direction
  const double lh = t * std::sin(th), lz = t * std::cos(th);
  if (t > 0 && lz >= fmin) {
    const double d = (h - lh) * (h - lh) + (z - lz) * (z - lz);
    if (d < best_d) best_h = lh, best_z = lz, best_d = d;
  }
  return best_z * up + best_h * dir;
}

LimitedWrench limit_wrench(const AllocationModel& model, const Wrench& t_in, const Eigen::Vector3d& Fref, double u_max,
                           const ForceCone* cone) {
  const int n = model.arms();
  LimitedWrench r;
  Wrench t = t_in;
  if (cone && Fref.norm() > 0) {
    const Eigen::Vector3d F = t.head<3>();
    const Eigen::Vector3d Fc = project_into_force_cone(F, Fref.normalized(), *cone);
    if ((Fc - F).norm() > 1e-12 * (1 + F.norm())) {
      t.head<3>() = Fc;
      r.cone_projected = true;
    }
  }
  r.wrench = t;
  const DofVector xt = model.least_norm_cs(t);
  if (max_throttle(xt, n) <= u_max) return r;  // Inside (after the cone, if it projected)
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
