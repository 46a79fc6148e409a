// Min-max hover allocation as a second-order cone program: primal-dual
// interior point with Nesterov-Todd scaling (see hover_minmax_socp.hpp).
//
// Conic form (after scaling the target to unit norm):
//   minimize c^T x  subject to  A x = b,  G x + sl = h,  sl in K,
//   x = (w, s), c = (0, 1), K a product of cones of dimension 1 (half line),
//   2 or 3 (second-order cone {x0 >= |x1|}); each cone touches the cap s and
//   the coordinates of one arm only:
//     rotating arm:   (s, w_i) in Q3            limit: (fmax_i, w_i) in Q3
//     fixed arm:      (s, w_i) in Q2            limit: (fmax_i, w_i) in Q2
//     push-only arm:  w_i >= 0, s - w_i >= 0    limit: fmax_i - w_i >= 0
//   dual: maximize -b^T y - h^T z  s.t.  c + A^T y + G^T z = 0, z in K.
// Every cone is stored padded to 3 components (the unused ones stay 0), so one
// set of formulas serves all three dimensions.
// Newton system: [H A^T; A 0], H = G^T W^-2 G is block diagonal in the arms
// plus the cap's row and column (an arrow); eliminating the arm blocks and the
// cap leaves K = sum_i A_i D_i^-1 A_i^T (6x6, Cholesky).
#include "core/hover_minmax_socp.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/hover_dual_newton.hpp"

namespace momav::core {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;
using V2 = Eigen::Vector2d;
using M2 = Eigen::Matrix2d;
using M32 = Eigen::Matrix<double, 3, 2>;
using M62 = Eigen::Matrix<double, 6, 2>;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxCones = 3 * kMaxArms;

struct Cone {
  int m = 1;     // 1: half line, 2 or 3: second-order cone
  int arm = 0;
  V3 gs = V3::Zero();      // G column of the cap
  M32 M = M32::Zero();     // G columns of the arm's coordinates
  V3 h = V3::Zero();
  V3 sl = V3::Zero(), z = V3::Zero();  // primal slack, dual
  // Nesterov-Todd scaling of (sl, z): W z = W^-1 sl = lam.
  M3 W = M3::Identity(), Winv = M3::Identity(), Theta = M3::Identity();  // Theta = W^-2
  V3 lam = V3::Zero();
  // Per-direction work.
  V3 rc = V3::Zero(), v = V3::Zero(), dsl = V3::Zero(), dz = V3::Zero();
};

struct Arm {
  int offset = 0, dof = 1;
  M62 A = M62::Zero();  // columns of the effectiveness matrix (second one 0 for a fixed arm)
  M2 D = M2::Zero(), Dinv = M2::Zero();
  V2 hs = V2::Zero();
  V2 rw = V2::Zero(), dw = V2::Zero();
};

double det(const V3& x) { return (x(0) - x.tail<2>().norm()) * (x(0) + x.tail<2>().norm()); }
// x o y (Jordan product of the second-order cone; reduces to x0 y0 on a half line).
V3 jprod(const V3& x, const V3& y) {
  V3 r;
  r(0) = x.dot(y);
  r.tail<2>() = x(0) * y.tail<2>() + y(0) * x.tail<2>();
  return r;
}
// u with x o u = r.
V3 jsolve(const V3& x, const V3& r) {
  const double d = det(x);
  V3 u;
  u(0) = (x(0) * r(0) - x.tail<2>().dot(r.tail<2>())) / d;
  u.tail<2>() = (r.tail<2>() - u(0) * x.tail<2>()) / x(0);
  return u;
}
// Largest step a with x + a d in the cone (x interior), +inf when unbounded.
double max_step(const V3& x, const V3& d, int m) {
  double a = kInf;
  if (d(0) < 0) a = -x(0) / d(0);
  if (m >= 2) {
    const double qa = d(0) * d(0) - d.tail<2>().squaredNorm();
    const double qb = x(0) * d(0) - x.tail<2>().dot(d.tail<2>());
    const double qc = det(x);
    const double disc = qb * qb - qa * qc;
    if (qa < 0 || (qb < 0 && disc >= 0)) {
      const double den = -qb + std::sqrt(std::max(0.0, disc));
      if (den > 0) a = std::min(a, qc / den);
    }
  }
  return a;
}
// Lowest "eigenvalue" of x in the cone (x0 - |x1|; x0 on a half line).
double cone_min(const V3& x, int m) { return m == 1 ? x(0) : x(0) - x.tail<2>().norm(); }

class Socp {
 public:
  Socp(const WrenchMap& map, const HoverLimits& limits, bool with_limits, double scale) : map_(map) {
    const Airframe& af = map.airframe();
    n_arms_ = af.arm_count();
    const EffectivenessMatrix& A = map.matrix();
    for (int i = 0; i < n_arms_; ++i) {
      Arm& a = arms_[std::size_t(i)];
      a.offset = map.offset(i);
      a.dof = af.arms[std::size_t(i)].dof();
      a.A.col(0) = A.col(a.offset);
      if (a.dof == 2) a.A.col(1) = A.col(a.offset + 1);
      const double fmax = with_limits && limits.has_max_thrust() ? limits.max_thrust(i) / scale : kInf;
      if (a.dof == 2 || !limits.push_only(i)) {
        Cone& c = add(i, a.dof + 1);
        c.gs(0) = -1;
        c.M(1, 0) = -1;
        if (a.dof == 2) c.M(2, 1) = -1;
        if (std::isfinite(fmax)) {
          Cone& l = add(i, a.dof + 1);
          l.h(0) = fmax;
          l.M(1, 0) = -1;
          if (a.dof == 2) l.M(2, 1) = -1;
        }
      } else {
        Cone& lo = add(i, 1);  // w >= 0
        lo.M(0, 0) = -1;
        Cone& up = add(i, 1);  // s - w >= 0
        up.gs(0) = -1;
        up.M(0, 0) = 1;
        if (std::isfinite(fmax)) {
          Cone& l = add(i, 1);  // fmax - w >= 0
          l.h(0) = fmax;
          l.M(0, 0) = 1;
        }
      }
    }
  }

