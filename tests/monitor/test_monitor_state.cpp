// The monitor's state: what /state.json says for a stream that runs, stops
// (no data after 0.4 s) and restarts; rejected datagrams counted by kind and
// ignored; events collected; the plots' history windowed and thinned.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "monitor/monitor_state.hpp"

using namespace momav;
using namespace momav::flight;
using namespace momav::monitor;

namespace {

std::vector<std::uint8_t> datagram(double t, std::uint32_t seq, std::uint16_t events = 0, const char* text = "") {
  TelemetryFrame f;
  f.t_s = t;
  f.sequence = seq;
  f.arm_state = 1;
  f.position_m = {0.5f, -0.25f, 1.0f};
  f.orientation_wxyz = {1, 0, 0, 0};
  f.voltage_V = 24.5f;
  f.event_count = events;
  std::snprintf(f.last_event.data(), f.last_event.size(), "%s", text);
  std::vector<std::uint8_t> b(kTelemetryMaxBytes);
  b.resize(encode_telemetry(f, b.data(), b.size()));
  return b;
}

}  // namespace

TEST(MonitorState, LiveThenNoDataAfterTheStreamStops) {
  MonitorState s;
  EXPECT_EQ(s.state_json(0.0)["status"], "no_data");
  EXPECT_TRUE(s.state_json(0.0)["t_s"].is_null());
  const auto d = datagram(3.25, 1);
  s.on_datagram(d.data(), d.size(), 100.0);
  auto j = s.state_json(100.1);
  EXPECT_EQ(j["status"], "live");
  EXPECT_EQ(j["t_s"], 3.25);
  EXPECT_EQ(j["arm_state"], "armed");
  EXPECT_EQ(j["position_m"][1], -0.25);
  EXPECT_EQ(j["voltage_V"], 24.5);
  EXPECT_EQ(j["mode"], "live");
  EXPECT_EQ(s.state_json(100.0 + MonitorState::kNoDataS - 0.01)["status"], "live");
  j = s.state_json(100.0 + MonitorState::kNoDataS + 0.01);
  EXPECT_EQ(j["status"], "no_data");
  EXPECT_EQ(j["t_s"], 3.25);  // the last values stay visible
  EXPECT_LE(MonitorState::kNoDataS, 0.5);
}

TEST(MonitorState, CountsAndIgnoresMalformedDatagrams) {
  MonitorState s;
  const auto good = datagram(1.0, 1);
  s.on_datagram(good.data(), good.size(), 10.0);
  auto truncated = good;
  truncated.resize(100);
  auto version = good;
  version[4] = 9;
  std::vector<std::uint8_t> foreign(44, 0);
  std::memcpy(foreign.data(), "MPOS", 4);
  s.on_datagram(truncated.data(), truncated.size(), 10.01);
  s.on_datagram(version.data(), version.size(), 10.02);
  s.on_datagram(foreign.data(), foreign.size(), 10.03);
  s.on_datagram(nullptr, 0, 10.04);
  std::mt19937 rng(5);
  for (int k = 0; k < 500; ++k) {
    std::vector<std::uint8_t> r(std::size_t(rng() % 700));
    for (auto& x : r) x = std::uint8_t(rng());
    s.on_datagram(r.data(), r.size(), 10.05);
  }
  const MonitorCounters c = s.counters();
  EXPECT_EQ(c.datagrams, 505);
  EXPECT_EQ(c.accepted, 1);
  EXPECT_EQ(c.bad_length, 1);
  EXPECT_EQ(c.wrong_version, 1);
  EXPECT_EQ(c.foreign, 2 + 500);
  const auto j = s.state_json(10.1);
  EXPECT_EQ(j["t_s"], 1.0);  // still the good frame
  EXPECT_EQ(j["counters"]["rejected"], 504);
}

TEST(MonitorState, CollectsEventsAndResetsOnANewFlight) {
  MonitorState s;
  auto a = datagram(0.0, 1, 1, "t=0.000 s: armed");
  auto b = datagram(0.02, 2, 1, "t=0.000 s: armed");
  auto c = datagram(0.04, 3, 3, "t=0.040 s: FAULT stale_pose: ...");
  s.on_datagram(a.data(), a.size(), 1.0);
  s.on_datagram(b.data(), b.size(), 1.02);
  s.on_datagram(c.data(), c.size(), 1.04);
  auto j = s.state_json(1.05);
  ASSERT_EQ(j["events"].size(), 2u);
  EXPECT_EQ(j["events"][0]["text"], "t=0.000 s: armed");
  EXPECT_EQ(j["events"][1]["t_s"], 0.04);
  EXPECT_EQ(j["events_missed"], 1);  // event 2 was never seen
  const long epoch = j["epoch"];
  // The sender restarted: sequence and time start again.
  auto d = datagram(0.0, 1);
  s.on_datagram(d.data(), d.size(), 2.0);
  j = s.state_json(2.0);
  EXPECT_EQ(j["epoch"], epoch + 1);
  EXPECT_EQ(j["events"].size(), 0u);
  EXPECT_EQ(s.frames_json(-1, 2.0)["frames"].size(), 1u);
}

TEST(MonitorState, HistoryKeepsTheLastSecondsThinnedTo100PerSecond) {
  MonitorState s;
  for (int k = 0; k <= 2500; ++k) {  // 10 s at 250 Hz
    const auto d = datagram(k * 0.004, std::uint32_t(k + 1));
    s.on_datagram(d.data(), d.size(), 1.0 + k * 0.004);
  }
  const auto j = s.frames_json(-1, 11.0);
  const auto& f = j["frames"];
  ASSERT_GT(f.size(), 0u);
  const double first = f.front()["t_s"], last = f.back()["t_s"];
  EXPECT_NEAR(last, 10.0, MonitorState::kHistoryStepS);
  EXPECT_GE(first, 10.0 - MonitorState::kHistoryS - 1e-9);
  EXPECT_LE(first, 10.0 - MonitorState::kHistoryS + 0.02);
  // One frame per 10 ms of flight time.
  EXPECT_NEAR(double(f.size()), MonitorState::kHistoryS / MonitorState::kHistoryStepS, 3.0);
  // Asking after the last index gives nothing new; indices increase.
  const long last_index = j["last_index"];
  EXPECT_EQ(s.frames_json(last_index, 11.0)["frames"].size(), 0u);
  for (std::size_t k = 1; k < f.size(); ++k) EXPECT_GT(f[k]["index"].get<long>(), f[k - 1]["index"].get<long>());
}
