// momav fly: the flight loop, in simulation (--sim) or on the drone's I2C bus.
#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <thread>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "flight/natnet_pose_source.hpp"
#include "flight/sim_flight.hpp"
#include "flight/udp_pose_source.hpp"
#include "hardware/linux_i2c_bus.hpp"
#include "io/atomic_file.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"

namespace momav::cli {
namespace {

struct Args {
  bool sim = false, fast = false, json = false, no_log = false, arm = false;
  std::string bus, hardware = "configs/hardware/momav.yaml", airframe = "momav";
  std::string trajectory = "orientation-sweep", setpoints, allocator = "sqp", log = "results/flight-log.csv";
  double rate = 250, duration = 0, min_battery = 21.0, stale_pose_ms = 100, rest = 2.0;
  std::string motor;
  double pose_latency_ms = 0, pose_noise_mm = 0, pose_noise_deg = 0;
  std::string pose = "natnet", natnet_version = "4.1", natnet_group = "239.255.42.99", natnet_interface = "0.0.0.0";
  int natnet_port = 1511, rigid_body_id = 1, udp_port = 5005;
  bool natnet_y_up = false;
  std::vector<std::string> inject;  // --inject motor-out:ARM@T_S | arm-jam:ARM@T_S (simulation)
};

void print_line(const char* line, void*) { std::fprintf(stderr, "momav fly: %s\n", line); }

nlohmann::json stats_json(const ErrorStats& s) {
  return {{"mean", s.mean}, {"sigma", s.sigma}, {"p90", s.p90}, {"max", s.max}, {"samples", s.samples}};
}

nlohmann::json summary(const FlightLog& log, Fault fault, const std::string& log_path) {
  nlohmann::json j;
  j["position_error_mm"] = stats_json(log.position_error());
  j["orientation_error_deg"] = stats_json(log.orientation_error());
  nlohmann::json faults = nlohmann::json::array();
  if (fault != Fault::None) {
    std::string msg;
    for (int k = 0; k < log.events(); ++k)
      if (std::strstr(log.event_text(k), "FAULT")) msg = log.event_text(k);
    faults.push_back({{"fault", to_string(fault)}, {"message", msg}});
  }
  j["faults"] = faults;
  nlohmann::json ev = nlohmann::json::array();
  for (int k = 0; k < log.events(); ++k) ev.push_back(log.event_text(k));
  j["events"] = ev;
  const SingularityPeaks sp = log.singularity_peaks();
  j["singularity_peaks"] = {{"count", sp.count}, {"mean_peak_position_error_mm", sp.mean_peak_mm}};
  j["ticks"] = log.rows().size();
  j["duration_s"] = log.rows().empty() ? 0.0 : log.rows().back().t_s - log.rows().front().t_s;
  if (!log_path.empty()) j["log"] = log_path;
  return j;
}

SetpointTrajectoryOptions trajectory_options(const Args& a) {
  SetpointTrajectoryOptions o;
  o.rest_s = a.rest;
  o.origin_m = Eigen::Vector3d(0, 0, 1.0);
  return o;
}

std::unique_ptr<SetpointSource> make_setpoints(const Args& a) {
  if (!a.setpoints.empty()) return std::make_unique<SetpointFile>(a.setpoints);
  return std::make_unique<TrajectorySetpoints>(
      SetpointTrajectory(parse_trajectory_kind(a.trajectory, "--trajectory"), trajectory_options(a)));
}

// Detected actuator failures (flight/failure_detector.hpp): at_s is the
// injection time when the simulation injected that failure, else the onset
// of the symptom.
nlohmann::json detected_failures_json(const FailureDetector& det, const std::vector<InjectedFailure>& injected) {
  nlohmann::json out = nlohmann::json::array();
  for (int k = 0; k < det.detected_count(); ++k) {
    const DetectedFailure& f = det.detected(k);
    double at = f.onset_s;
    for (const InjectedFailure& i : injected)
      if (i.applied && i.arm == f.arm && i.kind == f.kind) at = i.at_s;
    nlohmann::json j = {{"kind", f.kind == FailureKind::MotorOut ? "motor-out" : "arm-jam"},
                        {"arm", f.arm},
                        {"at_s", at},
                        {"detected_at_s", f.detected_at_s},
                        {"symptom_onset_s", f.onset_s}};
    if (f.kind == FailureKind::ArmJam) j["jam_angle_rad"] = f.jam_angle_rad;
    out.push_back(j);
  }
  return out;
}

int finish(const Args& a, const FlightLog& log, Fault fault, double wall_s, const nlohmann::json* failures = nullptr) {
  std::string path;
  if (!a.no_log) {
    const auto parent = std::filesystem::path(a.log).parent_path();
    if (!parent.empty()) io::ensure_directory(parent.string());
    log.write_csv(a.log);
    path = a.log;
  }
  nlohmann::json j = summary(log, fault, path);
  j["wall_time_s"] = wall_s;
  if (failures) j["detected_failures"] = *failures;
  if (a.json) {
    print_json(j);
  } else {
    const auto p = log.position_error(), o = log.orientation_error();
    std::cout << fmt::format("position error:    mean {:.1f} mm, sigma {:.1f} mm, P90 {:.1f} mm, max {:.1f} mm\n", p.mean,
                             p.sigma, p.p90, p.max)
              << fmt::format("orientation error: mean {:.2f} deg, sigma {:.2f} deg, P90 {:.2f} deg, max {:.2f} deg\n",
                             o.mean, o.sigma, o.p90, o.max)
              << fmt::format("fault: {}\n", to_string(fault));
    if (!path.empty()) std::cout << "log written to " << path << "\n";
  }
  if (fault == Fault::Signal) return kExitInterrupted;
  return fault == Fault::None ? kExitOk : kExitAnswerNo;
}

void run_sim(const Args& a) {
  const auto sp = make_setpoints(a);
  SimFlightOptions o;
  o.airframe = a.airframe;
  o.hardware = a.hardware;
  o.allocator = parse_allocator_kind(a.allocator, "--allocator");
  o.loop.rate_hz = a.rate;
  o.loop.min_battery_V = a.min_battery;
  o.loop.stale_pose_s = a.stale_pose_ms * 1e-3;
  o.fast = a.fast;
  o.max_duration_s = a.duration;
  o.plant.motor_file = a.motor;
  if (a.pose_latency_ms < 0 || a.pose_noise_mm < 0 || a.pose_noise_deg < 0 || !std::isfinite(a.pose_latency_ms) ||
      !std::isfinite(a.pose_noise_mm) || !std::isfinite(a.pose_noise_deg))
    throw InputError("", "--pose-latency-ms/--pose-noise-*", "must be finite and >= 0");
  o.pose.latency_ticks = int(std::lround(a.pose_latency_ms * 1e-3 * a.rate));
  if (o.pose.latency_ticks > SimPoseSource::kMaxLatencyTicks)
    throw InputError("", "--pose-latency-ms", fmt::format("at most {} control periods", SimPoseSource::kMaxLatencyTicks));
  o.pose.noise_position_m = a.pose_noise_mm * 1e-3;
  o.pose.noise_angle_rad = a.pose_noise_deg * M_PI / 180.0;
  for (const std::string& text : a.inject) o.inject.push_back(parse_injected_failure(text, hw::kMomavArms));
  SimFlight f(o, *sp);
  f.log().set_sink(print_line, nullptr);
  const auto w0 = std::chrono::steady_clock::now();
  f.run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  const nlohmann::json failures = detected_failures_json(f.loop().failure_detector(), f.injected());
  set_exit_status(finish(a, f.log(), f.loop().fault(), wall, &failures));
}

// Reads "arm" / "disarm" lines from stdin without blocking.
void poll_stdin(FlightLoop& loop) {
  pollfd p{STDIN_FILENO, POLLIN, 0};
  if (::poll(&p, 1, 0) <= 0 || !(p.revents & POLLIN)) return;
  char buf[64];
  const ssize_t n = ::read(STDIN_FILENO, buf, sizeof buf - 1);
  if (n <= 0) return;
  buf[n] = 0;
  if (std::strstr(buf, "disarm"))
    loop.request_disarm();
  else if (std::strstr(buf, "arm"))
    loop.request_arm();
}

void run_hardware(const Args& a) {
  const std::string af_path = io::resolve_data_file(a.airframe, "geometries", ".yaml");
  const Airframe af = load_airframe(af_path);
  if (!af.mass_kg) throw InputError(af_path, "mass_kg", "missing (needed to fly)");
  const hw::HardwareConfig hwc = hw::load_hardware_config(io::resolve_data_file(a.hardware, "configs/hardware", ".yaml"));
  const auto sp = make_setpoints(a);
  const AllocatorSettings settings = load_allocator_settings(af_path);
  auto alloc = make_allocator(parse_allocator_kind(a.allocator, "--allocator"), af, settings);
  PoseController pid(load_pose_controller_gains(af_path), *af.mass_kg, af.gravity_m_s2);
  std::unique_ptr<PoseSource> pose;
  if (a.pose == "natnet") {
    NatNetOptions n;
    n.port = a.natnet_port;
    n.multicast_group = a.natnet_group;
    n.interface_ip = a.natnet_interface;
    n.version = parse_natnet_version(a.natnet_version, "--natnet-version");
    n.rigid_body_id = a.rigid_body_id;
    n.y_up = a.natnet_y_up;
    pose = std::make_unique<NatNetPoseSource>(n);
  } else if (a.pose == "udp") {
    pose = std::make_unique<UdpPoseSource>("0.0.0.0", a.udp_port);
  } else {
    throw InputError("", "--pose", "expected natnet or udp, got '" + a.pose + "'");
  }
  hw::LinuxI2cBus bus(a.bus);
  hw::MomavLink link(bus, hwc);
  FlightLog log;
  log.set_sink(print_line, nullptr);
  FlightLoopOptions lo;
  lo.rate_hz = a.rate;
  lo.min_battery_V = a.min_battery;
  lo.stale_pose_s = a.stale_pose_ms * 1e-3;
  lo.auto_arm = a.arm;
  lo.failure_detection = hwc.failure_detection;
  const double limit = a.duration > 0 ? a.duration : sp->duration_s() + 600.0;
  log.reserve(std::size_t(limit * a.rate) + 16);
  FlightLoop loop(af, *alloc, pid, link, *pose, *sp, log, lo);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto now_s = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  if (!loop.start(now_s())) {
    loop.shutdown();
    set_exit_status(finish(a, log, loop.fault(), now_s()));
    return;
  }
  std::fprintf(stderr, "momav fly: type 'arm' or 'disarm' and Enter; Ctrl-C stops (throttle 0)\n");
  const auto period = std::chrono::duration<double>(1.0 / a.rate);
  auto next = clock::now();
  while (now_s() < limit) {
    poll_stdin(loop);
    if (!loop.tick(now_s()) || loop.fault() == Fault::Signal) break;
    next += std::chrono::duration_cast<clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  loop.shutdown();
  const nlohmann::json failures = detected_failures_json(loop.failure_detector(), {});
  set_exit_status(finish(a, log, loop.fault(), now_s(), &failures));
}

void run(const Args& a) {
  require_positive(a.rate, "--rate");
  if (a.rate > 2000) throw InputError("", "--rate", "at most 2000 Hz");
  require_positive(a.stale_pose_ms, "--stale-pose-ms");
  if (!std::isfinite(a.min_battery) || a.min_battery < 0) throw InputError("", "--min-battery", "must be >= 0");
  if (a.duration < 0 || !std::isfinite(a.duration)) throw InputError("", "--duration", "must be >= 0");
  if (a.rest < 0 || !std::isfinite(a.rest)) throw InputError("", "--rest", "must be >= 0");
  if (a.sim == !a.bus.empty()) throw InputError("", "--sim/--bus", "give exactly one of --sim or --bus /dev/i2c-N");
  if (!a.sim && !a.inject.empty()) throw InputError("", "--inject", "only with --sim");
  if (a.sim)
    run_sim(a);
  else
    run_hardware(a);
}

void setup(CLI::App& parent) {
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("fly", "fly the drone (or its simulation): pose PID, allocator, I2C hardware, failsafes");
  c->add_flag("--sim", a->sim, "fly the simulated drone (pose from the model)");
  c->add_option("--bus", a->bus, "I2C adapter of the real drone, e.g. /dev/i2c-8");
  c->add_option("--hardware", a->hardware, "hardware file: addresses, slots, permutations")->capture_default_str();
  c->add_option("--airframe", a->airframe, "airframe file (with allocator: and pose_controller:)")->capture_default_str();
  c->add_option("--rate", a->rate, "control rate, Hz")->capture_default_str();
  c->add_option("--trajectory", a->trajectory, "orientation-sweep | position-sweep | roll-revolutions | hold")
      ->capture_default_str();
  c->add_option("--setpoints", a->setpoints, "CSV of set-points t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg (instead of --trajectory)");
  c->add_option("--rest", a->rest, "hold at the start and end of a paper trajectory, s")->capture_default_str();
  c->add_option("--allocator", a->allocator, "sqp | pinv")->capture_default_str();
  c->add_option("--motor", a->motor,
                "simulation: fitted motor model (configs/motors/NAME.yaml) for the simulated motors; "
                "default the airframe's linear constants");
  c->add_option("--pose-latency-ms", a->pose_latency_ms, "simulation: motion-capture latency (whole control periods)");
  c->add_option("--pose-noise-mm", a->pose_noise_mm, "simulation: motion-capture position noise, sigma per axis");
  c->add_option("--pose-noise-deg", a->pose_noise_deg, "simulation: motion-capture orientation noise, sigma per axis");
  c->add_option("--inject", a->inject,
                "simulation: inject a failure, motor-out:ARM@T_S or arm-jam:ARM@T_S (repeatable)");
  c->add_flag("--fast", a->fast, "simulation: run faster than real time (same fixed step)");
  c->add_option("--duration", a->duration, "stop after this many seconds (0: the trajectory's length)");
  c->add_option("--log", a->log, "CSV flight log")->capture_default_str();
  c->add_flag("--no-log", a->no_log, "do not write the CSV flight log");
  c->add_flag("--json", a->json, "print the summary as JSON on stdout");
  c->add_option("--min-battery", a->min_battery, "failsafe: battery voltage limit, V")->capture_default_str();
  c->add_option("--stale-pose-ms", a->stale_pose_ms, "failsafe: pose age limit, ms")->capture_default_str();
  c->add_flag("--arm", a->arm, "hardware: arm as soon as the pose is fresh (else type 'arm')");
  c->add_option("--pose", a->pose, "hardware: pose source natnet | udp")->capture_default_str();
  c->add_option("--natnet-version", a->natnet_version, "NatNet stream version (3.x, 4.x)")->capture_default_str();
  c->add_option("--natnet-port", a->natnet_port, "NatNet data port")->capture_default_str();
  c->add_option("--natnet-group", a->natnet_group, "NatNet multicast group ('' = unicast)")->capture_default_str();
  c->add_option("--natnet-interface", a->natnet_interface, "local interface for multicast")->capture_default_str();
  c->add_option("--rigid-body-id", a->rigid_body_id, "Motive rigid body id of the drone")->capture_default_str();
  c->add_flag("--natnet-y-up", a->natnet_y_up, "Motive streams Y up (convert to Z up)");
  c->add_option("--udp-port", a->udp_port, "port of the simple pose datagram (--pose udp)")->capture_default_str();
  c->callback([a] { run(*a); });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