  // b: unit-norm target. Returns convergence; fills the iterate.
  bool solve(const Vec6& b, const MinMaxSocpOptions& opt, int& iterations) {
    init(b);
    const double tol = opt.tolerance;
    const double hnorm = [&] {
      double s = 0;
      for (int k = 0; k < n_cones_; ++k) s += cones_[std::size_t(k)].h.squaredNorm();
      return std::sqrt(s);
    }();
    int stalls = 0;
    best_gap_ = kInf;
    for (int it = 0; it <= opt.max_iterations; ++it) {
      iterations = it;
      // Residuals: r_d = c + A^T y + G^T z, r_p = A w - b, r_c = G x + sl - h.
      double rd2 = 0, rc2 = 0, gap = 0, hz = 0;
      rds_ = 1.0;
      for (int i = 0; i < n_arms_; ++i) arms_[std::size_t(i)].rw = arms_[std::size_t(i)].A.transpose() * y_;
      for (int k = 0; k < n_cones_; ++k) {
        Cone& c = cones_[std::size_t(k)];
        Arm& a = arms_[std::size_t(c.arm)];
        rds_ += c.gs.dot(c.z);
        a.rw += c.M.transpose() * c.z;
        c.rc = c.gs * s_ + c.M * armw(a) + c.sl - c.h;
        rc2 += c.rc.squaredNorm();
        gap += c.sl.dot(c.z);
        hz += c.h.dot(c.z);
      }
      for (int i = 0; i < n_arms_; ++i) {
        Arm& a = arms_[std::size_t(i)];
        if (a.dof == 1) a.rw(1) = 0;
        rd2 += a.rw.squaredNorm();
      }
      rd2 += rds_ * rds_;
      Vec6 rp = -b;
      for (int i = 0; i < n_arms_; ++i) rp += arms_[std::size_t(i)].A * armw(arms_[std::size_t(i)]);
      const double pobj = s_, dobj = -b.dot(y_) - hz;
      pres_ = std::max(rp.norm(), std::sqrt(rc2) / (1 + hnorm));
      double zmax = 0;
      for (int k = 0; k < n_cones_; ++k) zmax = std::max(zmax, cones_[std::size_t(k)].z(0));
      dres_ = std::sqrt(rd2) / std::max({1.0, y_.lpNorm<Eigen::Infinity>(), zmax});
      gap_ = gap;
      dobj_ = dobj;
      const double rel_gap = std::max(gap, std::abs(pobj - dobj)) / std::max(pobj, 1e-12);
      if (pres_ <= tol && dres_ <= tol && rel_gap <= tol) return true;
      // Near the optimum the scaling gets ill-conditioned and the progress
      // stops at a relative gap of about 1e-8 (degenerate optima): keep the
      // best iterate and return it once two iterations bring no progress
      // (the caller certifies the cap by weak duality anyway).
      const bool usable = pres_ <= opt.stall_residual && dres_ <= opt.stall_residual;
      if (usable && rel_gap < best_gap_) {
        best_gap_ = rel_gap;
        best_s_ = s_, best_w_ = w_, best_y_ = y_, best_dobj_ = dobj;
        stalls = 0;
      } else if (best_gap_ <= opt.stall_gap && ++stalls >= 1) {
        break;
      }
      if (it == opt.max_iterations || !std::isfinite(gap) || !(s_ < 1e12)) break;
      const double mu = gap / n_cones_;
      // Scaling and the reduced system.
      for (int k = 0; k < n_cones_; ++k)
        if (!nt_scaling(cones_[std::size_t(k)])) return restore_best(opt);
      if (!factor()) return restore_best(opt);
      // Predictor (affine) direction: q = lam \ (-lam o lam) = -lam.
      for (int k = 0; k < n_cones_; ++k) q_[std::size_t(k)] = -cones_[std::size_t(k)].lam;
      direction(rp);
      const double aa = std::min(1.0, max_steps());
      double gap_a = 0;
      for (int k = 0; k < n_cones_; ++k) {
        const Cone& c = cones_[std::size_t(k)];
        gap_a += (c.sl + aa * c.dsl).dot(c.z + aa * c.dz);
      }
      double sigma = std::clamp(gap_a / gap, 0.0, 1.0);
      sigma = sigma * sigma * sigma;
      // Corrector: r = -lam o lam - (W^-1 dsl_a) o (W dz_a) + sigma mu e, q = lam \ r.
      for (int k = 0; k < n_cones_; ++k) {
        Cone& c = cones_[std::size_t(k)];
        V3 r = -jprod(c.lam, c.lam) - jprod(c.Winv * c.dsl, c.W * c.dz);
        r(0) += sigma * mu;
        q_[std::size_t(k)] = jsolve(c.lam, r);
      }
      direction(rp);
      const double a = std::min(1.0, 0.99 * max_steps());
      if (!(a > 1e-12)) break;
      s_ += a * ds_;
      for (int i = 0; i < n_arms_; ++i) {
        Arm& ar = arms_[std::size_t(i)];
        w_(ar.offset) += a * ar.dw(0);
        if (ar.dof == 2) w_(ar.offset + 1) += a * ar.dw(1);
      }
      y_ += a * dy_;
      for (int k = 0; k < n_cones_; ++k) {
        Cone& c = cones_[std::size_t(k)];
        c.sl += a * c.dsl;
        c.z += a * c.dz;
      }
    }
    return restore_best(opt);
  }

