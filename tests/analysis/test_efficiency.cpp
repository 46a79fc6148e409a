// Efficiency maps against the paper's published table and closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "analysis/efficiency.hpp"
#include "core/airframe.hpp"
#include "core/rotation.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::analysis;

namespace {
struct TableRow {
  std::string name;
  double X1min, X1max, X2min, X2max;
};
std::vector<TableRow> read_paper_table(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "geometry,X1_min,X1_max,X2_min,X2_max");
  std::vector<TableRow> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream ss(line);
    TableRow r;
    std::string cell;
    std::getline(ss, r.name, ',');
    double* v[4] = {&r.X1min, &r.X1max, &r.X2min, &r.X2max};
    for (double* p : v) {
      std::getline(ss, cell, ',');
      *p = std::stod(cell);
    }
    rows.push_back(r);
  }
  return rows;
}

EfficiencyOptions quiet() {
  EfficiencyOptions o;
  o.progress = false;
  return o;
}
}  // namespace

TEST(Efficiency, RotatingArmsReproduceThePaperTable) {
  MOMAV_REQUIRE_SHARED(ref);
  const auto rows = read_paper_table(ref + "/paper-table-rotating.csv");
  ASSERT_EQ(rows.size(), 5u);
  const OrientationGrid grid = make_grid("paper");
  for (const auto& row : rows) {
    const Airframe af = load_airframe(test::geometry(row.name));
    const EfficiencySummary s = summarize(compute_efficiency(af, grid, quiet()));
    ASSERT_EQ(s.feasible, grid.points.size());
    // The paper prints two decimals, and a maximum above 0.985 as 1.00.
    EXPECT_NEAR(s.X1.min, row.X1min, 0.01) << row.name;
    EXPECT_NEAR(s.X1.max, row.X1max, 0.01 + (row.X1max == 1.0 ? 0.005 : 0.0)) << row.name;
    EXPECT_NEAR(s.X2.min, row.X2min, 0.01) << row.name;
    EXPECT_NEAR(s.X2.max, row.X2max, 0.01 + (row.X2max == 1.0 ? 0.005 : 0.0)) << row.name;
  }
}

TEST(Efficiency, PaperTextFigures) {
  // Section II: octahedron X1 in [0.82, 1.00], X2 in [0.67, 0.82]; the X2
  // minimum with a vertex (arm axis) vertical is 4 of 6 motors: 2/3; X1 minimum
  // 1 - 18% with a face vertical: sqrt(2/3).
  const Airframe af = load_airframe(test::geometry("oct_rot"));
  const OrientationGrid grid = make_grid("paper");
  const EfficiencyMap map = compute_efficiency(af, grid, quiet());
  const EfficiencySummary s = summarize(map);
  EXPECT_NEAR(s.X2.min, 2.0 / 3.0, 2e-3);
  EXPECT_NEAR(s.X1.min, std::sqrt(2.0 / 3.0), 2e-3);
  // With an arm axis exactly vertical X2 reaches the grid minimum (4 of 6
  // motors lift: 2/3 for an exact octahedron).
  const WrenchMap wm(af, WrenchMap::Options{false});
  const HoverProblem hp(wm);
  const HoverResult r = hp.solve(hp.hover_wrench(af.arms[0].rotation_axis, 1.0));
  EXPECT_LE(efficiency_metrics(r.thrust, 1.0).X2, s.X2.min + 1e-3);
}

TEST(Efficiency, FlippingGravityGivesTheSameMetrics) {
  // X(g) = X(-g): the least-norm allocation is linear in the target, so
  // flipping gravity flips every force. Compare points (roll, pitch) and
  // (roll + 180, -pitch), which have opposite up vectors.
  const Airframe af = load_airframe(test::geometry("odar_fix"));
  const OrientationGrid grid = make_grid("paper:10");
  const EfficiencyMap map = compute_efficiency(af, grid, quiet());
  const int n = grid.rows;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const auto& a = grid.points[i * n + j];
      const int i2 = (i + n / 2) % (n - 1), j2 = n - 1 - j;
      const auto& b = grid.points[i2 * n + j2];
      ASSERT_LT((a.up_body + b.up_body).norm(), 1e-9);
      EXPECT_NEAR(map.points[i * n + j].X1, map.points[i2 * n + j2].X1, 1e-9);
      EXPECT_NEAR(map.points[i * n + j].X2, map.points[i2 * n + j2].X2, 1e-9);
    }
}

