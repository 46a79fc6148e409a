// Replay input: a flight log written by the flight software reads back into
// frames equal to its rows (to the CSV's 6 significant digits), with events
// made from the state column; broken files are rejected naming file and place.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "simulation/sim_flight.hpp"
#include "io/errors.hpp"
#include "monitor/flight_log_reader.hpp"
#include "monitor/replay_player.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;
using namespace momav::simulation;
using namespace momav::monitor;

namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("momav_monitor_" + std::to_string(::getpid()) + "_" + name)).string();
}

void expect_close(float a, float b) { EXPECT_NEAR(a, b, 1e-5 * std::max(1.0f, std::abs(b))); }

struct LoggedFlight {
  std::string path = temp_path("log.csv");
  std::unique_ptr<SimFlight> f;
  TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::PositionSweep, [] {
    SetpointTrajectoryOptions o;
    o.rest_s = 0.3;
    o.origin_m = Eigen::Vector3d(0, 0, 1);
    return o;
  }())};
  LoggedFlight() {
    SimFlightOptions o;
    o.airframe = test::geometry("momav");
    o.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
    o.max_duration_s = 5.0;
    f = std::make_unique<SimFlight>(o, sp);
    f->run();
    f->log().write_csv(path);
  }
  ~LoggedFlight() { std::filesystem::remove(path); }
};

}  // namespace

TEST(FlightLogReader, ReadsBackTheRowsOfAFlightLog) {
  LoggedFlight lf;
  const auto frames = read_flight_log_csv(lf.path);
  const auto& rows = lf.f->log().rows();
  ASSERT_EQ(frames.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); k += 37) {
    const TelemetryFrame& f = frames[k];
    const FlightLogRow& r = rows[k];
    EXPECT_NEAR(f.t_s, r.t_s, 5e-5);
    EXPECT_EQ(f.arm_state, r.state);
    for (int i = 0; i < 3; ++i) {
      expect_close(f.position_m[i], r.position_m[i]);
      expect_close(f.setpoint_position_m[i], r.setpoint_position_m[i]);
      expect_close(f.force_world_N[i], r.force_world_N[i]);
    }
    for (int i = 0; i < 6; ++i) {
      expect_close(f.throttle[i], r.throttle[i]);
      expect_close(f.arm_angle_rad[i], r.arm_angle_rad[i]);
      expect_close(f.rpm[i], r.rpm[i]);
    }
    expect_close(f.voltage_V, r.voltage_V);
    EXPECT_EQ(f.iterations, r.iterations);
    EXPECT_EQ(f.radio_link, r.radio_link);
  }
  // Events from the state column: armed at the start, disarmed when the sweep was cut by the time limit or done.
  EXPECT_GE(frames.back().event_count, 1);
  EXPECT_NE(std::string(frames.front().last_event.data()).find("armed"), std::string::npos);
}