  bool restore_best(const MinMaxSocpOptions& opt) {
    if (!(best_gap_ <= opt.stall_gap)) return false;
    s_ = best_s_, w_ = best_w_, y_ = best_y_, dobj_ = best_dobj_;
    return true;
  }

  double cap() const { return s_; }
  double dual_objective() const { return dobj_; }
  const DofVector& w() const { return w_; }
  const Vec6& y() const { return y_; }

 private:
  Cone& add(int arm, int m) {
    Cone& c = cones_[std::size_t(n_cones_++)];
    c = Cone{};
    c.arm = arm;
    c.m = m;
    return c;
  }
  V2 armw(const Arm& a) const {
    return V2(w_(a.offset), a.dof == 2 ? w_(a.offset + 1) : 0.0);
  }

  void init(const Vec6& b) {
    const int n = map_.dof();
    w_.resize(n);
    // Least-norm allocation (meets A w = b), cap above its largest thrust.
    Mat6 AAt = Mat6::Zero();
    for (int i = 0; i < n_arms_; ++i) AAt.noalias() += arms_[std::size_t(i)].A * arms_[std::size_t(i)].A.transpose();
    AAt.diagonal().array() += 1e-12 * AAt.trace();
    const Vec6 l = AAt.ldlt().solve(b);
    double mx = 0;
    for (int i = 0; i < n_arms_; ++i) {
      const Arm& a = arms_[std::size_t(i)];
      const V2 wi = a.A.transpose() * l;
      w_(a.offset) = wi(0);
      if (a.dof == 2) w_(a.offset + 1) = wi(1);
      mx = std::max(mx, a.dof == 2 ? wi.norm() : std::abs(wi(0)));
    }
    if (!std::isfinite(mx)) {
      w_.setZero();
      mx = 1;
    }
    s_ = 1.5 * mx + 1e-2;
    y_.setZero();
    const double mu0 = s_ / std::max(1, n_cones_);
    for (int k = 0; k < n_cones_; ++k) {
      Cone& c = cones_[std::size_t(k)];
      c.sl = c.h - c.gs * s_ - c.M * armw(arms_[std::size_t(c.arm)]);
      const double margin = 0.1 * s_;
      const double lo = cone_min(c.sl, c.m);
      if (lo < margin) c.sl(0) += margin - lo;
      // Centred dual: z = mu0 sl^-1 (sl o z = mu0 e).
      V3 e = V3::Zero();
      e(0) = mu0;
      c.z = jsolve(c.sl, e);
    }
  }

