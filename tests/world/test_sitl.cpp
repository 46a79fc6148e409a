// Software in the loop, as users run it: `momav world` with the boards' real
// firmware and the unchanged `momav fly --bus` through libmomav_i2c_world.so,
// as separate processes on loopback, each bounded by --duration.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "firmware_host/firmware_test_support.hpp"
#include "remote_script_support.hpp"
#include "test_support.hpp"

using momav::test::run_momav;

namespace {

using momav::test::RemoteRow;
std::string script(const std::vector<RemoteRow>& rows) { return momav::test::remote_script_csv(rows); }
std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}
nlohmann::json last_json(const std::string& out) {
  const auto b = out.find('{');
  return b == std::string::npos ? nlohmann::json() : nlohmann::json::parse(out.substr(b), nullptr, false);
}
std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
// Rows of the world's CSV log as numbers, with the header's column names.
struct Csv {
  std::vector<std::string> cols;
  std::vector<std::vector<double>> rows;
  int col(const std::string& n) const {
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (cols[k] == n) return int(k);
    return -1;
  }
};
Csv read_csv(const std::string& path) {
  Csv c;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  for (std::string f; std::getline(h, f, ',');) c.cols.push_back(f);
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) r.push_back(std::atof(f.c_str()));
    c.rows.push_back(r);
  }
  return c;
}
}  // namespace

// Arm at 1 s, z stick up at 3 s, the orientation sweep from 6 s, stick down at
// 56 s, disarm at 62 s (the script docs/flight.md measures with --sim).
TEST(Sitl, ScriptedOrientationSweepEndsWithoutFaultPositionAndOrientationWithin1p5xOfSim) {
  MOMAV_REQUIRE_FIRMWARE();
  const std::string dir = momav::test::temp_dir("sitl_sweep");
  const std::string s = write_file(dir, "sweep.csv", momav::test::orientation_sweep_script_csv());
  const auto r = run_momav("sitl --remote-script " + s + " --log " + dir + "/f.csv --world-log " + dir +
                           "/w.csv --json");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const nlohmann::json j = last_json(r.out);
  ASSERT_TRUE(j.is_object()) << r.out;
  EXPECT_EQ(j["fly_exit"], 0);
  EXPECT_EQ(j["world_exit"], 0);
  const auto& f = j["flight"];
  EXPECT_TRUE(f["faults"].empty()) << f.dump();
  EXPECT_FALSE(f["armed_at_s"].is_null());
  EXPECT_TRUE(j["world"]["intact"].get<bool>());
  EXPECT_GT(j["world"]["max_z_m"].get<double>(), 0.6);
  // The same script and motion-capture model in one process (momav fly --sim).
  // One seed is one draw of the noise, and the in-process errors vary with it
  // (orientation mean 0.10..0.13 deg over seeds 1..12, docs/sitl.md): the
  // reference is the largest over seeds 1..12, as the SITL run is one draw too.
  double pos_sim = 0, ori_sim = 0;
  for (int seed = 1; seed <= 12; ++seed) {
    const auto sim = run_momav("fly --sim --fast --remote-script " + s + " --json --no-log --seed " + std::to_string(seed));
    ASSERT_EQ(sim.status, 0) << sim.err;
    const nlohmann::json k = last_json(sim.out);
    pos_sim = std::max(pos_sim, k["position_error_mm"]["mean"].get<double>());
    ori_sim = std::max(ori_sim, k["orientation_error_deg"]["mean"].get<double>());
  }
  const double pos = f["position_error_mm"]["mean"], ori = f["orientation_error_deg"]["mean"];
  // How the machine treated the two real-time processes (a stalled flight
  // process is the machine, not the code: said in the message if it fails).
  const Csv fl = read_csv(dir + "/f.csv");
  double max_gap_ms = 0;
  for (std::size_t r = 1; r < fl.rows.size(); ++r)
    max_gap_ms = std::max(max_gap_ms, 1e3 * (fl.rows[r][0] - fl.rows[r - 1][0]));
  std::printf("position error mean: sitl %.1f mm, --sim (largest of 12 seeds) %.1f mm; orientation: sitl %.3f deg, --sim %.3f deg; "
              "world CPU share %.1f %%, max lateness %.1f ms; longest flight tick interval %.1f ms\n",
              pos, pos_sim, ori, ori_sim, 100 * j["world"]["cpu_share"].get<double>(),
              j["world"]["max_lateness_ms"].get<double>(), max_gap_ms);
  // A flight process the machine stalled for more than 50 ms (12 ticks; the
  // drone's flight computer runs the flight alone) is not a measurement of the
  // flight code: the comparison is then skipped, the checks above still hold.
  if (max_gap_ms > 50.0)
    GTEST_SKIP() << "the machine stalled the flight process for " << max_gap_ms
                 << " ms (a tick interval > 50 ms): errors not compared (sitl " << ori << " deg, --sim " << ori_sim
                 << " deg; docs/sitl.md)";
  EXPECT_LE(pos, 1.5 * pos_sim);
  // Both flights send each motor's thrust through the fitted curve the motors follow
  // (flight/allocation/thrust_curve_map.hpp), so the allocator's model is exact in thrust in both:
  // unstalled SITL runs measured 0.84-0.87x of this reference (n = 5, docs/sitl.md).
  EXPECT_LE(ori, 1.5 * ori_sim);
}

