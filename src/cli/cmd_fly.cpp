// momav fly: the flight loop, in simulation (--sim) or on the drone's I2C bus.
#include <chrono>
#include <cmath>
#include <cstring>
#include <sched.h>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <map>
#include <thread>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "core/airframe_file.hpp"
#include "flight/onboard_flight.hpp"
#include "flight/realtime_thread.hpp"
#include "simulation/mocap_settings.hpp"
#include "flight/operator/remote_radio.hpp"
#include "flight/operator/remote_replay.hpp"
#include "hardware/radio_byte_log.hpp"
#include "flight/operator/remote_script.hpp"
#include "flight/setpoint_relaxation.hpp"
#include "simulation/motor_thrust_curve.hpp"
#include "simulation/sim_flight.hpp"
#include "flight/telemetry/telemetry_sender.hpp"
#include "io/atomic_file.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "render/flight_figure.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;
namespace {

struct Args {
  bool sim = false, fast = false, json = false, no_log = false, arm = false;
  std::string bus, hardware = "configs/hardware/momav.yaml", airframe = "momav";
  std::string trajectory = "orientation-sweep", setpoints, allocator = "sqp", log = "results/flight-log.csv";
  double rate = 250, duration = 0, min_battery = 21.0, stale_pose_ms = 100, rest = 2.0;
  std::string motor, flight_motor;
  double pose_latency_ms = 0, pose_noise_mm = 0, pose_noise_deg = 0;
  // Simulated motion capture: plant/mocap_model.hpp, flags override --mocap FILE.
  std::string mocap, estimator = "polyfit";
  double mocap_rate_hz = 240, pose_drop_fraction = 0, pose_occlusion_ms = 0, pose_jitter_ms = 0;
  unsigned seed = 1;
  std::map<std::string, CLI::Option*> given;
  bool was_given(const std::string& flag) const {
    auto it = given.find(flag);
    return it != given.end() && it->second->count() > 0;
  }
  std::string pose = "natnet", natnet_version = "4.1", natnet_group = "239.255.42.99", natnet_interface = "0.0.0.0";
  int natnet_port = 1511, rigid_body_id = 1, udp_port = 5005;
  bool natnet_y_up = false;
  std::string telemetry;  // udp://HOST:PORT (docs/monitor.md)
  double telemetry_rate_hz = 50;
  std::string remote, remote_config = "configs/remote/taranis.yaml", remote_script, link_loss;
  std::string remote_protocol, remote_log, remote_replay;  // sbus | crsf; radio byte logs
  std::vector<std::string> inject;  // --inject KIND@T_S (simulation/fault_injection.hpp)
  int realtime = 0;  // --realtime[=PRIO]: SCHED_FIFO priority (flight/realtime_thread.hpp); 0 off
  int cpu = -1;      // --cpu N
};


// The live telemetry stream, when --telemetry is given.
std::unique_ptr<TelemetrySender> make_telemetry(const Args& a, FlightLoop& loop) {
  if (a.telemetry.empty()) return nullptr;
  auto t = std::make_unique<TelemetrySender>(a.telemetry, a.telemetry_rate_hz);
  loop.set_tick_observer(t.get());
  std::fprintf(stderr, "momav fly: telemetry to %s at %g Hz, session %s\n", a.telemetry.c_str(), a.telemetry_rate_hz,
               format_session_id(t->session_id()).c_str());
  return t;
}

// Log lines on stderr. With SIGPIPE ignored (io::install_flight_signal_handlers) a closed
// stderr makes the write fail instead of ending the flight; the lines stay in the flight log.
void print_line(const char* line, void*) {
  static bool failed = false;
  if (failed) return;
  if (std::fprintf(stderr, "momav fly: %s\n", line) < 0 || std::fflush(stderr) != 0) failed = true;
}

// The flight log is kept in memory for the summary: a duration beyond this is refused (exit 2), not bad_alloc.
constexpr double kMaxFlightLogBytes = 1024.0 * 1024 * 1024;

void check_flight_length(double duration_s, double rate_hz, const std::string& option) {
  const double rows = (duration_s + kLandingBudgetS + 120.0) * rate_hz;  // + take-off, landing, landing budget
  const double bytes = rows * double(sizeof(FlightLogRow));
  if (!(bytes <= kMaxFlightLogBytes))
    throw InputError("", option,
                     fmt::format("a flight of {:g} s at {:g} Hz is too long: its log needs {:.0f} MB of memory (at most "
                                 "{:.0f} MB, about {:.0f} s at this rate)",
                                 duration_s, rate_hz, bytes / 1048576.0, kMaxFlightLogBytes / 1048576.0,
                                 kMaxFlightLogBytes / double(sizeof(FlightLogRow)) / rate_hz - kLandingBudgetS - 120.0));
}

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
  j["tick_overruns"] = log.tick_overruns();
  j["max_tick_overrun_ms"] = 1e3 * log.max_overrun_s();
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

nlohmann::json outcome_json(const FlightOutcome& o) {
  auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  nlohmann::json rej = nlohmann::json::array();
  for (const auto& r : o.arming_rejections) rej.push_back({{"t_s", r.t_s}, {"reason", r.reason}, {"detail", r.detail}});
  return {{"arming_rejections", rej},
          {"armed_at_s", opt(o.armed_at_s)},
          {"takeoff_at_s", opt(o.takeoff_at_s)},
          {"max_height_m", o.max_height_m},
          {"landed", o.landed},
          {"touchdown_speed_m_s", opt(o.touchdown_speed_m_s)},
          {"link_losses", o.link_losses},
          {"failsafe", o.failsafe ? nlohmann::json(*o.failsafe) : nlohmann::json(nullptr)},
          {"wrench_rejections", o.wrench_rejections},
          {"outcome", o.outcome},
          {"max_position_error_m", o.max_position_error_m},
          {"max_orientation_error_deg", o.max_orientation_error_deg},
          {"impact_speed_m_s", opt(o.impact_speed_m_s)},
          {"motors_stopped_at_height_m", opt(o.cut_height_m)},
          {"down_off_legs", o.down_off_legs.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.down_off_legs)},
          {"down_off_legs_at_s", opt(o.down_off_legs_at_s)},
          {"blind_return", o.blind_s ? nlohmann::json{{"blind_s", *o.blind_s},
                                                      {"position_error_m", *o.blind_position_error_m},
                                                      {"orientation_error_deg", *o.blind_orientation_error_deg}}
                                     : nlohmann::json(nullptr)},
          {"pose_rejections",
           {{"non_finite", o.pose_rejected[0]},
            {"outside_volume", o.pose_rejected[1]},
            {"not_advancing", o.pose_rejected[2]},
            {"jump", o.pose_rejected[3]}}}};
}

