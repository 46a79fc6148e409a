// momav bench safety as a user runs it: the JSON contract, every flight's
// outcome checked against the simulated drone's truth, the worst case's
// command reproducing that flight through `momav fly`, bad input, and Ctrl-C
// stopping with partial results marked.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

#include "test_support.hpp"

using momav::test::run_momav;

namespace {

TEST(CmdBenchSafety, JsonPerKindAndTheWorstCaseCommandReproducesItsFlight) {
  const std::string dir = momav::test::temp_dir("bench_safety");
  const auto r = run_momav("-q bench safety --flights 11 --seed 4 --trajectory position-sweep --json --out " + dir);
  ASSERT_TRUE(r.status == 0 || r.status == 4) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["flights"], 11);
  EXPECT_EQ(j["planned"], 11);
  EXPECT_EQ(j["interrupted"], false);
  EXPECT_EQ(j["throttle_violations"], 0);
  EXPECT_EQ(r.status, j["misreported"].get<int>() > 0 || j["unsafe_avoidable"].get<int>() > 0 ? 4 : 0);
  ASSERT_EQ(j["kinds"].size(), 11u);
  int total = 0;
  for (const auto& k : j["kinds"]) {
    int n = 0;
    for (const char* o : {"completed", "landed", "failsafe_landed", "crashed", "lost_control", "aborted"}) {
      ASSERT_TRUE(k["outcomes"][o].is_number()) << k["kind"] << " " << o;
      n += k["outcomes"][o].get<int>();
    }
    EXPECT_EQ(n, k["flights"].get<int>()) << k["kind"];
    EXPECT_GE(k["flights"].get<int>(), 1) << k["kind"];  // flight k's first fault is kind k mod 11
    total += n;
  }
  EXPECT_GE(total, 11);
  int outcome_sum = 0;
  for (const auto& [o, n] : j["outcomes"].items()) outcome_sum += n.get<int>();
  EXPECT_EQ(outcome_sum, 11);
  // Each flight: a truth crash is reported as a crash.
  for (const auto& f : j["flight_results"]) {
    if (f["truth_crashed"].get<bool>()) {
      EXPECT_EQ(f["outcome"], "crashed") << f["command"];
    }
    EXPECT_EQ(f["misreported"], false) << f["command"];
  }
  // The worst motor-out flight and the worst radio flight, flown again from their commands.
  for (const char* kind : {"motor-out", "radio-loss", "pose-freeze"}) {
    nlohmann::json w;
    for (const auto& k : j["kinds"])
      if (k["kind"] == kind) w = k["worst"];
    ASSERT_TRUE(w.is_object()) << kind;
    std::string cmd = w["command"];
    ASSERT_EQ(cmd.rfind("momav fly --sim", 0), 0u) << cmd;
    const auto again = run_momav(cmd.substr(6) + " --no-log");
    ASSERT_FALSE(again.out.empty()) << cmd << again.err;
    const auto f = nlohmann::json::parse(again.out);
    EXPECT_EQ(f["outcome"], w["outcome"]) << cmd;
    const auto& g = f["simulation"]["injections"]["ground_truth"];
    EXPECT_NEAR(g["max_position_error_m"].get<double>(), w["max_position_error_m"].get<double>(), 1e-9) << cmd;
    EXPECT_NEAR(g["max_orientation_error_deg"].get<double>(), w["max_orientation_error_deg"].get<double>(), 1e-9) << cmd;
    EXPECT_EQ(f["faults"].empty() ? std::string("none") : f["faults"][0]["fault"].get<std::string>(), w["fault"]) << cmd;
  }
}

TEST(CmdBenchSafety, BadInputIsExitTwo) {
  for (const char* bad : {"--flights 0", "--jobs 0", "--trajectory hold", "--trajectory loop"}) {
    const auto r = run_momav(std::string("-q bench safety --out /tmp ") + bad);
    EXPECT_EQ(r.status, 2) << bad << r.err;
  }
}

TEST(CmdBenchSafety, CtrlCStopsWithPartialResultsMarked) {
  const std::string dir = momav::test::temp_dir("bench_safety_int");
  {
    std::ofstream sh(dir + "/run.sh");
    sh << "'" << MOMAV_EXE << "' bench safety --flights 400 --json --out " << dir << " >" << dir << "/out 2>" << dir
       << "/err &\npid=$!\n"
       << "for i in $(seq 1 300); do grep -qE '\\(([3-9]|[1-9][0-9]+)/' " << dir
       << "/err 2>/dev/null && break; sleep 0.1; done\n"
       << "kill -INT $pid\nwait $pid\necho $? >" << dir << "/rc\n";
  }
  ASSERT_EQ(std::system(("sh " + dir + "/run.sh").c_str()), 0);
  auto slurp = [&](const std::string& f) {
    std::ifstream in(dir + "/" + f);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_EQ(slurp("rc"), "130\n") << slurp("err");
  const auto j = nlohmann::json::parse(slurp("out"));
  EXPECT_EQ(j["interrupted"], true);
  EXPECT_GE(j["flights"].get<int>(), 3);
  EXPECT_LT(j["flights"].get<int>(), 400);
  // No flight cut short by the Ctrl-C is counted: the flights without a signal fault run first, and
  // none of those counted ended aborted.
  for (const auto& f : j["flight_results"]) {
    bool signalled = false;
    for (const auto& i : f["inject"]) signalled = signalled || i.get<std::string>().rfind("signal:", 0) == 0;
    if (!signalled) {
      EXPECT_NE(f["outcome"], "aborted") << f["command"];
    }
  }
  EXPECT_NE(slurp("err").find("interrupted"), std::string::npos);
}

}  // namespace