TEST(Sitl, AbsentBoardRefusesToArmNamingItsAddress) {
  MOMAV_REQUIRE_FIRMWARE();
  const std::string dir = momav::test::temp_dir("sitl_absent");
  const std::string s = write_file(dir, "arm.csv", script({{0, 0, 0, 0.5, 0}, {1, 0, 1, 0.5, 0}, {3, 0, 1, 0.5, 0}}));
  const auto r = run_momav("sitl --absent 0x11 --remote-script " + s + " --log " + dir + "/f.csv --world-log " + dir +
                           "/w.csv --json");
  EXPECT_NE(r.status, 0);
  const nlohmann::json j = last_json(r.out);
  ASSERT_TRUE(j.is_object()) << r.out;
  EXPECT_NE(j["fly_exit"], 0);
  EXPECT_TRUE(j["flight"]["armed_at_s"].is_null());
  EXPECT_NE(r.err.find("controller 0x11 did not answer the start-up probe"), std::string::npos) << r.err;
}

TEST(Sitl, StalledBoardsWatchdogFlagReachesTheFlight) {
  MOMAV_REQUIRE_FIRMWARE();
  const std::string dir = momav::test::temp_dir("sitl_stall");
  const std::string s = write_file(dir, "hover.csv", script({{0, 0, 0, 0.5, 0}, {1, 0, 1, 0.5, 0}, {2, 0.6, 1, 0.5, 0},
                                                            {8, 0.6, 1, 0.5, 0}}));
  // --rate is a flight option: momav sitl passes it on to momav fly.
  const auto r = run_momav("sitl --stall 0x11@5:50 --remote-script " + s + " --log " + dir + "/f.csv --world-log " +
                           dir + "/w.csv --json --rate 200");
  const nlohmann::json j = last_json(r.out);
  ASSERT_TRUE(j.is_object()) << r.out << r.err;
  bool reported = false;
  for (const auto& e : j["flight"]["events"])
    if (e.get<std::string>().find("watchdog flag raised (arm1") != std::string::npos) reported = true;
  EXPECT_TRUE(reported) << j["flight"]["events"].dump();
  const double ticks = j["flight"]["ticks"].get<double>(), flown_s = j["flight"]["duration_s"].get<double>();
  EXPECT_GT(ticks, 0.9 * 200 * flown_s) << flown_s;
  EXPECT_LT(ticks, 1.02 * 200 * flown_s + 2) << flown_s;
  // One raise is reported, not a fault (docs/flight.md: 3 within 2 s latch it).
  EXPECT_TRUE(j["flight"]["faults"].empty()) << j["flight"].dump();
}