  static bool nt_scaling(Cone& c) {
    const double ds = det(c.sl), dz = det(c.z);
    if (!(ds > 0) || !(dz > 0) || !(c.sl(0) > 0) || !(c.z(0) > 0)) return false;
    const V3 sb = c.sl / std::sqrt(ds), zb = c.z / std::sqrt(dz);
    const double gamma = std::sqrt(0.5 * (1 + sb.dot(zb)));
    V3 wb;
    wb(0) = (sb(0) + zb(0)) / (2 * gamma);
    wb.tail<2>() = (sb.tail<2>() - zb.tail<2>()) / (2 * gamma);
    const double eta = std::sqrt(std::sqrt(ds / dz));
    M3 Wb;
    Wb(0, 0) = wb(0);
    Wb.block<1, 2>(0, 1) = wb.tail<2>().transpose();
    Wb.block<2, 1>(1, 0) = wb.tail<2>();
    Wb.block<2, 2>(1, 1) = M2::Identity() + wb.tail<2>() * wb.tail<2>().transpose() / (1 + wb(0));
    if (c.m < 3) Wb.row(2).setZero(), Wb.col(2).setZero(), Wb(2, 2) = 1;
    if (c.m < 2) Wb.row(1).setZero(), Wb.col(1).setZero(), Wb(1, 1) = 1;
    const V3 J(1, -1, -1);
    M3 Wbi = J.asDiagonal() * Wb * J.asDiagonal();
    if (c.m < 3) Wbi(2, 2) = 1;
    if (c.m < 2) Wbi(1, 1) = 1;
    c.W = eta * Wb;
    c.Winv = Wbi / eta;
    c.Theta = c.Winv * c.Winv;
    c.lam = c.W * c.z;
    return c.lam.allFinite() && c.lam(0) > 0;
  }

  bool factor() {
    for (int i = 0; i < n_arms_; ++i) {
      Arm& a = arms_[std::size_t(i)];
      a.D.setZero();
      a.hs.setZero();
    }
    hss_ = 0;
    for (int k = 0; k < n_cones_; ++k) {
      const Cone& c = cones_[std::size_t(k)];
      Arm& a = arms_[std::size_t(c.arm)];
      const M32 TM = c.Theta * c.M;
      a.D.noalias() += c.M.transpose() * TM;
      a.hs.noalias() += TM.transpose() * c.gs;
      hss_ += c.gs.dot(c.Theta * c.gs);
    }
    K_.setZero();
    u_.setZero();
    alpha_ = hss_;
    for (int i = 0; i < n_arms_; ++i) {
      Arm& a = arms_[std::size_t(i)];
      if (a.dof == 1) {
        if (!(a.D(0, 0) > 0)) return false;
        a.Dinv.setZero();
        a.Dinv(0, 0) = 1.0 / a.D(0, 0);
      } else {
        const double dt = a.D.determinant();
        if (!(dt > 0)) return false;
        a.Dinv << a.D(1, 1), -a.D(0, 1), -a.D(1, 0), a.D(0, 0);
        a.Dinv /= dt;
      }
      const M62 AD = a.A * a.Dinv;
      K_.noalias() += AD * a.A.transpose();
      u_.noalias() += AD * a.hs;
      alpha_ -= a.hs.dot(a.Dinv * a.hs);
    }
    const double reg = 1e-14 * K_.trace() + 1e-300;
    K_.diagonal().array() += reg;
    llt_.compute(K_);
    if (llt_.info() != Eigen::Success) return false;
    Kinv_u_ = llt_.solve(u_);
    denom_ = alpha_ + u_.dot(Kinv_u_);
    return std::isfinite(denom_) && denom_ > 0;
  }