RemoteConfig remote_config(const Args& a) {
  RemoteConfig c = load_remote_config(io::resolve_data_file(a.remote_config, "configs/remote", ".yaml"));
  if (!a.link_loss.empty()) c.link_loss = parse_link_loss_reaction(a.link_loss, "", "--link-loss");
  if (!a.remote_protocol.empty()) {
    hw::RadioProtocol p;
    if (!hw::parse_radio_protocol(a.remote_protocol, p))
      throw InputError("", "--remote-protocol", "expected sbus or crsf, got '" + a.remote_protocol + "'");
    apply_radio_protocol(c, p);
  }
  return c;
}

// Detected actuator failures (flight/failure_detector.hpp): at_s is the
// injection time when the simulation injected that failure, else the onset
// of the symptom (i2c_link: the first failed transfer); reason telemetry or
// i2c_link (then address, the lost arm board's).
nlohmann::json detected_failures_json(const FailureDetector& det, const std::vector<InjectedFailure>& injected) {
  nlohmann::json out = nlohmann::json::array();
  for (int k = 0; k < det.detected_count(); ++k) {
    const DetectedFailure& f = det.detected(k);
    double at = f.onset_s;
    for (const InjectedFailure& i : injected)
      if (f.source == FailureSource::Telemetry && i.applied && i.arm == f.arm && i.kind == f.kind) at = i.at_s;
    nlohmann::json j = {{"kind", f.kind == FailureKind::MotorOut ? "motor-out" : "arm-jam"},
                        {"arm", f.arm},
                        {"at_s", at},
                        {"detected_at_s", f.detected_at_s},
                        {"symptom_onset_s", f.onset_s}};
    if (f.kind == FailureKind::ArmJam) j["jam_angle_rad"] = f.jam_angle_rad;
    j["reason"] = to_string(f.source);
    if (f.source == FailureSource::I2cLink) j["address"] = fmt::format("0x{:02x}", f.address);
    out.push_back(j);
  }
  return out;
}