namespace {
struct KillRun {
  nlohmann::json world, fly2;
  std::string fly2_err, dir;
};
// World + flight; the flight is killed (SIGKILL) kill_s of script time after
// it started (timed from its "armed" line: arming is at 1 s of the script),
// a second flight starts once the motor board has stopped its ESCs (its
// failsafe, in the world's messages) and runs 5 s. The script
// (arm switch up at 1 s, z stick at hover_stick from 2 s) starts again from
// its first row when the second flight connects (the operator starts over).
// The waits are on conditions (the world's ready file, the flight's lines)
// with generous deadlines, so a loaded machine makes the run slower, not wrong.
KillRun run_kill(const std::string& tag, double hover_stick, double kill_s) {
  namespace fs = std::filesystem;
  KillRun k;
  k.dir = momav::test::temp_dir(tag);
  write_file(k.dir, "kill.csv", script({{0, 0, 0, 0.5, 0}, {1, 0, 1, 0.5, 0}, {2, hover_stick, 1, 0.5, 0},
                                        {30, hover_stick, 1, 0.5, 0}}));
  const std::string exe = MOMAV_EXE;
  const std::string pre = (fs::path(exe).parent_path() / "libmomav_i2c_world.so").string();
  const std::string fly = "LD_PRELOAD='" + pre + "' MOMAV_I2C_WORLD=i2c.sock '" + exe +
                          "' fly --bus /dev/i2c-8 --remote $PTY --natnet-group '' --natnet-port 47911 --no-log --json ";
  // wait_for FILE TEXT SECONDS: until FILE contains TEXT (0) or the deadline passed (1).
  const std::string sh =
      "set -u; cd '" + k.dir + "'; "
      "wait_for() { for i in $(seq $(( $3 * 20 ))); do grep -q \"$2\" \"$1\" 2>/dev/null && return 0; sleep 0.05; done; "
      "echo \"timed out waiting for '$2' in $1\" >&2; return 1; }; '" +
      exe +
      "' world --i2c i2c.sock --natnet udp://127.0.0.1:47911 --remote-script kill.csv --duration 80"
      " --log w.csv --ready-file ready.json --json > world.json 2> world.err & W=$!; "
      "wait_for ready.json remote 30 || { kill $W; exit 9; }; "
      "PTY=$(sed 's/.*\"remote\":\"\\([^\"]*\\)\".*/\\1/' ready.json); " +
      fly + "--duration 40 > fly1.json 2> fly1.err & F=$!; " +
      "wait_for fly1.err ': armed' 30 || { kill -9 $F; kill $W; exit 9; }; sleep " + std::to_string(kill_s - 1.05) +
      "; kill -9 $F; wait $F; wait_for world.err 'ESC frames stopped' 30 || { kill $W; exit 9; }; sleep 0.5; " + fly +
      "--duration 5 > fly2.json 2> fly2.err; sleep 0.5; kill -TERM $W; wait $W";
  std::ofstream(k.dir + "/run.sh") << sh;
  // The script ends with the world's exit status (3 when the drone did not stay intact); 9: a wait timed out;
  // 124: the whole run timed out.
  const int rc = std::system(("timeout 120 bash " + k.dir + "/run.sh 2> " + k.dir + "/run.err").c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) != 124 && WEXITSTATUS(rc) != 9) << rc << " " << slurp(k.dir + "/run.err");
  k.world = last_json(slurp(k.dir + "/world.json"));
  k.fly2 = last_json(slurp(k.dir + "/fly2.json"));
  k.fly2_err = slurp(k.dir + "/fly2.err");
  return k;
}
}  // namespace

