// momav bench safety: seeded simulated flights of the paper's trajectories,
// each with one or two injected faults of random kind, magnitude and time;
// outcomes per fault kind, checked against the simulated drone's ground truth,
// and the worst case of each kind with the command that reproduces it
// (simulation/safety_bench.hpp).
#include <fmt/format.h>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "io/errors.hpp"
#include "flight/setpoint_trajectory.hpp"
#include "simulation/safety_bench.hpp"

namespace momav::cli {
using namespace momav::flight;
using namespace momav::simulation;
namespace {

constexpr const char* kOutcomes[] = {"completed", "landed", "failsafe_landed", "crashed", "lost_control", "aborted"};

struct Args {
  int flights = 330, jobs = 2;
  unsigned seed = 1;
  std::vector<std::string> trajectories{"orientation-sweep", "position-sweep", "roll-revolutions"};
  std::string airframe = "momav", out = "results";
  bool json = false;
};

nlohmann::json flight_json(const SafetyFlightResult& r) {
  nlohmann::json inject = nlohmann::json::array();
  for (const Injection& f : r.plan.faults) inject.push_back(format_injection(f));
  return {{"outcome", r.outcome},
          {"fault", r.fault},
          {"trajectory", r.plan.trajectory},
          {"radio", r.plan.radio},
          {"inject", inject},
          {"unavoidable", r.plan.unavoidable},
          {"misreported", r.misreported},
          {"throttle_out_of_range", r.throttle_out_of_range},
          {"last_throttle_nonzero", r.last_throttle_nonzero},
          {"truth_crashed", r.truth_crashed},
          {"truth_lost_control", r.truth_lost_control},
          {"impact_speed_m_s", r.impact_speed_m_s},
          {"max_position_error_m", r.max_position_error_m},
          {"max_orientation_error_deg", r.max_orientation_error_deg},
          {"motors_stopped_height_m", r.motors_stopped_height_m},
          {"command", r.plan.command}};
}

void run(const Args& a) {
  if (a.flights < 1) throw InputError("", "--flights", "must be at least 1");
  if (a.flights > 100000) throw InputError("", "--flights", "at most 100000");
  if (a.jobs < 1) throw InputError("", "--jobs", "must be at least 1");
  if (a.trajectories.empty()) throw InputError("", "--trajectory", "give at least one");
  for (const auto& t : a.trajectories)
    if (parse_trajectory_kind(t, "--trajectory") == TrajectoryKind::Hold)
      throw InputError("", "--trajectory", "a paper trajectory, not hold");
  SafetySettings s;
  s.airframe = a.airframe;
  s.trajectories = a.trajectories;
  s.script_dir = a.out;
  write_safety_radio_scripts(s);  // the radio flights' commands name them
  const SafetyBenchResult res = run_safety_bench(s, a.flights, a.seed, a.jobs);

  std::map<std::string, int> totals;
  int misreported = 0, unsafe_avoidable = 0, unavoidable = 0, throttle_violations = 0;
  for (const auto& r : res.flights) {
    throttle_violations += r.throttle_out_of_range || r.last_throttle_nonzero;
    ++totals[r.outcome];
    misreported += r.misreported;
    unavoidable += r.plan.unavoidable;
    if ((r.outcome == "crashed" || r.outcome == "lost_control" || r.truth_crashed || r.truth_lost_control) &&
        !r.plan.unavoidable)
      ++unsafe_avoidable;
  }
  if (a.json) {
    nlohmann::json kinds = nlohmann::json::array();
    for (InjectionKind k : kAllInjectionKinds) {
      const SafetyKindSummary& sum = res.kinds[std::size_t(k)];
      nlohmann::json outcomes;
      for (const char* o : kOutcomes) outcomes[o] = sum.outcomes.count(o) ? sum.outcomes.at(o) : 0;
      kinds.push_back({{"kind", to_string(k)},
                       {"flights", sum.flights},
                       {"outcomes", outcomes},
                       {"misreported", sum.misreported},
                       {"unavoidable", sum.unavoidable},
                       {"worst", sum.worst < 0 ? nlohmann::json(nullptr) : flight_json(res.flights[std::size_t(sum.worst)])},
                       {"worst_alone", sum.worst_alone < 0 ? nlohmann::json(nullptr)
                                                           : flight_json(res.flights[std::size_t(sum.worst_alone)])}});
    }
    nlohmann::json all;
    for (const char* o : kOutcomes) all[o] = totals.count(o) ? totals.at(o) : 0;
    print_json({{"flights", res.flights.size()},
                {"planned", res.planned},
                {"interrupted", res.interrupted},
                {"seed", a.seed},
                {"wall_time_s", res.wall_s},
                {"outcomes", all},
                {"misreported", misreported},
                {"unavoidable", unavoidable},
                {"unsafe_avoidable", unsafe_avoidable},
                {"throttle_violations", throttle_violations},
                {"kinds", kinds},
                {"flight_results", [&] {
                   nlohmann::json l = nlohmann::json::array();
                   for (const auto& r : res.flights) l.push_back(flight_json(r));
                   return l;
                 }()}});
  } else {
    if (res.interrupted)
      std::cout << fmt::format("INTERRUPTED: partial results, {} of {} flights\n", res.flights.size(), res.planned);
    std::cout << fmt::format("{:<14} {:>7} | {:>9} {:>6} {:>8} {:>7} {:>7} {:>7} | {:>5} {:>5} | worst\n", "kind",
                             "flights", "completed", "landed", "fs_land", "crashed", "lost", "aborted", "misr", "unav");
    for (InjectionKind k : kAllInjectionKinds) {
      const SafetyKindSummary& sum = res.kinds[std::size_t(k)];
      const auto n = [&](const char* o) { return sum.outcomes.count(o) ? sum.outcomes.at(o) : 0; };
      const auto describe = [&](int i) {
        if (i < 0) return std::string("-");
        const SafetyFlightResult& w = res.flights[std::size_t(i)];
        return fmt::format("{}{} ({:.2f} m/s, stopped at {:.2f} m, error {:.2f} m)", w.outcome,
                           w.misreported ? " MISREPORTED" : "", w.impact_speed_m_s, w.motors_stopped_height_m,
                           w.max_position_error_m);
      };
      const std::string worst = describe(sum.worst) + "; alone: " + describe(sum.worst_alone);
      std::cout << fmt::format("{:<14} {:>7} | {:>9} {:>6} {:>8} {:>7} {:>7} {:>7} | {:>5} {:>5} | {}\n", to_string(k),
                               sum.flights, n("completed"), n("landed"), n("failsafe_landed"), n("crashed"),
                               n("lost_control"), n("aborted"), sum.misreported, sum.unavoidable, worst);
    }
    std::string counted;
    for (const char* o : kOutcomes)
      if (totals.count(o)) counted += fmt::format("{}{} {}", counted.empty() ? "" : ", ", totals.at(o), o);
    std::cout << fmt::format("{} flights ({}); {} misreported, {} with no safe outcome, {} unsafe where a safe outcome "
                             "exists, {} with a throttle outside [0, 1] or not 0 last; {:.1f} s wall time\n",
                             res.flights.size(), counted, misreported, unavoidable, unsafe_avoidable, throttle_violations,
                             res.wall_s);
    std::cout << "worst case per kind (and alone, when another), reproduce with:\n";
    for (InjectionKind k : kAllInjectionKinds) {
      const SafetyKindSummary& sum = res.kinds[std::size_t(k)];
      if (sum.worst >= 0) std::cout << fmt::format("  {:<14} {}\n", to_string(k), res.flights[std::size_t(sum.worst)].plan.command);
      if (sum.worst_alone >= 0 && sum.worst_alone != sum.worst)
        std::cout << fmt::format("  {:<14} {}\n", "  alone", res.flights[std::size_t(sum.worst_alone)].plan.command);
    }
  }
  std::fprintf(stderr, "momav bench safety: %zu flights in %.1f s wall time%s\n", res.flights.size(), res.wall_s,
               res.interrupted ? " (interrupted: partial results)" : "");
  set_exit_status(res.interrupted ? kExitInterrupted
                  : misreported > 0 || unsafe_avoidable > 0 || throttle_violations > 0 ? 4
                                                                                        : kExitOk);
}

void setup(CLI::App& parent) {
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand(
      "safety", "seeded simulated flights with random injected faults: outcomes per fault kind, worst cases");
  c->add_option("--flights", a->flights, "flights (flight k: fault kind k mod 11 first, seeded by --seed and k)")
      ->capture_default_str();
  c->add_option("--seed", a->seed, "seed of the campaign")->capture_default_str();
  c->add_option("--trajectory", a->trajectories, "paper trajectories drawn from (one or more)")->capture_default_str();
  c->add_option("--airframe", a->airframe, "airframe file")->capture_default_str();
  c->add_option("--jobs", a->jobs, "flights run in parallel")->capture_default_str();
  c->add_option("--out", a->out, "directory of the radio flights' transmitter scripts (bench-safety-radio-*.csv)")
      ->capture_default_str();
  c->add_flag("--json", a->json, "one JSON document on stdout");
  c->callback([a] { run(*a); });
}

}  // namespace
MOMAV_COMMAND("bench", setup);
}  // namespace momav::cli
