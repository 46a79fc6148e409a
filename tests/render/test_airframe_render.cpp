// OSMesa renders: size, a plausible covered share of the image, spin colors,
// determinism, and the hover arm angles checked against the hover condition.
#include <gtest/gtest.h>

#include <cmath>

#include "core/airframe.hpp"
#include "core/rotation.hpp"
#include "io/errors.hpp"
#include "render/airframe_render.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::render;

namespace {

double covered_share(const RgbaImage& img) {
  std::size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.at(x, y);
      n += !(p[0] > 245 && p[1] > 245 && p[2] > 245);
    }
  return double(n) / (double(img.width) * img.height);
}

// Pixels whose hue is clearly the spin color's (orange: r >> b, blue: b >> r).
void count_spin_pixels(const RgbaImage& img, int& orange, int& blue) {
  orange = blue = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.at(x, y);
      orange += p[0] > p[2] + 80 && p[0] > p[1] + 20;
      blue += p[2] > p[0] + 80 && p[2] > p[1] + 20;
    }
}

RenderOptions small() {
  RenderOptions o;
  o.width = 200;
  o.height = 160;
  o.supersample = 2;
  return o;
}

}  // namespace

TEST(AirframeRender, SizeCoverageAndDeterminism) {
  const Airframe af = load_airframe(test::geometry("oct_rot"));
  const RgbaImage a = render_airframe(af, small());
  ASSERT_EQ(a.width, 200);
  ASSERT_EQ(a.height, 160);
  const double share = covered_share(a);
  EXPECT_GT(share, 0.08);
  EXPECT_LT(share, 0.70);
  const RgbaImage b = render_airframe(af, small());
  EXPECT_EQ(a.pixels, b.pixels);
  // The corners are background.
  EXPECT_EQ(a.at(0, 0)[0], 255);
  EXPECT_EQ(a.at(199, 159)[2], 255);
}

TEST(AirframeRender, SpinDirectionsHaveTheirColors) {
  // MOMAV: three arms with spin -1 (blue) and three with +1 (orange).
  int orange = 0, blue = 0;
  count_spin_pixels(render_airframe(load_airframe(test::geometry("momav")), small()), orange, blue);
  EXPECT_GT(orange, 300);
  EXPECT_GT(blue, 300);
  EXPECT_LT(double(orange) / blue, 3.0);
  EXPECT_GT(double(orange) / blue, 1 / 3.0);
  // The paper's tetrahedron gives no spin: gray discs only.
  count_spin_pixels(render_airframe(load_airframe(test::geometry("tet_rot")), small()), orange, blue);
  EXPECT_EQ(orange, 0);
  EXPECT_EQ(blue, 0);
}

TEST(AirframeRender, TransparentBackground) {
  RenderOptions o = small();
  o.transparent = true;
  const RgbaImage img = render_airframe(load_airframe(test::geometry("hex_rot")), o);
  EXPECT_EQ(img.at(0, 0)[3], 0);
  EXPECT_EQ(img.at(100, 80)[3], 255);  // the body at the centre
}

TEST(AirframeRender, HoverArmAnglesSatisfyTheHoverCondition) {
  // Forces |f_i| n_i(a_i) from the returned angles must sum to the weight
  // along up with zero torque about the centre (paper Eq. 1 constraints).
  const Airframe af = load_airframe(test::geometry("oct_rot"));
  for (auto [roll, pitch] : {std::pair{0.0, 0.0}, {0.7, -0.4}, {2.5, 1.2}}) {
    std::vector<double> a, t;
    hover_arm_angles(af, roll, pitch, a, t);
    ASSERT_EQ(a.size(), 6u);
    Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
    for (int i = 0; i < 6; ++i) {
      const Eigen::Vector3d f = t[i] * af.arms[i].thrust_at_angle(a[i]);
      F += f;
      M += af.arms[i].position_m.cross(f);
    }
    EXPECT_NEAR((F - up_in_body(roll, pitch)).norm(), 0, 1e-9);
    EXPECT_NEAR(M.norm(), 0, 1e-9);
  }
}

