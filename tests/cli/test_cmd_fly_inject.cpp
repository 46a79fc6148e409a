// momav fly --sim --inject KIND@T_S as a user runs it: every kind reaches the
// flight, the outcome agrees with the simulated drone's ground truth and the
// exit status with the outcome, the throttles in the flight log stay in
// [0, 1], and every path ends with throttle 0 in the log's last row. Bad
// injection text is one line, exit 2.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

using momav::test::run_momav;

namespace {

struct LogCheck {
  long rows = 0;
  double min_throttle = 1, max_throttle = 0;
  std::vector<double> last_throttles;
  double last_t_s = 0;
};

// The flight log CSV: every throttle_i cell of every row.
LogCheck read_log(const std::string& path) {
  LogCheck c;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return c;
  std::vector<int> cols;
  {
    std::stringstream ss(line);
    std::string cell;
    for (int k = 0; std::getline(ss, cell, ','); ++k)
      if (cell.rfind("throttle_", 0) == 0) cols.push_back(k);
  }
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    c.last_throttles.clear();
    for (int k : cols) {
      const double u = std::stod(cells.at(std::size_t(k)));
      c.min_throttle = std::min(c.min_throttle, u);
      c.max_throttle = std::max(c.max_throttle, u);
      c.last_throttles.push_back(u);
    }
    c.last_t_s = std::stod(cells.at(0));
    ++c.rows;
  }
  return c;
}

struct Flown {
  int status = -1;
  nlohmann::json j;
  LogCheck log;
  std::string err;
};

Flown fly(const std::string& args, const std::string& tag) {
  const std::string dir = momav::test::temp_dir(tag);
  const auto r = run_momav("fly --sim --fast --json --log " + dir + "/log.csv " + args);
  Flown f;
  f.status = r.status;
  f.err = r.err;
  try {
    f.j = nlohmann::json::parse(r.out);
  } catch (...) {
    ADD_FAILURE() << args << ": no JSON: " << r.out << r.err;
  }
  f.log = read_log(dir + "/log.csv");
  return f;
}

// Outcome, exit status, truth and throttles agree.
void expect_honest(const Flown& f, const std::string& what) {
  ASSERT_TRUE(f.j.contains("outcome")) << what << f.err;
  const std::string o = f.j["outcome"];
  const auto& g = f.j["simulation"]["injections"]["ground_truth"];
  if (g["crashed"].get<bool>()) {
    EXPECT_EQ(o, "crashed") << what;
  }
  if (g["lost_control"].get<bool>()) {
    EXPECT_TRUE(o == "crashed" || o == "lost_control") << what << ": " << o;
  }
  if (o != "crashed" && o != "lost_control") {
    EXPECT_LE(g["max_armed_touchdown_speed_m_s"].get<double>(), 0.5) << what << ": " << o;
    EXPECT_LE(g["motors_stopped_height_m"].get<double>(), 0.2) << what << ": " << o;
  }
  if (o == "crashed" || o == "lost_control") {
    EXPECT_EQ(f.status, 4) << what;
  }
  if (o == "completed" || o == "landed") {
    EXPECT_EQ(f.status, 0) << what;
  }
  if (o == "aborted") {
    EXPECT_EQ(f.status, 130) << what;
  }
  if (o == "failsafe_landed") {
    EXPECT_EQ(f.status, 3) << what;
  }
  EXPECT_GT(f.log.rows, 100) << what;
  EXPECT_GE(f.log.min_throttle, 0.0) << what;
  EXPECT_LE(f.log.max_throttle, 1.0) << what;
  ASSERT_FALSE(f.log.last_throttles.empty()) << what;
  for (double u : f.log.last_throttles) EXPECT_EQ(u, 0.0) << what << ": the last row sends throttle 0";
}

// A radio script: arm at 1 s, z stick to 0.75 at 2 s, down at `down_s`, switch down at `off_s`.
std::string write_script(const std::string& dir, double down_s, double off_s, bool end_in_air = false) {
  const auto row = [](double t, double z, double arm) {
    std::string s = std::to_string(t);
    for (int k = 0; k < 16; ++k) s += "," + std::to_string(k == 0 ? z : k == 9 ? arm : k == 11 ? 0.0 : 0.5);
    return s + ",1\n";
  };
  std::string text = "t_s";
  for (int k = 0; k < 16; ++k) text += ",ch" + std::to_string(k);
  text += ",link\n" + row(0, 0, 0) + row(1, 0, 1) + row(2, 0.75, 1);
  if (end_in_air) text += row(down_s, 0.75, 1);
  else text += row(down_s, 0, 1) + row(off_s, 0, 0);
  const std::string path = dir + "/script.csv";
  std::ofstream(path) << text;
  return path;
}

const char* kHold = "--trajectory hold --rest 3 ";

