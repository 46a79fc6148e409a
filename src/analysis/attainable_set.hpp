#pragma once
// The attainable wrench set W = { A w : w_i in C_i } of an airframe within its
// motor limits (body frame; C_i a disk |w_i| <= c_i for a rotating arm, an
// interval for a fixed arm), as a 6-D polytope in facet form:
//  * fixed-tilt arms: W is a zonotope, the image of the throttle box, with
//    one generator per arm; its facets are exact (below);
//  * rotating arms: each motor force lies in a disk; its boundary is sampled
//    by the 2m vertices of the inscribed regular 2m-gon, which is itself the
//    Minkowski sum of m segments, so the inner approximation W_m is again a
//    zonotope (m generators per rotating arm).
// Facets of a zonotope with generators g_j: every hyperplane spanned by 5
// linearly independent generators gives the facet pair +-n with offset
// h(n) = n.c + sum_j |n.g_j| (c the centre). They are enumerated by arm
// (a rotating arm contributes nothing, one generator or its whole plane).
// Error bound (all arms rotating, or any mix): the 2m-gon contains the disk
// scaled by k = cos(pi/2m), so W_m contains the image of the disks scaled by
// k, and a force margin r of W at hover point p gives at least
// k r - (1-k) |p| in W_m: inner <= true <= inner/k + (1-k)/k |p|.
// Besides, for each facet normal the exact support of W gives an outer
// halfspace: the outer margin (>= true) is reported too.
// The set does not depend on the orientation: only the hover point moves.
#include <Eigen/Core>
#include <vector>

#include "core/hover_problem.hpp"

namespace momav::analysis {

struct AttainableSetOptions {
  int polygon_sides = 16;  // 2m: vertices sampled on each rotating arm's disk boundary
};

struct AttainableSet {
  // Facets n_k^T x <= b_k (|n_k| = 1) of the inner polytope; outer_b_k =
  // exact support of W along n_k (= b_k up to rounding when exact).
  std::vector<Eigen::Matrix<double, 6, 1>> normal;
  std::vector<double> b, outer_b;
  int generators = 0;
  bool exact = false;    // W itself (fixed-tilt arms only)
  double shrink = 1.0;   // k = cos(pi / 2m): W_m contains k W (1 when exact)
};

// Throws std::invalid_argument when a limit is infinite (W unbounded).
AttainableSet compute_attainable_set(const core::WrenchMap& map, const core::HoverLimits& limits,
                                     const AttainableSetOptions& opt = {});

// Exact support function h(n) = max_{w in C} n^T A w of W.
double attainable_support(const core::WrenchMap& map, const core::HoverLimits& limits, const Eigen::Matrix<double, 6, 1>& n);

// Control margins at a hover wrench p = (F, M) inside W (units of W):
//  force: radius of the largest ball of extra force (torque held at M) around
//         p inside W = min_k (b_k - n_k.p) / |n_k,force|;
//  torque: the same for extra torque at force F.
// 0 when p is outside the (inner) polytope.
struct ControlMargins {
  double force = 0, torque = 0;              // inner polytope (conservative)
  double force_outer = 0, torque_outer = 0;  // outer bound on the true value
  bool inside = false;                       // p inside the inner polytope
};

// Fast repeated margin queries for hover points of one force magnitude:
// facets sorted by a lower bound of their ratio, scanned until it exceeds the
// best found (exact minimum, typically a few dozen facets per query).
class MarginEvaluator {
 public:
  MarginEvaluator(const AttainableSet& set, double force_norm);
  // outer = false skips the outer bounds (half the work).
  ControlMargins evaluate(const Eigen::Matrix<double, 6, 1>& p, bool outer = true) const;
  std::size_t facets() const { return b_.size(); }

 private:
  struct Sorted {
    std::vector<int> order;
    std::vector<double> lower;  // lower bound of the ratio, ascending
  };
  double scan(const Sorted& s, const Eigen::Matrix<double, 6, 1>& p, const std::vector<double>& b, bool force,
              bool& outside) const;
  std::vector<Eigen::Matrix<double, 6, 1>> n_;
  std::vector<double> b_, outer_b_, inv_f_, inv_m_;
  Sorted force_in_, force_out_, torque_in_, torque_out_;
};

}  // namespace momav::analysis
