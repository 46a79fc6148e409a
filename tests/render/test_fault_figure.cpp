// `momav faults --out DIR`: the cases' feasibility and X2 maps as a grid
// (render/fault_figure.hpp) and one CSV per case. References: MOMAV at 2.5 kg
// needs at most 0.25 x weight = 6.13 N per motor intact and 9.19 N with a
// motor out (docs/faults.md, closed form at the worst orientation), so at an
// 8 N limit the intact airframe hovers everywhere and each single failure
// does not: the figure must show red (infeasible) cells in the failure
// columns exactly where the failure case is infeasible, and none in the
// intact column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fmt/format.h>
#include <set>
#include <nlohmann/json.hpp>

#include "analysis/efficiency_csv.hpp"
#include "analysis/fault_analysis.hpp"
#include "core/airframe.hpp"
#include "render/color_scale.hpp"
#include "render/composite_figure.hpp"
#include "render/fault_figure.hpp"
#include "render/image.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::analysis;
namespace {

bool near(const std::uint8_t* p, const render::Rgb& c, int tol = 3) {
  return std::abs(p[0] - c.r * 255) <= tol && std::abs(p[1] - c.g * 255) <= tol && std::abs(p[2] - c.b * 255) <= tol;
}

TEST(FaultFigure, PanelsPerCaseAndInfeasibleCellsWhereTheCaseCannotHover) {
  const Airframe af = load_airframe(test::geometry("momav"));
  FaultOptions o;
  o.mass_kg = 2.5;
  o.max_thrust_N = 8.0;
  o.margins = false;
  o.progress = false;
  const OrientationGrid grid = make_grid("paper:10");
  const FaultReport r = analyze_faults(af, grid, o);
  ASSERT_EQ(r.cases.size(), 7u);  // intact + 6 single motor failures
  EXPECT_EQ(r.cases[0].feasible, r.cases[0].orientations);
  const std::string dir = test::temp_dir("fault_figure");
  const std::string path = dir + "/f.png";
  render::write_fault_figure(r, path, render::FigureFormat::Png);
  const render::RgbaImage img = render::read_png(path);
  const render::FaultFigureLayout L = render::fault_figure_layout(r);
  ASSERT_EQ(img.width, L.width);
  ASSERT_EQ(img.height, L.height);
  EXPECT_EQ(L.columns, render::kFaultFigureColumns);  // 7 cases: two rows of cases
  EXPECT_EQ(L.case_rows, 2);
  EXPECT_LT(img.width, 2000);
  // Pixel of grid orientation (roll, pitch) in case c, row (0 status, 1 X2).
  auto px = [&](int c, int row, double roll, double pitch) {
    return img.at(L.panel_x(c) + int((roll + 180) / 360 * L.panel),
                  L.panel_y(c, row) + int((180 - pitch) / 360 * L.panel));
  };

  for (int c = 1; c < 7; ++c) {
    const FaultCase& fc = r.cases[std::size_t(c)];
    ASSERT_GT(fc.orientations - fc.feasible, 0u) << fc.label();  // 9.19 N needed > 8 N somewhere
    int infeasible_checked = 0, feasible_checked = 0;
    for (std::size_t k = 0; k < grid.points.size(); ++k) {
      const Orientation& p = grid.points[k];
      if (std::abs(p.roll_deg) > 170 || std::abs(p.pitch_deg) > 170) continue;  // keep off the panel edges
      const bool inf = fc.status[k] == HoverStatus::Infeasible;
      if (inf) {
        EXPECT_TRUE(near(px(c, 0, p.roll_deg, p.pitch_deg), render::kInfeasibleColor)) << fc.label() << " " << k;
        // (The X2 row interpolates between cells: its red cells are counted below.)
        // The intact column at the same orientation is feasible: another colour.
        EXPECT_TRUE(near(px(0, 0, p.roll_deg, p.pitch_deg), render::kFeasibleColor)) << k;
        EXPECT_FALSE(near(px(0, 1, p.roll_deg, p.pitch_deg), render::kInfeasibleColor, 40)) << k;
        ++infeasible_checked;
      } else if (fc.status[k] == HoverStatus::Optimal && feasible_checked < 50) {
        EXPECT_TRUE(near(px(c, 0, p.roll_deg, p.pitch_deg), render::kFeasibleColor)) << fc.label() << " " << k;
        ++feasible_checked;
      }
    }
    EXPECT_GT(infeasible_checked, 0) << fc.label();
    // The X2 row shows red (infeasible) cells for the failure, none for the intact airframe.
    auto red_in = [&](int col, int row) {
      int n = 0;
      for (int y = L.panel_y(col, row); y < L.panel_y(col, row) + L.panel; ++y)
        for (int x = L.panel_x(col); x < L.panel_x(col) + L.panel; ++x) n += near(img.at(x, y), render::kInfeasibleColor);
      return n;
    };
    EXPECT_GT(red_in(c, 1), 0) << fc.label();
    EXPECT_EQ(red_in(0, 1), 0);
    // The case is named above its column: dark text pixels in the heading band.
    int dark = 0;
    for (int y = L.heading_y(c) - 8; y < L.heading_y(c) + 8; ++y)
      for (int x = L.panel_x(c) + 20; x < L.panel_x(c) + L.panel; ++x)
        if (img.at(x, y)[0] < 100) ++dark;
    EXPECT_GT(dark, 20) << fc.label();
    // Its summary ("feasible 93.2% (...)", "needs ... N per motor") under the heading.
    int summary = 0;
    for (int y = L.summary_y(c, 0) - 6; y < L.summary_y(c, 1) + 6; ++y)
      for (int x = L.panel_x(c); x < L.panel_x(c) + L.panel; ++x)
        if (img.at(x, y)[0] < 100) ++summary;
    EXPECT_GT(summary, 60) << fc.label();
  }
  // Failure panels differ from the intact one.
  EXPECT_NE(img.pixels, render::RgbaImage(img.width, img.height).pixels);
}

TEST(FaultFigure, LettersStayUniqueAndAnAllFeasibleMapStatesItsShareAndMargin) {
  std::set<std::string> letters;
  for (int k = 0; k < 800; ++k) letters.insert(render::panel_letter(k));
  EXPECT_EQ(letters.size(), 800u);
  EXPECT_EQ(render::panel_letter(0), "A");
  EXPECT_EQ(render::panel_letter(25), "Z");
  EXPECT_EQ(render::panel_letter(26), "AA");
  EXPECT_EQ(render::panel_letter(27), "AB");
  // MOMAV intact at 2.5 kg and 13 N needs 6.13 N at most (0.25 x weight, docs/faults.md):
  // every orientation hovers, and the box says so and gives the margin and that thrust.
  const Airframe af = load_airframe(test::geometry("momav"));
  FaultOptions o;
  o.mass_kg = 2.5;
  o.max_thrust_N = 13.0;
  o.progress = false;
  const FaultReport r = analyze_faults(af, make_grid("paper:20"), o);
  const FaultCase& intact = r.cases.at(0);
  ASSERT_EQ(intact.feasible, intact.orientations);
  const auto lines = render::fault_case_summary(r, intact);
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines[0], fmt::format("feasible at all {} orientations", intact.orientations));
  EXPECT_NE(lines[1].find("margin"), std::string::npos) << lines[1];
  EXPECT_NEAR(std::stod(lines[1].substr(lines[1].find("margin") + 7)), intact.force_margin_N, 0.01);
  EXPECT_NEAR(std::stod(lines[2].substr(6)), 0.25 * 2.5 * af.gravity_m_s2, 0.05);
  // 22 cases (intact, 6 singles, 15 pairs): at most six per row of cases, so four rows.
  FaultOptions o2 = o;
  o2.failures = 2;
  o2.margins = false;
  const FaultReport r2 = analyze_faults(af, make_grid("paper:30"), o2);
  ASSERT_EQ(r2.cases.size(), 22u);
  const render::FaultFigureLayout L = render::fault_figure_layout(r2);
  EXPECT_EQ(L.case_rows, 4);
  EXPECT_LT(L.width, 2000);
  std::set<std::string> labels;
  for (const FaultCase& c : r2.cases) labels.insert(c.label());
  EXPECT_EQ(labels.size(), r2.cases.size());
}

