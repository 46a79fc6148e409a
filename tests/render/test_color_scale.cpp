// Color scales: viridis against matplotlib's published values, the paper's
// fixed ranges, and status colors that no scale value can be mistaken for.
#include <gtest/gtest.h>

#include <cmath>

#include "render/color_scale.hpp"

using namespace momav::render;

namespace {
double dist(const Rgb& a, const Rgb& b) { return std::sqrt(std::pow(a.r - b.r, 2) + std::pow(a.g - b.g, 2) + std::pow(a.b - b.b, 2)); }
Rgb hex(unsigned v) { return {((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0}; }
}  // namespace

TEST(ColorScale, ViridisMatchesMatplotlibHexValues) {
  // matplotlib viridis: 0 -> #440154, 0.25 -> #3b528b, 0.5 -> #21918c, 0.75 -> #5ec962, 1 -> #fde725.
  EXPECT_LT(dist(viridis(0), hex(0x440154)), 0.01);
  EXPECT_LT(dist(viridis(0.25), hex(0x3b528b)), 0.02);
  EXPECT_LT(dist(viridis(0.5), hex(0x21918c)), 0.02);
  EXPECT_LT(dist(viridis(0.75), hex(0x5ec962)), 0.03);
  EXPECT_LT(dist(viridis(1), hex(0xfde725)), 0.01);
}

TEST(ColorScale, ClampsAndMapsTheRange) {
  const ColorScale x1 = default_scale("X1");
  EXPECT_DOUBLE_EQ(x1.lo, 0.6);
  EXPECT_DOUBLE_EQ(x1.hi, 1.0);
  const ColorScale x2 = default_scale("X2");
  EXPECT_DOUBLE_EQ(x2.lo, 0.3);
  EXPECT_DOUBLE_EQ(x2.hi, 1.0);
  EXPECT_LT(dist(x1(0.8), viridis(0.5)), 1e-12);
  EXPECT_LT(dist(x1(0.2), viridis(0)), 1e-12);
  EXPECT_LT(dist(x1(1.7), viridis(1)), 1e-12);
  EXPECT_LT(dist(x2(0.65), viridis(0.5)), 1e-12);
  const ColorScale none = default_scale("thrust_per_weight_0");
  EXPECT_FALSE(none.hi > none.lo);
}

TEST(ColorScale, StatusColorsAreFarFromEveryScaleColor) {
  for (int k = 0; k <= 1000; ++k) {
    const Rgb c = viridis(k / 1000.0);
    EXPECT_GT(dist(c, kInfeasibleColor), 0.35) << k;
    EXPECT_GT(dist(c, kFailedColor), 0.15) << k;
  }
  EXPECT_GT(dist(kInfeasibleColor, kFailedColor), 0.35);
}
