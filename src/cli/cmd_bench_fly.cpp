// momav bench fly: compute time of the flight loop per tick (pose PID,
// allocator, codec and simulated-bus transfers; not the plant's physics),
// measured while flying a paper trajectory in simulation.
#include <algorithm>
#include <fmt/format.h>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "flight/sim_flight.hpp"
#include "flight/telemetry_sender.hpp"
#include "io/errors.hpp"

namespace momav::cli {
namespace {

struct Args {
  std::string trajectory = "orientation-sweep", allocator = "sqp", airframe = "momav";
  double rate = 250;
  bool json = false;
  std::string telemetry;  // udp://HOST:PORT: measure with the telemetry stream on
  double telemetry_rate_hz = 50;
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
  SimFlight f(o, sp);
  std::unique_ptr<TelemetrySender> telemetry;
  if (!a.telemetry.empty()) {
    telemetry = std::make_unique<TelemetrySender>(a.telemetry, a.telemetry_rate_hz);
    f.loop().set_tick_observer(telemetry.get());
  }
  f.run();
  std::vector<double> us;
  for (const auto& r : f.log().rows())
    if (r.state == std::uint8_t(ArmState::Armed)) us.push_back(r.compute_us);
  if (us.empty()) throw std::runtime_error("the flight produced no armed ticks");
  const double period_us = 1e6 / a.rate;
  const double p50 = quantile(us, 0.5), p99 = quantile(us, 0.99), mx = *std::max_element(us.begin(), us.end());
  const double free_p99 = 1.0 - p99 / period_us;
  const bool ok = free_p99 > 0.9;
  if (a.json) {
    print_json({{"ticks", us.size()},
                {"trajectory", a.trajectory},
                {"allocator", a.allocator},
                {"rate_hz", a.rate},
                {"compute_us", {{"p50", p50}, {"p99", p99}, {"max", mx}}},
                {"period_us", period_us},
                {"free_fraction_p99", free_p99},
                {"free_fraction_max", 1.0 - mx / period_us},
                {"pass", ok},
                {"fault", to_string(f.loop().fault())},
                {"telemetry", telemetry ? nlohmann::json{{"url", a.telemetry},
                                                         {"rate_hz", a.telemetry_rate_hz},
                                                         {"sent", telemetry->sent()},
                                                         {"dropped", telemetry->dropped()},
                                                         {"errors", telemetry->errors()}}
                                        : nlohmann::json(nullptr)}});
  } else {
    std::cout << fmt::format("flight loop ({} allocator, {} ticks of {}): compute per tick p50 {:.1f} us, p99 {:.1f} us, "
                             "max {:.1f} us\n",
                             a.allocator, us.size(), a.trajectory, p50, p99, mx)
              << fmt::format("{:.0f} Hz period {:.0f} us: {:.1f} % free at p99 ({:.1f} % at max) -> {}\n", a.rate,
                             period_us, 100 * free_p99, 100 * (1.0 - mx / period_us), ok ? "PASS (> 90 %)" : "FAIL");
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
  c->callback([a] { run(*a); });
}

}  // namespace
MOMAV_COMMAND("bench", setup);
}  // namespace momav::cli
