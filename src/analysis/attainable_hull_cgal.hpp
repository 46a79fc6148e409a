#pragma once
// The attainable wrench set of a fixed-tilt airframe as the convex hull of its
// vertices, computed by CGAL (dD convex hull, exact rational arithmetic).
// The zonotope's vertices are among the 2^N images of the corners of the
// thrust box; CGAL triangulates the hull's boundary, and coplanar simplices
// are merged into facets here. An independent check of the exact facet
// enumeration in attainable_set.cpp (same facets, same margins), and a way to
// get the hull of any sampled point set of an airframe.
#include <Eigen/Core>
#include <vector>

#include "core/hover_problem.hpp"

namespace momav::analysis {

struct HullFacets {
  std::vector<Eigen::Matrix<double, 6, 1>> normal;  // unit outward normals
  std::vector<double> b;                            // n.x <= b
  std::size_t simplices = 0;                        // boundary simplices CGAL produced
};

// Convex hull of 6-D points (exact arithmetic). Throws std::invalid_argument
// if the points do not span 6 dimensions.
HullFacets cgal_hull_6d(const std::vector<Eigen::Matrix<double, 6, 1>>& points);

// Fixed-tilt airframes with finite limits only (throws std::invalid_argument
// otherwise): the hull of the 2^N thrust-box corners mapped by A.
HullFacets cgal_zonotope_hull(const core::WrenchMap& map, const core::HoverLimits& limits);

// Force margin of hover point p (largest ball of extra force at the held torque)
// from facets: min_k (b_k - n_k.p) / |n_k force part|; negative when outside.
double hull_force_margin(const HullFacets& h, const Eigen::Matrix<double, 6, 1>& p);

}  // namespace momav::analysis
