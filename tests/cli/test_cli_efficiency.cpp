// The CLI as a user meets it: JSON contract, CSV output, bad input, --help on
// every subcommand, interruption.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "test_support.hpp"

using momav::test::run_momav;
namespace fs = std::filesystem;

namespace {
int count_lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}
}  // namespace

TEST(CliEfficiency, JsonContract) {
  const std::string out = momav::test::temp_dir("eff_json");
  const auto r = run_momav("efficiency hex_rot tet_rot --grid sphere:500 --json --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);  // stdout holds only JSON
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["name"], "hex_rot");
  EXPECT_EQ(j[1]["name"], "tet_rot");
  for (const auto& g : j)
    for (const char* m : {"X1", "X2"}) {
      ASSERT_TRUE(g[m].is_object());
      EXPECT_TRUE(g[m]["min"].is_number());
      EXPECT_TRUE(g[m]["max"].is_number());
      EXPECT_TRUE(g[m]["argmin"]["roll_deg"].is_number());
      EXPECT_TRUE(g[m]["argmin"]["pitch_deg"].is_number());
      EXPECT_LE(g[m]["min"].get<double>(), g[m]["max"].get<double>());
    }
  // hex_rot: level flight uses all six motors fully (X1 = X2 = 1); X2 min 0.5.
  EXPECT_NEAR(j[0]["X2"]["max"].get<double>(), 1.0, 0.01);
  EXPECT_NEAR(j[0]["X2"]["min"].get<double>(), 0.5, 0.01);
  // The CSV map: header + one row per orientation.
  std::ifstream csv(out + "/efficiency_hex_rot.csv");
  ASSERT_TRUE(csv.good());
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("roll_deg,pitch_deg,yaw_deg,up_x,up_y,up_z,status,X1,X2", 0), 0u);
  int rows = 0;
  std::string line;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 500);
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
}

