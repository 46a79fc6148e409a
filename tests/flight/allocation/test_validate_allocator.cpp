// Validation of the flight allocator against the analysis optimum
// (flight/allocation/validate_allocator.hpp, `momav validate`): run (a) matches the
// efficiency analysis's own map (analysis/efficiency.hpp with drag torque),
// run (b) departs only where an arm's optimal throttle is below the band.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "analysis/efficiency.hpp"
#include "core/rotation.hpp"
#include "flight/allocation/validate_allocator.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::analysis;
using namespace momav::flight;
namespace {

class ValidateAllocatorTest : public ::testing::Test {
 protected:
  Airframe af = load_airframe(test::geometry("momav"));
  AllocatorSettings settings = load_allocator_settings(test::geometry("momav"));
  OrientationGrid grid = make_grid("paper:30");
  ValidateOptions opt;
  void SetUp() override { opt.progress = false; }
};

TEST_F(ValidateAllocatorTest, MatchedRunReachesTheEfficiencyAnalysisOptimumEverywhere) {
  AllocatorSettings matched = settings;
  matched.lower_band_penalty = false;
  const ValidateRun run = validate_allocator(af, matched, grid, opt, "matched");
  EfficiencyOptions eo;
  eo.drag_torque = true;
  eo.progress = false;
  eo.threads = 1;
  const EfficiencyMap map = compute_efficiency(af, grid, eo);
  ASSERT_EQ(run.points.size(), map.points.size());
  EXPECT_EQ(run.orientations, int(grid.points.size()));
  EXPECT_EQ(run.mismatches, 0);
  EXPECT_LE(run.max_abs_dX1, 1e-3);
  EXPECT_LE(run.max_abs_dX2, 1e-3);
  for (std::size_t k = 0; k < map.points.size(); ++k) {
    // the reference of the validation is the analysis's map ...
    EXPECT_NEAR(run.points[k].X1_opt, map.points[k].X1, 1e-9) << k;
    EXPECT_NEAR(run.points[k].X2_opt, map.points[k].X2, 1e-9) << k;
    // ... and the allocator reaches it
    EXPECT_NEAR(run.points[k].X1, map.points[k].X1, 1e-3) << k;
    EXPECT_NEAR(run.points[k].X2, map.points[k].X2, 1e-3) << k;
  }
}

TEST_F(ValidateAllocatorTest, PaperVariantAlsoMatchesFromThePseudoinverseStart) {
  AllocatorSettings matched = settings;
  matched.lower_band_penalty = false;
  matched.variant = SqpVariant::Paper;
  opt.start = ValidateStart::Pinv;
  const ValidateRun run = validate_allocator(af, matched, make_grid("sphere:200"), opt, "matched");
  EXPECT_EQ(run.mismatches, 0);
  EXPECT_LE(run.max_abs_dX1, 1e-3);
  EXPECT_LE(run.max_abs_dX2, 1e-3);
}

// As configured, the band's lower edge (upl = 0.05) holds an idle arm above
// its optimal throttle. At level hover every optimal throttle is inside the
// band (all six equal by symmetry): no departure. Where arm 0's axis is
// vertical (pitch -54.7 deg) its optimal thrust is nearly zero and the
// allocator must depart: it costs X1.
TEST_F(ValidateAllocatorTest, AsConfiguredRunDepartsOnlyWhereAnArmIsBelowTheBand) {
  OrientationGrid g;
  g.spec = "custom";
  g.kind = OrientationGrid::Kind::Sphere;
  const Eigen::Vector3d x0 = af.arms[0].rotation_axis;
  const double pitch_vertical = -rad2deg(std::atan2(x0.x(), x0.z()));
  // walk from level hover to the vertical-axis orientation in 1 degree steps
  const int steps = int(std::ceil(std::abs(pitch_vertical)));
  for (int k = 0; k <= steps; ++k) {
    Orientation o;
    o.pitch_deg = k == steps ? pitch_vertical : -double(k);
    o.up_body = up_in_body(0, deg2rad(o.pitch_deg));
    g.points.push_back(o);
  }
  opt.start = ValidateStart::Previous;
  const ValidateRun run = validate_allocator(af, settings, g, opt, "as_configured");
  const ValidatePoint& level = run.points[0];
  const ValidatePoint& vertical = run.points.back();
  EXPECT_NEAR(level.X1, level.X1_opt, 1e-6);
  EXPECT_NEAR(level.X2, level.X2_opt, 1e-6);
  EXPECT_LT(level.max_force_error_N, 1e-3);
  ASSERT_TRUE(vertical.settled);
  EXPECT_LT(vertical.X1, vertical.X1_opt - 1e-3);  // the idle arm costs efficiency
  EXPECT_GT(vertical.max_force_error_N, 0.1);
  EXPECT_TRUE(vertical.mismatch);
  EXPECT_EQ(run.at_dX1, steps);
}

TEST_F(ValidateAllocatorTest, CsvHasOneLinePerOrientation) {
  AllocatorSettings matched = settings;
  matched.lower_band_penalty = false;
  const OrientationGrid small = make_grid("sphere:20");
  const ValidateRun run = validate_allocator(af, matched, small, opt, "matched");
  const std::string path = test::temp_dir("validate_csv") + "/v.csv";
  write_validate_csv(run, path);
  std::ifstream in(path);
  std::string line;
  int lines = 0;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("roll_deg,pitch_deg,yaw_deg,X1_opt", 0), 0u);
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 20);
}