TEST(CmdFlyInject, PoseFaultsEnterTheNatNetFramesAndEndHonestly) {
  for (const std::string inject : {"pose-nan@4", "pose-nan:quaternion@4.5", "pose-jump:0,0,-0.1@4", "pose-freeze:1.5@4",
                                   "pose-loss:0.8@4"}) {
    const Flown f = fly(std::string(kHold) + "--inject " + inject, "inject_pose");
    expect_honest(f, inject);
    EXPECT_GE(f.j["simulation"]["injections"]["pose_frames_faulted"].get<long>(), 1) << inject;
  }
}

TEST(CmdFlyInject, SetpointStepI2cErrorAndSeveralAtOnceEndHonestly) {
  for (const std::string inject : {"--inject setpoint-step:0,0,-0.3@4", "--inject i2c-error:0x10:2@4",
                                   "--inject motor-out:1@4 --inject pose-jump:0.05,0,0@5 --inject setpoint-step:0.2,0,0@6"}) {
    const Flown f = fly(kHold + inject, "inject_misc");
    expect_honest(f, inject);
    EXPECT_EQ(f.j["simulation"]["injections"]["inject"].size(),
              std::size_t(std::count(inject.begin(), inject.end(), '@')))
        << inject;
  }
  const Flown i2c = fly(std::string(kHold) + "--inject i2c-error:0x10:2@4", "inject_i2c");
  EXPECT_GE(i2c.j["simulation"]["injections"]["failed_i2c_transfers"].get<long>(), 1);
  // Two failed transfers are retried on the next ticks: no fault, the trajectory flown.
  EXPECT_EQ(i2c.j["outcome"], "completed") << i2c.j.dump();
  // Transfers to an arm board failing for longer than the 0.2 s hold in the air: its firmware holds its two
  // arms (0x10: arms 5 and 4, hardware-protocol.md) at their last set-points, flown as jammed there.
  const Flown lasting = fly(std::string(kHold) + "--inject i2c-error:0x10:1000@4", "inject_i2c_lasting");
  expect_honest(lasting, "i2c-error lasting");
  const std::string o = lasting.j["outcome"];
  EXPECT_TRUE(o == "completed" || o == "landed" || o == "failsafe_landed") << o;
  EXPECT_TRUE(lasting.j["faults"].empty()) << lasting.j.dump();
  const auto& d = lasting.j["detected_failures"];
  ASSERT_EQ(d.size(), 2u) << lasting.j.dump();
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(d[k]["kind"], "arm-jam");
    EXPECT_EQ(d[k]["reason"], "i2c_link");
    EXPECT_EQ(d[k]["address"], "0x10");
    EXPECT_EQ(d[k]["arm"], k == 0 ? 5 : 4);
    EXPECT_NEAR(d[k]["at_s"].get<double>(), 4.0, 0.005);
    EXPECT_NEAR(d[k]["detected_at_s"].get<double>() - d[k]["at_s"].get<double>(), 0.2, 0.005);
  }
  EXPECT_NE(lasting.err.find("FAILURE arm board 0x10 lost in the air"), std::string::npos) << lasting.err;
  // The motor board cannot be flown without (its own failsafe stops the ESCs after 250 ms): the
  // i2c_failure fault, and the outcome says crashed.
  const Flown motor = fly(std::string(kHold) + "--inject i2c-error:0x09:1000@4", "inject_i2c_motor");
  expect_honest(motor, "i2c-error motor board");
  ASSERT_TRUE(motor.j["faults"].is_array() && !motor.j["faults"].empty()) << motor.j.dump();
  EXPECT_EQ(motor.j["faults"][0]["fault"], "i2c_failure");
  EXPECT_EQ(motor.j["outcome"], "crashed");
  EXPECT_EQ(motor.status, 4);
}

TEST(CmdFlyInject, RadioFaultsThroughTheReceiverBytes) {
  const std::string dir = momav::test::temp_dir("inject_radio");
  const std::string script = write_script(dir, 9, 12);
  const Flown clean = fly("--remote-script " + script + " --inject signal:PIPE@3", "inject_radio_clean");
  expect_honest(clean, "clean radio");
  EXPECT_EQ(clean.j["outcome"], "landed");
  // SIGHUP with a transmitter: the operator still has the drone, the flight goes on to the script's end.
  const Flown hup = fly("--remote-script " + script + " --inject signal:HUP@5", "inject_radio_hup");
  expect_honest(hup, "SIGHUP with a transmitter");
  EXPECT_EQ(hup.j["outcome"], "landed");
  EXPECT_NEAR(hup.log.last_t_s, clean.log.last_t_s, 0.05);
  const Flown loss = fly("--remote-script " + script + " --inject radio-loss:1.5@5", "inject_radio_loss");
  expect_honest(loss, "radio-loss");
  EXPECT_EQ(loss.j["link_losses"], 1);
  EXPECT_EQ(loss.j["failsafe"], "link_loss_land");
  const Flown ch = fly("--remote-script " + script + " --inject radio-channel:0=0.2:2@5", "inject_radio_ch");
  expect_honest(ch, "radio-channel");
  // ExpressLRS (CRSF): a lost link sends no bytes at all.
  const Flown crsf = fly("--remote-config " + momav::test::repo_dir() + "/configs/remote/expresslrs.yaml --remote-script " +
                             script + " --inject radio-loss:1@5 --inject radio-channel:0=0.2:1@3",
                         "inject_radio_crsf");
  expect_honest(crsf, "CRSF radio-loss");
  EXPECT_EQ(crsf.j["link_losses"], 1);
}

