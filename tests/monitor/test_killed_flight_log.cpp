// The flight log of a flight that did not end: `momav fly --sim` (paced in
// real time) killed with SIGKILL mid-flight leaves a log, flushed at least
// every 0.5 s while it flew, that the replay and `momav plot` read; a log cut
// inside a row (a copy of a file being written, a full disk) is read without
// its partial last row, said once on stderr.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "io/errors.hpp"
#include "monitor/flight_log_reader.hpp"
#include "process.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;

namespace {

long count_char(const std::string& s, char c) { return long(std::count(s.begin(), s.end(), c)); }

long count_occurrences(const std::string& s, const std::string& what) {
  long n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// Whole rows (lines ending in '\n') after the header.
long whole_rows(const std::string& text) { return std::max(0L, count_char(text, '\n') - 1); }

}  // namespace

TEST(KilledFlightLog, ASigkilledFlightLeavesALogThatReplayAndPlotRead) {
  const std::string dir = test::temp_dir("killed_flight_log");
  const std::string log = dir + "/flight.csv";
  // The hold trajectory for up to a minute, paced in real time (not --fast): killed long before its end.
  test::Child fly({MOMAV_EXE, "fly", "--sim", "--trajectory", "hold", "--duration", "60", "--log", log},
                  dir + "/fly.out", dir + "/fly.err");
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  // Watch the file grow: every change of its size is a flush; the gaps between them while flying.
  std::uintmax_t size = 0;
  double last_change = -1, worst_gap = 0;
  long rows_before_kill = 0;
  while (clock::now() - start < std::chrono::seconds(30)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const double now = std::chrono::duration<double>(clock::now() - start).count();
    std::error_code ec;
    const std::uintmax_t s = std::filesystem::file_size(log, ec);
    if (ec || s == size) continue;
    size = s;
    rows_before_kill = whole_rows(test::read_text(log));
    if (rows_before_kill > 0) {
      if (last_change >= 0) worst_gap = std::max(worst_gap, now - last_change);
      last_change = now;
    }
    if (rows_before_kill >= 2 * 250) break;  // two seconds of flight on disk
  }
  ASSERT_GE(rows_before_kill, 500) << test::read_text(dir + "/fly.err");
  ASSERT_EQ(fly.poll(), -1) << "the flight ended by itself";
  ::kill(fly.pid(), SIGKILL);
  ASSERT_EQ(fly.wait(10.0), 128 + SIGKILL);
  std::printf("killed flight: %ld rows on disk before the kill, longest time between flushes %.3f s\n", rows_before_kill,
              worst_gap);
  EXPECT_LE(worst_gap, 0.5);

  // The replay's reader: every row of 4 ms ticks from t = 0, at least those seen before the kill.
  testing::internal::CaptureStderr();
  const std::vector<TelemetryFrame> frames = monitor::read_flight_log_csv(log);
  const std::string warned = testing::internal::GetCapturedStderr();
  ASSERT_GE(long(frames.size()), rows_before_kill);
  for (std::size_t k = 0; k < frames.size(); ++k) ASSERT_NEAR(frames[k].t_s, 0.004 * double(k), 1e-4) << k;
  EXPECT_EQ(frames[10].arm_state, 1);  // armed at once (the third tick)
  // A log killed between flushes ends on a whole row: nothing to warn about.
  EXPECT_EQ(warned, "");
  // The events written beside it.
  EXPECT_NE(test::read_text(dir + "/flight.events.txt").find("s: armed\n"), std::string::npos);
  // momav plot draws it, titled from the side file written before the flight.
  const auto p = test::run_momav("plot " + log + " --out " + dir);
  EXPECT_EQ(p.status, 0) << p.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/flight.png")) << p.out << p.err;
  std::filesystem::remove_all(dir);
}

TEST(KilledFlightLog, ALogCutInsideARowDropsThatRowOnce) {
  const std::string dir = test::temp_dir("cut_flight_log");
  const auto f = test::run_momav("fly --sim --fast --trajectory hold --rest 1 --log " + dir + "/whole.csv --json");
  ASSERT_EQ(f.status, 0) << f.err;
  const std::string text = test::read_text(dir + "/whole.csv");
  // Cut in the middle of the 300th row (line 301 of the file).
  std::size_t at = 0;
  for (int k = 0; k < 300; ++k) at = text.find('\n', at) + 1;
  const std::size_t end = text.find('\n', at);
  ASSERT_NE(end, std::string::npos);
  const std::string cut = text.substr(0, at + (end - at) / 2);
  ASSERT_EQ(whole_rows(cut), 299);
  const std::string path = dir + "/cut.csv";
  std::ofstream(path, std::ios::binary) << cut;

  testing::internal::CaptureStderr();
  const std::vector<TelemetryFrame> frames = monitor::read_flight_log_csv(path);
  const std::string warned = testing::internal::GetCapturedStderr();
  EXPECT_EQ(frames.size(), 299u);
  EXPECT_NEAR(frames.back().t_s, 0.004 * 298, 1e-4);
  EXPECT_EQ(count_char(warned, '\n'), 1) << warned;
  EXPECT_NE(warned.find(path + ": line 301 is cut short"), std::string::npos) << warned;

  // momav plot: the figure, and the same one line.
  const auto p = test::run_momav("plot " + path + " --out " + dir);
  EXPECT_EQ(p.status, 0) << p.err;
  EXPECT_EQ(count_occurrences(p.err, "cut short"), 1) << p.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/cut.png"));

  // momav monitor --replay: starts (the page is served), says it once.
  {
    test::MonitorProcess m(dir, {"--replay", path, "--listen", "0"});
    EXPECT_GT(m.http, 0) << test::read_text(m.err);
    m.child->stop();
    EXPECT_EQ(count_occurrences(test::read_text(m.err), "cut short"), 1) << test::read_text(m.err);
  }

  // A cut right after a row's '\n' is a shorter whole log; a cut inside the header is not a flight log.
  std::ofstream(path, std::ios::binary) << cut.substr(0, at);
  testing::internal::CaptureStderr();
  EXPECT_EQ(monitor::read_flight_log_csv(path).size(), 299u);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  std::ofstream(path, std::ios::binary) << text.substr(0, 40);
  EXPECT_THROW(monitor::read_flight_log_csv(path), InputError);
  std::filesystem::remove_all(dir);
}
