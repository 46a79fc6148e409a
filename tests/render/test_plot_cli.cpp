// `momav plot`, `momav render` and `efficiency --plot` as a user runs them:
// files written, JSON on stdout, exit 2 with one clear line on bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "render/image.hpp"
#include "render/map_figures.hpp"
#include "test_support.hpp"

using namespace momav;
namespace fs = std::filesystem;

namespace {
void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
bool one_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }
}  // namespace

TEST(PlotCli, TitlesFromFileStems) {
  EXPECT_EQ(render::title_from_stem("efficiency_oct_rot"), "oct_rot");
  EXPECT_EQ(render::title_from_stem("efficiency_odar_fix_unidirectional"), "odar_fix (unidirectional)");
  EXPECT_EQ(render::title_from_stem("efficiency_momav_max13N"), "momav (max13N)");
  EXPECT_EQ(render::title_from_stem("feasibility_momav_unidirectional_m2.5kg_max13N_minmax"),
            "momav (unidirectional m2.5kg max13N minmax)");
  EXPECT_EQ(render::title_from_stem("mine"), "mine");
}

TEST(PlotCli, EfficiencyPlotThenReplotFromTheCsv) {
  const std::string dir = test::temp_dir("plotcli");
  auto r = test::run_momav("-q efficiency oct_rot --grid paper:10 --plot --json --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at(0).at("plots").size(), 2u);
  const render::RgbaImage x1 = render::read_png(dir + "/efficiency_oct_rot_X1.png");
  EXPECT_EQ(x1.width, render::heatmap_layout().width);
  ASSERT_TRUE(fs::exists(dir + "/efficiency_oct_rot_X2.png"));
  // Re-plot from the CSV into another directory: the same pixels.
  r = test::run_momav("plot " + dir + "/efficiency_oct_rot.csv --json --out " + dir + "/re");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out).at("files").size(), 2u);
  EXPECT_EQ(render::read_png(dir + "/re/efficiency_oct_rot_X1.png").pixels, x1.pixels);
  // Composite without icons, and sphere views as SVG.
  r = test::run_momav("plot " + dir + "/efficiency_oct_rot.csv " + dir +
                      "/efficiency_oct_rot.csv --composite both --no-icons --label a --label b --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/both.png"));
  r = test::run_momav("plot " + dir + "/efficiency_oct_rot.csv --sphere --no-heatmap --format svg --metric X2 --out " +
                      dir + "/s");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/s/efficiency_oct_rot_X2_sphere.svg"));
  EXPECT_FALSE(fs::exists(dir + "/s/efficiency_oct_rot_X2.svg"));
}

TEST(PlotCli, BadCsvsExitTwoWithOneLineAndNoFile) {
  const std::string dir = test::temp_dir("plotcli_bad");
  auto r = test::run_momav("plot " + dir + "/missing.csv --out " + dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.csv: no such file"), std::string::npos) << r.err;
  EXPECT_TRUE(one_line(r.err)) << r.err;

  write(dir + "/bad.csv", "roll_deg,pitch_deg,status,X1\n0,0,optimal,0.9\n0,2,optimal,zero\n");
  r = test::run_momav("plot " + dir + "/bad.csv --out " + dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.csv: line 3, column 4 (X1)"), std::string::npos) << r.err;
  EXPECT_TRUE(one_line(r.err)) << r.err;

  write(dir + "/good.csv", "roll_deg,pitch_deg,status,X1\n0,0,optimal,0.9\n0,2,optimal,0.8\n");
  r = test::run_momav("plot " + dir + "/good.csv --metric X7 --out " + dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("X7"), std::string::npos) << r.err;
  r = test::run_momav("plot " + dir + "/good.csv --range X1=1,0.5 --out " + dir);
  EXPECT_EQ(r.status, 2);
  r = test::run_momav("plot " + dir + "/good.csv --format gif --out " + dir);
  EXPECT_EQ(r.status, 2);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".png") << e.path();
}

TEST(RenderCli, WritesOnePngPerGeometryAndRejectsBadOptions) {
  const std::string dir = test::temp_dir("rendercli");
  auto r = test::run_momav("render tet_rot sqr_rot --size 120x90 --supersample 1 --json --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.size(), 2u);
  const render::RgbaImage img = render::read_png(dir + "/render_sqr_rot.png");
  EXPECT_EQ(img.width, 120);
  EXPECT_EQ(img.height, 90);
  r = test::run_momav("render hex_rot --arm-angles 10,20 --out " + dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--arm-angles"), std::string::npos) << r.err;
  r = test::run_momav("render hex_rot --size 100 --out " + dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
  r = test::run_momav("render hex_rot --orientation 10,20 --out " + dir);
  EXPECT_EQ(r.status, 2);
  r = test::run_momav("render hex_rot --arm-angles 0,60,120,180,240,300 --orientation 30,0,0 -o " + dir + "/h.png");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/h.png"));
  EXPECT_FALSE(fs::exists(dir + "/render_hex_rot.png"));
}
