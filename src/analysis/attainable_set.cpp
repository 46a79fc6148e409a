// The attainable wrench set as a zonotope in facet form (see attainable_set.hpp).
#include "analysis/attainable_set.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <unordered_set>
#include <string>
#include <numeric>
#include "core/rotation.hpp"
#include <stdexcept>
#include <tuple>

namespace momav::analysis {
using namespace momav::core;
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

struct ArmBounds {
  bool disk;
  int offset;
  double lo, hi;  // fixed arm interval; disk: hi = radius
};

std::vector<ArmBounds> arm_bounds(const WrenchMap& map, const HoverLimits& limits) {
  const Airframe& af = map.airframe();
  std::vector<ArmBounds> out;
  for (int i = 0; i < af.arm_count(); ++i) {
    const double c = limits.has_max_thrust() ? limits.max_thrust(i) : INFINITY;
    if (!std::isfinite(c) || !(c > 0))
      throw std::invalid_argument("attainable set needs a finite positive thrust limit on every arm");
    ArmBounds b;
    b.disk = af.arms[i].kind == ArmKind::Rotating;
    b.offset = map.offset(i);
    b.hi = c;
    b.lo = b.disk ? -c : (limits.push_only(i) ? 0.0 : -c);
    out.push_back(b);
  }
  return out;
}

// Force coordinates of the support point of W along n.
DofVector support_w(const WrenchMap& map, const std::vector<ArmBounds>& arms, const Vec6& n) {
  const DofVector v = map.matrix().transpose() * n;
  DofVector w = DofVector::Zero(map.dof());
  for (const ArmBounds& a : arms) {
    const int o = a.offset;
    if (a.disk) {
      const double nv = std::hypot(v(o), v(o + 1));
      if (nv > 0) w(o) = a.hi * v(o) / nv, w(o + 1) = a.hi * v(o + 1) / nv;
    } else {
      w(o) = v(o) >= 0 ? a.hi : a.lo;
    }
  }
  return w;
}

}  // namespace

double attainable_support(const WrenchMap& map, const HoverLimits& limits, const Vec6& n) {
  const auto arms = arm_bounds(map, limits);
  return n.dot(map.matrix() * support_w(map, arms, n));
}

AttainableSet compute_attainable_set(const WrenchMap& map, const HoverLimits& limits, const AttainableSetOptions& opt) {
  const auto arms = arm_bounds(map, limits);
  const auto& A = map.matrix();
  if (opt.polygon_sides < 4 || opt.polygon_sides % 2)
    throw std::invalid_argument("polygon_sides must be even and >= 4");
  const int m = opt.polygon_sides / 2;
  // Zonotope: centre + generators (half segments), grouped by arm.
  Vec6 centre = Vec6::Zero();
  std::vector<std::vector<Vec6>> gen(arms.size());
  bool all_fixed = true;
  for (std::size_t i = 0; i < arms.size(); ++i) {
    const ArmBounds& a = arms[i];
    if (a.disk) {
      all_fixed = false;
      // Regular 2m-gon inscribed in the disk of radius c = sum of m segments of
      // half length c sin(pi/2m) along the directions k pi/m + pi/2.
      const double half = a.hi * std::sin(kPi / (2.0 * m));
      for (int k = 0; k < m; ++k) {
        const double phi = kPi * k / m + kPi / 2;
        gen[i].push_back(half * (std::cos(phi) * A.col(a.offset) + std::sin(phi) * A.col(a.offset + 1)));
      }
    } else {
      centre += 0.5 * (a.lo + a.hi) * A.col(a.offset);
      gen[i].push_back(0.5 * (a.hi - a.lo) * A.col(a.offset));
    }
  }
  std::vector<Vec6> flat;
  for (const auto& g : gen) flat.insert(flat.end(), g.begin(), g.end());
  auto zono_support = [&](const Vec6& n) {
    double h = n.dot(centre);
    for (const auto& g : flat) h += std::abs(n.dot(g));
    return h;
  };

  AttainableSet out;
  out.generators = int(flat.size());
  out.exact = all_fixed;
  out.shrink = all_fixed ? 1.0 : std::cos(kPi / (2.0 * m));
  std::unordered_set<std::string> seen;
  double scale = 0;
  for (const auto& g : flat) scale = std::max(scale, g.norm());
  Eigen::Matrix<double, 6, 5> M;
  // Depth-first choice per arm: nothing, one generator, or (rotating) its plane.
  std::vector<int> pick;  // encoded columns: arm, generator (-1 = plane)
  std::function<void(std::size_t, int)> rec = [&](std::size_t arm, int cols) {
    if (cols == 5) {
      // Normal: orthogonal complement of the 5 columns (last column of Q of a
      // column-pivoting QR); rank < 5 spans no hyperplane.
      Eigen::ColPivHouseholderQR<Eigen::Matrix<double, 6, 5>> qr(M);
      qr.setThreshold(1e-10);
      if (qr.rank() < 5) return;
      Eigen::Matrix<double, 6, 6> Q = qr.householderQ();
      Vec6 n = Q.col(5);
      int big = 0;
      n.cwiseAbs().maxCoeff(&big);
      if (n(big) < 0) n = -n;
      std::string key(6 * sizeof(long long), '\0');
      for (int d = 0; d < 6; ++d) {
        const long long q = std::llround(n(d) * 1e9);
        std::memcpy(&key[d * sizeof(long long)], &q, sizeof q);
      }
      if (!seen.insert(key).second) return;
      for (const double sgn : {1.0, -1.0}) {
        const Vec6 nn = sgn * n;
        const double b = zono_support(nn);
        out.normal.push_back(nn);
        out.b.push_back(b);
        out.outer_b.push_back(std::max(b, nn.dot(A * support_w(map, arms, nn))));
      }
      return;
    }
    if (arm == arms.size()) return;
    // Not enough arms left to fill the columns?
    int room = 0;
    for (std::size_t j = arm; j < arms.size(); ++j) room += arms[j].disk ? 2 : 1;
    if (cols + room < 5) return;
    rec(arm + 1, cols);  // nothing from this arm
    for (std::size_t k = 0; k < gen[arm].size(); ++k) {
      M.col(cols) = gen[arm][k];
      rec(arm + 1, cols + 1);
    }
    if (arms[arm].disk && cols + 2 <= 5) {
      M.col(cols) = A.col(arms[arm].offset);
      M.col(cols + 1) = A.col(arms[arm].offset + 1);
      rec(arm + 1, cols + 2);
    }
  };
  (void)scale;
  rec(0, 0);
  if (out.normal.empty())
    throw std::invalid_argument("attainable wrench set is not full-dimensional (not fully actuated)");
  return out;
}