TEST(CliEfficiency, UnidirectionalInfeasibleIsNotANumber) {
  const std::string out = momav::test::temp_dir("eff_uni");
  const auto r = run_momav("-q efficiency hex_fix --grid sphere:40 --unidirectional --json --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j[0]["infeasible"].get<int>(), 0);
  std::ifstream csv(out + "/efficiency_hex_fix_unidirectional.csv");
  ASSERT_TRUE(csv.good());
  std::string line;
  std::getline(csv, line);
  int infeasible = 0;
  while (std::getline(csv, line)) {
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
    if (line.find(",infeasible,") != std::string::npos) ++infeasible;
  }
  EXPECT_EQ(infeasible, j[0]["infeasible"].get<int>());
}

TEST(CliEfficiency, BadInputExitsTwoWithOneClearLine) {
  const std::string dir = momav::test::temp_dir("eff_bad");
  {
    std::ofstream f(dir + "/broken.yaml");
    f << "arms:\n  - position_m: [1, 0, 0]\n    rotation_axis: [1, 0]\n";
  }
  {
    std::ofstream f(dir + "/underactuated.yaml");
    f << "arms:\n  - position_m: [1, 0, 0]\n    rotation_axis: [1, 0, 0]\n"
         "  - position_m: [-1, 0, 0]\n    rotation_axis: [-1, 0, 0]\n";
  }
  struct Case {
    std::string args, must_contain;
  } cases[] = {
      {"efficiency " + dir + "/missing.yaml", "missing.yaml"},
      {"efficiency " + dir + "/broken.yaml --out " + dir, "arms[0].rotation_axis"},
      {"efficiency " + dir + "/underactuated.yaml --out " + dir, "not fully actuated"},
      {"efficiency oct_rot --grid sphere:0 --out " + dir, "--grid"},
      {"efficiency oct_rot --solver magic --out " + dir, "--solver"},
      {"efficiency oct_rot --max-thrust 5 --out " + dir, "--mass"},
      {"efficiency oct_rot --max-thrust -5 --mass 2 --out " + dir, "--max-thrust"},
      {"efficiency oct_rot --drag --out " + dir, "torque_constant_Nm"},
      {"efficiency oct_rot --grid paper:0.01 --out " + dir, "--grid"},
      {"efficiency " + dir + " --out " + dir, "is a directory"},
  };
  for (const auto& c : cases) {
    const auto r = run_momav("-q " + c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.must_contain), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // Nothing was written for the failed runs.
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().extension(), ".yaml") << e.path();
}

TEST(CliEfficiency, EachGeometryUsesItsOwnMass) {
  // With --max-thrust and no --mass every file's own mass_kg applies: a light
  // copy of the drone run after the real one must give the light copy's result.
  const std::string dir = momav::test::temp_dir("eff_mass");
  std::ifstream in(momav::test::geometry("momav"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string key = "mass_kg: 2.50";
  ASSERT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "mass_kg: 0.50");
  std::ofstream(dir + "/light.yaml") << text;
  const std::string common = " --grid paper:10 --max-thrust 6 --json --no-csv";
  const auto alone = run_momav("-q efficiency " + dir + "/light.yaml" + common);
  const auto both = run_momav("-q efficiency momav " + dir + "/light.yaml" + common);
  ASSERT_EQ(alone.status, 0) << alone.err;
  ASSERT_EQ(both.status, 0) << both.err;
  const auto a = nlohmann::json::parse(alone.out), b = nlohmann::json::parse(both.out);
  EXPECT_EQ(a[0]["feasible"], b[1]["feasible"]);
  EXPECT_EQ(a[0]["infeasible"].get<int>(), 0);  // 6 N motors lift 0.5 kg everywhere
  EXPECT_GT(b[0]["infeasible"].get<int>(), 0);  // but not 2.5 kg (4.9 N per motor at best)
}

TEST(CliEfficiency, FileLimitsApplyPerArm) {
  // A level hexagon with rotating arms: 1 kg, each arm lifts m g / 6 = 1.63 N
  // unbounded. Arm 0 limited to 1.0 N in the file: still hovers, the others
  // carry more, so X2 at level drops below 1; without --file-limits it is 1.
  const std::string dir = momav::test::temp_dir("eff_limits");
  std::ofstream f(dir + "/hex.yaml");
  f << "mass_kg: 1.0\nmotor:\n  max_thrust_N: 10\narms:\n";
  const double c = std::sqrt(3.0) / 2;
  const double p[6][2] = {{1, 0}, {0.5, c}, {-0.5, c}, {-1, 0}, {-0.5, -c}, {0.5, -c}};
  for (int k = 0; k < 6; ++k) {
    f << "  - position_m: [" << p[k][0] << ", " << p[k][1] << ", 0]\n    rotation_axis: [" << p[k][0] << ", " << p[k][1]
      << ", 0]\n";
    if (k == 0) f << "    max_thrust_N: 1.0\n";
  }
  f.close();
  const auto with = run_momav("-q efficiency " + dir + "/hex.yaml --grid paper:180 --file-limits --json --no-csv");
  const auto without = run_momav("-q efficiency " + dir + "/hex.yaml --grid paper:180 --json --no-csv");
  ASSERT_EQ(with.status, 0) << with.err;
  ASSERT_EQ(without.status, 0) << without.err;
  const auto a = nlohmann::json::parse(with.out), b = nlohmann::json::parse(without.out);
  EXPECT_EQ(a[0]["infeasible"].get<int>(), 0);
  EXPECT_NEAR(b[0]["X2"]["max"].get<double>(), 1.0, 1e-9);
  EXPECT_LT(a[0]["X2"]["max"].get<double>(), 0.99);
}

TEST(CliEfficiency, MinMaxObjectiveHasItsOwnFileAndCanOnlyRaiseX2) {
  const std::string dir = momav::test::temp_dir("eff_minmax");
  const auto ls = run_momav("-q efficiency hex_rot --grid sphere:60 --json --out " + dir);
  const auto mm = run_momav("-q efficiency hex_rot --grid sphere:60 --objective minmax --json --out " + dir);
  ASSERT_EQ(ls.status, 0) << ls.err;
  ASSERT_EQ(mm.status, 0) << mm.err;
  const auto a = nlohmann::json::parse(ls.out), b = nlohmann::json::parse(mm.out);
  EXPECT_EQ(b[0]["objective"], "minmax");
  EXPECT_TRUE(fs::exists(dir + "/efficiency_hex_rot.csv"));
  EXPECT_TRUE(fs::exists(dir + "/efficiency_hex_rot_minmax.csv"));
  // Minimizing the largest thrust can only raise X2 = m g / (N max |f_i|).
  EXPECT_GE(b[0]["X2"]["min"].get<double>(), a[0]["X2"]["min"].get<double>() - 1e-6);
  EXPECT_GE(b[0]["X2"]["max"].get<double>(), a[0]["X2"]["max"].get<double>() - 1e-6);
}

TEST(CliEfficiency, InterruptLeavesNoHalfWrittenFile) {
  const std::string dir = momav::test::temp_dir("eff_int");
  const std::string exe = MOMAV_EXE;
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stdout);
    freopen("/dev/null", "w", stderr);
    execl(exe.c_str(), exe.c_str(), "efficiency", "oct_fix", "--grid", "sphere:2000000", "--unidirectional",
          "--out", dir.c_str(), (char*)nullptr);
    _exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(pid, SIGINT);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 130);
  EXPECT_TRUE(fs::is_empty(dir)) << "left files in " << dir;
}

TEST(CliEfficiency, EverySubcommandHasHelp) {
  const auto top = run_momav("--help");
  ASSERT_EQ(top.status, 0);
  std::stringstream ss(top.out);
  std::string line;
  bool in_sub = false;
  std::vector<std::string> names;
  while (std::getline(ss, line)) {
    if (line.rfind("Subcommands:", 0) == 0 || line.rfind("SUBCOMMANDS:", 0) == 0) {
      in_sub = true;
      continue;
    }
    if (in_sub && line.size() > 2 && line[0] == ' ') {
      std::stringstream ls(line);
      std::string name;
      ls >> name;
      names.push_back(name);
    }
  }
  ASSERT_FALSE(names.empty()) << top.out;
  EXPECT_NE(std::find(names.begin(), names.end(), "efficiency"), names.end());
  for (const auto& n : names) {
    const auto r = run_momav(n + " --help");
    EXPECT_EQ(r.status, 0) << n << ": " << r.err;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << n;
  }
  const auto b = run_momav("bench efficiency --help");
  EXPECT_EQ(b.status, 0);
  EXPECT_EQ(run_momav("no-such-command").status, 2);
}
