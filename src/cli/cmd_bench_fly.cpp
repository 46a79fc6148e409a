// momav bench fly: compute time of the flight loop per tick (pose PID,
// allocator, codec and simulated-bus transfers; not the plant's physics),
// measured while flying a paper trajectory in simulation.
#include <algorithm>
#include <fmt/format.h>
#include <iostream>
#include <limits>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "simulation/fault_injection.hpp"
#include "simulation/sim_flight.hpp"
#include "flight/realtime_thread.hpp"
#include "flight/telemetry/telemetry_sender.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;
namespace {

struct Args {
  std::string trajectory = "orientation-sweep", allocator = "sqp", airframe = "momav";
  double rate = 250;
  bool json = false;
  std::string telemetry;  // udp://HOST:PORT: measure with the telemetry stream on
  double telemetry_rate_hz = 50;
  int repeat = 5;  // flights; per tick the least compute time
  std::vector<std::string> inject;  // motor-out:ARM@T_S | arm-jam:ARM@T_S: measure the failure reaction too
  int realtime = 0;  // --realtime[=PRIO]: the flights on a SCHED_FIFO thread (flight/realtime_thread.hpp); 0 off
  int cpu = -1;      // --cpu N
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))];
}

void run(const Args& a) {
  require_positive(a.rate, "--rate");
  SetpointTrajectoryOptions to;
  to.rest_s = 2.0;
  to.origin_m = Eigen::Vector3d(0, 0, 1);
  TrajectorySetpoints sp{SetpointTrajectory(parse_trajectory_kind(a.trajectory, "--trajectory"), to)};
  SimFlightOptions o;
  o.airframe = a.airframe;
  o.allocator = parse_allocator_kind(a.allocator, "--allocator");
  o.loop.rate_hz = a.rate;
  double first_failure_s = std::numeric_limits<double>::infinity();
  const int arms = load_airframe(io::resolve_data_file(a.airframe, "geometries", ".yaml")).arm_count();
  for (const std::string& text : a.inject) {
    o.inject.push_back(parse_injected_failure(text, arms, "--inject"));
    first_failure_s = std::min(first_failure_s, o.inject.back().at_s);
  }
  // The flight is deterministic: fly it `repeat` times and keep each tick's
  // least compute time, so a tick the OS preempted (another process on the
  // core) does not count as the loop's own cost.
  if (a.repeat < 1 || a.repeat > 100) throw InputError("", "--repeat", "must be from 1 to 100");
  if (a.realtime != 0 && (a.realtime < 1 || a.realtime > 99))
    throw InputError("", "--realtime", "the SCHED_FIFO priority must be 1..99 (leave --realtime out for normal scheduling)");
  // The flights run on this thread: at real-time priority (and pinned) a tick is measured as the drone's
  // computer would run it with --realtime, without the preemption by other processes that --repeat filters.
  nlohmann::json realtime = nullptr;
  if (a.realtime != 0 || a.cpu >= 0) {
    enter_realtime({a.realtime, a.cpu});
    realtime = {{"priority", a.realtime}, {"cpu", a.cpu >= 0 ? nlohmann::json(a.cpu) : nlohmann::json(nullptr)},
                {"scheduling", current_scheduling()}};
  }
  std::unique_ptr<SimFlight> f;
  std::unique_ptr<TelemetrySender> telemetry;
  std::vector<double> us, t_s;
  double worst_us = 0;  // the slowest armed tick of any run, as measured (preemption included)
  for (int rep = 0; rep < a.repeat; ++rep) {
    f = std::make_unique<SimFlight>(o, sp);
    if (!a.telemetry.empty()) {
      telemetry = std::make_unique<TelemetrySender>(a.telemetry, a.telemetry_rate_hz);
      f->loop().set_tick_observer(telemetry.get());
    }
    f->run();
    std::size_t k = 0;
    for (const auto& r : f->log().rows()) {
      if (r.state != std::uint8_t(ArmState::Armed)) continue;
      worst_us = std::max(worst_us, double(r.compute_us));
      if (rep == 0) {
        us.push_back(r.compute_us), t_s.push_back(r.t_s);
      } else {
        if (k >= us.size() || std::abs(t_s[k] - r.t_s) > 1e-9)
          throw std::runtime_error("the repeated flights differ (not deterministic): use --repeat 1");
        us[k] = std::min(us[k], double(r.compute_us));
      }
      ++k;
    }
    if (k != us.size()) throw std::runtime_error("the repeated flights differ (not deterministic): use --repeat 1");
  }
  std::vector<double> after;  // ticks from the first injected failure on
  for (std::size_t k = 0; k < us.size(); ++k)
    if (t_s[k] >= first_failure_s) after.push_back(us[k]);
  if (us.empty()) throw std::runtime_error("the flight produced no armed ticks");
  const double period_us = 1e6 / a.rate;
  const double p50 = quantile(us, 0.5), p99 = quantile(us, 0.99), mx = *std::max_element(us.begin(), us.end());
  const double free_p99 = 1.0 - p99 / period_us;
  const double after_max = after.empty() ? 0.0 : *std::max_element(after.begin(), after.end());
  // With failures injected, every tick after the first one must also meet the period.
  const bool ok = free_p99 > 0.9 && (a.inject.empty() || after_max < period_us);
  const int checks = a.inject.empty() ? 0 : f->setpoint_relaxation().max_checks_per_step();
  if (a.json) {
    print_json({{"ticks", us.size()},
                {"trajectory", a.trajectory},
                {"allocator", a.allocator},
                {"rate_hz", a.rate},
                {"repeat", a.repeat},
                {"compute_us", {{"p50", p50}, {"p99", p99}, {"max", mx}}},
                {"worst_tick_us", worst_us},
                {"period_us", period_us},
                {"free_fraction_p99", free_p99},
                {"free_fraction_max", 1.0 - mx / period_us},
                {"pass", ok},
                {"fault", to_string(f->loop().fault())},
                {"realtime", realtime},
                {"after_failure", a.inject.empty() ? nlohmann::json(nullptr)
                                                   : nlohmann::json{{"ticks", after.size()},
                                                                    {"p99", quantile(after, 0.99)},
                                                                    {"max", after_max},
                                                                    {"detected", f->loop().failure_detector().detected_count()},
                                                                    {"relaxation", to_string(f->setpoint_relaxation().mode())},
                                                                    {"max_feasibility_tests_per_tick", checks}}},
                {"telemetry", telemetry ? nlohmann::json{{"url", a.telemetry},
                                                         {"rate_hz", a.telemetry_rate_hz},
                                                         {"sent", telemetry->sent()},
                                                         {"dropped", telemetry->dropped()},
                                                         {"errors", telemetry->errors()}}
                                        : nlohmann::json(nullptr)}});
  } else {
    std::cout << fmt::format("flight loop ({} allocator, {} ticks of {}{}): compute per tick p50 {:.1f} us, p99 {:.1f} us, "
                             "max {:.1f} us\n",
                             a.allocator, us.size(), a.trajectory,
                             realtime.is_null() ? "" : ", " + realtime["scheduling"].get<std::string>(), p50, p99, mx)
              << fmt::format("worst tick as measured (any run, preemption included): {:.1f} us{}\n", worst_us,
                             a.repeat > 1 ? " (--repeat 1 for the max of one run)" : "")
              << fmt::format("{:.0f} Hz period {:.0f} us: {:.1f} % free at p99 ({:.1f} % at max) -> {}\n", a.rate,
                             period_us, 100 * free_p99, 100 * (1.0 - mx / period_us), ok ? "PASS (> 90 %)" : "FAIL");
    if (!a.inject.empty())
      std::cout << fmt::format("after the first injected failure ({} ticks, {} detected, reaction {}): p99 {:.1f} us, "
                               "max {:.1f} us (period {:.0f} us), at most {} feasibility tests per tick\n",
                               after.size(), f->loop().failure_detector().detected_count(),
                               to_string(f->setpoint_relaxation().mode()), quantile(after, 0.99), after_max, period_us,
                               checks);
    if (telemetry)
      std::cout << fmt::format("telemetry to {} at {:g} Hz (flight time): {} sent, {} dropped, {} errors\n", a.telemetry,
                               a.telemetry_rate_hz, telemetry->sent(), telemetry->dropped(), telemetry->errors());
  }
  set_exit_status(ok ? kExitOk : kExitAnswerNo);
}

