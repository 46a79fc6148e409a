// On loopback, as an operator runs it: `momav fly --sim --telemetry` streams
// into `momav monitor`; /state.json follows the flight (time advancing, values
// equal to the flight log's row at the same time), shows "no_data" within
// 0.5 s of the stream stopping, and survives malformed and foreign datagrams.
#include <gtest/gtest.h>
#include <httplib.h>

#include <arpa/inet.h>
#include <cmath>
#include <filesystem>
#include <map>
#include <netinet/in.h>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <sys/socket.h>

#include "flight/telemetry/telemetry_codec.hpp"
#include "monitor/flight_log_reader.hpp"
#include "process.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("momav_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

void send_udp(int port, const std::vector<std::uint8_t>& b) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(std::uint16_t(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::sendto(fd, b.data(), b.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
  ::close(fd);
}

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

}  // namespace

TEST(MonitorLoopback, StateFollowsASimulatedFlightAndTheFlightLog) {
  const fs::path dir = temp_dir("loopback");
  test::MonitorProcess mon(dir.string(), {"--listen", "0"});
  ASSERT_GT(mon.http, 0) << test::read_text(mon.err);
  ASSERT_GT(mon.udp, 0) << test::read_text(mon.err);
  httplib::Client http("127.0.0.1", mon.http);
  http.set_read_timeout(2, 0);
  auto state = [&]() -> nlohmann::json {
    auto r = http.Get("/state.json");
    if (!r || r->status != 200) return nullptr;
    return nlohmann::json::parse(r->body);
  };
  ASSERT_EQ(state()["status"], "no_data");

  // Paced to real time: the position sweep starts moving the set-point at t = 0.5 s.
  const std::string log = (dir / "flight.csv").string();
  test::Child fly({MOMAV_EXE, "fly", "--sim", "--trajectory", "position-sweep", "--rest", "0.5", "--duration", "3",
                   "--telemetry", "udp://127.0.0.1:" + std::to_string(mon.udp), "--telemetry-rate-hz", "50", "--log",
                   log, "--json", "--hardware", test::repo_dir() + "/configs/hardware/momav.yaml"},
                  (dir / "fly.out").string(), (dir / "fly.err").string());
  std::vector<nlohmann::json> samples;
  while (fly.poll() < 0) {
    const auto j = state();
    if (j.is_object() && j["status"] == "live") samples.push_back(j);
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
  }
  const double exited = now_s();
  ASSERT_EQ(fly.poll(), 0) << test::read_text((dir / "fly.err").string());
  // The stream stopped: "no_data" within 0.5 s.
  double no_data_at = -1;
  while (now_s() < exited + 2.0) {
    const auto j = state();
    if (j.is_object() && j["status"] == "no_data") {
      no_data_at = now_s();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GT(no_data_at, 0) << "never showed no_data";
  EXPECT_LT(no_data_at - exited, 0.5);

  // Time advanced through the flight, and each sample is the log's row at that time.
  ASSERT_GE(samples.size(), 15u);
  const auto frames = monitor::read_flight_log_csv(log);
  std::map<long, const TelemetryFrame*> by_tick;
  for (const auto& f : frames) by_tick[std::lround(f.t_s * 250.0)] = &f;
  double prev = -1, first = samples.front()["t_s"], last = 0;
  bool saw_step = false;
  for (const auto& s : samples) {
    const double t = s["t_s"];
    EXPECT_GE(t, prev);
    prev = last = t;
    const auto it = by_tick.find(std::lround(t * 250.0));
    ASSERT_NE(it, by_tick.end()) << t;
    const TelemetryFrame& r = *it->second;
    EXPECT_NEAR(r.t_s, t, 1e-4);
    auto near = [&](const nlohmann::json& v, float want, const char* what) {
      EXPECT_NEAR(v.get<double>(), want, 1e-5 * std::max(1.0, std::abs(double(want)))) << what << " at t = " << t;
    };
    for (int k = 0; k < 3; ++k) {
      near(s["position_m"][k], r.position_m[k], "position_m");
      near(s["setpoint_position_m"][k], r.setpoint_position_m[k], "setpoint_position_m");
      near(s["force_world_N"][k], r.force_world_N[k], "force_world_N");
    }
    for (int k = 0; k < 4; ++k) near(s["orientation_wxyz"][k], r.orientation_wxyz[k], "orientation_wxyz");
    for (int i = 0; i < 6; ++i) {
      near(s["throttle"][i], r.throttle[i], "throttle");
      near(s["arm_angle_rad"][i], r.arm_angle_rad[i], "arm_angle_rad");
      near(s["arm_setpoint_rad"][i], r.arm_setpoint_rad[i], "arm_setpoint_rad");
      near(s["current_A"][i], r.current_A[i], "current_A");
    }
    near(s["voltage_V"], r.voltage_V, "voltage_V");
    near(s["position_error_mm"], r.position_error_mm, "position_error_mm");
    EXPECT_EQ(s["arm_state"], r.arm_state == 1 ? "armed" : r.arm_state == 0 ? "disarmed" : "faulted");
    for (int k = 0; k < 3; ++k)
      if (std::abs(s["setpoint_position_m"][k].get<double>() - samples.front()["setpoint_position_m"][k].get<double>()) > 0.005)
        saw_step = true;
  }
  EXPECT_GT(last - first, 2.0);
  EXPECT_TRUE(saw_step) << "the set-point never moved (the sweep starts at t = 0.5 s)";
  const auto after = state();
  EXPECT_EQ(after["counters"]["rejected"], 0);
  EXPECT_GT(after["counters"]["accepted"].get<long>(), 100);
  EXPECT_GE(after["events"].size(), 2u);  // "controllers answered", "armed", ...

  // Malformed and foreign datagrams: counted, ignored, the monitor keeps serving.
  TelemetryFrame f;
  f.t_s = 99;
  f.sequence = 1;
  std::vector<std::uint8_t> good(kTelemetryMaxBytes);
  good.resize(encode_telemetry(f, good.data(), good.size()));
  auto truncated = good;
  truncated.resize(good.size() / 2);
  auto version = good;
  version[4] = kTelemetryVersion + 1;  // a version newer than the decoder knows
  std::mt19937 rng(3);
  std::vector<std::uint8_t> noise(300);
  for (auto& x : noise) x = std::uint8_t(rng());
  std::vector<std::uint8_t> huge(9000, 0x4D);
  for (const auto& b : {truncated, version, noise, huge}) send_udp(mon.udp, b);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto bad = state();
  ASSERT_TRUE(bad.is_object());
  EXPECT_EQ(bad["counters"]["rejected"], 4);
  EXPECT_EQ(bad["counters"]["bad_length"], 1);     // the truncated one
  EXPECT_EQ(bad["counters"]["wrong_version"], 1);
  EXPECT_EQ(bad["counters"]["foreign"], 2);        // random bytes, and 9000 bytes of 'M' (no MTLM magic)
  EXPECT_EQ(bad["t_s"], after["t_s"]);  // still the flight's last frame
  EXPECT_EQ(mon.child->stop(), 130);
  fs::remove_all(dir);
}

// Two flights into one monitor (a second drone, or the drone flown again while the monitor still runs):
// it stays on the first flight's session, counts the second's datagrams apart, and mixes nothing.
TEST(MonitorLoopback, ASecondFlightIsCountedApartNeverMixedIn) {
  const fs::path dir = temp_dir("loopback_sessions");
  test::MonitorProcess mon(dir.string(), {"--listen", "0"});
  ASSERT_GT(mon.udp, 0) << test::read_text(mon.err);
  httplib::Client http("127.0.0.1", mon.http);
  http.set_read_timeout(2, 0);
  const std::string url = "udp://127.0.0.1:" + std::to_string(mon.udp);
  auto fly = [&](const std::string& args) {
    const auto r = test::run_momav("fly --sim --fast --no-log --json --telemetry " + url + " " + args);
    std::smatch m;
    const std::regex re("session ([0-9a-f]{16})");
    EXPECT_TRUE(std::regex_search(r.err, m, re)) << r.err;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the monitor has read everything
    return std::make_pair(nlohmann::json::parse(r.out), m.size() > 1 ? m[1].str() : std::string());
  };
  const auto [a, session_a] = fly("--trajectory hold --rest 1");
  const auto [b, session_b] = fly("--trajectory position-sweep --rest 0.5 --duration 2");
  ASSERT_NE(session_a, session_b);
  const auto r = http.Get("/state.json");
  ASSERT_TRUE(r && r->status == 200);
  const auto st = nlohmann::json::parse(r->body);
  EXPECT_EQ(st["session"], session_a);
  // Still the first flight's end: its last event and its flight time (the second flew only 2 s + landing).
  const auto& events = st["events"];
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back()["text"], a["events"].back());
  EXPECT_NEAR(st["t_s"].get<double>(), a["duration_s"].get<double>(), 0.03);
  for (const auto& e : events) EXPECT_EQ(e["text"].get<std::string>().find("time limit"), std::string::npos) << e;
  // The second flight's datagrams: counted under its session, at least 50 per flight second.
  ASSERT_EQ(st["other_sessions"].size(), 1u);
  EXPECT_EQ(st["other_sessions"][0]["session"], session_b);
  EXPECT_GE(st["counters"]["other_session"].get<double>(), 50 * b["duration_s"].get<double>() - 5);
  EXPECT_EQ(st["other_sessions"][0]["datagrams"], st["counters"]["other_session"]);
  EXPECT_EQ(st["counters"]["rejected"], 0);
  EXPECT_EQ(mon.child->stop(), 130);
  EXPECT_NE(test::read_text(mon.err).find("followed session " + session_a), std::string::npos) << test::read_text(mon.err);
  fs::remove_all(dir);
}

TEST(MonitorLoopback, BadSessionIdsAreExitTwoWithOneLine) {
  for (const char* id : {"xyz", "0", "12345678901234567", "''"}) {
    const auto r = test::run_momav(std::string("monitor --listen 0 --http 0 --session ") + id);
    EXPECT_EQ(r.status, 2) << id << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("--session"), std::string::npos) << r.err;
  }
}
