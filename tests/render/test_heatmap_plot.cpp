// Heat maps: image size, a known map value on the expected pixel color,
// infeasible points in their labeled color, and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>

#include "render/heatmap_plot.hpp"
#include "render_test_maps.hpp"

using namespace momav;
using namespace momav::analysis;
using namespace momav::render;

namespace {

RgbaImage draw(const OrientationMap& m, const std::string& metric) {
  const HeatmapLayout L = heatmap_layout();
  FigureCanvas c("", FigureFormat::Png, L.width, L.height);
  draw_heatmap_figure(c, m, metric, scale_for(m, metric, false), "test");
  return c.image();
}

// Pixel of the plot at (roll, pitch) degrees.
const std::uint8_t* pixel(const RgbaImage& img, double roll, double pitch) {
  const HeatmapLayout L = heatmap_layout();
  const int x = L.plot_x + int((roll + 180) / 360 * L.plot_size);
  const int y = L.plot_y + int((180 - pitch) / 360 * L.plot_size);
  return img.at(x, y);
}

void expect_color(const std::uint8_t* p, const Rgb& c, int tol = 2) {
  EXPECT_NEAR(p[0], c.r * 255, tol);
  EXPECT_NEAR(p[1], c.g * 255, tol);
  EXPECT_NEAR(p[2], c.b * 255, tol);
}

}  // namespace

TEST(HeatmapPlot, KnownValuesLandOnTheirScaleColors) {
  const OrientationMap m = test::linear_grid_map(2, 120);
  const RgbaImage img = draw(m, "X1");
  const HeatmapLayout L = heatmap_layout();
  ASSERT_EQ(img.width, L.width);
  ASSERT_EQ(img.height, L.height);
  // roll 0: X1 = 0.8, the middle of the fixed 0.6..1.0 scale.
  expect_color(pixel(img, 1, 45), viridis(0.5));
  // roll -90: X1 = 0.7 -> a quarter up the scale.
  expect_color(pixel(img, -89, -100), viridis(0.25));
  // roll > 120 is infeasible: red, whatever the pitch.
  expect_color(pixel(img, 150, 10), kInfeasibleColor);
  expect_color(pixel(img, 170, -170), kInfeasibleColor);
}

TEST(HeatmapPlot, X2UsesItsOwnFixedScale) {
  const OrientationMap m = test::linear_grid_map(10);  // 10 degree cells: the pixels below fall in cells 0 and 90
  const RgbaImage img = draw(m, "X2");
  // pitch 0: X2 = 0.65, the middle of 0.3..1.0 (pitch on the vertical axis).
  expect_color(pixel(img, -120, 1), viridis(0.5));
  // pitch 90: X2 = 0.825 -> (0.825 - 0.3) / 0.7 = 0.75.
  expect_color(pixel(img, 30, 91), viridis(0.75));
}

TEST(HeatmapPlot, PlotAreaIsFullyCoveredAndRenderingIsDeterministic) {
  const OrientationMap m = test::linear_grid_map(2, 100);
  const RgbaImage a = draw(m, "X1"), b = draw(m, "X1");
  EXPECT_EQ(a.pixels, b.pixels);
  // Inside the plot frame (away from the min/max box) no white page shows.
  const HeatmapLayout L = heatmap_layout();
  int white = 0, total = 0;
  for (int y = L.plot_y + L.plot_size / 4; y < L.plot_y + L.plot_size - 2; ++y)
    for (int x = L.plot_x + 2; x < L.plot_x + L.plot_size - 2; ++x, ++total) {
      const auto* p = a.at(x, y);
      white += p[0] > 250 && p[1] > 250 && p[2] > 250;
    }
  EXPECT_EQ(white, 0) << total;
}

TEST(HeatmapPlot, StatsAndAutoRange) {
  const OrientationMap m = test::linear_grid_map(10, 90);
  const MapStats st = map_stats(m, "X1");
  EXPECT_EQ(st.infeasible, 9u * 37u);
  EXPECT_NEAR(st.min, 0.6, 1e-12);
  EXPECT_NEAR(st.max, 0.6 + 0.4 * 270 / 360, 1e-12);
  const ColorScale a = scale_for(m, "X1", true);
  EXPECT_NEAR(a.lo, 0.6, 1e-12);
  EXPECT_NEAR(a.hi, 0.9, 1e-12);
  const ColorScale f = scale_for(m, "X1", false);
  EXPECT_DOUBLE_EQ(f.hi, 1.0);
}

TEST(HeatmapPlot, StatusMapOfAFeasibilityCsv) {
  const OrientationMap m = parse_orientation_csv(
      "roll_deg,pitch_deg,status\n-180,-180,feasible\n-180,180,feasible\n180,-180,infeasible\n180,180,infeasible\n",
      "feasibility_q.csv");
  const RgbaImage img = draw(m, "");
  expect_color(pixel(img, -100, 0), kFeasibleColor);
  expect_color(pixel(img, 100, 0), kInfeasibleColor);
}

TEST(HeatmapPlot, ColorBarsHaveFiveToElevenTicksOnEveryScale) {
  int d = -1;
  auto t = colorbar_ticks({0.6, 1.0}, &d);  // the paper's X1 scale: every 0.1
  ASSERT_EQ(t.size(), 5u);
  EXPECT_NEAR(t.front(), 0.6, 1e-12);
  EXPECT_NEAR(t.back(), 1.0, 1e-12);
  EXPECT_EQ(d, 1);
  EXPECT_EQ(colorbar_ticks({0.3, 1.0}).size(), 8u);  // X2 0.3..1.0
  t = colorbar_ticks({0.87, 1.0}, &d);               // a map's own narrow range (hex_fix push-only X1)
  EXPECT_EQ(t.size(), 6u);                           // 0.875, 0.9, ..., 1.0
  EXPECT_EQ(d, 3);
  for (const ColorScale s : {ColorScale{0, 1}, {0.123, 0.129}, {3, 250}, {-7.5, 12}, {0.5, 0.5001}}) {
    t = colorbar_ticks(s, &d);
    EXPECT_GE(t.size(), 5u) << s.lo << ".." << s.hi;
    EXPECT_LE(t.size(), 11u) << s.lo << ".." << s.hi;
    for (double v : t) EXPECT_TRUE(v >= s.lo - 1e-9 && v <= s.hi + 1e-9) << v;
    // Labels with `d` decimals tell neighbouring ticks apart.
    for (std::size_t k = 1; k < t.size(); ++k)
      EXPECT_NE(fmt::format("{:.{}f}", t[k], d), fmt::format("{:.{}f}", t[k - 1], d));
  }
}

TEST(HeatmapPlot, ColorBarLabelsStayClearOfTheMap) {
  const OrientationMap m = test::linear_grid_map(2, 120);
  const RgbaImage img = draw(m, "X1");
  const HeatmapLayout L = heatmap_layout();
  // Between the map's right edge and the bar: background only.
  for (int y = L.plot_y; y < L.plot_y + L.plot_size; ++y)
    for (int x = L.plot_x + L.plot_size + 2; x < L.bar_x - 2; ++x) {
      const std::uint8_t* p = img.at(x, y);
      ASSERT_TRUE(p[0] > 240 && p[1] > 240 && p[2] > 240) << x << "," << y;
    }
  // The tick labels right of the bar fit in the figure.
  int dark_right = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = L.bar_x + L.bar_w + 6; x < img.width; ++x) dark_right += img.at(x, y)[0] < 100;
  EXPECT_GT(dark_right, 50);
  for (int y = 0; y < img.height; ++y) EXPECT_GT(img.at(img.width - 1, y)[0], 240);
}