// The log's side file <stem>.meta.json: what flew, for the flight figure's title (render/flight_figure.hpp).
void write_log_meta(const Args& a, const std::string& log_path) {
  std::string mocap;
  if (a.sim) {
    mocap = (a.mocap.empty() ? std::string("optitrack") : std::filesystem::path(a.mocap).stem().string()) + " mocap";
    std::vector<std::string> given;
    for (const auto& [flag, unit] : std::vector<std::pair<const char*, const char*>>{
             {"--pose-noise-mm", "mm"}, {"--pose-noise-deg", "deg"}, {"--pose-latency-ms", "ms"}}) {
      if (!a.was_given(flag)) continue;
      const double v = std::string(flag) == "--pose-noise-mm" ? a.pose_noise_mm
                       : std::string(flag) == "--pose-noise-deg" ? a.pose_noise_deg : a.pose_latency_ms;
      given.push_back(fmt::format("{:g} {}", v, unit));
    }
    if (a.was_given("--pose-drop-fraction")) given.push_back(fmt::format("{:g}% dropped", 100 * a.pose_drop_fraction));
    for (std::size_t k = 0; k < given.size(); ++k) mocap += (k ? ", " : " (") + given[k] + (k + 1 == given.size() ? ")" : "");
  } else {
    mocap = a.pose + " pose";
  }
  const nlohmann::json j = {
      {"airframe", std::filesystem::path(a.airframe).stem().string()},
      {"trajectory", a.setpoints.empty() ? a.trajectory : "set-points " + std::filesystem::path(a.setpoints).filename().string()},
      {"source", a.sim ? (a.motor == "linear" ? "simulated, linear motors" : "simulated") : "hardware " + a.bus},
      {"mocap", mocap}};
  io::AtomicFile f(render::flight_log_meta_path(log_path));
  f.stream() << j.dump(2) << "\n";
  f.commit();
}

// Streams the flight log while flying (flight/flight_log_writer.hpp), its side file first.
void start_log(const Args& a, FlightLog& log) {
  if (a.no_log) return;
  const auto parent = std::filesystem::path(a.log).parent_path();
  if (!parent.empty()) io::ensure_directory(parent.string());
  write_log_meta(a, a.log);
  log.stream_to(a.log);
}

// Once the flight is set up, before its log is opened (a refusal leaves no file): the loop's thread at real-time priority.
nlohmann::json enter_realtime_if_asked(const Args& a) {
  if (a.realtime == 0 && a.cpu < 0) return nullptr;
  enter_realtime({a.realtime, a.cpu});
  const std::string sched = current_scheduling();
  std::fprintf(stderr, "momav fly: flight loop at %s%s, memory locked\n", sched.c_str(),
               a.cpu >= 0 ? fmt::format(" on CPU {}", a.cpu).c_str() : "");
  return {{"priority", a.realtime}, {"cpu", a.cpu >= 0 ? nlohmann::json(a.cpu) : nlohmann::json(nullptr)},
          {"scheduling", sched}};
}

