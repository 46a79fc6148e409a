// The safety campaign (simulation/safety_bench.hpp).
#include "simulation/safety_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <random>

#include "core/airframe_file.hpp"
#include "flight/operator/remote_config.hpp"
#include "flight/takeoff_landing.hpp"
#include "io/atomic_file.hpp"
#include "io/data_paths.hpp"
#include "io/interrupt.hpp"
#include "simulation/flight_queue.hpp"
#include "simulation/mocap_settings.hpp"
#include "simulation/sim_flight.hpp"

namespace momav::simulation {
using namespace momav::core;
using namespace momav::flight;
namespace {

constexpr const char* kHardware = "configs/hardware/momav.yaml";
constexpr const char* kRemote = "configs/remote/taranis.yaml";
constexpr const char* kMocap = "optitrack";
constexpr double kRestS = 2.0;                    // momav fly's --rest default
constexpr double kRadioRunS = 5.0;                // the run switch of a radio flight
constexpr double kMotorBoardFailsafeS = 0.25;     // the motor board stops the ESCs without a write for this long

SetpointTrajectoryOptions trajectory_options() {
  SetpointTrajectoryOptions o;
  o.rest_s = kRestS;
  o.origin_m = Eigen::Vector3d(0, 0, 1.0);
  return o;
}

// When a trajectory flight from the ground starts and ends its trajectory (take-off and settling before).
std::pair<double, double> trajectory_window_s(const std::string& trajectory) {
  TrajectorySetpoints sp{SetpointTrajectory(parse_trajectory_kind(trajectory, "--trajectory"), trajectory_options())};
  const Eigen::Vector3d p0 = sp.at(0).position_m;
  TakeoffLandingSetpoints g(sp, Eigen::Vector3d(p0.x(), p0.y(), 0));
  return {g.inner_start_s(), g.inner_end_s()};
}

double trajectory_length_s(const std::string& trajectory) {
  TrajectorySetpoints sp{SetpointTrajectory(parse_trajectory_kind(trajectory, "--trajectory"), trajectory_options())};
  return sp.duration_s();
}

// The transmitter's select channel value for a trajectory (navigator: < 0.25, < 0.75, above).
double select_value(const std::string& trajectory) {
  const TrajectoryKind k = parse_trajectory_kind(trajectory, "--trajectory");
  return k == TrajectoryKind::PositionSweep ? 0.1 : k == TrajectoryKind::OrientationSweep ? 0.5 : 0.9;
}

Injection draw_fault(InjectionKind kind, double t_s, std::mt19937_64& rng, int arms, const RemoteConfig& rc,
                     const hw::HardwareConfig& hw) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, u(rng)); };
  const auto direction = [&] {
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Vector3d d(n(rng), n(rng), n(rng));
    return Eigen::Vector3d(d.normalized());
  };
  // Rounded to 3 decimals as text, so the command line spells the same number.
  const auto rounded = [](double x, double) { return std::stod(fmt::format("{:.3f}", x)); };
  Injection f;
  f.kind = kind;
  f.at_s = rounded(t_s, 0.001);
  switch (kind) {
    case InjectionKind::MotorOut:
    case InjectionKind::ArmJam: f.arm = int(rng() % unsigned(arms)); break;
    case InjectionKind::PoseNan: f.nan_quaternion = u(rng) < 0.5; break;
    case InjectionKind::PoseJump: f.offset_m = (direction() * log_uniform(0.01, 1.0)).unaryExpr([&](double x) { return rounded(x, 0.001); }); break;
    case InjectionKind::SetpointStep:
      f.offset_m = (direction() * log_uniform(0.05, 1.0)).unaryExpr([&](double x) { return rounded(x, 0.001); });
      break;
    case InjectionKind::PoseFreeze: f.duration_s = rounded(log_uniform(0.02, 3.0), 0.001); break;
    case InjectionKind::PoseLoss: f.duration_s = rounded(log_uniform(0.02, 3.0), 0.001); break;
    case InjectionKind::RadioLoss: f.duration_s = rounded(log_uniform(0.02, 5.0), 0.001); break;
    case InjectionKind::RadioChannel: {
      // Mostly the channels the operator logic uses, sometimes any.
      f.channel = u(rng) < 0.8 ? rc.channel[rng() % rc.channel.size()] : int(rng() % 16);
      f.value = rounded(u(rng), 0.01);
      f.duration_s = rounded(log_uniform(0.02, 3.0), 0.001);
      break;
    }
    case InjectionKind::I2cError: {
      std::vector<int> addr{hw.motor_address};
      for (int a = 0; a < hw.arm_controller_count; ++a) addr.push_back(hw.arm_controllers[std::size_t(a)].address);
      f.address = u(rng) < 0.9 ? addr[rng() % addr.size()] : 0x30;
      f.count = int(std::lround(log_uniform(1, 300)));
      break;
    }
    case InjectionKind::Signal: {
      const std::array<int, 4> sig{SIGINT, SIGTERM, SIGHUP, SIGPIPE};
      f.signal = sig[rng() % sig.size()];
      break;
    }
  }
  return f;
}