TEST(FlightLogReader, RejectsBrokenFilesNamingThePlace) {
  LoggedFlight lf;
  std::ifstream in(lf.path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  auto write = [&](const std::string& text) {
    const std::string p = temp_path("bad.csv");
    std::ofstream(p) << text;
    return p;
  };
  auto message = [&](const std::string& text) {
    const std::string p = write(text);
    try {
      read_flight_log_csv(p);
    } catch (const InputError& e) {
      std::filesystem::remove(p);
      return std::string(e.what());
    }
    std::filesystem::remove(p);
    return std::string("accepted");
  };
  EXPECT_NE(message("").find("empty"), std::string::npos);
  EXPECT_NE(message(header + "\n").find("no rows"), std::string::npos);
  EXPECT_NE(message("t_s,state\n0,armed\n").find("x_m"), std::string::npos);
  EXPECT_NE(message(header + "\n" + row.substr(0, row.rfind(',')) + "\n").find("line 2"), std::string::npos);
  std::string bad = row;
  bad.replace(bad.find(',') + 1, 8, "flying,X");
  EXPECT_NE(message(header + "\n" + bad + "\n").find("line 2"), std::string::npos);
  EXPECT_THROW(read_flight_log_csv(temp_path("does-not-exist.csv")), InputError);
  // The last column is the tick overrun count; logs written before it existed still replay.
  ASSERT_EQ(header.substr(header.rfind(',') + 1), "tick_overruns");
  header = header.substr(0, header.rfind(','));
  row = row.substr(0, row.rfind(','));
  EXPECT_EQ(message(header + "\n" + row + "\n"), "accepted");
  // Before it, the radio link state and its quality (empty: not reported), by name.
  ASSERT_EQ(header.substr(header.rfind(',') + 1), "radio_link_quality_pct");
  const std::string h1 = header.substr(0, header.rfind(','));
  ASSERT_EQ(h1.substr(h1.rfind(',') + 1), "radio_link");
  const std::string r1 = row.substr(0, row.rfind(','));
  const std::string no_rl = r1.substr(0, r1.rfind(','));
  EXPECT_NE(message(h1 + "\n" + no_rl + ",lost\n").find("column radio_link"), std::string::npos);
  EXPECT_EQ(message(h1 + "\n" + no_rl + ",frame_lost\n"), "accepted");
  EXPECT_EQ(message(header + "\n" + no_rl + ",ok,87\n"), "accepted");
  EXPECT_NE(message(header + "\n" + no_rl + ",ok,-3\n").find("column radio_link_quality_pct"), std::string::npos);
  {
    const std::string q = write(header + "\n" + no_rl + ",no_link_quality,0\n");
    const auto lq = read_flight_log_csv(q);
    std::filesystem::remove(q);
    ASSERT_EQ(lq.size(), 1u);
    EXPECT_EQ(lq[0].radio_link, 5);
    EXPECT_EQ(lq[0].radio_link_quality_pct, 0);
  }
  // A log of the older format (no radio_link column) still replays, as not_used.
  const std::string p = write(h1.substr(0, h1.rfind(',')) + "\n" + no_rl + "\n");
  const auto old = read_flight_log_csv(p);
  std::filesystem::remove(p);
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0].radio_link_quality_pct, -1);
  EXPECT_EQ(old[0].radio_link, 0);
}

TEST(ReplayPlayer, PlaysAtSpeedPausesSeeksAndStopsAtTheEnd) {
  LoggedFlight lf;
  const auto frames = read_flight_log_csv(lf.path);
  MonitorState state(true);
  ReplayPlayer p(frames, 2.0, state);
  const double t0 = frames.front().t_s, t1 = frames.back().t_s;
  EXPECT_EQ(state.state_json(0)["status"], "replay");
  p.step(0.5);  // 0.5 s of wall time at 2x
  EXPECT_NEAR(p.position_s(), t0 + 1.0, 1e-9);
  auto j = state.state_json(0);
  EXPECT_NEAR(j["t_s"].get<double>(), t0 + 1.0, 0.0041);  // the row at or before that time
  EXPECT_LE(j["t_s"].get<double>(), t0 + 1.0 + 1e-9);
  p.pause();
  p.step(1.0);
  EXPECT_NEAR(p.position_s(), t0 + 1.0, 1e-9);
  EXPECT_TRUE(state.state_json(0)["replay"]["paused"].get<bool>());
  p.seek(3.0);
  j = state.frames_json(-1, 0);
  EXPECT_NEAR(j["state"]["t_s"].get<double>(), 3.0, 0.0041);
  // The plots' window before the seek position is filled in.
  EXPECT_LE(j["frames"][0]["t_s"].get<double>(), t0 + 0.01);
  EXPECT_GT(j["frames"].size(), 100u);
  p.play();
  p.step(100.0);
  EXPECT_EQ(p.position_s(), t1);
  EXPECT_TRUE(p.paused());
  EXPECT_EQ(state.state_json(0)["t_s"].get<double>(), t1);
  p.play();  // from the beginning again
  EXPECT_EQ(p.position_s(), t0);
  EXPECT_THROW(ReplayPlayer({}, 1.0, state), InputError);
  EXPECT_THROW(ReplayPlayer(frames, 0.0, state), InputError);
}