TEST(FaultFigure, CliWritesTheFigureAndOneCsvPerCaseThatPlotReadsBack) {
  const std::string dir = test::temp_dir("fault_figure_cli");
  auto r = test::run_momav("-q faults momav --max-thrust 8 --grid paper:20 --no-margins --json --out " + dir);
  ASSERT_EQ(r.status, 3) << r.err;  // single failures cannot hover everywhere at 8 N
  const auto j = nlohmann::json::parse(r.out);
  const std::string fig = j.at("figure").get<std::string>();
  EXPECT_EQ(fig, dir + "/faults_momav.png");
  const render::RgbaImage img = render::read_png(fig);
  EXPECT_EQ(img.width, render::fault_figure_layout(7).width);
  ASSERT_EQ(j.at("cases").size(), 7u);
  const std::string csv1 = j.at("cases").at(1).at("csv").get<std::string>();
  EXPECT_EQ(csv1, dir + "/faults_momav_motor_0.csv");
  const OrientationMap m = read_orientation_csv(csv1);
  EXPECT_TRUE(m.is_grid);
  EXPECT_EQ(m.samples.size(), j.at("cases").at(1).at("orientations").get<std::size_t>());
  EXPECT_EQ(m.count(PointStatus::Feasible), j.at("cases").at(1).at("feasible").get<std::size_t>());
  EXPECT_EQ(read_orientation_csv(dir + "/faults_momav_intact.csv").count(PointStatus::Infeasible), 0u);
  r = test::run_momav("plot " + csv1 + " --out " + dir + "/re");
  EXPECT_EQ(r.status, 0) << r.err;
  r = test::run_momav("faults momav --format jpg --out " + dir + "/bad");
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad/faults_momav.jpg"));
}

}  // namespace
}  // namespace momav