int finish(const Args& a, FlightLog& log, Fault fault, bool interrupted, double wall_s, const FlightOutcome& outcome,
           const nlohmann::json& realtime, const nlohmann::json* failures = nullptr,
           const nlohmann::json* simulation = nullptr) {
  std::string path;
  if (!a.no_log) {
    const std::string error = log.close_stream();
    if (!error.empty())
      std::fprintf(stderr, "momav fly: error: writing the flight log %s failed (%s): it is incomplete\n", a.log.c_str(),
                   error.c_str());
    path = a.log;
  }
  nlohmann::json j = summary(log, fault, path);
  j["wall_time_s"] = wall_s;
  j.update(outcome_json(outcome));
  if (failures) j["detected_failures"] = *failures;
  if (simulation) j["simulation"] = *simulation;
  j["realtime"] = realtime;
  if (a.json) {
    print_json(j);
  } else {
    const auto p = log.position_error(), o = log.orientation_error();
    std::cout << fmt::format("outcome: {} (max position error {:.3f} m, max orientation error {:.1f} deg, impact {})\n",
                             outcome.outcome, outcome.max_position_error_m, outcome.max_orientation_error_deg,
                             outcome.impact_speed_m_s ? fmt::format("{:.2f} m/s", *outcome.impact_speed_m_s) : "-")
              << fmt::format("position error:    mean {:.1f} mm, sigma {:.1f} mm, P90 {:.1f} mm, max {:.1f} mm\n", p.mean,
                             p.sigma, p.p90, p.max)
              << fmt::format("orientation error: mean {:.2f} deg, sigma {:.2f} deg, P90 {:.2f} deg, max {:.2f} deg\n",
                             o.mean, o.sigma, o.p90, o.max)
              << fmt::format("fault: {}\n", to_string(fault))
              << fmt::format("armed at: {}, take-off at: {}, max height {:.2f} m, landed: {}, touchdown {}, "
                             "link losses {}, failsafe: {}\n",
                             outcome.armed_at_s ? fmt::format("{:.2f} s", *outcome.armed_at_s) : "never",
                             outcome.takeoff_at_s ? fmt::format("{:.2f} s", *outcome.takeoff_at_s) : "never",
                             outcome.max_height_m, outcome.landed ? "yes" : "no",
                             outcome.touchdown_speed_m_s ? fmt::format("{:.2f} m/s", *outcome.touchdown_speed_m_s) : "-",
                             outcome.link_losses, outcome.failsafe ? *outcome.failsafe : "none");
    if (!a.fast)
      std::cout << fmt::format("tick overruns: {} (ticks that ended after the next tick's deadline; worst {:.3f} ms late)\n",
                               log.tick_overruns(), 1e3 * log.max_overrun_s());
    for (const auto& r : outcome.arming_rejections)
      std::cout << fmt::format("arming rejected at {:.2f} s: {}: {}\n", r.t_s, r.reason, r.detail);
    if (!path.empty()) std::cout << "log written to " << path << "\n";
  }
  std::cout.flush();
  if (!std::cout)
    std::fprintf(stderr, "momav fly: stdout is closed (broken pipe): the summary was not delivered%s%s\n",
                 path.empty() ? "" : "; the flight log is ", path.c_str());
  const int status = outcome_exit_status(outcome.outcome);
  if (status == 4) return status;  // a crash or lost control is reported as one, whatever ended the flight
  if (fault == Fault::Signal || interrupted) return kExitInterrupted;
  return fault == Fault::None && !outcome.failsafe ? status : kExitAnswerNo;
}

// What was injected and how much of it reached the flight software (frames changed or withheld,
// failed I2C transfers), with the ground truth of the simulated drone.
nlohmann::json injections_json(const SimFlight& f) {
  nlohmann::json list = nlohmann::json::array();
  for (const Injection& i : f.injections()) list.push_back(format_injection(i));
  const GroundTruth g = f.ground_truth();
  nlohmann::json j = {{"inject", list},
                      {"failed_i2c_transfers", f.faulty_bus().failed_transfers()},
                      {"ground_truth",
                       {{"crashed", g.crashed},
                        {"lost_control", g.lost_control},
                        {"max_position_error_m", g.max_position_error_m},
                        {"max_orientation_error_deg", g.max_orientation_error_deg},
                        {"max_armed_touchdown_speed_m_s", g.max_armed_touchdown_speed_m_s},
                        {"max_touchdown_speed_m_s", g.max_touchdown_speed_m_s},
                        {"motors_stopped_height_m", g.motors_stopped_height_m},
                        {"frame_contact", g.frame_contact.empty() ? nlohmann::json(nullptr) : nlohmann::json(g.frame_contact)}}}};
  if (const SimMocapPoseSource* m = f.mocap_pose_source()) j["pose_frames_faulted"] = m->frames_faulted();
  return j;
}

