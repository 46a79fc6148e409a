#pragma once
// Looking up a map's value at any orientation: exact cell lookup on a regular
// roll x pitch grid; nearest sample (by the up direction in the body frame,
// which is all hover depends on) otherwise, or for directions that come from
// a sphere view.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "analysis/efficiency_csv.hpp"

namespace momav::render {

struct MapValue {
  analysis::PointStatus status = analysis::PointStatus::Failed;
  double value = 0;  // NaN when the point has no value of this metric
};

class MapSampler {
 public:
  // metric "" = status only (values NaN).
  MapSampler(const analysis::OrientationMap& map, const std::string& metric);
  // Nearest grid cell on a roll/pitch grid; nearest up direction otherwise.
  MapValue at_roll_pitch(double roll_deg, double pitch_deg) const;
  // Nearest sample by up direction (unit vector, body frame).
  MapValue at_up(const Eigen::Vector3d& up_body) const;
  // Smooth version for sphere views: on a roll/pitch grid, bilinear between the
  // four surrounding cells when all four have values; nearest otherwise.
  MapValue interpolated_at_up(const Eigen::Vector3d& up_body) const;
  std::size_t nearest_index(const Eigen::Vector3d& up_body) const;

 private:
  MapValue value(std::size_t k) const;
  const analysis::OrientationMap* map_;
  const std::vector<double>* values_ = nullptr;
  // Bucket grid over the cube [-1, 1]^3 for nearest-direction queries.
  int cells_ = 1;
  double h_ = 2;
  std::vector<std::vector<std::size_t>> buckets_;
  int cell_of(double c) const;
};

}  // namespace momav::render
