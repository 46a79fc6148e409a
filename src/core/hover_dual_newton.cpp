// Semismooth Newton on the dual of the bounded hover QP (see hover_dual_newton.hpp).
#include "core/hover_dual_newton.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

namespace momav::core {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct ArmSet {
  bool disk = false;     // rotating arm
  int offset = 0;
  double radius = kInf;  // disk radius
  double lo = -kInf, hi = kInf;  // fixed arm interval
};

struct Evaluation {
  double g = 0;          // dual value
  double support = 0;    // sum_i max_{C_i} v_i^T w_i (may be +inf)
  DofVector w;           // projection (primal candidate)
  Mat6 H;                // A J A^T
};

class Dual {
 public:
  // `big` replaces infinite bounds (a thrust no real allocation reaches), so
  // that infeasibility always has a finite certificate.
  Dual(const WrenchMap& map, const HoverLimits& limits, double cap, double big) : A_(map.matrix()) {
    const Airframe& af = map.airframe();
    n_sets_ = af.arm_count();
    max_objective_ = 0;
    for (int i = 0; i < af.arm_count(); ++i) {
      ArmSet& s = sets_[i];
      s.offset = map.offset(i);
      double c = limits.has_max_thrust() ? limits.max_thrust(i) : kInf;
      c = std::min({c, cap, big});
      if (af.arms[i].kind == ArmKind::Rotating) {
        s.disk = true;
        s.radius = c;
        max_objective_ += c * c;
      } else {
        s.hi = c;
        s.lo = limits.push_only(i) ? 0.0 : -c;
        max_objective_ += std::max(s.lo * s.lo, s.hi * s.hi);
      }
    }
  }

  double max_objective() const { return max_objective_; }

  void evaluate(const Vec6& lambda, const Wrench& t, Evaluation& e, bool need_hessian) const {
    const int n = int(A_.cols());
    const DofVector v = A_.transpose() * lambda;
    e.w.resize(n);
    e.g = lambda.dot(t);
    e.support = 0;
    // J is block diagonal (1x1 or 2x2 blocks); H = sum_i A_i J_i A_i^T.
    if (need_hessian) e.H.setZero();
    for (int k = 0; k < n_sets_; ++k) {
      const ArmSet& s = sets_[std::size_t(k)];
      const int o = s.offset;
      if (s.disk) {
        const Eigen::Vector2d y(0.5 * v(o), 0.5 * v(o + 1));
        const double ny = y.norm();
        Eigen::Vector2d w = y;
        Eigen::Matrix2d J = 0.5 * Eigen::Matrix2d::Identity();
        if (ny > s.radius) {
          w = (s.radius / ny) * y;
          const Eigen::Vector2d u = y / ny;
          J = 0.5 * (s.radius / ny) * (Eigen::Matrix2d::Identity() - u * u.transpose());
        }
        e.w(o) = w(0);
        e.w(o + 1) = w(1);
        e.g += w.squaredNorm() - 2.0 * y.dot(w);
        e.support += std::isfinite(s.radius) ? s.radius * 2.0 * ny : (ny > 0 ? kInf : 0.0);
        if (need_hessian) {
          const auto Ai = A_.middleCols<2>(o);
          e.H.noalias() += Ai * J * Ai.transpose();
        }
      } else {
        const double y = 0.5 * v(o);
        const double w = std::clamp(y, s.lo, s.hi);
        e.w(o) = w;
        e.g += w * w - 2.0 * y * w;
        const double vv = v(o);
        e.support += vv > 0 ? (std::isfinite(s.hi) ? vv * s.hi : kInf)
                            : (vv < 0 ? (std::isfinite(s.lo) ? vv * s.lo : kInf) : 0.0);
        if (need_hessian && y > s.lo && y < s.hi) {
          const auto a = A_.col(o);
          e.H.noalias() += 0.5 * a * a.transpose();
        }
      }
    }
  }

  const EffectivenessMatrix& A() const { return A_; }

 private:
  const EffectivenessMatrix& A_;
  std::array<ArmSet, kMaxArms> sets_{};  // fixed size: no heap allocation per solve
  int n_sets_ = 0;
  double max_objective_ = 0;
};

}  // namespace