void run_sim(const Args& a) {
  const auto sp = make_setpoints(a);
  SimFlightOptions o;
  o.airframe = a.airframe;
  o.hardware = io::resolve_data_file(a.hardware, "configs/hardware", ".yaml");
  // The real drone's file by default: an airframe of another arm count flies on
  // its simulation_layout (hardware_config.hpp); a file given explicitly must match.
  o.fit_hardware_to_airframe = !a.was_given("--hardware");
  o.allocator = parse_allocator_kind(a.allocator, "--allocator");
  o.loop.rate_hz = a.rate;
  o.loop.min_battery_V = a.min_battery;
  o.loop.stale_pose_s = a.stale_pose_ms * 1e-3;
  o.fast = a.fast;
  o.max_duration_s = a.duration;
  // The simulated drone as the real one is by default: its motors as the
  // thrust stand measured them (the airframe file's motor.model), the flight
  // sending each motor's thrust through the same curve, and OptiTrack-like
  // motion capture. `--motor linear` / `--mocap ideal`: the idealised simulation
  // (linear motors in both); `--flight-motor linear`: the allocator's throttles
  // sent as they are to the fitted motors (the model mismatch of before).
  o.airframe_file = std::make_shared<const AirframeFile>(
      read_airframe_file(io::resolve_data_file(a.airframe, "geometries", ".yaml")));
  const Airframe& af = o.airframe_file->airframe;
  o.plant.motor_file = a.motor == "linear" ? "" : !a.motor.empty() ? a.motor : af.motor.model;
  const std::string mocap_file = a.mocap == "ideal" ? "" : !a.mocap.empty() ? a.mocap : "optitrack";
  o.flight_motor = a.flight_motor.empty() ? "plant" : a.flight_motor;
  const std::string flight_motor = o.flight_motor == "plant" ? o.plant.motor_file : o.flight_motor;
  const nlohmann::json simulation = {{"motor_model", o.plant.motor_file.empty() ? "linear" : o.plant.motor_file},
                                     {"flight_motor_model", flight_motor.empty() ? "linear" : flight_motor},
                                     {"mocap", mocap_file.empty() ? "ideal" : mocap_file}};
  o.use_mocap = true;
  o.mocap = mocap_options_from_cli(mocap_file, {
      {"--mocap-rate-hz", a.was_given("--mocap-rate-hz"), a.mocap_rate_hz},
      {"--pose-latency-ms", a.was_given("--pose-latency-ms"), a.pose_latency_ms},
      {"--pose-jitter-ms", a.was_given("--pose-jitter-ms"), a.pose_jitter_ms},
      {"--pose-noise-mm", a.was_given("--pose-noise-mm"), a.pose_noise_mm},
      {"--pose-noise-deg", a.was_given("--pose-noise-deg"), a.pose_noise_deg},
      {"--pose-drop-fraction", a.was_given("--pose-drop-fraction"), a.pose_drop_fraction},
      {"--pose-occlusion-ms", a.was_given("--pose-occlusion-ms"), a.pose_occlusion_ms},
  }, a.was_given("--seed"), a.seed);
  o.loop.estimator.kind = parse_estimator_kind(a.estimator, "--estimator");
  o.start_on_ground = true;
  // A transmitter: a script (simulated) or a real one on a serial port flying the simulation.
  std::unique_ptr<RemoteConfig> rc;
  std::unique_ptr<RemoteScript> script;
  std::unique_ptr<RadioSource> radio;
  SerialRadio* serial_radio = nullptr;
  if (!a.remote_script.empty() || !a.remote.empty() || !a.remote_replay.empty()) {
    rc = std::make_unique<RemoteConfig>(remote_config(a));
    if (!a.remote_replay.empty()) {
      auto replay = std::make_unique<ReplayRadio>(hw::read_radio_byte_log(a.remote_replay), *rc, a.remote_replay);
      // As with a script, the flight lasts until the replay's last frame.
      if (!(o.max_duration_s > 0)) o.max_duration_s = replay->end_s();
      radio = std::move(replay);
    } else if (!a.remote_script.empty()) {
      // Heard through a simulated receiver's bytes (simulation/sim_receiver.hpp), where radio faults enter.
      script = std::make_unique<RemoteScript>(load_remote_script(a.remote_script));
      o.remote_script = script.get();
      // Up to just past the last row, so that row is applied too.
      if (!(o.max_duration_s > 0)) o.max_duration_s = script->end_s() + 0.05;
    } else {
      auto serial = std::make_unique<SerialRadio>(a.remote, *rc);
      if (!a.remote_log.empty()) serial->record_to(a.remote_log);
      serial_radio = serial.get();
      radio = std::move(serial);
      if (!(o.max_duration_s > 0)) o.max_duration_s = 600.0;
    }
    o.remote = rc.get();
    o.radio = radio.get();
  }
  for (const std::string& text : a.inject) o.injections.push_back(parse_injection(text, af.arm_count(), "--inject"));
  o.signals_to_process = true;  // signal:NAME is raised in this process, whose handlers are installed below
  if (o.max_duration_s > 0)
    check_flight_length(o.max_duration_s, a.rate, a.duration > 0 ? "--duration" : "--remote-script");
  else
    check_flight_length(sp->duration_s(), a.rate, !a.setpoints.empty() ? "--setpoints" : "--rest");
  io::install_flight_signal_handlers();
  SimFlight f(o, *sp);
  f.log().set_sink(print_line, nullptr);
  const auto telemetry = make_telemetry(a, f.loop());
  const nlohmann::json realtime = enter_realtime_if_asked(a);
  start_log(a, f.log());
  const auto w0 = std::chrono::steady_clock::now();
  f.run();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  if (serial_radio && !a.remote_log.empty())
    std::fprintf(stderr, "momav fly: %ld receiver bytes recorded to %s\n", serial_radio->finish_recording(),
                 a.remote_log.c_str());
  const nlohmann::json failures = detected_failures_json(f.loop().failure_detector(), f.injected());
  nlohmann::json sim = simulation;
  sim["injections"] = injections_json(f);
  set_exit_status(finish(a, f.log(), f.loop().fault(), f.loop().signals() > 0, wall, f.outcome(), realtime, &failures, &sim));
}