MarginEvaluator::MarginEvaluator(const AttainableSet& set, double force_norm)
    : n_(set.normal), b_(set.b), outer_b_(set.outer_b) {
  const std::size_t K = n_.size();
  inv_f_.resize(K);
  inv_m_.resize(K);
  for (std::size_t k = 0; k < K; ++k) {
    const double nf = n_[k].head<3>().norm(), nm = n_[k].tail<3>().norm();
    inv_f_[k] = nf > 1e-12 ? 1.0 / nf : 0.0;
    inv_m_[k] = nm > 1e-12 ? 1.0 / nm : 0.0;
  }
  auto build = [&](Sorted& s, const std::vector<double>& b, const std::vector<double>& inv) {
    std::vector<std::pair<double, int>> lb;
    for (std::size_t k = 0; k < K; ++k) {
      if (inv[k] == 0) continue;
      // n.p <= |n_F| |F| for hover points p = (F, 0) with |F| <= force_norm.
      lb.emplace_back((b[k] - n_[k].head<3>().norm() * force_norm) * inv[k], int(k));
    }
    std::sort(lb.begin(), lb.end());
    for (const auto& [l, k] : lb) s.lower.push_back(l), s.order.push_back(k);
  };
  build(force_in_, b_, inv_f_);
  build(force_out_, outer_b_, inv_f_);
  build(torque_in_, b_, inv_m_);
  build(torque_out_, outer_b_, inv_m_);
}

double MarginEvaluator::scan(const Sorted& s, const Vec6& p, const std::vector<double>& b, bool force,
                             bool& outside) const {
  const std::vector<double>& inv = force ? inv_f_ : inv_m_;
  double best = INFINITY;
  for (std::size_t j = 0; j < s.order.size(); ++j) {
    if (s.lower[j] >= best) break;
    const int k = s.order[j];
    const double slack = b[k] - n_[k].dot(p);
    if (slack < 0) outside = true;
    best = std::min(best, slack * inv[k]);
  }
  return best;
}

ControlMargins MarginEvaluator::evaluate(const Vec6& p, bool outer) const {
  ControlMargins m;
  bool out_in = false, out_outer = false;
  m.force = scan(force_in_, p, b_, true, out_in);
  m.torque = scan(torque_in_, p, b_, false, out_in);
  if (outer) {
    m.force_outer = scan(force_out_, p, outer_b_, true, out_outer);
    m.torque_outer = scan(torque_out_, p, outer_b_, false, out_outer);
  }
  m.inside = !out_in;
  if (out_in) m.force = m.torque = 0;
  if (out_outer) m.force_outer = m.torque_outer = 0;
  return m;
}

}  // namespace momav::analysis
