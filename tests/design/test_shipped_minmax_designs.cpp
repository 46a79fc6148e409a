// The shipped min-max designs (geometries/*_minmax_rot.yaml, docs/design.md)
// against the octahedron, by an evaluation independent of the design search:
// per-orientation min-max hover solves (core/hover_problem, not the dual of
// analysis/worst_case_fast) on a cube-sphere grid with a proven covering
// radius, which bounds the true worst case from both sides.
//
// The bound: the smallest common thrust cap c(u) = 1 / (N X2(u)) of the
// hover force u (zero torque) is a norm. Cover the sphere by cells, each with
// a centre q and every point u of the cell within r of q; then
// c(u) <= c(q) + r max c, and at the u where c is largest this gives
// max c <= c(q) / (1 - r), i.e.
//   X2_worst >= min over cells (1 - r) X2(q).
// Cells: squares of side h on the faces of the cube [-1, 1]^3, pushed onto
// the sphere; a face point p is within h / sqrt(2) of its square's centre
// and the radial projection onto the unit ball does not increase distances,
// so r = h / sqrt(2). X2(-u) = X2(u) (no bounds): three faces suffice. A cell
// whose bound is below the target is split in four (as far as needed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "analysis/worst_case.hpp"
#include "analysis/worst_case_fast.hpp"
#include "core/hover_problem.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::analysis;
namespace {

struct CellBound {
  double sample_min = 1e9;  // smallest X2 at a cell centre: an upper bound of the worst case
  double lower = 1e9;       // min over the final cells of (1 - r) X2(q): a lower bound
  int solves = 0;
  bool certified = true;    // every final cell's bound reached the target
};

// Splits cells until (1 - r) X2(q) >= target, at most max_depth times.
CellBound minmax_X2_bounds(const Airframe& af, double target, int max_depth) {
  const WrenchMap map(af, WrenchMap::Options{false});
  const HoverProblem p(map, {}, HoverObjective::MinMax);
  CellBound b;
  std::function<void(int, double, double, double, int)> cell = [&](int face, double a0, double b0, double h, int depth) {
    Eigen::Vector3d q;
    q[face] = 1.0;
    q[(face + 1) % 3] = a0 + h / 2;
    q[(face + 2) % 3] = b0 + h / 2;
    const double v = metric_at(p, WorstMetric::X2, q.normalized());
    ++b.solves;
    ASSERT_TRUE(std::isfinite(v)) << q.transpose();  // min-max without bounds always has an allocation
    b.sample_min = std::min(b.sample_min, v);
    const double bound = (1.0 - h / std::sqrt(2.0)) * v;
    if (bound >= target || depth == max_depth) {
      b.lower = std::min(b.lower, bound);
      b.certified = b.certified && bound >= target;
      return;
    }
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) cell(face, a0 + i * h / 2, b0 + j * h / 2, h / 2, depth + 1);
  };
  const int k = 8;  // first cells: 8 x 8 per face
  for (int face = 0; face < 3; ++face)
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) cell(face, -1.0 + 2.0 * i / k, -1.0 + 2.0 * j / k, 2.0 / k, 0);
  return b;
}

TEST(ShippedMinmaxDesigns, CellBoundHoldsForTheOctahedron) {
  // The method on a known case: the octahedron's min-max worst case is 2/3
  // (the least-squares bound is reached and min-max gains nothing,
  // docs/design.md): the bounds must enclose it, and it cannot be certified
  // above 2/3.
  const CellBound b = minmax_X2_bounds(load_airframe(test::geometry("oct_rot")), 2.0 / 3.0 + 0.002, 1);
  EXPECT_GE(b.sample_min, 2.0 / 3.0 - 1e-7);
  EXPECT_LE(b.lower, 2.0 / 3.0);
  EXPECT_FALSE(b.certified);
}

TEST(ShippedMinmaxDesigns, SixMinmaxRotBeatsTheOctahedron) {
  // docs/design.md: fast value 0.701307; sphere:20000 of min-max solves gives
  // 0.701351, i.e. the true worst case is in [0.6887, 0.70131]. Proven here:
  // above 2/3 + 0.002.
  const Airframe af = load_airframe(test::geometry("six_minmax_rot"));
  const CellBound b = minmax_X2_bounds(af, 2.0 / 3.0 + 0.002, 4);
  EXPECT_TRUE(b.certified) << b.lower;
  EXPECT_GE(b.lower, 2.0 / 3.0 + 0.002);
  // The design search's own value (the dual) lies between the bounds.
  FastWorstCaseOptions o;
  o.objective = HoverObjective::MinMax;
  const double fast = fast_worst_case(af, o).min;
  EXPECT_LE(fast, b.sample_min + 1e-7);
  EXPECT_GE(fast, b.lower);
  std::printf("six_minmax_rot: worst-case X2 in [%.6f, %.6f], %d min-max solves\n", b.lower, b.sample_min, b.solves);
}

}  // namespace
}  // namespace momav
