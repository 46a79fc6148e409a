#include "analysis/attainable_hull_cgal.hpp"

#include <CGAL/Cartesian_d.h>
#include <CGAL/Convex_hull_d.h>
#include <CGAL/Gmpq.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace momav::analysis {
using namespace momav::core;
namespace {
using K = CGAL::Cartesian_d<CGAL::Gmpq>;
using Hull = CGAL::Convex_hull_d<K>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
}  // namespace

namespace {
using QPoint = std::array<CGAL::Gmpq, 6>;

HullFacets hull_of(const std::vector<QPoint>& points) {
  Hull hull(6);
  for (const QPoint& p : points) hull.insert(K::Point_d(6, p.begin(), p.end()));
  if (hull.current_dimension() != 6) throw std::invalid_argument("points do not span 6 dimensions");
  HullFacets out;
  struct Plane {
    Vec6 n;
    double b;
  };
  std::vector<Plane> planes;
  for (auto f = hull.facets_begin(); f != hull.facets_end(); ++f) {
    ++out.simplices;
    const K::Hyperplane_d h = hull.hyperplane_supporting(f);
    // h: sum_i a_i x_i + a_6 = 0, the hull on its negative side.
    Vec6 a;
    for (int i = 0; i < 6; ++i) a(i) = CGAL::to_double(h.coefficient(i));
    const double a6 = CGAL::to_double(h.coefficient(6));
    const double len = a.norm();
    planes.push_back({a / len, -a6 / len});
  }
  // Merge the simplices of one facet (coplanar: equal normals and offsets).
  std::sort(planes.begin(), planes.end(), [](const Plane& x, const Plane& y) {
    for (int i = 0; i < 6; ++i)
      if (std::abs(x.n(i) - y.n(i)) > 1e-9) return x.n(i) < y.n(i);
    return x.b < y.b - 1e-9;
  });
  for (const Plane& p : planes) {
    if (!out.normal.empty() && (out.normal.back() - p.n).cwiseAbs().maxCoeff() <= 1e-9 &&
        std::abs(out.b.back() - p.b) <= 1e-9)
      continue;
    out.normal.push_back(p.n);
    out.b.push_back(p.b);
  }
  return out;
}
}  // namespace

HullFacets cgal_hull_6d(const std::vector<Vec6>& points) {
  std::vector<QPoint> q;
  q.reserve(points.size());
  for (const Vec6& p : points) {
    QPoint e;
    for (int i = 0; i < 6; ++i) e[i] = CGAL::Gmpq(p(i));  // exact conversion of the doubles
    q.push_back(e);
  }
  return hull_of(q);
}

HullFacets cgal_zonotope_hull(const WrenchMap& map, const HoverLimits& limits) {
  const Airframe& af = map.airframe();
  if (!af.all_fixed()) throw std::invalid_argument("cgal_zonotope_hull: fixed-tilt arms only");
  if (!limits.has_max_thrust()) throw std::invalid_argument("cgal_zonotope_hull: needs finite thrust limits");
  const int n = map.dof();
  if (n > 16) throw std::invalid_argument("cgal_zonotope_hull: too many arms");
  // Corners summed in exact arithmetic: in doubles, rounding would make the
  // points of one facet slightly non-coplanar and the exact hull would see
  // thousands of slivers.
  std::vector<QPoint> gen_lo(n), gen_hi(n);
  for (int j = 0; j < n; ++j) {
    const CGAL::Gmpq hi(limits.max_thrust(j)), lo = limits.push_only(j) ? CGAL::Gmpq(0) : -hi;
    for (int i = 0; i < 6; ++i) {
      const CGAL::Gmpq a(map.matrix()(i, j));
      gen_lo[j][i] = lo * a;
      gen_hi[j][i] = hi * a;
    }
  }
  std::vector<QPoint> pts;
  pts.reserve(std::size_t(1) << n);
  for (unsigned mask = 0; mask < (1u << n); ++mask) {
    QPoint p;
    for (int i = 0; i < 6; ++i) p[i] = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < 6; ++i) p[i] += ((mask >> j) & 1u) ? gen_hi[j][i] : gen_lo[j][i];
    pts.push_back(p);
  }
  return hull_of(pts);
}

double hull_force_margin(const HullFacets& h, const Vec6& p) {
  double best = INFINITY;
  for (std::size_t k = 0; k < h.b.size(); ++k) {
    const double nf = h.normal[k].head<3>().norm();
    const double slack = h.b[k] - h.normal[k].dot(p);
    if (nf < 1e-12) {
      if (slack < 0) return slack;  // torque-only facet violated: outside
      continue;
    }
    best = std::min(best, slack / nf);
  }
  return best;
}

}  // namespace momav::analysis
