// Composite figures: layout size, known values in the right column and row.
#include <gtest/gtest.h>

#include "render/composite_figure.hpp"
#include "render_test_maps.hpp"

using namespace momav;
using namespace momav::analysis;
using namespace momav::render;

TEST(CompositeFigure, ColumnsRowsAndValues) {
  const OrientationMap a = test::linear_grid_map(4), b = test::linear_grid_map(4, 0);
  std::vector<CompositeColumn> cols(2);
  cols[0].map = &a;
  cols[0].label = "a";
  cols[1].map = &b;
  cols[1].label = "b";
  RgbaImage icon(50, 50);
  for (auto& v : icon.pixels) v = 255;
  for (int y = 20; y < 30; ++y)
    for (int x = 20; x < 30; ++x) icon.at(x, y)[1] = icon.at(x, y)[2] = 0;  // a red square in the middle
  cols[0].icon = icon;
  const CompositeLayout L = composite_layout(2, 2, true);
  EXPECT_EQ(L.width, L.left + 2 * L.panel + L.gap + L.bar_area);
  FigureCanvas c("", FigureFormat::Png, L.width, L.height);
  draw_composite(c, cols, {"X1", "X2"}, {default_scale("X1"), default_scale("X2")}, "t");
  const RgbaImage img = c.image();
  ASSERT_EQ(img.width, L.width);
  ASSERT_EQ(img.height, L.height);
  auto px = [&](int col, int row, double roll, double pitch) {
    return img.at(L.panel_x(col) + int((roll + 180) / 360 * L.panel), L.panel_y(row) + int((180 - pitch) / 360 * L.panel));
  };
  auto expect = [](const std::uint8_t* p, const Rgb& c) {
    EXPECT_NEAR(p[0], c.r * 255, 3);
    EXPECT_NEAR(p[1], c.g * 255, 3);
    EXPECT_NEAR(p[2], c.b * 255, 3);
  };
  expect(px(0, 0, 1, 20), viridis(0.5));     // X1 0.8 at roll 0
  expect(px(0, 1, 50, 1), viridis(0.5));     // X2 0.65 at pitch 0
  expect(px(1, 0, 90, 20), kInfeasibleColor);  // b: roll > 0 infeasible
  expect(px(1, 1, -91, 90), viridis(0.75));  // b, X2 row, pitch 90 -> 0.825
  // The icon is scaled into the icon cell: its red square at the cell centre.
  const std::uint8_t* ic = img.at(L.panel_x(0) + L.panel / 2, L.panel_y(-1) + L.panel / 2);
  EXPECT_GT(ic[0], 200);
  EXPECT_LT(ic[1], 60);
}
