// momav motor fit / compare as a user runs them (tables, JSON, bad input).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sizing/motor_model.hpp"
#include "synthetic_stand_log.hpp"
#include "test_support.hpp"

using namespace momav;
using ::testing::HasSubstr;

namespace {
std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST(MotorFitCommand, WritesAModelAndPrintsTheStepTable) {
  const std::string dir = test::temp_dir("cmd_fit");
  const std::string log = write(dir, "syn.csv", test::SyntheticStand{}.csv());
  const std::string out = dir + "/syn_motor.yaml";
  const auto r = test::run_momav("motor fit '" + log + "' --voltage 23.1 --out '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("throttle"));
  EXPECT_THAT(r.out, HasSubstr("eff_N/W"));
  const sizing::MotorModel m = sizing::load_motor_model(out);
  EXPECT_EQ(m.name(), "syn_motor");
  EXPECT_NEAR(m.thrust(0.5), 22 * 0.25 + 1.0, 0.08);
}

TEST(MotorFitCommand, FewNanLinesAreDroppedWithAWarning) {
  const std::string dir = test::temp_dir("cmd_fit_nan");
  std::string csv = test::SyntheticStand{}.csv();
  // Blank the current of one line in the middle of the file.
  std::size_t pos = csv.size() / 2;
  pos = csv.find('\n', pos) + 1;
  const std::size_t end = csv.find('\n', pos);
  std::string line = csv.substr(pos, end - pos);
  std::size_t c = 0;
  for (int k = 0; k < 6; ++k) c = line.find(',', c) + 1;  // esc_curr is the 7th field
  line.replace(c, line.find(',', c) - c, "nan");
  csv.replace(pos, end - pos, line);
  const auto r = test::run_momav("motor fit '" + write(dir, "nan1.csv", csv) + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("1 lines with NaN/inf/empty values dropped"));
  EXPECT_NO_THROW(nlohmann::json::parse(r.out));
}

TEST(MotorFitCommand, JsonHasStepsAndModel) {
  const std::string dir = test::temp_dir("cmd_fit_json");
  const std::string log = write(dir, "syn.csv", test::SyntheticStand{}.csv());
  const auto r = test::run_momav("motor fit '" + log + "' --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["steps"].size(), 13u);
  EXPECT_NEAR(j["steps"][0]["throttle"].get<double>(), 0.2, 1e-9);
  EXPECT_NEAR(j["steps"][0]["thrust_N"].get<double>(), 22 * 0.04 + 0.4, 0.06);
  EXPECT_TRUE(j["model"]["thrust_constant_extrapolated"].get<bool>());
}

TEST(MotorFitCommand, BadLogsExitTwoWithOneLineAndNoFile) {
  const std::string dir = test::temp_dir("cmd_fit_bad");
  const std::string out = dir + "/never.yaml";
  const std::string header = "com_ts,esc_setp,esc_volt,esc_curr,esc_rpm,bota_fy,bota_fz\n";
  struct Case {
    std::string name, text, expect;
  };
  std::string flat = header;
  for (int k = 0; k < 100; ++k) flat += std::to_string(0.01 * k) + ",0.3,23,2,7000,4,0\n";
  std::string nan = header;
  for (int k = 0; k < 100; ++k) nan += std::to_string(0.01 * k) + (k % 3 ? ",0.3,23,2,7000,4,0\n" : ",0.3,nan,2,7000,4,0\n");
  const std::vector<Case> cases = {
      {"nocol.csv", "com_ts,esc_setp,esc_volt,esc_rpm,bota_fy,bota_fz\n1,0.2,23,4000,1,1\n", "esc_curr"},
      {"back.csv", header + "1,0.2,23,0.5,4000,1,1\n0.5,0.2,23,0.5,4000,1,1\n", "backwards"},
      {"flat.csv", flat, "no throttle steps"},
      {"nan.csv", nan, "NaN"},
  };
  for (const auto& c : cases) {
    const std::string log = write(dir, c.name, c.text);
    const auto r = test::run_momav("motor fit '" + log + "' --out '" + out + "'");
    EXPECT_EQ(r.status, 2) << c.name;
    EXPECT_THAT(r.err, HasSubstr(c.name));
    EXPECT_THAT(r.err, HasSubstr(c.expect));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  EXPECT_EQ(test::run_momav("motor fit /nonexistent.csv").status, 2);
}

TEST(MotorFitCommand, PaperLogReportsTheUnreliableStep) {
  MOMAV_REQUIRE_SHARED(ref);
  const auto r = test::run_momav("motor fit '" + ref + "/thrust-stand/slipring-before-esc.csv' --voltage 23.1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("UNRELIABLE: motor fault"));
  EXPECT_THAT(r.err, HasSubstr("throttle 0.8 not fitted"));
}

TEST(MotorCompareCommand, PaperAfterEscIsAbout90Percent) {
  MOMAV_REQUIRE_SHARED(ref);
  const std::string d = ref + "/thrust-stand/";
  const auto r = test::run_momav("motor compare '" + d + "no-slipring.csv' '" + d + "slipring-after-esc.csv' --voltage 23.1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["relative_efficiency"].get<double>(), 0.90, 0.03);
  EXPECT_NEAR(j["band_N"][0].get<double>(), 4.8, 1e-12);
}

TEST(MotorCompareCommand, BandOutsideTheDataExitsTwo) {
  const std::string m = test::repo_dir() + "/configs/motors/tmotor_f100_8331.yaml";
  const auto r = test::run_momav("motor compare '" + m + "' '" + m + "' --band 0.5,30");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("not inside the common fitted range"));
}
