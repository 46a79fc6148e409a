#include "render/map_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/rotation.hpp"

namespace momav::render {
using namespace momav::core;
using namespace momav::analysis;

MapSampler::MapSampler(const OrientationMap& map, const std::string& metric) : map_(&map) {
  if (!metric.empty()) values_ = &map.metric(metric);
  // About two samples per cell on the sphere: the sphere's area 4 pi covers
  // ~ 4 pi / h^2 cells of side h.
  const double n = double(std::max<std::size_t>(1, map.samples.size()));
  h_ = std::clamp(std::sqrt(4 * kPi * 2.0 / n), 2.0 / 256, 2.0);
  cells_ = std::max(1, int(std::ceil(2.0 / h_)));
  h_ = 2.0 / cells_;
  buckets_.assign(std::size_t(cells_) * cells_ * cells_, {});
  for (std::size_t k = 0; k < map.samples.size(); ++k) {
    const Eigen::Vector3d& u = map.samples[k].up_body;
    buckets_[(std::size_t(cell_of(u.x())) * cells_ + cell_of(u.y())) * cells_ + cell_of(u.z())].push_back(k);
  }
}

int MapSampler::cell_of(double c) const { return std::clamp(int(std::floor((c + 1.0) / h_)), 0, cells_ - 1); }

MapValue MapSampler::value(std::size_t k) const {
  MapValue v;
  v.status = map_->samples[k].status;
  v.value = values_ ? (*values_)[k] : std::numeric_limits<double>::quiet_NaN();
  return v;
}

std::size_t MapSampler::nearest_index(const Eigen::Vector3d& up) const {
  const int cx = cell_of(up.x()), cy = cell_of(up.y()), cz = cell_of(up.z());
  double best = std::numeric_limits<double>::infinity();
  std::size_t arg = 0;
  for (int r = 0; r <= cells_; ++r) {
    // Cells at Chebyshev distance exactly r from the query's cell.
    for (int i = std::max(0, cx - r); i <= std::min(cells_ - 1, cx + r); ++i)
      for (int j = std::max(0, cy - r); j <= std::min(cells_ - 1, cy + r); ++j)
        for (int l = std::max(0, cz - r); l <= std::min(cells_ - 1, cz + r); ++l) {
          if (std::max({std::abs(i - cx), std::abs(j - cy), std::abs(l - cz)}) != r) continue;
          for (std::size_t k : buckets_[(std::size_t(i) * cells_ + j) * cells_ + l]) {
            const double d = (map_->samples[k].up_body - up).squaredNorm();
            if (d < best || (d == best && k < arg)) best = d, arg = k;
          }
        }
    // Every point within distance r*h of the query lies in the cells searched so far.
    if (std::isfinite(best) && std::sqrt(best) <= r * h_) break;
  }
  return arg;
}

MapValue MapSampler::at_up(const Eigen::Vector3d& up_body) const {
  if (map_->samples.empty()) return {};
  if (map_->is_grid) {
    double roll, pitch;
    roll_pitch_from_up(up_body, roll, pitch);
    // A grid that covers the direction's (roll, pitch) represents it exactly.
    const auto& R = map_->roll_values;
    const auto& P = map_->pitch_values;
    const double rd = rad2deg(roll), pd = rad2deg(pitch);
    const double sr = R[1] - R[0], sp = P[1] - P[0];
    if (rd >= R.front() - sr / 2 && rd <= R.back() + sr / 2 && pd >= P.front() - sp / 2 && pd <= P.back() + sp / 2)
      return at_roll_pitch(rd, pd);
  }
  return value(nearest_index(up_body));
}

MapValue MapSampler::interpolated_at_up(const Eigen::Vector3d& up_body) const {
  if (!map_->is_grid || !values_) return at_up(up_body);
  double roll, pitch;
  roll_pitch_from_up(up_body, roll, pitch);
  const auto& R = map_->roll_values;
  const auto& P = map_->pitch_values;
  const double fr = (rad2deg(roll) - R[0]) / (R[1] - R[0]), fp = (rad2deg(pitch) - P[0]) / (P[1] - P[0]);
  const long i0 = long(std::floor(fr)), j0 = long(std::floor(fp));
  if (i0 < 0 || j0 < 0 || i0 + 1 >= long(R.size()) || j0 + 1 >= long(P.size())) return at_up(up_body);
  const double tr = fr - i0, tp = fp - j0;
  double v = 0;
  for (int di = 0; di < 2; ++di)
    for (int dj = 0; dj < 2; ++dj) {
      const std::size_t k = std::size_t(i0 + di) * P.size() + std::size_t(j0 + dj);
      const double x = (*values_)[k];
      if (map_->samples[k].status != PointStatus::Feasible || !std::isfinite(x)) return at_up(up_body);
      v += (di ? tr : 1 - tr) * (dj ? tp : 1 - tp) * x;
    }
  return {PointStatus::Feasible, v};
}

MapValue MapSampler::at_roll_pitch(double roll_deg, double pitch_deg) const {
  if (map_->samples.empty()) return {};
  if (map_->is_grid) {
    const auto& R = map_->roll_values;
    const auto& P = map_->pitch_values;
    const double sr = R[1] - R[0], sp = P[1] - P[0];
    const long i = std::clamp(std::lround((roll_deg - R[0]) / sr), 0L, long(R.size()) - 1);
    const long j = std::clamp(std::lround((pitch_deg - P[0]) / sp), 0L, long(P.size()) - 1);
    return value(std::size_t(i) * P.size() + std::size_t(j));
  }
  return value(nearest_index(up_in_body(deg2rad(roll_deg), deg2rad(pitch_deg))));
}

}  // namespace momav::render