// The flight process killed mid-hover: the motor board's own failsafe stops
// its ESCs within 250 ms plus one ESC period of the last throttle write, and
// the drone falls. A restarted flight command finds the boards; it arms the
// fallen drone only where the arming checks allow it.
TEST(Sitl, FlightKilledMidHoverMotorBoardFailsafeStopsTheMotorsAndTheDroneFalls) {
  MOMAV_REQUIRE_FIRMWARE();
  const KillRun k = run_kill("sitl_kill", 0.8, 7.5);
  const nlohmann::json& w = k.world;
  ASSERT_TRUE(w.is_object()) << slurp(k.dir + "/world.err");
  double gap_ms = -1, t_stop = -1;
  for (const auto& e : w["events"]) {
    const std::string text = e["event"];
    const auto p = text.find(" ms after the last throttle write");
    if (text.rfind("ESC frames stopped", 0) == 0 && p != std::string::npos && gap_ms < 0) {
      const auto b = text.rfind(", ", p);
      gap_ms = std::atof(text.substr(b + 2, p - b - 2).c_str());
      t_stop = e["t_s"];
    }
  }
  std::printf("ESC frames stopped %.1f ms after the last write (at %.3f s)\n", gap_ms, t_stop);
  ASSERT_GT(gap_ms, 0) << w["events"].dump();
  EXPECT_LE(gap_ms, 250.0 + 2.0 + 0.5);  // 250 ms + one 2 ms ESC period (+ the 1 ms step's resolution)
  EXPECT_GE(gap_ms, 240.0);
  // The drone falls: from its hover height down to the ground after the stop.
  const Csv c = read_csv(k.dir + "/w.csv");
  const int iz = c.col("z_m"), it = c.col("t_s"), ivz = c.col("vz_m_s");
  double z_before = 0, z_min_after = 1e9, vz_min = 0;
  for (const auto& r : c.rows) {
    if (r[it] <= t_stop - 0.3) z_before = r[iz];
    if (r[it] > t_stop && r[it] < t_stop + 1.0) {
      z_min_after = std::min(z_min_after, r[iz]);
      vz_min = std::min(vz_min, r[ivz]);
    }
  }
  EXPECT_GT(z_before, 0.3);
  EXPECT_LT(z_min_after, 0.05);
  EXPECT_LT(vz_min, -1.5);
  EXPECT_FALSE(w["intact"].get<bool>());  // the world says so
  ASSERT_TRUE(k.fly2.is_object()) << k.fly2_err;
  EXPECT_NE(k.fly2_err.find("controllers answered"), std::string::npos) << k.fly2_err;
  // Where the fallen drone lies decides arming: tilted or away from the sticks' set-point, arming is
  // rejected; back on its legs where it started (it happens, the fall is not repeatable), the second
  // flight arms and must then fly intact.
  if (k.fly2["armed_at_s"].is_null()) {
    EXPECT_FALSE(k.fly2["arming_rejections"].empty()) << k.fly2.dump();
  } else {
    const std::string outcome = k.fly2["outcome"];
    EXPECT_TRUE(outcome == "landed" || outcome == "completed") << k.fly2.dump();
  }
}

// Killed while armed on the ground: the restarted flight command finds the boards and arms again.
TEST(Sitl, RestartedFlightFindsTheBoardsAndArmsAgain) {
  MOMAV_REQUIRE_FIRMWARE();
  const KillRun k = run_kill("sitl_restart", 0.0, 3.0);
  ASSERT_TRUE(k.fly2.is_object()) << k.fly2_err;
  EXPECT_NE(k.fly2_err.find("controllers answered"), std::string::npos) << k.fly2_err;
  EXPECT_FALSE(k.fly2["armed_at_s"].is_null()) << k.fly2.dump();
  EXPECT_TRUE(k.fly2["faults"].empty()) << k.fly2.dump();
}

// momav bench sitl runs world + flight and measures both: the world's CPU
// share, the flight's ticks, and each I2C transfer timed in the flight process.
TEST(Sitl, BenchSitlReportsTheWorldAndTheFlightTick) {
  MOMAV_REQUIRE_FIRMWARE();
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = run_momav("bench sitl --duration 4 --json");
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::json j = last_json(r.out);
  ASSERT_TRUE(j.is_object()) << r.out << r.err;
  EXPECT_EQ(j["flight"]["exit"], 0) << j.dump();
  EXPECT_EQ(j["world"]["exit"], 0) << j.dump();
  const double cpu = j["world"]["cpu_share"];
  EXPECT_GT(cpu, 0.0);
  EXPECT_LT(cpu, 1.0);
  // Armed from 1 s of the script at least to its end at 4 s (then it lands
  // and disarms), at 250 Hz; never more ticks than the run's wall time holds.
  const double ticks = j["flight"]["armed_ticks"];
  EXPECT_GT(ticks, 0.8 * 3 * 250);
  EXPECT_LT(ticks, 250 * run_s + 2);
  // Every tick writes the throttles and the three arm boards' set-points and reads all four: 8 transfers.
  EXPECT_GE(j["i2c"]["transfers_timed"].get<double>(), 8 * ticks);
  const auto& c = j["flight"]["compute_us"];
  EXPECT_LE(c["p50"].get<double>(), c["p99"].get<double>());
  EXPECT_LE(c["p99"].get<double>(), c["max"].get<double>());
  // The exit status says whether the targets held (0) or not (3), never an error.
  EXPECT_TRUE(r.status == 0 || r.status == 3) << r.status << r.err;
  EXPECT_EQ(r.status == 0, j["pass"].get<bool>());
}
