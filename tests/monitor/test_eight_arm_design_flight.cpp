// A new user's path with an eight-arm airframe: `momav design --arms 8`
// writes a flyable file (defaults said on stderr), `momav fly --sim` flies the
// paper's orientation sweep with it, and the log, its figure, the replay and
// the monitor's airframe JSON carry eight arms.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/airframe.hpp"
#include "monitor/airframe_json.hpp"
#include "monitor/flight_log_reader.hpp"
#include "monitor/telemetry_json.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using momav::test::run_momav;

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();  // a trailing empty cell
  return out;
}
int columns_with_stem(const std::vector<std::string>& header, const std::string& stem) {
  int n = 0;
  for (const auto& h : header)
    if (h.rfind(stem, 0) == 0 && h.size() > stem.size() && std::isdigit(static_cast<unsigned char>(h[stem.size()]))) ++n;
  return n;
}
}  // namespace

TEST(EightArmDesignFlight, DesignFliesTheOrientationSweepAndEveryViewShowsEightArms) {
  const std::string dir = test::temp_dir("eight_arm_design");
  const auto d = run_momav("design --arms 8 --evaluations 120 --starts 2 --no-figure --out " + dir);
  ASSERT_EQ(d.status, 0) << d.err;
  const std::string af_path = dir + "/design_8_rot_X2_ls.yaml";
  ASSERT_TRUE(std::filesystem::exists(af_path)) << d.out;
  // The defaults it used are said on stderr.
  for (const char* what : {"default mass_kg", "default inertia_kg_m2", "default pose_controller", "default ground_contact"})
    EXPECT_NE(d.err.find(what), std::string::npos) << what << "\n" << d.err;
  const Airframe af = load_airframe(af_path);
  ASSERT_EQ(af.arm_count(), 8);
  ASSERT_TRUE(af.mass_kg.has_value());
  // The reference (momav.yaml, 2.50 kg for six arms) per arm, times eight.
  EXPECT_NEAR(*af.mass_kg, 2.50 * 8 / 6, 1e-9);
  ASSERT_TRUE(af.inertia_kg_m2.has_value());

  const std::string log = dir + "/flight.csv";
  const auto f = run_momav("fly --sim --fast --airframe " + af_path + " --trajectory orientation-sweep --json --log " + log);
  ASSERT_EQ(f.status, 0) << f.err << f.out;
  const auto j = nlohmann::json::parse(f.out);
  EXPECT_TRUE(j["faults"].empty()) << f.out;

  // The log: eight of each per-arm column.
  std::ifstream in(log);
  std::string header_line, row;
  ASSERT_TRUE(std::getline(in, header_line));
  const auto header = split(header_line);
  for (const char* stem : {"throttle_", "arm_setpoint_rad_", "arm_angle_rad_", "current_A_", "rpm_"})
    EXPECT_EQ(columns_with_stem(header, stem), 8) << stem;
  long rows = 0, armed_rows_with_thrust_on_arm7 = 0;
  std::size_t c7 = 0;
  for (std::size_t k = 0; k < header.size(); ++k)
    if (header[k] == "throttle_7") c7 = k;
  while (std::getline(in, row)) {
    const auto cells = split(row);
    ASSERT_EQ(cells.size(), header.size());
    ++rows;
    if (cells[1] == "armed" && std::stod(cells[c7]) > 0.05) ++armed_rows_with_thrust_on_arm7;
  }
  EXPECT_GT(rows, 250 * 60);
  EXPECT_GT(armed_rows_with_thrust_on_arm7, 250 * 60);  // the eighth motor carries load through the sweep

  // The figure is drawn from those columns.
  const auto p = run_momav("plot " + log + " --format svg --out " + dir);
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_GT(std::filesystem::file_size(dir + "/flight.svg"), 1000u);

  // The replay: frames of eight arms, their JSON state with eight throttles.
  const auto frames = monitor::read_flight_log_csv(log);
  ASSERT_FALSE(frames.empty());
  EXPECT_EQ(frames.front().arm_count, 8);
  const nlohmann::json state = monitor::frame_to_json(frames[frames.size() / 2]);
  EXPECT_EQ(state["arm_count"], 8);
  EXPECT_EQ(state["throttle"].size(), 8u);
  EXPECT_EQ(state["arm_angle_rad"].size(), 8u);
  // The page's airframe: the file's eight arms.
  const nlohmann::json a = monitor::airframe_json(af);
  EXPECT_EQ(a["arm_count"], 8);
  ASSERT_EQ(a["arms"].size(), 8u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(a["arms"][i]["position_m"][0].get<double>(), af.arms[std::size_t(i)].position_m.x());
    EXPECT_EQ(a["arms"][i]["spin"].get<int>(), af.arms[std::size_t(i)].spin);
  }
  // Replaying it against the six-arm default airframe is refused with both counts.
  const auto m = run_momav("monitor --replay " + log + " --http 0");
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("8 arms"), std::string::npos) << m.err;
  EXPECT_NE(m.err.find("has 6"), std::string::npos) << m.err;
}