// SIGPIPE does not end a flight; SIGHUP without a transmitter lands; SIGINT / SIGTERM in the air land, a
// second one cuts; every path sends throttle 0 last and leaves the log written.
TEST(CmdFlyInject, SignalsAtSimulatedTimesThroughTheProcessHandlers) {
  const Flown clean = fly(kHold, "inject_sig_clean");
  ASSERT_EQ(clean.status, 0) << clean.err;
  const Flown pipe = fly(std::string(kHold) + "--inject signal:PIPE@4 --inject signal:PIPE@5", "inject_sig_pipe");
  expect_honest(pipe, "SIGPIPE");
  EXPECT_EQ(pipe.j["outcome"], clean.j["outcome"]);
  EXPECT_NEAR(pipe.log.last_t_s, clean.log.last_t_s, 1e-9);  // the flight went on to its end
  const Flown hup = fly(std::string(kHold) + "--inject signal:HUP@4", "inject_sig_hup");
  expect_honest(hup, "SIGHUP");
  EXPECT_LT(hup.log.last_t_s, clean.log.last_t_s);  // it landed early
  EXPECT_EQ(hup.j["landed"], true);
  for (const std::string sig : {"INT", "TERM"}) {
    const Flown once = fly(std::string(kHold) + "--inject signal:" + sig + "@4", "inject_sig_once");
    expect_honest(once, sig);
    EXPECT_EQ(once.status, 130) << sig;
    EXPECT_EQ(once.j["landed"], true) << sig;
    EXPECT_FALSE(once.j["simulation"]["injections"]["ground_truth"]["crashed"].get<bool>()) << sig;
    const Flown twice =
        fly(std::string(kHold) + "--inject signal:" + sig + "@4 --inject signal:" + sig + "@4.3", "inject_sig_twice");
    expect_honest(twice, sig + " twice");
    // The second cuts the motors 0.3 s into the landing, still about 1 m up: a crash by the truth, exit 4.
    EXPECT_TRUE(twice.j["simulation"]["injections"]["ground_truth"]["crashed"].get<bool>()) << sig;
    EXPECT_EQ(twice.status, 4) << sig;
  }
}

TEST(CmdFlyInject, TimeLimitAndScriptEndLandAndTheLastRowIsApplied) {
  // --duration ends the hold in the air: a controlled landing, not a cut.
  const Flown limit = fly("--trajectory hold --rest 20 --duration 6", "inject_limit");
  expect_honest(limit, "--duration");
  EXPECT_EQ(limit.j["outcome"], "landed");
  EXPECT_LT(limit.j["motors_stopped_at_height_m"].get<double>(), 0.2);
  // A script that ends with the drone in the air lands.
  const std::string dir = momav::test::temp_dir("inject_script_end");
  const Flown air = fly("--remote-script " + write_script(dir, 6, 0, true), "inject_script_air");
  expect_honest(air, "script ends in the air");
  EXPECT_EQ(air.j["landed"], true);
  EXPECT_GT(air.j["max_height_m"].get<double>(), 0.3);
  // The last row (arm switch down at 9 s, after the z stick landed the drone) is applied: the switch disarms.
  const Flown last = fly("--remote-script " + write_script(dir, 6, 9), "inject_script_last");
  expect_honest(last, "script's last row");
  bool by_switch = false;
  for (const auto& e : last.j["events"]) by_switch = by_switch || e.get<std::string>().find("disarmed by the arm switch") != std::string::npos;
  EXPECT_TRUE(by_switch) << last.j["events"].dump();
}

TEST(CmdFlyInject, BadInjectionTextIsOneLineExitTwo) {
  for (const std::string bad : {"pose-nan", "pose-jump:1,2@3", "radio-channel:17=0.5:1@2", "i2c-error:0x200:1@1",
                                "signal:KILL@2", "teleport@3", "pose-loss:0@1", "motor-out:6@1"}) {
    const auto r = run_momav("fly --sim --fast --no-log --trajectory hold --rest 1 --inject " + bad);
    EXPECT_EQ(r.status, 2) << bad << r.err;
    EXPECT_NE(r.err.find("--inject"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("expected"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  // A fault with no place to enter: a radio fault without a transmitter, a step of a transmitter's set-points.
  auto r = run_momav("fly --sim --fast --no-log --trajectory hold --rest 1 --inject radio-loss:1@2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--remote-script"), std::string::npos) << r.err;
  const std::string dir = momav::test::temp_dir("inject_bad");
  r = run_momav("fly --sim --fast --no-log --remote-script " + write_script(dir, 3, 4) + " --inject setpoint-step:0,0,1@2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--inject"), std::string::npos) << r.err;
}

}  // namespace