void run_hardware(const Args& a) {
  for (const char* f : {"--mocap-rate-hz", "--pose-latency-ms", "--pose-jitter-ms", "--pose-noise-mm", "--pose-noise-deg",
                        "--pose-drop-fraction", "--pose-occlusion-ms", "--seed"})
    if (a.was_given(f)) throw InputError("", f, "simulation only (with --sim)");
  if (!a.mocap.empty()) throw InputError("", "--mocap", "simulation only (with --sim)");
  if (!a.motor.empty()) throw InputError("", "--motor", "simulation only (with --sim)");
  OnboardFlightOptions o;
  o.bus = a.bus;
  o.airframe_path = io::resolve_data_file(a.airframe, "geometries", ".yaml");
  o.hardware_path = io::resolve_data_file(a.hardware, "configs/hardware", ".yaml");
  o.stack.allocator = parse_allocator_kind(a.allocator, "--allocator");
  // The motors' thrust curve: the airframe file's motor.model unless --flight-motor says otherwise.
  o.stack.thrust_curve = load_thrust_curve_map(
      a.flight_motor.empty() ? read_airframe_file(o.airframe_path).airframe.motor.model : a.flight_motor);
  o.stack.loop.rate_hz = a.rate;
  o.stack.loop.min_battery_V = a.min_battery;
  o.stack.loop.stale_pose_s = a.stale_pose_ms * 1e-3;
  o.stack.loop.auto_arm = a.arm;
  o.stack.loop.estimator.kind = parse_estimator_kind(a.estimator, "--estimator");
  o.pose.kind = parse_pose_input_kind(a.pose, "--pose");
  o.pose.natnet.port = a.natnet_port;
  o.pose.natnet.multicast_group = a.natnet_group;
  o.pose.natnet.interface_ip = a.natnet_interface;
  o.pose.natnet.version = parse_natnet_version(a.natnet_version, "--natnet-version");
  o.pose.natnet.rigid_body_id = a.rigid_body_id;
  o.pose.natnet.y_up = a.natnet_y_up;
  o.pose.udp_port = a.udp_port;
  const auto sp = make_setpoints(a);
  // With a transmitter the operator ends the flight (Ctrl-C after landing): at most 15 min (a battery).
  o.time_limit_s = a.duration > 0 ? a.duration : (a.remote.empty() ? sp->duration_s() + 600.0 : 900.0);
  if (!a.remote.empty()) {
    o.remote_device = a.remote;
    o.remote = remote_config(a);
    o.remote_log = a.remote_log;
  }
  check_flight_length(o.time_limit_s, a.rate,
                      a.duration > 0 ? "--duration" : !a.setpoints.empty() ? "--setpoints" : "--rest");
  io::install_flight_signal_handlers();
  OnboardFlight f(o, *sp);
  f.log().set_sink(print_line, nullptr);
  const auto telemetry = make_telemetry(a, f.loop());
  const nlohmann::json realtime = enter_realtime_if_asked(a);
  start_log(a, f.log());
  f.run();
  const nlohmann::json failures = detected_failures_json(f.loop().failure_detector(), {});
  set_exit_status(finish(a, f.log(), f.loop().fault(), f.loop().signals() > 0, f.elapsed_s(),
                         flight_outcome(f.log(), f.loop(), f.operator_logic(), outcome_thresholds(f.airframe_file())),
                         realtime, &failures));
}