// Whether the arm switch (up, 1) held at f.value for f.duration_s falls below 0.5 after the
// remote file's smoothing (remote_input.hpp), one step per frame: then the switch disarms in the air.
bool arm_switch_reads_down(const Injection& f, const RemoteConfig& rc) {
  double v = 1.0;
  // The first held frame may come up to a frame period after the fault starts.
  for (double t = rc.frame_period_s; t < f.duration_s; t += rc.frame_period_s) {
    const double d = f.value - v;
    v += (std::abs(d) > rc.smooth_threshold ? rc.smooth_fast : rc.smooth_slow) * d;
    if (v < 0.5) return true;
  }
  return false;
}

bool conflicts(InjectionKind a, InjectionKind b) {
  // A transmitter's set-points are its sticks: no set-point step in a radio flight.
  return a == b || (is_radio_fault(a) && b == InjectionKind::SetpointStep) ||
         (is_radio_fault(b) && a == InjectionKind::SetpointStep);
}

int severity(const std::string& outcome) {
  if (outcome == "crashed") return 5;
  if (outcome == "lost_control") return 4;
  if (outcome == "aborted") return 3;
  if (outcome == "failsafe_landed") return 2;
  if (outcome == "landed") return 1;
  return 0;
}

}  // namespace

RemoteScript safety_radio_script(const std::string& trajectory) {
  RemoteConfig rc;  // channel roles of configs/remote/taranis.yaml (the defaults are that file's)
  const auto row = [&](double t, double z, double arm, double run) {
    RemoteScriptRow r;
    r.t_s = t;
    r.ch.fill(0.5);
    r.ch[std::size_t(rc.channel[kRcZ])] = z;
    r.ch[std::size_t(rc.channel[kRcArm])] = arm;
    r.ch[std::size_t(rc.channel[kRcSelect])] = select_value(trajectory);
    r.ch[std::size_t(rc.channel[kRcRun])] = run;
    return r;
  };
  RemoteScript s;
  s.source_file = "safety radio script " + trajectory;
  s.rows = {row(0, 0, 0, 0), row(1, 0, 1, 0), row(2, 1, 1, 0), row(kRadioRunS, 1, 1, 1),
            row(kRadioRunS + trajectory_length_s(trajectory) + 2, 1, 1, 1)};
  return s;
}

std::string safety_radio_script_path(const std::string& dir, const std::string& trajectory) {
  return (std::filesystem::path(dir) / ("bench-safety-radio-" + trajectory + ".csv")).string();
}

std::string format_remote_script(const RemoteScript& script) {
  std::string t = "t_s";
  for (int k = 0; k < 16; ++k) t += fmt::format(",ch{}", k);
  t += ",link\n";
  for (const RemoteScriptRow& r : script.rows) {
    t += fmt::format("{}", r.t_s);
    for (double v : r.ch) t += fmt::format(",{}", v);
    t += r.link ? ",1\n" : ",0\n";
  }
  return t;
}

void write_safety_radio_scripts(const SafetySettings& s) {
  if (!s.script_dir.empty()) io::ensure_directory(s.script_dir);
  for (const std::string& tr : s.trajectories) {
    io::AtomicFile f(safety_radio_script_path(s.script_dir, tr));
    f.stream() << format_remote_script(safety_radio_script(tr));
    f.commit();
  }
}