HoverResult solve_hover_dual_newton(const WrenchMap& map, const HoverLimits& limits, const Wrench& target,
                                    const DualNewtonOptions& opt, Eigen::Matrix<double, 6, 1>* lambda_io) {
  HoverResult r;
  const Dual dual(map, limits, opt.cap, 1e6 * std::max(1.0, target.head<3>().norm()));
  const auto& A = dual.A();
  Vec6 lambda;
  if (lambda_io && lambda_io->allFinite()) {
    lambda = *lambda_io;
  } else {
    // Unconstrained optimum: w = A^T lambda / 2 = least-norm solution.
    const Mat6 AAt = A * A.transpose();
    lambda = 2.0 * AAt.ldlt().solve(target);
  }
  const double tol = opt.tolerance * std::max(1.0, target.norm());
  const double hscale = (A * A.transpose()).trace() / 6.0;
  const bool bounded = std::isfinite(dual.max_objective());
  Evaluation e, trial;
  dual.evaluate(lambda, target, e, true);
  for (int it = 0; it <= opt.max_iterations; ++it) {
    r.iterations = it;
    const Wrench res = target - A * e.w;
    if (res.norm() <= tol) {
      r.status = HoverStatus::Optimal;
      r.w = e.w;
      r.thrust = map.thrust_magnitudes(e.w);
      if (lambda_io) *lambda_io = lambda;
      return r;
    }
    // Weak duality: g(lambda) <= optimum <= max objective over the box when feasible.
    const double sep = lambda.dot(target) - e.support;
    if ((bounded && e.g > dual.max_objective() * (1 + 1e-9) + 1e-12) ||
        (std::isfinite(e.support) && sep > 1e-10 * lambda.norm() * std::max(1.0, target.norm()))) {
      r.status = HoverStatus::Infeasible;
      if (opt.certificate) *opt.certificate = lambda;
      if (opt.messages) r.message = "no allocation within the limits (dual certificate)";
      return r;
    }
    if (it == opt.max_iterations) break;
    Mat6 H = e.H;
    H.diagonal().array() += 1e-13 * hscale + 1e-300;
    Vec6 d = H.ldlt().solve(res);
    if (!d.allFinite()) d = res;
    const double slope = res.dot(d);
    double alpha = 1.0;
    bool moved = false;
    const Vec6 base = lambda;
    for (int ls = 0; ls < 60; ++ls, alpha *= 0.5) {
      const Vec6 cand = base + alpha * d;
      dual.evaluate(cand, target, trial, false);
      // Ascent of the dual, or (where g changes below rounding, close to the
      // optimum) a smaller residual.
      const double rnorm = (target - A * trial.w).norm();
      const bool ascent = trial.g >= e.g + 1e-4 * alpha * slope;
      const bool flat = trial.g >= e.g - 1e-13 * std::max(1.0, std::abs(e.g));
      if (ascent || (flat && rnorm <= (1 - 1e-4 * alpha) * res.norm())) {
        lambda = cand;
        moved = true;
        // Where the dual is flat in curvature (clamped arms) a full step can be
        // far too short: extrapolate while the dual keeps rising (this also
        // reaches the weak-duality certificate fast when it is unbounded).
        if (ls == 0) {
          double best = trial.g;
          for (int ex = 0; ex < 80; ++ex) {
            alpha *= 4.0;
            const Vec6 far = base + alpha * d;
            dual.evaluate(far, target, trial, false);
            if (!(trial.g > best + 1e-4 * alpha * slope)) break;
            best = trial.g;
            lambda = far;
          }
        }
        break;
      }
    }
    if (!moved) {
      // Gradient step fallback (numerically flat Newton direction).
      lambda += (1.0 / std::max(hscale, 1e-300)) * res;
    }
    dual.evaluate(lambda, target, e, true);
  }
  r.status = HoverStatus::SolverFailed;
  if (opt.messages) r.message = "dual Newton did not converge";
  return r;
}

}  // namespace momav::core
