// Map lookups: exact cells on a roll/pitch grid, nearest direction on
// scattered (sphere) maps checked against brute force.
#include <gtest/gtest.h>

#include <random>

#include "core/orientation_grid.hpp"
#include "render/map_sampler.hpp"
#include "render_test_maps.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::analysis;
using namespace momav::render;

TEST(MapSampler, GridLookupReturnsTheNearestCell) {
  const OrientationMap m = test::linear_grid_map(10);
  const MapSampler s(m, "X1");
  // roll 33 -> cell 30: X1 = 0.6 + 0.4 * 210 / 360.
  EXPECT_NEAR(s.at_roll_pitch(33, -71).value, 0.6 + 0.4 * 210 / 360, 1e-12);
  EXPECT_NEAR(s.at_roll_pitch(-180, 0).value, 0.6, 1e-12);
  EXPECT_NEAR(s.at_roll_pitch(180, 0).value, 1.0, 1e-12);
  const MapSampler s2(m, "X2");
  EXPECT_NEAR(s2.at_roll_pitch(0, 44).value, 0.3 + 0.7 * 220 / 360, 1e-12);
}

TEST(MapSampler, NearestDirectionMatchesBruteForce) {
  const OrientationGrid g = sphere_grid(3000);
  OrientationMap m;
  for (const auto& o : g.points) {
    MapSample s;
    s.roll_deg = o.roll_deg;
    s.pitch_deg = o.pitch_deg;
    s.up_body = o.up_body;
    m.samples.push_back(s);
    m.metrics["v"].push_back(o.up_body.z());
  }
  m.metric_names = {"v"};
  const MapSampler s(m, "v");
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  for (int t = 0; t < 500; ++t) {
    const Eigen::Vector3d q = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    std::size_t best = 0;
    for (std::size_t k = 1; k < m.samples.size(); ++k)
      if ((m.samples[k].up_body - q).squaredNorm() < (m.samples[best].up_body - q).squaredNorm()) best = k;
    EXPECT_NEAR((m.samples[s.nearest_index(q)].up_body - q).norm(), (m.samples[best].up_body - q).norm(), 1e-12);
  }
}

TEST(MapSampler, GridLookupByUpDirection) {
  const OrientationMap m = test::linear_grid_map(2);
  const MapSampler s(m, "X1");
  // up = (0, sin 30, cos 30): roll 30, pitch 0.
  const Eigen::Vector3d up(0, 0.5, std::sqrt(3.0) / 2);
  EXPECT_NEAR(s.at_up(up).value, 0.6 + 0.4 * 210 / 360, 1e-12);
}

TEST(MapSampler, InterpolationIsExactForALinearMap) {
  // X1 is linear in roll and X2 in pitch, so bilinear interpolation between
  // 10 degree cells must give the exact values in between.
  const OrientationMap m = test::linear_grid_map(10);
  const MapSampler s1(m, "X1"), s2(m, "X2");
  const Eigen::Vector3d up = up_in_body(deg2rad(33), deg2rad(12));
  EXPECT_NEAR(s1.interpolated_at_up(up).value, 0.6 + 0.4 * 213 / 360, 1e-9);
  EXPECT_NEAR(s2.interpolated_at_up(up).value, 0.3 + 0.7 * 192 / 360, 1e-9);
  // Next to an infeasible cell it falls back to the nearest cell.
  const OrientationMap f = test::linear_grid_map(10, 30);
  const MapSampler sf(f, "X1");
  EXPECT_EQ(sf.interpolated_at_up(up_in_body(deg2rad(37), deg2rad(12))).status, PointStatus::Infeasible);
  EXPECT_EQ(sf.interpolated_at_up(up_in_body(deg2rad(27), deg2rad(12))).status, PointStatus::Feasible);
}