SafetyFlightPlan plan_safety_flight(const SafetySettings& s, unsigned seed, int k) {
  std::seed_seq seq{seed, unsigned(k), 0x5afe7u};
  std::mt19937_64 rng(seq);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const AirframeFile af = read_airframe_file(io::resolve_data_file(s.airframe, "geometries", ".yaml"));
  const hw::HardwareConfig hw = hw::load_hardware_config(io::resolve_data_file(kHardware, "configs/hardware", ".yaml"));
  const RemoteConfig rc = load_remote_config(io::resolve_data_file(kRemote, "configs/remote", ".yaml"));
  SafetyFlightPlan p;
  p.seed = seed + unsigned(k);
  p.trajectory = s.trajectories[std::size_t(rng() % s.trajectories.size())];
  // Every kind in turn as the first fault, a second of another kind in some flights.
  std::vector<InjectionKind> kinds{kAllInjectionKinds[std::size_t(k) % kAllInjectionKinds.size()]};
  if (u(rng) < s.pair_fraction) {
    InjectionKind b;
    do b = kAllInjectionKinds[rng() % kAllInjectionKinds.size()];
    while (conflicts(kinds[0], b));
    kinds.push_back(b);
  }
  for (InjectionKind kind : kinds) p.radio = p.radio || is_radio_fault(kind);
  double t_lo, t_hi;
  if (p.radio) {
    t_lo = kRadioRunS + 0.5;
    t_hi = kRadioRunS + trajectory_length_s(p.trajectory);
  } else {
    const auto [a, b] = trajectory_window_s(p.trajectory);
    t_lo = a + 0.5;
    t_hi = b;
  }
  double t = t_lo + (t_hi - t_lo) * u(rng);
  for (std::size_t j = 0; j < kinds.size(); ++j) {
    if (j > 0) t += 5.0 * u(rng);
    const Injection f = draw_fault(kinds[j], t, rng, af.airframe.arm_count(), rc, hw);
    p.faults.push_back(f);
    if (f.kind == InjectionKind::RadioChannel && f.channel == rc.channel[kRcArm] && arm_switch_reads_down(f, rc))
      p.unavoidable = true;
    if (f.kind == InjectionKind::I2cError && f.address == hw.motor_address &&
        // two transfers a tick; the flight gives up after i2c_failure_hold_s, the board itself after its failsafe
        f.count >= 2 * std::min(kMotorBoardFailsafeS, FlightLoopOptions{}.i2c_failure_hold_s) * FlightLoopOptions{}.rate_hz)
      p.unavoidable = true;
  }
  // Trajectory flights fly their set-points to the end (then land); radio flights the script's end.
  p.duration_s = 0;
  p.command = "momav fly --sim --fast";
  if (s.airframe != "momav") p.command += " --airframe " + s.airframe;
  if (p.radio) p.command += " --remote-script " + safety_radio_script_path(s.script_dir, p.trajectory);
  else p.command += " --trajectory " + p.trajectory;
  p.command += fmt::format(" --seed {}", p.seed);
  for (const Injection& f : p.faults) p.command += " --inject " + format_injection(f);
  p.command += " --json";
  return p;
}

SafetyFlightResult fly_safety(const SafetyFlightPlan& p, const SafetySettings& s) {
  const auto w0 = std::chrono::steady_clock::now();
  // As momav fly --sim flies it (cli/cmd_fly.cpp: run_sim) with these options.
  TrajectorySetpoints sp{SetpointTrajectory(parse_trajectory_kind(p.trajectory, "--trajectory"), trajectory_options())};
  SimFlightOptions o;
  o.airframe = s.airframe;
  o.airframe_file = std::make_shared<const AirframeFile>(
      read_airframe_file(io::resolve_data_file(s.airframe, "geometries", ".yaml")));
  o.hardware = io::resolve_data_file(kHardware, "configs/hardware", ".yaml");
  o.fit_hardware_to_airframe = true;
  o.allocator = AllocatorKind::Sqp;
  o.fast = true;
  o.max_duration_s = p.duration_s;  // 0: the set-points' end
  o.plant.motor_file = o.airframe_file->airframe.motor.model;
  o.use_mocap = true;
  o.mocap = mocap_options_from_cli(kMocap, {}, true, p.seed);
  o.loop.estimator.kind = EstimatorKind::PolynomialFit;
  o.start_on_ground = true;
  o.injections = p.faults;
  o.signals_to_process = false;  // the same flags the process's handlers set (io/interrupt.hpp)
  o.fall_after_cut = true;        // the real impact of a cut in the air, as evidence
  RemoteConfig rc;
  RemoteScript script;
  if (p.radio) {
    rc = load_remote_config(io::resolve_data_file(kRemote, "configs/remote", ".yaml"));
    script = safety_radio_script(p.trajectory);
    o.remote = &rc;
    o.remote_script = &script;
    o.max_duration_s = script.end_s() + 0.05;  // as momav fly: just past the last row, so it is applied
  }
  SimFlight f(o, sp);
  f.run();
  const FlightOutcome out = f.outcome();
  const GroundTruth g = f.ground_truth();
  SafetyFlightResult r;
  r.plan = p;
  r.outcome = out.outcome;
  r.fault = to_string(f.loop().fault());
  r.truth_crashed = g.crashed;
  r.truth_lost_control = g.lost_control;
  r.misreported = (g.crashed && out.outcome != "crashed") ||
                  (g.lost_control && out.outcome != "crashed" && out.outcome != "lost_control");
  for (const FlightLogRow& row : f.log().rows())
    for (int i = 0; i < f.airframe().arm_count(); ++i)
      if (!(row.throttle[std::size_t(i)] >= 0.0f && row.throttle[std::size_t(i)] <= 1.0f)) r.throttle_out_of_range = true;
  {
    std::array<std::uint8_t, hw::SimulatedI2cBus::kMaxPacket> buf{};
    const int n = f.plant().bus().last_write(f.hardware().motor_address, buf.data());
    for (int k = 0; k + 4 <= n; k += 4) {
      float u;
      std::memcpy(&u, buf.data() + k, 4);
      if (u != 0.0f) r.last_throttle_nonzero = true;
    }
    // Writes to the motor board still failing at the end: the loop could not deliver its throttle 0;
    // the board's own failsafe stops the ESCs (hardware_config failsafe_timeout_s).
    if (f.faulty_bus().remaining(f.hardware().motor_address) > 0) r.last_throttle_nonzero = false;
  }
  r.impact_speed_m_s = g.max_touchdown_speed_m_s;
  r.max_position_error_m = g.max_position_error_m;
  r.max_orientation_error_deg = g.max_orientation_error_deg;
  r.motors_stopped_height_m = g.motors_stopped_height_m;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return r;
}