TEST(Efficiency, FixedTiltConfigurationsMatchAnIndependentComputation) {
  // Reference values from a separate program written by a reviewer straight
  // from paper-configurations.md: vectors rotated into the world frame with a
  // hand-written R = Rz Ry Rx, minimum-norm solve by SVD, signed thrusts, the
  // paper grid. (The paper's Fig. 3 shows these maps; it prints no table.)
  struct Ref {
    const char* name;
    double X1min, X1max, X2min, X2max;
  } refs[] = {
      {"oct_fix", 0.6324884, 0.8164384, 0.3333120, 0.4672568},
      {"cub_fix", 0.5773503, 0.8115529, 0.3333337, 0.5773503},
      {"odar_fix", 0.2516028, 0.9513718, 0.2232650, 0.6843596},
      {"o7p_fix", 0.4654784, 0.8169075, 0.2057009, 0.5599822},
      {"hex_fix", 0.3711563, 1.0000000, 0.2401926, 0.8660254},
  };
  const OrientationGrid grid = make_grid("paper");
  for (const auto& r : refs) {
    const EfficiencySummary s = summarize(compute_efficiency(load_airframe(test::geometry(r.name)), grid, quiet()));
    EXPECT_NEAR(s.X1.min, r.X1min, 2e-7) << r.name;
    EXPECT_NEAR(s.X1.max, r.X1max, 2e-7) << r.name;
    EXPECT_NEAR(s.X2.min, r.X2min, 2e-7) << r.name;
    EXPECT_NEAR(s.X2.max, r.X2max, 2e-7) << r.name;
  }
}

TEST(Efficiency, IpoptAndClosedFormMapsAgree) {
  const OrientationGrid grid = make_grid("sphere:60");
  for (const char* n : {"tet_rot", "cub_fix", "o7p_fix"}) {
    const Airframe af = load_airframe(test::geometry(n));
    EfficiencyOptions cf = quiet(), ip = quiet();
    ip.solver = HoverSolver::Ipopt;
    const EfficiencyMap a = compute_efficiency(af, grid, cf), b = compute_efficiency(af, grid, ip);
    EXPECT_EQ(a.ipopt_solves, 0u);
    EXPECT_EQ(b.ipopt_solves, grid.points.size());
    for (std::size_t k = 0; k < grid.points.size(); ++k) {
      ASSERT_EQ(b.points[k].status, HoverStatus::Optimal);
      EXPECT_NEAR(a.points[k].X1, b.points[k].X1, 1e-6) << n;
      EXPECT_NEAR(a.points[k].X2, b.points[k].X2, 1e-6) << n;
    }
  }
}

TEST(Efficiency, UnidirectionalReportsInfeasibleOrientations) {
  // A hexagon with tilted push-only propellers hovers only near level; other
  // orientations have no allocation and are never reported as numbers.
  const Airframe af = load_airframe(test::geometry("hex_fix"));
  EfficiencyOptions o = quiet();
  o.unidirectional = true;
  const EfficiencyMap map = compute_efficiency(af, make_grid("sphere:100"), o);
  const EfficiencySummary s = summarize(map);
  EXPECT_GT(s.infeasible, 0u);
  EXPECT_GT(s.feasible, 0u);
  // Level is feasible: all six thrusts equal and positive (cos 30 deg each way).
  EXPECT_NEAR(summarize(compute_efficiency(af, make_grid("paper:180"), o)).X1.max, std::cos(kPi / 6), 1e-9);
  EXPECT_EQ(s.failed, 0u);
  for (const auto& p : map.points)
    if (p.status == HoverStatus::Optimal) EXPECT_GE(p.thrust.minCoeff(), -1e-9);
  // The stricter problem can only raise the optimal sum of squared thrusts.
  const EfficiencyMap free = compute_efficiency(af, make_grid("sphere:100"), quiet());
  for (std::size_t k = 0; k < map.points.size(); ++k)
    if (map.points[k].status == HoverStatus::Optimal) {
      EXPECT_GE(map.points[k].thrust.squaredNorm(), free.points[k].thrust.squaredNorm() - 1e-9);
    }
}
