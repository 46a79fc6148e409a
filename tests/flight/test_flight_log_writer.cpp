// The flight log written while flying (flight/flight_log_writer.hpp): a loop
// appending a row every 4 ms in real time sees its rows in the file within
// 0.5 s, an event's row and text at once, no allocation on any thread while
// it flies, and at the end the same file as write_csv.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "flight/arming_state.hpp"
#include "flight/flight_log.hpp"
#include "flight/flight_log_writer.hpp"
#include "heap_counter.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The t_s of every whole row in the CSV text (the header skipped); -1 rows on a malformed line.
std::vector<double> row_times(const std::string& text) {
  std::vector<double> t;
  std::size_t at = text.find('\n');
  while (at != std::string::npos && at + 1 < text.size()) {
    const std::size_t end = text.find('\n', at + 1);
    if (end == std::string::npos) break;  // a partial row
    t.push_back(std::stod(text.substr(at + 1, text.find(',', at + 1) - at - 1)));
    at = end;
  }
  return t;
}

FlightLogRow row_at(int k) {
  FlightLogRow r;
  r.t_s = k * 0.004;
  r.state = std::uint8_t(ArmState::Armed);
  r.position_m = {0.001f * float(k), -0.5f, 1.0f};
  r.orientation_wxyz = {1, 0, 0, 0};
  r.throttle[0] = 0.5f;
  r.compute_us = 3.25f;
  return r;
}

}  // namespace

TEST(FlightLogWriter, RowsReachTheFileWithinHalfASecondAndEventsAtOnce) {
  const std::string dir = test::temp_dir("flight_log_writer");
  const std::string path = dir + "/f.csv";
  FlightLog log;
  log.set_arm_count(6);
  log.reserve(1000);
  log.stream_to(path);
  ASSERT_TRUE(log.streaming());
  // The header is there before the first row.
  EXPECT_EQ(slurp(path), flight_log_csv_header(6));

  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  double worst_lag_s = 0, event_latency_s = -1;
  const int n = 375;  // 1.5 s at 250 Hz
  std::vector<clock::time_point> appended(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    std::this_thread::sleep_until(t0 + std::chrono::microseconds(4000 * k));
    if (k == 200) log.event(k * 0.004, "FAULT test: something happened");
    log.append(row_at(k));
    appended[std::size_t(k)] = clock::now();
    if (k == 200) {
      // The event and the row of its tick are written at once, not at the next periodic flush.
      const auto e0 = clock::now();
      while (clock::now() - e0 < std::chrono::seconds(2)) {
        const std::string ev = slurp(flight_log_events_path(path));
        if (ev.find("FAULT test") != std::string::npos && row_times(slurp(path)).size() == 201u) {
          event_latency_s = std::chrono::duration<double>(clock::now() - e0).count();
          EXPECT_EQ(ev, "t=0.800 s: FAULT test: something happened\n");
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
    // Every 25 ticks (0.1 s): the file must hold every row appended more than 0.5 s ago (by the wall
    // clock, should this thread itself fall behind).
    if (k % 25 == 0 && k > 0) {
      const auto now = clock::now();
      const std::vector<double> t = row_times(slurp(path));
      int must = 0;
      while (must <= k && appended[std::size_t(must)] <= now - std::chrono::milliseconds(500)) ++must;
      ASSERT_GE(int(t.size()), must) << "at row " << k;
      // How far behind the loop the file is: the age of the oldest row not yet in it.
      if (int(t.size()) <= k)
        worst_lag_s = std::max(worst_lag_s, std::chrono::duration<double>(now - appended[t.size()]).count());
    }
  }
  EXPECT_LE(worst_lag_s, 0.5);
  ASSERT_GE(event_latency_s, 0) << "the event did not reach the file within 2 s";
  EXPECT_LT(event_latency_s, 0.5);
  std::printf("flight log: worst lag of the file behind the loop %.3f s, event written after %.1f ms\n", worst_lag_s,
              1e3 * event_latency_s);

  EXPECT_EQ(log.close_stream(), "");
  EXPECT_FALSE(log.streaming());
  // All rows, in order, and the same bytes as the log written after the flight.
  const std::string text = slurp(path);
  const std::vector<double> t = row_times(text);
  ASSERT_EQ(int(t.size()), n);
  for (int k = 0; k < n; ++k) ASSERT_NEAR(t[std::size_t(k)], k * 0.004, 5e-5) << k;
  log.write_csv(dir + "/after.csv");
  EXPECT_EQ(text, slurp(dir + "/after.csv"));
  std::filesystem::remove_all(dir);
}

// While streaming, neither the loop's append/event nor the writer thread allocates.
TEST(FlightLogWriter, NoHeapAllocationWhileFlying) {
  const std::string dir = test::temp_dir("flight_log_writer_heap");
  FlightLog log;
  log.set_arm_count(12);
  log.reserve(600);
  log.stream_to(dir + "/f.csv");
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // the writer has started and slept once
  const long before = test::heap_allocations();
  for (int k = 0; k < 500; ++k) {
    log.append(row_at(k));
    if (k % 100 == 0) log.event(k * 0.004, "an event");
    if (k % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(30));  // the writer drains meanwhile
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(250));
  EXPECT_EQ(test::heap_allocations() - before, 0);
  EXPECT_EQ(log.close_stream(), "");
  std::filesystem::remove_all(dir);
}

TEST(FlightLogWriter, AnUnwritablePathIsAnInputErrorNamingIt) {
  FlightLog log;
  log.reserve(10);
  try {
    log.stream_to("/nonexistent-dir/f.csv");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/f.csv"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(log.streaming());
}

// A full disk: the write error is reported when the stream closes, not thrown in the loop.
TEST(FlightLogWriter, AWriteErrorIsReportedAtTheEnd) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string dir = test::temp_dir("flight_log_writer_full");
  std::filesystem::create_symlink("/dev/full", dir + "/f.csv");  // the events file beside it is a plain file
  FlightLog log;
  log.reserve(100);
  log.stream_to(dir + "/f.csv");
  for (int k = 0; k < 100; ++k) log.append(row_at(k));
  const std::string e = log.close_stream();
  EXPECT_NE(e.find("No space left"), std::string::npos) << e;
  std::filesystem::remove_all(dir);
}

// A row is formatted without allocation and fits the documented bound for 12 arms of the longest numbers.
TEST(FlightLogWriter, TheLongestRowFitsItsBuffer) {
  FlightLogRow r;
  r.t_s = -1.234567890123e300;
  for (auto* a : {&r.throttle, &r.arm_setpoint_rad, &r.arm_angle_rad, &r.current_A, &r.rpm}) a->fill(-1.23456789e-30f);
  r.position_m.fill(-3.4e38f);
  r.radio_link_quality_pct = 254;
  r.tick_overruns = 4294967295u;
  char buf[kFlightLogMaxRowChars];
  const std::size_t n = format_flight_log_row(r, 12, buf, sizeof buf);
  ASSERT_GT(n, 0u);
  EXPECT_EQ(buf[n - 1], '\n');
  EXPECT_EQ(std::string(buf, n).substr(n - 16), ",254,4294967295\n");
  EXPECT_EQ(format_flight_log_row(r, 12, buf, 100), 0u);  // too small: nothing, never an overflow
}