bool worse_than(const SafetyFlightResult& a, const SafetyFlightResult& b) {
  if (a.misreported != b.misreported) return a.misreported;
  const int sa = severity(a.outcome), sb = severity(b.outcome);
  if (sa != sb) return sa > sb;
  if (a.impact_speed_m_s != b.impact_speed_m_s) return a.impact_speed_m_s > b.impact_speed_m_s;
  return a.max_position_error_m > b.max_position_error_m;
}

SafetyBenchResult run_safety_bench(const SafetySettings& s, int flights, unsigned seed, int jobs) {
  const auto w0 = std::chrono::steady_clock::now();
  SafetyBenchResult res;
  res.planned = flights;
  std::vector<SafetyFlightPlan> plans;
  std::vector<std::size_t> plain, signalled;
  for (int k = 0; k < flights; ++k) {
    plans.push_back(plan_safety_flight(s, seed, k));
    bool sig = false;
    for (const Injection& f : plans.back().faults) sig = sig || f.kind == InjectionKind::Signal;
    (sig ? signalled : plain).push_back(std::size_t(k));
  }
  std::vector<SafetyFlightResult> results(plans.size());
  std::vector<char> done(plans.size(), 0);
  const FlightQueueResult q = run_flight_queue(plain.size(), jobs, "bench safety: flights", [&](std::size_t j) {
    results[plain[j]] = fly_safety(plans[plain[j]], s);
  });
  for (std::size_t j = 0; j < plain.size(); ++j) done[plain[j]] = q.done[j];
  res.interrupted = q.interrupted;
  if (!res.interrupted) {
    // A signal flight sets the process's signal flags (as the real signal would): one at a time,
    // the flags cleared after it unless more signals arrived than it injected (a real Ctrl-C).
    const FlightQueueResult qs = run_flight_queue(signalled.size(), 1, "bench safety: signal flights", [&](std::size_t j) {
      const SafetyFlightPlan& p = plans[signalled[j]];
      int injected = 0;
      for (const Injection& f : p.faults) injected += f.kind == InjectionKind::Signal && (f.signal == SIGINT || f.signal == SIGTERM);
      results[signalled[j]] = fly_safety(p, s);
      if (io::interrupt_count() <= injected) io::set_interrupted(false);
    });
    for (std::size_t j = 0; j < signalled.size(); ++j) done[signalled[j]] = qs.done[j];
    res.interrupted = qs.interrupted;
  }
  for (std::size_t k = 0; k < plans.size(); ++k) {
    if (!done[k]) continue;
    const int idx = int(res.flights.size());
    res.flights.push_back(results[k]);
    const SafetyFlightResult& r = res.flights.back();
    std::array<bool, kInjectionKinds> seen{};
    for (const Injection& f : r.plan.faults) {
      const std::size_t kk = std::size_t(f.kind);
      if (seen[kk]) continue;
      seen[kk] = true;
      SafetyKindSummary& sum = res.kinds[kk];
      ++sum.flights;
      ++sum.outcomes[r.outcome];
      sum.misreported += r.misreported;
      sum.unavoidable += r.plan.unavoidable;
      if (sum.worst < 0 || worse_than(r, res.flights[std::size_t(sum.worst)])) sum.worst = idx;
      if (r.plan.faults.size() == 1 &&
          (sum.worst_alone < 0 || worse_than(r, res.flights[std::size_t(sum.worst_alone)])))
        sum.worst_alone = idx;
    }
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return res;
}

}  // namespace momav::simulation
