// momav fly --sim on the orientation-sweep transmitter script of docs/sitl.md,
// seeds 1..12: the flight sending each motor's thrust through the fitted curve
// (the default: flight/allocation/thrust_curve_map.hpp) against linear motors
// in plant and flight (the allocator's model is then exact: the reference) and
// against the allocator's throttles sent as they are to the fitted motors
// (--flight-motor linear: the flight before the thrust-curve map).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "remote_script_support.hpp"
#include "test_support.hpp"

namespace {

struct Errors {
  double ori_mean_deg = -1, pos_mean_mm = -1;
  int status = -1;
};

// Seeds 1..12 of `momav fly --sim --fast --remote-script S --json --no-log --seed N EXTRA`, two at a time.
std::vector<Errors> seeds(const std::string& dir, const std::string& script, const std::string& extra,
                          const std::string& tag) {
  std::vector<Errors> e(12);
  auto run = [&](int k) {
    const std::string out = dir + "/" + tag + std::to_string(k) + ".json";
    const std::string cmd = std::string("'") + MOMAV_EXE + "' -q fly --sim --fast --remote-script " + script +
                            " --json --no-log --seed " + std::to_string(k + 1) + " " + extra + " >" + out +
                            " 2>/dev/null";
    const int rc = std::system(cmd.c_str());
    e[std::size_t(k)].status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    std::ifstream in(out);
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_object()) {
      e[std::size_t(k)].ori_mean_deg = j["orientation_error_deg"]["mean"].get<double>();
      e[std::size_t(k)].pos_mean_mm = j["position_error_mm"]["mean"].get<double>();
    }
  };
  for (int k = 0; k < 12; k += 2) {
    std::thread a(run, k), b(run, k + 1);
    a.join();
    b.join();
  }
  return e;
}

double max_ori(const std::vector<Errors>& e) {
  double m = 0;
  for (const Errors& x : e) m = std::max(m, x.ori_mean_deg);
  return m;
}
double mean_ori(const std::vector<Errors>& e) {
  double s = 0;
  for (const Errors& x : e) s += x.ori_mean_deg;
  return s / double(e.size());
}

}  // namespace

TEST(CmdFlyThrustCurve, FittedMotorsThroughTheCurveFlyTheSweepAsWellAsLinearMotorsAndBetterThanWithout) {
  const std::string dir = momav::test::temp_dir("fly_thrust_curve");
  const std::string s = dir + "/sweep.csv";
  std::ofstream(s) << momav::test::orientation_sweep_script_csv();
  const std::vector<Errors> curve = seeds(dir, s, "", "curve");             // fitted motors, the map (default)
  const std::vector<Errors> linear = seeds(dir, s, "--motor linear", "lin");  // linear in both
  const std::vector<Errors> before = seeds(dir, s, "--flight-motor linear", "raw");
  for (const auto* v : {&curve, &linear, &before})
    for (std::size_t k = 0; k < v->size(); ++k) {
      ASSERT_EQ((*v)[k].status, 0) << "seed " << k + 1;
      ASSERT_GT((*v)[k].ori_mean_deg, 0) << "seed " << k + 1;
    }
  std::printf("orientation error mean over seeds 1..12 (largest / mean of the seeds): curve %.3f / %.3f deg, "
              "linear %.3f / %.3f deg, without the curve %.3f / %.3f deg\n",
              max_ori(curve), mean_ori(curve), max_ori(linear), mean_ori(linear), max_ori(before), mean_ori(before));
  // With the map the allocator's linear model is exact in thrust, as with linear motors: the seeds'
  // largest and average errors within 25 % and 15 % of the linear motors' (the fitted motors' 20 ms
  // spin-up and the curve's dead band below the idle thrust remain).
  EXPECT_LE(max_ori(curve), 1.25 * max_ori(linear));
  EXPECT_LE(mean_ori(curve), 1.15 * mean_ori(linear));
  // And better than the allocator's throttles sent as they are (the mismatch the map removes).
  EXPECT_LT(max_ori(curve), max_ori(before));
  EXPECT_LT(mean_ori(curve), mean_ori(before));
  double pos_curve = 0, pos_linear = 0;
  for (std::size_t k = 0; k < curve.size(); ++k) {
    pos_curve = std::max(pos_curve, curve[k].pos_mean_mm);
    pos_linear = std::max(pos_linear, linear[k].pos_mean_mm);
  }
  EXPECT_LE(pos_curve, 1.15 * pos_linear);
}

TEST(CmdFlyThrustCurve, FlightMotorIsReportedAndABadOneIsExitTwo) {
  auto r = momav::test::run_momav("fly --sim --fast --trajectory hold --rest 0.5 --json --no-log");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["simulation"]["flight_motor_model"], "tmotor_f100_8331");  // the airframe's motor.model
  r = momav::test::run_momav("fly --sim --fast --trajectory hold --rest 0.5 --motor linear --json --no-log");
  ASSERT_EQ(r.status, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["simulation"]["flight_motor_model"], "linear");  // follows --motor
  r = momav::test::run_momav("fly --sim --fast --trajectory hold --flight-motor no_such_motor --json --no-log");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no_such_motor"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}
