// The command-line contracts of momav family / sweep / design (docs/design.md),
// bad input, and the MPI run (mpirun -np 2) against the single-process one.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "core/airframe.hpp"
#include "design/mpi_ranks.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
namespace {

std::string tmpdir(const std::string& tag) {
  const auto d = std::filesystem::temp_directory_path() / ("momav_design_" + tag + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

TEST(DesignCli, FamilyWritesALoadableFile) {
  const std::string d = tmpdir("family");
  const auto r = test::run_momav("family tilted-polygon --arms 6 --param tilt_deg=30 --out " + d + "/t.yaml --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Airframe a = load_airframe(d + "/t.yaml");
  const Airframe hex = load_airframe(test::geometry("hex_fix"));
  for (int i = 0; i < 6; ++i) EXPECT_LT((a.arms[i].thrust_direction - hex.arms[i].thrust_direction).norm(), 1e-9);
  EXPECT_EQ(test::run_momav("-q family triangle --arms 6 --out " + d + "/x.yaml").status, 2);
  EXPECT_EQ(test::run_momav("-q family rotating-ring --arms 3 --out " + d + "/x.yaml").status, 2);
  EXPECT_EQ(test::run_momav("-q family rotating-ring --arms 6 --param bogus=1 --out " + d + "/x.yaml").status, 2);
  EXPECT_FALSE(std::filesystem::exists(d + "/x.yaml"));
  std::filesystem::remove_all(d);
}

TEST(DesignCli, SweepJsonCsvAndBadRanges) {
  const std::string d = tmpdir("sweep");
  const auto r = test::run_momav("-q sweep tilted-polygon --arms 6 --param tilt_deg=20:40:10 --out " + d + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 3u);
  EXPECT_EQ(j["rows"][1]["tilt_deg"], 30.0);
  EXPECT_NEAR(j["rows"][1]["X2_min"].get<double>(), 0.240192231, 1e-6);  // docs/feasibility.md: hex_fix
  EXPECT_TRUE(std::filesystem::exists(j["csv"].get<std::string>()));
  EXPECT_TRUE(std::filesystem::exists(j["figure"].get<std::string>()));
  for (const char* bad : {"tilt_deg=40:20:10", "tilt_deg=20:40:0", "tilt_deg=20:40:-5", "nope=1:2:1"})
    EXPECT_EQ(test::run_momav(std::string("-q sweep tilted-polygon --arms 6 --out ") + d + " --param " + bad).status, 2)
        << bad;
  EXPECT_EQ(test::run_momav("-q sweep nofamily --arms 6 --param x=1:2:1 --out " + d).status, 2);
  EXPECT_EQ(test::run_momav("-q sweep tilted-polygon --arms 13 --param tilt_deg=1:2:1 --out " + d).status, 2);
  std::filesystem::remove_all(d);
}

TEST(DesignCli, DesignJsonContractAndBadInput) {
  const std::string d = tmpdir("design");
  const auto r = test::run_momav("-q design --arms 6 --arm-type rotating --evaluations 200 --seed 3 --no-figure --out " +
                                 d + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"arms", "arm_type", "metric", "objective", "best", "evaluations", "wall_s", "ranks"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["arms"], 6);
  EXPECT_EQ(j["arm_type"], "rotating");
  EXPECT_EQ(j["metric"], "X2");
  EXPECT_EQ(j["objective"], "least-squares");
  EXPECT_EQ(j["ranks"], 1);
  EXPECT_LE(j["evaluations"].get<long>(), 200);
  const auto& b = j["best"];
  for (const char* k : {"value", "file", "worst_orientation"}) EXPECT_TRUE(b.contains(k)) << k;
  EXPECT_TRUE(b["worst_orientation"].contains("roll_deg"));
  EXPECT_TRUE(b["worst_orientation"].contains("pitch_deg"));
  // The file is valid input for other commands, with the same worst case.
  const auto w = test::run_momav("-q worst-case " + b["file"].get<std::string>() + " --metric X2 --json");
  ASSERT_EQ(w.status, 0) << w.err;
  EXPECT_NEAR(nlohmann::json::parse(w.out)["min"].get<double>(), b["value"].get<double>(), 1e-8);
  for (const char* bad : {"--arms 3", "--arms 13", "--arm-type wobbly", "--family triangle", "--min-arm-angle 120",
                          "--prop-radius 0.9", "--metric X3", "--objective l1", "--arm-type fixed --family rotating-ring",
                          "--evaluations 0", "--arms 7 --symmetry central", "--arms 8 --start hex_rot",
                          "--start hex_fix", "--start oct_rot --family rotating-ring", "--start /nonexistent.yaml"})
    EXPECT_EQ(test::run_momav(std::string("-q design --evaluations 50 --no-figure --out ") + d + " " + bad).status, 2)
        << bad;
  std::filesystem::remove_all(d);
}

// The library names the option field (DesignOptions.evaluations); the CLI's line names the flag.
TEST(DesignCli, BadOptionMessagesNameTheFlag) {
  const std::string d = tmpdir("flags");
  const std::pair<const char*, const char*> cases[] = {
      {"--evaluations 5", "momav: error: --evaluations: must be from 10 to 1e8"},
      {"--min-arm-angle 95", "momav: error: --min-arm-angle: no design with 6 arms can meet 95 deg"},
      {"--min-arm-angle=-5", "momav: error: --min-arm-angle: must be from 0 to 180 degrees"},
      {"--arms 8 --prop-radius 0.7", "momav: error: --prop-radius: no design with 8 arms of 1 m can clear"},
      {"--family triangle", "momav: error: --family: "}};
  for (const auto& [args, line] : cases) {
    const auto r = test::run_momav(std::string("-q design --no-figure --out ") + d + " " + args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err.rfind(line, 0), 0u) << args << ": " << r.err;
    EXPECT_EQ(r.err.find("DesignOptions"), std::string::npos) << r.err;
  }
  std::filesystem::remove_all(d);
}

TEST(DesignCli, MpiTwoRanksEqualOneProcess) {
  if (!design::mpi_available()) GTEST_SKIP() << "built without MPI";
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun not found";
  const std::string d = tmpdir("mpi");
  const std::string args = " -q design --arms 6 --metric X1 --evaluations 120 --starts 3 --seed 5 --threads 1 "
                           "--no-figure --json --out ";
  const auto one = test::run_momav(args + d + "/one");
  ASSERT_EQ(one.status, 0) << one.err;
  // run_momav quotes the binary; mpirun runs it.
  const std::string cmd = "mpirun -np 2 --allow-run-as-root --oversubscribe '" + std::string(MOMAV_EXE) + "'" + args +
                          d + "/two >" + d + "/two.json 2>" + d + "/two.err";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(d + "/two.json");
  const auto two = nlohmann::json::parse(in);
  const auto a = nlohmann::json::parse(one.out);
  EXPECT_EQ(two["ranks"], 2);
  EXPECT_EQ(a["ranks"], 1);
  EXPECT_EQ(two["best"]["value"], a["best"]["value"]);
  EXPECT_EQ(two["best"]["parameters"], a["best"]["parameters"]);
  EXPECT_EQ(two["evaluations"], a["evaluations"]);
  std::ifstream h1(d + "/one/design_6_rot_X1_ls_history.csv"), h2(d + "/two/design_6_rot_X1_ls_history.csv");
  const std::string s1((std::istreambuf_iterator<char>(h1)), {}), s2((std::istreambuf_iterator<char>(h2)), {});
  EXPECT_FALSE(s1.empty());
  EXPECT_EQ(s1, s2);
  std::filesystem::remove_all(d);
}

// Min-max with 2 local starts: one process runs them one after the other,
// 2 and 3 ranks spread every candidate over the ranks (cooperative
// candidates, design_search.hpp). Same search, same result, same history.
TEST(DesignCli, MpiCooperativeMinmaxTwoAndThreeRanksEqualOneProcess) {
  if (!design::mpi_available()) GTEST_SKIP() << "built without MPI";
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun not found";
  const std::string d = tmpdir("mpimm");
  const std::string args = " -q design --arms 6 --objective minmax --evaluations 40 --seed 4 --threads 1 "
                           "--no-figure --json --out ";
  const auto one = test::run_momav(args + d + "/one");
  ASSERT_EQ(one.status, 0) << one.err;
  const auto a = nlohmann::json::parse(one.out);
  std::ifstream h1(d + "/one/design_6_rot_X2_minmax_history.csv");
  const std::string s1((std::istreambuf_iterator<char>(h1)), {});
  EXPECT_FALSE(s1.empty());
  for (int np : {2, 3}) {
    const std::string out = d + "/np" + std::to_string(np);
    const std::string cmd = "mpirun -np " + std::to_string(np) + " --allow-run-as-root --oversubscribe '" +
                            std::string(MOMAV_EXE) + "'" + args + out + " >" + out + ".json 2>" + out + ".err";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(out + ".json");
    const auto b = nlohmann::json::parse(in);
    EXPECT_EQ(b["ranks"], np);
    EXPECT_EQ(b["starts"], 2);
    EXPECT_TRUE(b["timing"]["cooperative_local"]) << np;  // the path this test is about
    EXPECT_TRUE(b["timing"]["cooperative_verify"]) << np;
    EXPECT_EQ(b["best"]["value"], a["best"]["value"]) << np;
    EXPECT_EQ(b["best"]["parameters"], a["best"]["parameters"]) << np;
    EXPECT_EQ(b["best"]["gravity_body"], a["best"]["gravity_body"]) << np;
    EXPECT_EQ(b["evaluations"], a["evaluations"]) << np;
    std::ifstream h2(out + "/design_6_rot_X2_minmax_history.csv");
    const std::string s2((std::istreambuf_iterator<char>(h2)), {});
    EXPECT_EQ(s1, s2) << np;
  }
  std::filesystem::remove_all(d);
}

}  // namespace
}  // namespace momav
