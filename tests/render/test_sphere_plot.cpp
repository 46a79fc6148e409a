// Sphere views: the projections' geometry (centres, rims, equal area) and a
// known value at a known pixel.
#include <gtest/gtest.h>

#include <cmath>

#include "render/sphere_plot.hpp"
#include "render_test_maps.hpp"

using namespace momav;
using namespace momav::analysis;
using namespace momav::render;

TEST(SpherePlot, CentresAndRims) {
  for (auto p : {SphereProjection::Orthographic, SphereProjection::EqualArea}) {
    EXPECT_NEAR((sphere_view_gravity(p, true, 0, 0) - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-12);
    EXPECT_NEAR((sphere_view_gravity(p, false, 0, 0) - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-12);
    EXPECT_NEAR((sphere_view_gravity(p, true, 1, 0) - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-9);
    // From below, screen up is body -y; from above, +y.
    EXPECT_NEAR((sphere_view_gravity(p, true, 0, 1) - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-9);
    EXPECT_NEAR((sphere_view_gravity(p, false, 0, 1) - Eigen::Vector3d(0, 1, 0)).norm(), 0, 1e-9);
  }
}

TEST(SpherePlot, EqualAreaDiscRadiusSquaredIsTheCapAreaShare) {
  // Lambert: the disc of radius q holds the cap of polar angle theta with
  // area share 1 - cos(theta) of the hemisphere, so q^2 = 1 - cos(theta).
  for (double q : {0.1, 0.3, 0.5, 0.7, 0.9, 1.0}) {
    const Eigen::Vector3d g = sphere_view_gravity(SphereProjection::EqualArea, false, q, 0);
    EXPECT_NEAR(q * q, 1 - g.z(), 1e-12) << q;
    const Eigen::Vector3d o = sphere_view_gravity(SphereProjection::Orthographic, false, q, 0);
    EXPECT_NEAR(o.x(), q, 1e-12);
  }
}

TEST(SpherePlot, UprightHoverValueAtTheLeftDiscCentre) {
  // X1 = 0.6 + 0.4 (roll + 180) / 360: upright hover (roll 0) = 0.8; upside down
  // (up = -z, roll 180 on the grid) = 1.0.
  const OrientationMap m = test::linear_grid_map(2);
  const SphereLayout L = sphere_layout();
  FigureCanvas c("", FigureFormat::Png, L.width, L.height);
  draw_sphere_figure(c, m, "X1", default_scale("X1"), SphereProjection::EqualArea, "t");
  const RgbaImage img = c.image();
  ASSERT_EQ(img.width, L.width);
  ASSERT_EQ(img.height, L.height);
  const std::uint8_t* p = img.at(L.cx1 + 3, L.cy + 3);  // off the cross hair
  const Rgb e = viridis(0.5);
  EXPECT_NEAR(p[0], e.r * 255, 3);
  EXPECT_NEAR(p[1], e.g * 255, 3);
  EXPECT_NEAR(p[2], e.b * 255, 3);
  // Outside both discs: white page.
  const std::uint8_t* w = img.at(2, L.height - 2);
  EXPECT_EQ(w[0], 255);
}