TEST(AirframeRender, LayoutFollowsArmAnglesAndOrientation) {
  const Airframe af = load_airframe(test::geometry("hex_rot"));
  RenderOptions o = small();
  o.arm_angles_rad = {0.3, 0.3, 0.3, 0.3, 0.3, 0.3};
  o.orientation_deg = Eigen::Vector3d(20, -10, 45);
  const SceneLayout s = layout_scene(af, o);
  const Eigen::Matrix3d R = rotation_zyx(deg2rad(20), deg2rad(-10), deg2rad(45));
  ASSERT_EQ(s.arms.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR((s.arms[i].disc_normal - R * af.arms[i].thrust_at_angle(0.3)).norm(), 0, 1e-9);
    EXPECT_NEAR(s.arms[i].position.norm(), 1.0, 1e-9);  // hexagon: every motor at the same radius
  }
  o.arm_angles_rad = {0.1, 0.2};
  EXPECT_THROW(layout_scene(af, o), InputError);
}

TEST(AirframeRender, FixedArmsWithNegativeThrustGetReversedArrows) {
  // The paper's fixed-tilt analysis lets thrust take either sign; the least-norm
  // hover of cub_fix upright uses some arms in reverse.
  const Airframe af = load_airframe(test::geometry("cub_fix"));
  const SceneLayout s = layout_scene(af, small());
  std::vector<double> a, t;
  hover_arm_angles(af, 0, 0, a, t);
  ASSERT_EQ(t.size(), 8u);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(s.arms[i].reversed, t[i] < 0) << i;
}

TEST(AirframeRender, KeyNamesTheSpinColorsAndTheBodyAxesAreDrawn) {
  const Airframe af = load_airframe(test::geometry("momav"));  // spins +1 and -1
  RenderOptions o;
  o.width = o.height = 300;
  o.supersample = 2;
  auto red_axis = [](const RgbaImage& img, int y_end) {
    int n = 0;
    for (int y = 0; y < y_end; ++y)
      for (int x = 0; x < img.width; ++x) {
        const auto* p = img.at(x, y);
        n += p[0] > 150 && p[1] < 60 && p[2] < 60;  // body x red; the orange discs have g > 80
      }
    return n;
  };
  const RgbaImage plain = render_airframe(af, o);
  EXPECT_EQ(red_axis(plain, plain.height), 0);
  o.body_axes = true;
  RgbaImage img = render_airframe(af, o);
  EXPECT_GT(red_axis(img, img.height), 30);
  const KeyBox box = draw_render_key(img, af, true);
  // Bottom-left, inside the image, tall enough for 2 spins + thrust + 3 axes.
  EXPECT_GE(box.x, 0);
  EXPECT_LE(box.y + box.h, img.height);
  EXPECT_LT(box.x + box.w, img.width);
  EXPECT_GE(box.h, 6 * 8);
  int orange = 0, blue = 0, dark = 0, red = 0;
  for (int y = box.y; y < box.y + box.h; ++y)
    for (int x = box.x; x < box.x + box.w; ++x) {
      const auto* p = img.at(x, y);
      orange += p[0] > p[2] + 80 && p[0] > p[1] + 20;
      blue += p[2] > p[0] + 80 && p[2] > p[1] + 20;
      dark += p[0] < 110 && p[1] < 110 && p[2] < 110;
      red += p[0] > 150 && p[1] < 60 && p[2] < 60;
    }
  EXPECT_GT(orange, 10);
  EXPECT_GT(blue, 10);
  EXPECT_GT(dark, 50);  // the labels and the thrust arrow
  EXPECT_GT(red, 5);
  // An airframe without spins: only "spin not given" and the thrust arrow (2 entries against 6).
  const KeyBox b2 = [&] {
    RgbaImage i2 = render_airframe(load_airframe(test::geometry("oct_rot")), small());
    return draw_render_key(i2, load_airframe(test::geometry("oct_rot")), false);
  }();
  EXPECT_GT(b2.h, 0);
  EXPECT_LT(2 * b2.h, box.h);
}
