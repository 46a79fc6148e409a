// Fast worst cases from closed forms and duality (see worst_case_fast.hpp).
#include "analysis/worst_case_fast.hpp"

#include <nlopt.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/rotation.hpp"
#include "io/interrupt.hpp"

namespace momav::analysis {
using namespace momav::core;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Vec3 = Eigen::Vector3d;
using ForceRows = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxDof, 3>;

// Point k of an n-point Fibonacci lattice on the unit sphere.
Vec3 fibonacci(int k, int n) {
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  const double z = 1.0 - (2.0 * k + 1.0) / n;
  const double s = std::sqrt(std::max(0.0, 1 - z * z));
  const double a = golden * k;
  return {s * std::cos(a), s * std::sin(a), z};
}

// Rows of the pseudoinverse that map the hover force (unit weight, zero torque) to w.
ForceRows force_rows(const WrenchMap& map) {
  const Eigen::MatrixXd A = map.matrix();
  const Eigen::Matrix<double, 6, 6> AAt = A * A.transpose();
  const Eigen::MatrixXd P = A.transpose() * AAt.ldlt().solve(Eigen::Matrix<double, 6, 6>::Identity());
  return P.leftCols<3>();
}

struct ArmBlock {
  int offset = 0, dof = 1;
};
std::vector<ArmBlock> arm_blocks(const WrenchMap& map) {
  std::vector<ArmBlock> b(map.arms());
  for (int i = 0; i < map.arms(); ++i) b[i] = {map.offset(i), map.airframe().arms[i].dof()};
  return b;
}

void fill_roll_pitch(WorstCaseResult& r) {
  double roll = 0, pitch = 0;
  roll_pitch_from_up(r.up_body, roll, pitch);
  r.roll_deg = rad2deg(roll);
  r.pitch_deg = rad2deg(pitch);
}

// Best distinct seeds (antipodes count as the same direction when `even`).
std::vector<Vec3> distinct_best(std::vector<std::pair<double, Vec3>> seeds, int count, bool even, double min_deg) {
  std::stable_sort(seeds.begin(), seeds.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec3> out;
  const double c = std::cos(deg2rad(min_deg));
  for (const auto& [v, u] : seeds) {
    if (int(out.size()) >= count) break;
    bool distinct = true;
    for (const auto& q : out) {
      const double d = q.dot(u);
      distinct = distinct && d < c && (!even || -d < c);
    }
    if (distinct) out.push_back(u);
  }
  return out;
}

// Nelder-Mead (NLopt) over a tangent-plane chart at `start`: minimizes f(u) for unit u.
template <class F>
void chart_polish(F& f, const Vec3& start, int evals) {
  struct Chart {
    F* f;
    Vec3 u0, e1, e2;
  } c{&f, start.normalized(), {}, {}};
  const Vec3 a = std::abs(c.u0.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  c.e1 = c.u0.cross(a).normalized();
  c.e2 = c.u0.cross(c.e1);
  nlopt::opt local(nlopt::LN_NELDERMEAD, 2);
  local.set_min_objective(
      [](unsigned, const double* x, double*, void* data) {
        Chart* ch = static_cast<Chart*>(data);
        return (*ch->f)(Vec3(ch->u0 + x[0] * ch->e1 + x[1] * ch->e2).normalized());
      },
      &c);
  local.set_lower_bounds({-0.6, -0.6});
  local.set_upper_bounds({0.6, 0.6});
  local.set_initial_step({0.03, 0.03});
  local.set_xtol_abs(1e-10);
  local.set_ftol_abs(1e-14);
  local.set_maxeval(evals);
  std::vector<double> x = {0, 0};
  double v = 0;
  try {
    local.optimize(x, v);
  } catch (const nlopt::roundoff_limited&) {
  } catch (const std::invalid_argument&) {
  }
}

// ---- least squares, X1: maximize S(u) = sum_i |B_i u| ----
WorstCaseResult ls_worst_X1(const WrenchMap& map, const FastWorstCaseOptions& opt) {
  const ForceRows B = force_rows(map);
  const auto blocks = arm_blocks(map);
  WorstCaseResult r;
  auto S = [&](const Vec3& u, Vec3* grad) {
    double s = 0;
    if (grad) grad->setZero();
    for (const auto& b : blocks) {
      const auto Bi = B.middleRows(b.offset, b.dof);
      const Eigen::Vector2d y = b.dof == 2 ? Eigen::Vector2d(Bi * u) : Eigen::Vector2d(Bi.row(0).dot(u), 0.0);
      const double n = y.norm();
      s += n;
      if (grad && n > 0) *grad += Bi.transpose() * y.head(b.dof) / n;
    }
    ++r.evaluations;
    return s;
  };
  const int n = opt.seeds > 0 ? opt.seeds : 800;
  std::vector<std::pair<double, Vec3>> seeds;
  seeds.reserve(n);
  double best = -1;
  Vec3 best_u = Vec3::UnitZ();
  for (int k = 0; k < n; ++k) {
    const Vec3 u = fibonacci(k, n);
    const double s = S(u, nullptr);
    seeds.emplace_back(-s, u);
    if (s > best) best = s, best_u = u;
  }
  r.grid_min = 1.0 / best;
  // S has many nearly equal local maxima (oct_fix: 0.63243 and 0.632426 in
  // different places): ascend from many distinct seeds, each finished by
  // Nelder-Mead (the ascent can stall where some B_i u = 0, a kink of S).
  auto negS = [&](const Vec3& u) {
    const double s = S(u, nullptr);
    if (s > best) best = s, best_u = u;
    return -s;
  };
  for (Vec3 u : distinct_best(seeds, std::max(opt.polish_starts, 12), true, 8.0)) {
    Vec3 g;
    double s = S(u, &g);
    for (int it = 0; it < 300 && g.norm() > 0; ++it) {
      const Vec3 un = g.normalized();
      Vec3 gn;
      const double sn = S(un, &gn);
      if (!(sn >= s)) break;  // monotone ascent (S convex, homogeneous); stop on rounding
      const double step = (un - u).norm();
      u = un, g = gn, s = sn;
      if (step < 1e-13) break;
    }
    if (s > best) best = s, best_u = u;
    chart_polish(negS, u, 150);
  }
  r.min = 1.0 / best;
  r.up_body = best_u.normalized();
  return r;
}

// ---- min-max, X2: min over unit v, mu of h(v, mu) = sum_i |F_i v + M_i mu| ----
struct MinmaxDual {
  Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxDof, 3> F, M;  // rows of A^T: force and torque parts
  std::vector<ArmBlock> blocks;
  explicit MinmaxDual(const WrenchMap& map) : blocks(arm_blocks(map)) {
    const EffectivenessMatrix& A = map.matrix();
    F = A.topRows<3>().transpose();
    M = A.bottomRows<3>().transpose();
  }
  // True (unsmoothed) value.
  double h(const Vec3& v, const Vec3& mu) const {
    const DofVector y = F * v + M * mu;
    double s = 0;
    for (const auto& b : blocks) s += y.segment(b.offset, b.dof).norm();
    return s;
  }
  // min_mu h(v, mu): Newton on the smoothed sum sqrt(|y_i|^2 + eps^2), eps -> 1e-10.
  double solve(const Vec3& v, Vec3& mu) const {
    const DofVector c = F * v;
    double eps = 1e-2;
    for (int stage = 0; stage < 5; ++stage, eps *= 1e-2) {
      const double e2 = eps * eps;
      auto value = [&](const Vec3& m) {
        const DofVector y = c + M * m;
        double s = 0;
        for (const auto& b : blocks) s += std::sqrt(y.segment(b.offset, b.dof).squaredNorm() + e2);
        return s;
      };
      double f = value(mu);
      for (int it = 0; it < 40; ++it) {
        const DofVector y = c + M * mu;
        Vec3 g = Vec3::Zero();
        Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
        for (const auto& b : blocks) {
          const auto yi = y.segment(b.offset, b.dof);
          const auto Mi = M.middleRows(b.offset, b.dof);
          const double s = std::sqrt(yi.squaredNorm() + e2);
          g += Mi.transpose() * yi / s;
          const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2, 1> yv = yi;
          Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2, 2> D =
              Eigen::MatrixXd::Identity(b.dof, b.dof) / s - yv * yv.transpose() / (s * s * s);
          H.noalias() += Mi.transpose() * D * Mi;
        }
        H.diagonal().array() += 1e-14 * std::max(1.0, H.trace());
        const Vec3 d = -H.ldlt().solve(g);
        if (!d.allFinite()) break;
        const double dec = -g.dot(d);  // Newton decrement^2
        double t = 1.0, fn = f;
        Vec3 cand = mu;
        for (int ls = 0; ls < 50; ++ls, t *= 0.5) {
          cand = mu + t * d;
          fn = value(cand);
          if (fn <= f - 1e-4 * t * dec) break;
        }
        if (!(fn < f)) break;
        mu = cand;
        f = fn;
        if (dec < 1e-24 * std::max(1.0, f)) break;
      }
    }
    return h(v, mu);
  }
};

// Runs the n independent pieces f(i, &out[i * width]) through opt.split, or in order here.
void run_pieces(const FastWorstCaseOptions& opt, int n, int width, const std::function<void(int, double*)>& f,
                std::vector<double>& out) {
  out.assign(std::size_t(std::max(0, n)) * std::size_t(width), 0.0);
  if (n <= 0) return;
  if (opt.split) {
    (*opt.split)(n, width, f, out);
  } else {
    for (int i = 0; i < n; ++i) f(i, &out[std::size_t(i) * std::size_t(width)]);
  }
}

WorstCaseResult minmax_worst_X2(const WrenchMap& map, const FastWorstCaseOptions& opt) {
  const MinmaxDual dual(map);
  const double N = map.arms();
  WorstCaseResult r;
  // phi(v) = min_mu h(v, mu) is a norm (convex), but its minimum over the sphere can
  // sit in a narrow dip that a design search will find and exploit if the seeds
  // miss it: a dense seed set (about 5 degrees apart), then Nelder-Mead.
  // Seeds and polish starts are independent pieces (opt.split), combined in
  // index order (the first of equal minima wins, as in one sequential pass).
  const int n = opt.seeds > 0 ? opt.seeds : 1600;  // h(-v,-mu) = h(v,mu): the upper half is enough
  std::vector<double> out;
  run_pieces(opt, n / 2, 1, [&](int k, double* o) {
    Vec3 mu = Vec3::Zero();
    o[0] = dual.solve(fibonacci(k, n), mu);
  }, out);
  std::vector<std::pair<double, Vec3>> seeds;
  double best = std::numeric_limits<double>::infinity();
  Vec3 best_v = Vec3::UnitZ();
  for (int k = 0; k < n / 2; ++k) {
    const Vec3 v = fibonacci(k, n);
    seeds.emplace_back(out[k], v);
    if (out[k] < best) best = out[k], best_v = v;
  }
  r.evaluations = n / 2;
  r.grid_min = best / N;
  const std::vector<Vec3> starts = distinct_best(seeds, std::max(opt.polish_starts, 8), true, 8.0);
  // Per start: best h, its v, evaluations.
  run_pieces(opt, int(starts.size()), 5, [&](int j, double* o) {
    Vec3 mu = Vec3::Zero(), bv = starts[j];
    double b = std::numeric_limits<double>::infinity();
    long count = 0;
    auto f = [&](const Vec3& v) {
      ++count;
      const double h = dual.solve(v, mu);
      if (h < b) b = h, bv = v;
      return h;
    };
    chart_polish(f, starts[j], opt.polish_evaluations);
    o[0] = b, o[1] = bv.x(), o[2] = bv.y(), o[3] = bv.z(), o[4] = double(count);
  }, out);
  for (std::size_t j = 0; j < starts.size(); ++j) {
    const double* o = &out[5 * j];
    if (o[0] < best) best = o[0], best_v = Vec3(o[1], o[2], o[3]);
    r.evaluations += long(o[4]);
  }
  r.min = best / N;
  r.up_body = best_v.normalized();
  return r;
}

// ---- anything else: seeded search over the per-orientation solver ----
WorstCaseResult seeded_search(const Airframe& af, const WrenchMap& map, const FastWorstCaseOptions& opt) {
  HoverLimits limits;
  limits.unidirectional = opt.unidirectional;
  const HoverProblem problem(map, limits, opt.objective, opt.minmax_method);
  const double sign = opt.maximize ? -1.0 : 1.0;
  // The metric at u, 0 where there is no allocation (cannot hover here: the worst case).
  auto value = [&](const Vec3& u, bool& failed) {
    if (io::interrupted()) throw nlopt::forced_stop();
    const HoverResult h = problem.solve(problem.hover_wrench(u, 1.0), HoverSolver::Auto);
    failed = !h.ok();
    if (failed) return 0.0;
    const EfficiencyMetrics m = efficiency_metrics(h.thrust, 1.0);
    return opt.metric == WorstMetric::X1 ? m.X1 : m.X2;
  };
  WorstCaseResult r;
  const bool expensive = opt.objective == HoverObjective::MinMax;
  const int n = opt.seeds > 0 ? opt.seeds : (expensive ? 120 : 400);
  // Seeds and polish starts are independent pieces (opt.split), combined in
  // index order: the first of equal extremes wins, as in one sequential pass.
  std::vector<double> out;
  try {
    run_pieces(opt, n, 2, [&](int k, double* o) {
      bool failed = false;
      o[0] = value(fibonacci(k, n), failed);
      o[1] = failed ? 1 : 0;
    }, out);
  } catch (const nlopt::forced_stop&) {
    io::throw_if_interrupted();
    throw;
  }
  std::vector<std::pair<double, Vec3>> seeds;
  seeds.reserve(n);
  for (int k = 0; k < n; ++k) {
    const Vec3 u = fibonacci(k, n);
    const double v = out[2 * k];
    if (k == 0 || sign * v < sign * r.min) r.min = v, r.up_body = u;
    r.failures += long(out[2 * k + 1]);
    seeds.emplace_back(sign * v, u);
  }
  r.evaluations = n;
  r.grid_min = r.min;
  // Where the seeds already found "cannot hover" (value 0) nothing is lower.
  if (!(r.min == 0 && !opt.maximize)) {
    const bool even = !opt.unidirectional;  // without bounds X(u) = X(-u)
    const std::vector<Vec3> starts = distinct_best(seeds, opt.polish_starts, even, 8.0);
    // Per start: found anything, best value, its u, evaluations, failures.
    run_pieces(opt, int(starts.size()), 7, [&](int j, double* o) {
      bool have = false;
      double b = 0;
      Vec3 bu = starts[j];
      long count = 0, failures = 0;
      auto f = [&](const Vec3& u) {
        ++count;
        bool failed = false;
        const double v = value(u, failed);
        failures += failed;
        if (!have || sign * v < sign * b) have = true, b = v, bu = u;
        return sign * v;
      };
      try {
        chart_polish(f, starts[j], expensive ? opt.polish_evaluations / 3 : opt.polish_evaluations);
      } catch (const nlopt::forced_stop&) {
      }
      io::throw_if_interrupted();
      o[0] = have ? 1 : 0, o[1] = b, o[2] = bu.x(), o[3] = bu.y(), o[4] = bu.z();
      o[5] = double(count), o[6] = double(failures);
    }, out);
    for (std::size_t j = 0; j < starts.size(); ++j) {
      const double* o = &out[7 * j];
      if (o[0] > 0.5 && sign * o[1] < sign * r.min) r.min = o[1], r.up_body = Vec3(o[2], o[3], o[4]);
      r.evaluations += long(o[5]);
      r.failures += long(o[6]);
    }
  }
  return r;
}

bool unbounded(const Airframe& af, const FastWorstCaseOptions& opt) {
  return !opt.unidirectional || af.all_rotating();
}

}  // namespace

bool fast_worst_case_splits(const FastWorstCaseOptions& opt) {
  const std::string m = fast_worst_case_method(opt);
  return m == "minmax-dual" || m == "seeded-search";
}

const char* fast_worst_case_method(const FastWorstCaseOptions& opt) {
  if (opt.maximize || opt.unidirectional) return "seeded-search";
  if (opt.objective == HoverObjective::LeastSquares)
    return opt.metric == WorstMetric::X2 ? "closed-form" : "sphere-ascent";
  return opt.metric == WorstMetric::X2 ? "minmax-dual" : "seeded-search";
}

double least_squares_worst_X2(const WrenchMap& map, Vec3* up) {
  const ForceRows B = force_rows(map);
  double smax = 0;
  Vec3 best = Vec3::UnitZ();
  for (const auto& b : arm_blocks(map)) {
    const auto Bi = B.middleRows(b.offset, b.dof);
    double s;
    Vec3 v;
    if (b.dof == 1) {
      s = Bi.row(0).norm();
      v = Bi.row(0).transpose() / std::max(s, 1e-300);
    } else {
      const Eigen::Matrix2d G = Bi * Bi.transpose();
      const double tr = G.trace(), det = G.determinant();
      const double lmax = 0.5 * (tr + std::sqrt(std::max(0.0, tr * tr - 4 * det)));
      s = std::sqrt(lmax);
      // Eigenvector of G for lmax (the better conditioned of the two formulas).
      Eigen::Vector2d e(G(0, 1), lmax - G(0, 0));
      const Eigen::Vector2d e2(lmax - G(1, 1), G(1, 0));
      if (e2.norm() > e.norm()) e = e2;
      if (e.norm() < 1e-300) e = Eigen::Vector2d(1, 0);
      v = (Bi.transpose() * e.normalized()).normalized();
    }
    if (s > smax) smax = s, best = v;
  }
  if (up) *up = best;
  return 1.0 / (double(map.arms()) * smax);
}

double minmax_dual_value(const WrenchMap& map, const Vec3& v, Vec3* mu) {
  const MinmaxDual dual(map);
  Vec3 m = mu ? *mu : Vec3::Zero();
  if (!m.allFinite()) m.setZero();
  const double h = dual.solve(v.normalized(), m);
  if (mu) *mu = m;
  return h;
}

WorstCaseResult fast_worst_case(const Airframe& af, const FastWorstCaseOptions& opt) {
  const WrenchMap map(af, WrenchMap::Options{false});
  WorstCaseResult r;
  const bool free = unbounded(af, opt) && !opt.maximize;
  if (free && opt.objective == HoverObjective::LeastSquares && opt.metric == WorstMetric::X2) {
    r.min = least_squares_worst_X2(map, &r.up_body);
    r.grid_min = r.min;
    r.evaluations = 1;
  } else if (free && opt.objective == HoverObjective::LeastSquares) {
    r = ls_worst_X1(map, opt);
  } else if (free && opt.metric == WorstMetric::X2) {
    r = minmax_worst_X2(map, opt);
  } else {
    r = seeded_search(af, map, opt);
  }
  fill_roll_pitch(r);
  return r;
}

}  // namespace momav::analysis