TEST(ValidateCli, JsonHasTheContractFieldsAndPasses) {
  const auto r = test::run_momav("validate geometries/momav.yaml --grid paper:45 --json --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"max_abs_dX1", "max_abs_dX2", "max_force_error_N", "orientations", "mismatches"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["orientations"].get<int>(), 81);  // 9 x 9 (-180..180 in 45 degree steps)
  EXPECT_EQ(j["mismatches"].get<int>(), 0);
  EXPECT_LE(j["max_abs_dX1"].get<double>(), 1e-3);
  ASSERT_TRUE(j.contains("as_configured"));
  for (const char* k : {"max_abs_dX1", "max_abs_dX2", "max_abs_dX1_at", "max_abs_dX2_at"})
    EXPECT_TRUE(j["as_configured"].contains(k)) << k;
  EXPECT_TRUE(j["as_configured"]["max_abs_dX1_at"].contains("roll_deg"));
}

TEST(ValidateCli, BadInputIsOneLineAndExit2) {
  auto r = test::run_momav("validate geometries/hex_fix.yaml --grid paper:45 --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("hex_fix"), std::string::npos) << r.err;
  r = test::run_momav("validate geometries/momav.yaml --grid paper:7 --quiet");
  EXPECT_EQ(r.status, 2);
  r = test::run_momav("validate geometries/momav.yaml --dt -1 --quiet");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--dt"), std::string::npos);
}

TEST(AllocateCli, SolvesOnceAndPrintsJson) {
  const auto r = test::run_momav(
      "allocate --geometry geometries/momav.yaml --orientation 30,20,10 --force 0,0,24.5 --torque 0,0,0.1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["throttle"].size(), 6u);
  EXPECT_EQ(j["arm_angle_deg"].size(), 6u);
  EXPECT_TRUE(j.contains("iterations"));
  EXPECT_LT(j["residual"].get<double>(), 1e-3);
  // the achieved world wrench is the requested one
  EXPECT_NEAR(j["force_world_N"][2].get<double>(), 24.5, 1e-3);
  EXPECT_NEAR(j["torque_world_Nm"][2].get<double>(), 0.1, 1e-3);
}

TEST(AllocateCli, BadVectorsAreExit2) {
  EXPECT_EQ(test::run_momav("allocate --orientation 1,2").status, 2);
  EXPECT_EQ(test::run_momav("allocate --force 0,0,nan").status, 2);
  EXPECT_EQ(test::run_momav("allocate --allocator magic").status, 2);
}

TEST(AllocateCli, SweepShowsThePseudoinverseFlipAndSqpDoesNot) {
  const auto r = test::run_momav("allocate --sweep --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["allocators"].size(), 2u);
  EXPECT_EQ(j["allocators"][0]["allocator"], "sqp");
  EXPECT_LE(j["allocators"][0]["max_arm_speed_rad_s"].get<double>(), 1.5 * 3.14);
  EXPECT_EQ(j["allocators"][1]["allocator"], "pinv");
  EXPECT_GT(j["allocators"][1]["max_arm_step_deg"].get<double>(), 150.0);
}

}  // namespace
}  // namespace momav