void run(const Args& a) {
  require_positive(a.rate, "--rate");
  if (a.rate > 2000) throw InputError("", "--rate", "at most 2000 Hz");
  require_positive(a.stale_pose_ms, "--stale-pose-ms");
  if (!std::isfinite(a.min_battery) || a.min_battery < 0) throw InputError("", "--min-battery", "must be >= 0");
  if (a.duration < 0 || !std::isfinite(a.duration)) throw InputError("", "--duration", "must be >= 0");
  if (a.rest < 0 || !std::isfinite(a.rest)) throw InputError("", "--rest", "must be >= 0");
  if (a.sim == !a.bus.empty()) throw InputError("", "--sim/--bus", "give exactly one of --sim or --bus /dev/i2c-N");
  if (!a.remote_script.empty() && !a.sim) throw InputError("", "--remote-script", "only with --sim");
  if (!a.remote_script.empty() && !a.remote.empty())
    throw InputError("", "--remote/--remote-script", "give one transmitter, not both");
  if (!a.remote_replay.empty() && !a.sim) throw InputError("", "--remote-replay", "only with --sim");
  if (!a.remote_replay.empty() && (!a.remote.empty() || !a.remote_script.empty()))
    throw InputError("", "--remote-replay", "give one transmitter, not --remote or --remote-script as well");
  if (!a.remote_log.empty() && a.remote.empty()) throw InputError("", "--remote-log", "records a receiver: needs --remote DEV");
  if (a.arm && !a.remote_replay.empty())
    throw InputError("", "--arm", "with a transmitter, arming is by its arm switch only");
  if (a.arm && (!a.remote.empty() || !a.remote_script.empty()))
    throw InputError("", "--arm", "with a transmitter, arming is by its arm switch only");
  if (!a.link_loss.empty()) parse_link_loss_reaction(a.link_loss, "", "--link-loss");
  if (!a.sim && !a.inject.empty()) throw InputError("", "--inject", "only with --sim");
  if ((a.realtime != 0 || a.was_given("--realtime")) && (a.realtime < 1 || a.realtime > 99))
    throw InputError("", "--realtime", "the SCHED_FIFO priority must be 1..99 (leave --realtime out for normal scheduling)");
  if (a.cpu < -1 || a.cpu >= CPU_SETSIZE) throw InputError("", "--cpu", fmt::format("expected a CPU number, got {}", a.cpu));
  if (a.fast && (a.realtime != 0 || a.cpu >= 0))
    throw InputError("", a.realtime != 0 ? "--realtime" : "--cpu",
                     "not with --fast (a loop that never sleeps would hold its CPU at real-time priority)");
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
  a->given["--hardware"] = c->add_option("--hardware", a->hardware, "hardware file: addresses, slots, permutations (--sim: its layout generated for another arm count unless given)")->capture_default_str();
  c->add_option("--airframe", a->airframe, "airframe file (with allocator: and pose_controller:)")->capture_default_str();
  c->add_option("--rate", a->rate, "control rate, Hz")->capture_default_str();
  c->add_option("--trajectory", a->trajectory, "orientation-sweep | position-sweep | roll-revolutions | hold")
      ->capture_default_str();
  c->add_option("--setpoints", a->setpoints, "CSV of set-points t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg (instead of --trajectory)");
  c->add_option("--rest", a->rest, "hold at the start and end of a paper trajectory, s")->capture_default_str();
  c->add_option("--allocator", a->allocator, "sqp | pinv")->capture_default_str();
  c->add_option("--motor", a->motor,
                "simulation: fitted motor model (configs/motors/NAME.yaml) for the simulated motors; default the "
                "airframe file's motor.model, else linear; "
                "'linear': the linear constants (the flight's too, unless --flight-motor)");
  c->add_option("--flight-motor", a->flight_motor,
                "the flight's motor model (configs/motors/NAME.yaml or a path): each motor's thrust is sent as its "
                "throttle on that curve at the measured battery voltage; default the airframe file's motor.model "
                "(--sim: the simulated motors' model); 'linear': the allocator's throttles as they are");
  a->given["--pose-latency-ms"] =
      c->add_option("--pose-latency-ms", a->pose_latency_ms, "simulation: motion-capture latency, ms (any value)");
  a->given["--pose-noise-mm"] =
      c->add_option("--pose-noise-mm", a->pose_noise_mm, "simulation: motion-capture position noise, sigma per axis");
  a->given["--pose-noise-deg"] =
      c->add_option("--pose-noise-deg", a->pose_noise_deg, "simulation: motion-capture orientation noise, sigma per axis");
  a->given["--mocap-rate-hz"] =
      c->add_option("--mocap-rate-hz", a->mocap_rate_hz, "simulation: motion-capture frame rate (default 240)");
  a->given["--pose-drop-fraction"] =
      c->add_option("--pose-drop-fraction", a->pose_drop_fraction, "simulation: fraction of frames lost, 0..1");
  a->given["--pose-occlusion-ms"] = c->add_option(
      "--pose-occlusion-ms", a->pose_occlusion_ms, "simulation: one occlusion burst mid-flight (tracking lost), ms");
  a->given["--pose-jitter-ms"] =
      c->add_option("--pose-jitter-ms", a->pose_jitter_ms, "simulation: sigma of the frames' arrival jitter, ms");
  a->given["--seed"] = c->add_option("--seed", a->seed, "simulation: seed of every random draw (default 1)");
  c->add_option("--mocap", a->mocap,
                "simulation: motion-capture file (default configs/mocap/optitrack.yaml; 'ideal': no latency, "
                "noise, drift or drops, 240 Hz); the flags below override it");
  c->add_option("--estimator", a->estimator, "velocity estimation: polyfit (order 2, 24 frames) | difference")
      ->capture_default_str();
  c->add_option("--inject", a->inject,
                "simulation: inject a fault at T_S (repeatable): motor-out:ARM, arm-jam:ARM, pose-nan[:position|:quaternion], "
                "pose-jump:DX,DY,DZ, pose-freeze:S, pose-loss:S, setpoint-step:DX,DY,DZ, radio-loss:S, "
                "radio-channel:CH=V:S, i2c-error:ADDR:N, signal:INT|TERM|HUP|PIPE, each followed by @T_S");
  a->given["--realtime"] = c->add_flag("--realtime{" + std::to_string(kDefaultRealtimePriority) + "}", a->realtime,
              "flight loop at SCHED_FIFO priority PRIO (--realtime=PRIO, default " +
                  std::to_string(kDefaultRealtimePriority) +
                  "), memory locked; needs root, CAP_SYS_NICE or an rtprio limit");
  c->add_option("--cpu", a->cpu, "pin the flight loop's thread to this CPU (with or without --realtime; not with --fast)");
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
  c->add_option("--telemetry", a->telemetry, "live telemetry datagrams to udp://HOST:PORT (momav monitor)");
  c->add_option("--telemetry-rate-hz", a->telemetry_rate_hz, "telemetry datagrams per second of flight time")
      ->capture_default_str();
  c->add_option("--remote", a->remote, "radio transmitter: the receiver's serial device (SBUS or CRSF), e.g. /dev/ttyUSB0 (arming by switch)");
  c->add_option("--remote-config", a->remote_config, "remote file: channels, ranges, smoothing, limits")
      ->capture_default_str();
  c->add_option("--remote-script", a->remote_script,
                "simulation: scripted transmitter, CSV t_s,ch0,...,ch15,link (values in [0, 1])");
  c->add_option("--remote-protocol", a->remote_protocol,
                 "receiver protocol of --remote / --remote-replay: sbus | crsf (default: the remote file's)");
  c->add_option("--remote-log", a->remote_log, "with --remote: record the receiver's raw bytes to this file (a radio byte log)");
  c->add_option("--remote-replay", a->remote_replay,
                "simulation: a radio byte log as the transmitter, one channel frame per frame_period_s of the remote file");
  c->add_option("--link-loss", a->link_loss, "reaction to a lost radio link: land | cut (default: the remote file's)");
  c->callback([a] { run(*a); });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
