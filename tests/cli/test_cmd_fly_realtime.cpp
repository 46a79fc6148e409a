// `momav fly --realtime[=PRIO] [--cpu N]`: the loop's thread at SCHED_FIFO with
// memory locked when permitted (reported in the summary), one clear line and
// exit 2 when not (what to do: CAP_SYS_NICE, rtprio limits), and tick
// overruns in the summary of every paced flight.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

using momav::test::run_momav;

namespace {
int count_lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }
std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
const std::string kPaced = "fly --sim --trajectory hold --rest 0.2 --duration 0.5 --no-log ";
}  // namespace

TEST(CmdFlyRealtime, BadPrioritiesAndFastAreExitTwoWithOneLine) {
  for (const char* args : {"--realtime=0", "--realtime=100", "--realtime=-3", "--cpu -5", "--cpu 100000"}) {
    const auto r = run_momav(kPaced + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << args << "\n" << r.err;
  }
  const auto f = run_momav("fly --sim --fast --no-log --realtime");
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("--realtime: not with --fast"), std::string::npos) << f.err;
}

// Without the permission (CAP_SYS_NICE dropped from the bounding set, rtprio limit 0): refused
// before anything flies, in one line that says what to do; no log file is left.
TEST(CmdFlyRealtime, NotPermittedIsOneLineSayingWhatToDo) {
  const std::string dir = momav::test::temp_dir("fly_realtime_denied");
  const std::string log = dir + "/f.csv";
  const std::string cmd = std::string("command -v setpriv >/dev/null && command -v prlimit >/dev/null && "
                                      "prlimit --rtprio=0 setpriv --bounding-set=-sys_nice --inh-caps=-sys_nice '") +
                          MOMAV_EXE + "' fly --sim --trajectory hold --duration 0.5 --realtime=20 --log " + log +
                          " >" + dir + "/out 2>" + dir + "/err";
  const int rc = std::system(cmd.c_str());
  if (!WIFEXITED(rc) || WEXITSTATUS(rc) == 1 || WEXITSTATUS(rc) == 127)
    GTEST_SKIP() << "setpriv/prlimit not usable here (exit " << rc << ")";
  const std::string err = read_file(dir + "/err");
  ASSERT_EQ(WEXITSTATUS(rc), 2) << err;
  EXPECT_EQ(count_lines(err), 1) << err;
  EXPECT_NE(err.find("--realtime: SCHED_FIFO priority 20 not permitted"), std::string::npos) << err;
  EXPECT_NE(err.find("CAP_SYS_NICE"), std::string::npos) << err;
  EXPECT_NE(err.find("rtprio 20"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(log));
  std::filesystem::remove_all(dir);
}

// Where permitted (root or CAP_SYS_NICE, as in this project's CI container): the flight runs at
// SCHED_FIFO, said in the summary; a paced flight's summary counts its overruns.
TEST(CmdFlyRealtime, PermittedRunsAtFifoAndReportsOverruns) {
  const auto r = run_momav(kPaced + "--realtime=15 --cpu 0 --json");
  if (r.status == 2 && r.err.find("not permitted") != std::string::npos)
    GTEST_SKIP() << "real-time priorities not permitted here: " << r.err;
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["realtime"]["scheduling"], "SCHED_FIFO 15");
  EXPECT_EQ(j["realtime"]["priority"], 15);
  EXPECT_EQ(j["realtime"]["cpu"], 0);
  ASSERT_TRUE(j["tick_overruns"].is_number_integer());
  EXPECT_GE(j["tick_overruns"].get<long>(), 0);
  EXPECT_LT(j["tick_overruns"].get<long>(), j["ticks"].get<long>());
  // Without --realtime: null, and the text summary has its overrun line.
  const auto t = run_momav(kPaced);
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("tick overruns: "), std::string::npos) << t.out;
  const auto n = run_momav(kPaced + "--json");
  EXPECT_TRUE(nlohmann::json::parse(n.out)["realtime"].is_null());
}

// `momav bench fly --realtime`: the benchmark's flights on the same SCHED_FIFO thread, so its worst
// tick (--repeat 1) is the one the drone's computer would see under `momav fly --realtime`.
TEST(CmdFlyRealtime, BenchFlyRunsItsFlightsAtFifoWhenPermitted) {
  for (const char* args : {"--realtime=0", "--realtime=100", "--cpu 100000"}) {
    const auto r = run_momav(std::string("bench fly --trajectory hold --repeat 1 ") + args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << args << "\n" << r.err;
  }
  const auto r = run_momav("bench fly --trajectory hold --repeat 1 --realtime=15 --cpu 0 --json");
  if (r.status == 2 && r.err.find("not permitted") != std::string::npos)
    GTEST_SKIP() << "real-time priorities not permitted here: " << r.err;
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["realtime"]["scheduling"], "SCHED_FIFO 15");
  EXPECT_EQ(j["realtime"]["cpu"], 0);
  // One run: the worst tick is the max of the per-tick compute times.
  EXPECT_DOUBLE_EQ(j["worst_tick_us"].get<double>(), j["compute_us"]["max"].get<double>());
  const auto n = run_momav("bench fly --trajectory hold --repeat 1 --json");
  ASSERT_EQ(n.status, 0) << n.err;
  EXPECT_TRUE(nlohmann::json::parse(n.out)["realtime"].is_null());
}
