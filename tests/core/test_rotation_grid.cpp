// Rotation convention and orientation grids.
#include <gtest/gtest.h>

#include <random>

#include "core/orientation_grid.hpp"
#include "core/rotation.hpp"
#include "io/errors.hpp"

using namespace momav;
using namespace momav::core;

TEST(Rotation, UpInBodyIsRTransposeEz) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> d(-kPi, kPi);
  for (int k = 0; k < 100; ++k) {
    const double r = d(rng), p = d(rng), y = d(rng);
    const Eigen::Matrix3d R = rotation_zyx(r, p, y);
    EXPECT_LT((R.transpose() * Eigen::Vector3d::UnitZ() - up_in_body(r, p)).norm(), 1e-12);
    EXPECT_LT((quaternion_zyx(r, p, y).toRotationMatrix() - R).norm(), 1e-12);
  }
  // Rx(90 deg) turns body y to world z: up in the body is +y.
  EXPECT_LT((up_in_body(kPi / 2, 0) - Eigen::Vector3d(0, 1, 0)).norm(), 1e-12);
  // Ry(90 deg) turns body -x to world z.
  EXPECT_LT((up_in_body(0, kPi / 2) - Eigen::Vector3d(-1, 0, 0)).norm(), 1e-12);
}

TEST(Rotation, RollPitchFromUpRoundTrip) {
  std::mt19937 rng(2);
  std::normal_distribution<double> n;
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d u = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    double r, p;
    roll_pitch_from_up(u, r, p);
    EXPECT_LT((up_in_body(r, p) - u).norm(), 1e-12);
  }
}

TEST(Grid, PaperGrid) {
  const OrientationGrid g = make_grid("paper");
  EXPECT_EQ(g.rows, 181);
  EXPECT_EQ(g.cols, 181);
  ASSERT_EQ(g.points.size(), 181u * 181u);
  EXPECT_DOUBLE_EQ(g.points.front().roll_deg, -180);
  EXPECT_DOUBLE_EQ(g.points.front().pitch_deg, -180);
  EXPECT_DOUBLE_EQ(g.points[1].pitch_deg, -178);
  EXPECT_DOUBLE_EQ(g.points[181].roll_deg, -178);
  EXPECT_DOUBLE_EQ(g.points.back().roll_deg, 180);
  EXPECT_DOUBLE_EQ(g.points.back().pitch_deg, 180);
  for (const auto& p : g.points) EXPECT_DOUBLE_EQ(p.yaw_deg, 0);
}

TEST(Grid, SphereIsNearUniform) {
  const OrientationGrid g = make_grid("sphere:4000");
  ASSERT_EQ(g.points.size(), 4000u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& p : g.points) {
    EXPECT_NEAR(p.up_body.norm(), 1.0, 1e-12);
    // The stored roll/pitch reproduce the direction.
    EXPECT_LT((up_in_body(deg2rad(p.roll_deg), deg2rad(p.pitch_deg)) - p.up_body).norm(), 1e-9);
    mean += p.up_body;
    second += p.up_body * p.up_body.transpose();
  }
  mean /= 4000;
  second /= 4000;
  // Uniform on the sphere: mean 0, second moment I/3.
  EXPECT_LT(mean.norm(), 1e-3);
  EXPECT_LT((second - Eigen::Matrix3d::Identity() / 3).norm(), 2e-3);
}

TEST(Grid, BadSpecs) {
  for (const char* s : {"", "sphere", "sphere:", "sphere:0", "sphere:1.5", "sphere:abc", "paper:7", "paper:-2", "cube"})
    EXPECT_THROW(make_grid(s), InputError) << s;
  EXPECT_EQ(make_grid("paper:10").points.size(), 37u * 37u);
}