void setup(CLI::App& parent) {
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("fly", "flight loop compute time per tick (simulated bus)");
  c->add_option("--trajectory", a->trajectory, "orientation-sweep | position-sweep | roll-revolutions")->capture_default_str();
  c->add_option("--allocator", a->allocator, "sqp | pinv")->capture_default_str();
  c->add_option("--airframe", a->airframe, "airframe file")->capture_default_str();
  c->add_option("--rate", a->rate, "control rate, Hz")->capture_default_str();
  c->add_flag("--json", a->json, "JSON on stdout");
  c->add_option("--telemetry", a->telemetry, "measure with telemetry datagrams sent to udp://HOST:PORT");
  c->add_option("--telemetry-rate-hz", a->telemetry_rate_hz, "telemetry datagrams per second of flight time")
      ->capture_default_str();
  c->add_option("--repeat", a->repeat,
                 "fly the (deterministic) flight this many times and keep each tick's least compute time "
                 "(filters ticks the OS preempted); 1: every tick as measured, max = the true worst tick")
      ->capture_default_str();
  c->add_option("--inject", a->inject,
                 "inject a failure, motor-out:ARM@T_S or arm-jam:ARM@T_S (repeatable): measures the ticks of the "
                 "failure reaction too (each must fit in the period)");
  c->add_flag("--realtime{" + std::to_string(kDefaultRealtimePriority) + "}", a->realtime,
              "fly on a SCHED_FIFO thread at priority PRIO (--realtime=PRIO, default " +
                  std::to_string(kDefaultRealtimePriority) +
                  "), memory locked, as `momav fly --realtime`; needs root, CAP_SYS_NICE or an rtprio limit");
  c->add_option("--cpu", a->cpu, "pin the flights' thread to this CPU (with or without --realtime)");
  c->callback([a] { run(*a); });
}

}  // namespace
MOMAV_COMMAND("bench", setup);
}  // namespace momav::cli
