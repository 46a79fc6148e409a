// The robustness features as a user meets them: the motion-capture flags and files of
// `momav fly --sim` (bad values exit 2 naming the option or field, no log is
// left), `momav bench robustness --json` (its fields, zero faults, a figure),
// and `momav plot` of a flight log.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "test_support.hpp"

using momav::test::run_momav;

TEST(CmdFlyMocap, BadMotionCaptureValuesAreExitTwoNamingTheOption) {
  const std::string dir = momav::test::temp_dir("fly_mocap_bad");
  for (const std::string& bad : {"--pose-noise-mm -1", "--pose-noise-deg nan", "--pose-latency-ms -4",
                                 "--mocap-rate-hz 0", "--pose-drop-fraction 1.5", "--pose-occlusion-ms inf"}) {
    const auto r = run_momav("fly --sim --fast --trajectory hold --rest 0.2 " + bad + " --log " + dir + "/log.csv");
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << bad << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/log.csv")) << bad;
  }
  {
    std::ofstream f(dir + "/m.yaml");
    f << "rate_hz: 240\nframe_jitter_ms: 1\n";
  }
  const auto r = run_momav("fly --sim --fast --trajectory hold --mocap " + dir + "/m.yaml --log " + dir + "/log.csv");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("frame_jitter_ms"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/log.csv"));
}

TEST(CmdFlyMocap, NoisyFlightWithTheOptiTrackFileCompletesAndPlots) {
  const std::string dir = momav::test::temp_dir("fly_mocap_ok");
  // A flight that used to fault (0.2 mm, 0.1 deg, 4 ms, fitted motors), on the position sweep to keep it short.
  const auto r = run_momav("fly --sim --fast --trajectory position-sweep --rest 0.5 --motor tmotor_f100_8331 --mocap optitrack "
                           "--pose-noise-mm 1.0 --pose-noise-deg 0.2 --pose-latency-ms 12 --pose-drop-fraction 0.01 "
                           "--pose-occlusion-ms 50 --seed 3 --json --log " + dir + "/flight.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["faults"].empty());
  const auto p = run_momav("plot " + dir + "/flight.csv --out " + dir + " --format svg --json");
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/flight.svg"));
  EXPECT_GT(std::filesystem::file_size(dir + "/flight.svg"), 10000u);
}

TEST(CmdBenchRobustness, JsonFieldsZeroFaultsAndAFigure) {
  const std::string dir = momav::test::temp_dir("bench_robust");
  const auto r = run_momav("bench robustness --flights 1 --trajectory position-sweep --json --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.is_array());
  EXPECT_GE(j.size(), 15u);
  bool has_goal_level = false;
  for (const auto& l : j) {
    EXPECT_EQ(l["flights"], 1);
    EXPECT_EQ(l["faults"], 0) << l["level"];
    // Each flight is counted by its outcome: here every one flies its trajectory and lands.
    ASSERT_TRUE(l["outcomes"].is_object()) << l.dump();
    EXPECT_EQ(l["outcomes"].value("completed", 0), 1) << l["outcomes"].dump();
    for (const char* k : {"position_error_mm", "orientation_error_deg"})
      for (const char* f : {"mean", "sigma", "p90", "max"}) EXPECT_TRUE(l[k][f].is_number()) << k << "." << f;
    for (const char* f : {"trajectory", "noise_position_mm", "noise_orientation_deg", "latency_ms", "drop_fraction",
                          "occlusion_ms"})
      EXPECT_TRUE(l["level"].contains(f)) << f;
    if (l["level"]["noise_position_mm"] == 1.0 && l["level"]["latency_ms"] == 12.0 && l["level"]["drop_fraction"] == 0.01)
      has_goal_level = true;
  }
  EXPECT_TRUE(has_goal_level);
  EXPECT_TRUE(std::filesystem::exists(dir + "/bench-robustness.png"));
  EXPECT_EQ(run_momav("bench robustness --flights 0 --json").status, 2);
  EXPECT_EQ(run_momav("bench robustness --trajectory loop --json").status, 2);
}