  // Newton direction for the complementarity right-hand sides q_ (scaled).
  void direction(const Vec6& rp) {
    // rx = -r_d - G^T Theta (r_c + W q)
    double rxs = -rds_;
    for (int i = 0; i < n_arms_; ++i) {
      Arm& a = arms_[std::size_t(i)];
      a.dw = -a.rw;  // a.rw holds r_d's arm part
    }
    for (int k = 0; k < n_cones_; ++k) {
      Cone& c = cones_[std::size_t(k)];
      c.v = c.Theta * (c.rc + c.W * q_[std::size_t(k)]);
      Arm& a = arms_[std::size_t(c.arm)];
      a.dw -= c.M.transpose() * c.v;
      rxs -= c.gs.dot(c.v);
    }
    // Reduce: rho2 = rxs - sum hs^T D^-1 rx_w, rho3 = -rp - sum A_i D^-1 rx_w.
    double rho2 = rxs;
    Vec6 rho3 = -rp;
    for (int i = 0; i < n_arms_; ++i) {
      Arm& a = arms_[std::size_t(i)];
      if (a.dof == 1) a.dw(1) = 0;
      const V2 Drw = a.Dinv * a.dw;
      rho2 -= a.hs.dot(Drw);
      rho3.noalias() -= a.A * Drw;
    }
    const Vec6 Kr = llt_.solve(rho3);
    ds_ = (rho2 - u_.dot(Kr)) / denom_;
    dy_ = -(Kr + Kinv_u_ * ds_);
    for (int i = 0; i < n_arms_; ++i) {
      Arm& a = arms_[std::size_t(i)];
      a.dw = a.Dinv * (a.dw - a.hs * ds_ - a.A.transpose() * dy_);
      if (a.dof == 1) a.dw(1) = 0;
    }
    for (int k = 0; k < n_cones_; ++k) {
      Cone& c = cones_[std::size_t(k)];
      const V3 Gdx = c.gs * ds_ + c.M * arms_[std::size_t(c.arm)].dw;
      c.dz = c.Theta * Gdx + c.v;
      c.dsl = -c.rc - Gdx;
    }
  }

  double max_steps() const {
    double a = kInf;
    for (int k = 0; k < n_cones_; ++k) {
      const Cone& c = cones_[std::size_t(k)];
      a = std::min(a, max_step(c.lam, c.Winv * c.dsl, c.m));
      a = std::min(a, max_step(c.lam, c.W * c.dz, c.m));
    }
    return a;
  }

  const WrenchMap& map_;
  int n_arms_ = 0, n_cones_ = 0;
  std::array<Arm, kMaxArms> arms_{};
  std::array<Cone, kMaxCones> cones_{};
  std::array<V3, kMaxCones> q_{};
  DofVector w_;
  double s_ = 0;
  Vec6 y_ = Vec6::Zero();
  double rds_ = 0;
  double hss_ = 0, alpha_ = 0, denom_ = 0;
  Mat6 K_;
  Vec6 u_, Kinv_u_;
  Eigen::LLT<Mat6> llt_;
  double ds_ = 0;
  Vec6 dy_ = Vec6::Zero();
  double pres_ = 0, dres_ = 0, gap_ = 0, dobj_ = 0;
  double best_gap_ = kInf, best_s_ = 0, best_dobj_ = 0;
  DofVector best_w_;
  Vec6 best_y_ = Vec6::Zero();
};

std::atomic<long long> g_socp{0}, g_bisection{0}, g_ipopt{0};

}  // namespace

// Weak-duality lower bound on the min-max cap: for any allocation A w = t,
//   lambda^T t = sum_i (A_i^T lambda)^T w_i <= max_i |w_i| * sigma(lambda),
// sigma(lambda) = sum_i max over the unit set of arm i of (A_i^T lambda)^T w_i
// (|A_i^T lambda| for a rotating arm, |a_i^T lambda| for a fixed one,
// max(0, a_i^T lambda) when it pushes only). Per-arm limits only shrink the
// sets, so the bound holds with them too. Any lambda gives one; the duals of
// the capped problems near the optimum give tight ones.
double minmax_cap_lower_bound(const WrenchMap& map, const HoverLimits& limits, const Wrench& t,
                              const Eigen::Matrix<double, 6, 1>& lambda) {
  if (!lambda.allFinite()) return 0.0;
  const double lt = lambda.dot(t);
  if (!(lt > 0)) return 0.0;
  const DofVector v = map.matrix().transpose() * lambda;
  const Airframe& af = map.airframe();
  double s = 0;
  for (int i = 0; i < af.arm_count(); ++i) {
    const int o = map.offset(i);
    if (af.arms[std::size_t(i)].kind == ArmKind::Rotating) s += std::hypot(v(o), v(o + 1));
    else s += limits.push_only(i) ? std::max(0.0, v(o)) : std::abs(v(o));
  }
  return s > 0 ? lt / s : kInf;
}

