// The monitor's state: what /state.json says for a stream that runs, stops
// (no data after 0.4 s) and restarts; rejected datagrams counted by kind and
// ignored; events collected and never erased; one session followed; the
// plots' history windowed and thinned.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "monitor/monitor_state.hpp"

using namespace momav;
using namespace momav::flight;
using namespace momav::monitor;

namespace {

constexpr std::uint64_t kSession = 0x1111222233334444ULL;

std::vector<std::uint8_t> datagram(double t, std::uint32_t seq, std::uint16_t events = 0, const char* text = "",
                                   std::uint64_t session = kSession) {
  TelemetryFrame f;
  f.session_id = session;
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

TEST(MonitorState, CollectsEventsAndNoDatagramErasesThem) {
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
  EXPECT_EQ(j["session"], "1111222233334444");
  const long epoch = j["epoch"];
  const std::size_t frames = s.frames_json(-1, 1.05)["frames"].size();
  // Crafted to clear the list: the same session, the sequence and time back to the start (what a
  // restarted sender looked like before sessions), and no events.
  auto restart = datagram(0.0, 1);
  s.on_datagram(restart.data(), restart.size(), 2.0);
  // The same session with a newer sequence but event count 0 and no text; then a lower count with a text.
  auto zero = datagram(0.06, 4, 0, "");
  s.on_datagram(zero.data(), zero.size(), 2.01);
  auto lower = datagram(0.08, 5, 1, "t=0.080 s: fake event");
  s.on_datagram(lower.data(), lower.size(), 2.02);
  j = s.state_json(2.05);
  EXPECT_EQ(j["epoch"], epoch);
  ASSERT_EQ(j["events"].size(), 2u);
  EXPECT_EQ(j["events"][1]["text"], "t=0.040 s: FAULT stale_pose: ...");
  EXPECT_EQ(j["counters"]["out_of_order"], 1);
  EXPECT_EQ(s.frames_json(-1, 2.05)["frames"].size(), frames + 2);  // the two newer frames are plotted
  // The next real event is taken.
  auto d = datagram(0.10, 6, 4, "t=0.100 s: landing");
  s.on_datagram(d.data(), d.size(), 2.1);
  j = s.state_json(2.1);
  ASSERT_EQ(j["events"].size(), 3u);
  EXPECT_EQ(j["events"][2]["text"], "t=0.100 s: landing");
}

// Two senders (two drones, or a flight restarted while the first still sends) into one monitor:
// it follows the first session, counts the other's datagrams and never shows them.
TEST(MonitorState, FollowsOneSessionAndCountsTheOthers) {
  constexpr std::uint64_t kOther = 0x9999aaaabbbbccccULL;
  MonitorState s;
  int mine = 0, theirs = 0;
  for (int k = 0; k < 200; ++k) {
    // Interleaved: ours at 1.000 + k/100 s flight time and z = 1; theirs starting again at t = 0, 3 events.
    const auto a = datagram(1.0 + 0.01 * k, std::uint32_t(k + 1), 1, "t=0.000 s: armed");
    s.on_datagram(a.data(), a.size(), 10.0 + 0.01 * k);
    ++mine;
    if (k % 2 == 0) {
      auto b = datagram(0.01 * k, std::uint32_t(k / 2 + 1), 3, "t=0.500 s: FAULT of the other flight", kOther);
      s.on_datagram(b.data(), b.size(), 10.0 + 0.01 * k + 0.001);
      ++theirs;
    }
  }
  const auto j = s.frames_json(-1, 12.0);
  const auto& st = j["state"];
  EXPECT_EQ(st["session"], "1111222233334444");
  EXPECT_EQ(st["counters"]["accepted"], mine);
  EXPECT_EQ(st["counters"]["other_session"], theirs);
  ASSERT_EQ(st["other_sessions"].size(), 1u);
  EXPECT_EQ(st["other_sessions"][0]["session"], "9999aaaabbbbcccc");
  EXPECT_EQ(st["other_sessions"][0]["datagrams"], theirs);
  ASSERT_EQ(st["events"].size(), 1u);
  EXPECT_EQ(st["events"][0]["text"], "t=0.000 s: armed");
  EXPECT_DOUBLE_EQ(st["t_s"].get<double>(), 1.0 + 0.01 * 199);
  // Every plotted frame is ours: flight time from 1 s on, strictly increasing.
  double prev = 0;
  for (const auto& f : j["frames"]) {
    EXPECT_GE(f["t_s"].get<double>(), 1.0);
    EXPECT_GT(f["t_s"].get<double>(), prev);
    prev = f["t_s"];
  }

  // Told which one to follow (--session): the other sender's datagrams, even the first, are only counted.
  MonitorState chosen(false, kOther);
  const auto a = datagram(5.0, 1, 0, "", kSession);
  chosen.on_datagram(a.data(), a.size(), 1.0);
  EXPECT_EQ(chosen.state_json(1.0)["status"], "no_data");
  const auto b = datagram(2.0, 1, 0, "", kOther);
  chosen.on_datagram(b.data(), b.size(), 1.1);
  EXPECT_EQ(chosen.state_json(1.1)["t_s"], 2.0);
  EXPECT_EQ(chosen.counters().other_session, 1);
  EXPECT_EQ(chosen.state_json(1.1)["session"], "9999aaaabbbbcccc");
}

// Versions 1-2 carry no session (0): such a sender is followed as session 0, with the same rules.
TEST(MonitorState, SendersWithoutSessionAreOneSession) {
  MonitorState s;
  auto a = datagram(1.0, 10, 1, "t=1.000 s: armed", 0);
  a.resize(a.size() - 8);  // version 2: no session id
  a[4] = 2;
  a[6] = std::uint8_t(a.size() & 0xFF);
  a[7] = std::uint8_t(a.size() >> 8);
  s.on_datagram(a.data(), a.size(), 1.0);
  EXPECT_EQ(s.counters().accepted, 1);
  EXPECT_EQ(s.state_json(1.0)["session"], "0000000000000000");
  const auto v3 = datagram(1.1, 11, 1, "t=1.000 s: armed");  // a version-3 sender: another session
  s.on_datagram(v3.data(), v3.size(), 1.1);
  EXPECT_EQ(s.counters().other_session, 1);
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