MinMaxCapResult solve_minmax_cap_socp(const WrenchMap& map, const HoverLimits& limits, const Wrench& target,
                                      const MinMaxSocpOptions& opt) {
  MinMaxCapResult r;
  const double scale = target.norm();
  if (map.dof() == 0 || !(scale > 0) || !std::isfinite(scale)) {
    r.converged = map.dof() > 0 && scale == 0;
    r.w = DofVector::Zero(map.dof());
    return r;
  }
  Socp p(map, limits, opt.with_limits, scale);
  r.converged = p.solve(target / scale, opt, r.iterations);
  r.cap = p.cap() * scale;
  r.dual_objective = p.dual_objective() * scale;
  r.w = p.w() * scale;
  r.lambda = -p.y();
  return r;
}

HoverResult solve_hover_minmax_socp(const WrenchMap& map, const HoverLimits& limits, const Wrench& target) {
  HoverResult r;
  r.status = HoverStatus::SolverFailed;
  if (map.dof() == 0) {
    r.status = HoverStatus::Infeasible;
    return r;
  }
  MinMaxSocpOptions o;
  o.with_limits = false;
  MinMaxCapResult s = solve_minmax_cap_socp(map, limits, target, o);
  int iterations = s.iterations;
  double min_limit = kInf;
  if (limits.has_max_thrust()) min_limit = limits.max_thrust.minCoeff();
  bool binding = false;
  DualNewtonOptions dn;
  dn.messages = false;
  if (!s.converged || s.cap > min_limit) {
    // Decide feasibility within the limits exactly as the least-squares path does.
    const HoverResult f = solve_hover_dual_newton(map, limits, target, dn);
    iterations += f.iterations;
    if (f.status == HoverStatus::Infeasible) {
      r.status = HoverStatus::Infeasible;
      r.iterations = iterations;
      return r;
    }
    if (!f.ok() || !s.converged) return r;  // not certified: the caller falls back
    binding = true;
    o.with_limits = true;
    s = solve_minmax_cap_socp(map, limits, target, o);
    iterations += s.iterations;
    if (!s.converged) return r;
  }
  // Stage 2: least norm with every |f_i| capped just above the optimum. The
  // capped problem degenerates as the cap approaches the optimum: dual Newton
  // converges reliably from 5e-8 above it (else once more from 1.5e-7). The
  // least-norm allocation moves like the square root of that distance (X1
  // within ~2e-4; a further solve at 1e-9 would cost a third more time).
  const double lb = binding ? s.dual_objective : minmax_cap_lower_bound(map, limits, target, s.lambda);
  const double base = std::max({s.cap, map.thrust_magnitudes(s.w).maxCoeff(), lb});
  Vec6 lam;
  for (const double delta : {5e-8, 1.5e-7}) {
    lam.setConstant(std::numeric_limits<double>::quiet_NaN());
    dn.cap = base * (1 + delta);
    HoverResult s2 = solve_hover_dual_newton(map, limits, target, dn, &lam);
    iterations += s2.iterations;
    if (!s2.ok()) continue;
    // Certificate: an exact allocation within kMinMaxSocpGap of the lower bound.
    if (!(s2.thrust.maxCoeff() <= lb * (1 + kMinMaxSocpGap))) break;
    r = std::move(s2);
    break;
  }
  r.iterations = iterations;
  return r;
}


MinMaxFastCounts minmax_fast_counts() {
  MinMaxFastCounts c;
  c.socp = g_socp.load(std::memory_order_relaxed);
  c.bisection_fallbacks = g_bisection.load(std::memory_order_relaxed);
  c.ipopt_fallbacks = g_ipopt.load(std::memory_order_relaxed);
  return c;
}
void reset_minmax_fast_counts() {
  g_socp.store(0);
  g_bisection.store(0);
  g_ipopt.store(0);
}
void count_minmax_fast(bool socp_certified, bool used_ipopt) {
  if (socp_certified) g_socp.fetch_add(1, std::memory_order_relaxed);
  else g_bisection.fetch_add(1, std::memory_order_relaxed);
  if (used_ipopt) g_ipopt.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace momav::core
