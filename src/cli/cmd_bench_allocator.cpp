// momav bench allocator: the flight allocators along the paper's orientation
// sweep at 250 Hz and 1 kHz (solve time, iterations, fallbacks, arm speed).
#include <fmt/format.h>

#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "core/airframe.hpp"
#include "core/airframe_file.hpp"
#include "flight/allocation/allocator.hpp"
#include "flight/allocation/allocator_sweep.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::flight;
namespace {

struct Args {
  std::string geometry = "momav";
  std::vector<double> rates{250.0, 1000.0};
  std::vector<std::string> allocators{"sqp", "sqp-paper", "pinv"};
  std::string trajectory = "orientation-sweep";
  int repeat = 3;
  bool json = false;
};

nlohmann::json report_json(const AllocatorSweepReport& r) {
  return {{"allocator", r.allocator},
          {"rate_hz", r.rate_hz},
          {"ticks", r.ticks},
          {"solve_p50_us", r.solve_p50_us},
          {"solve_p99_us", r.solve_p99_us},
          {"solve_max_us", r.solve_max_us},
          {"solve_mean_us", r.solve_mean_us},
          {"iterations_mean", r.iterations_mean},
          {"iterations_max", r.iterations_max},
          {"max_iter_hits", r.max_iter_hits},
          {"fallbacks", r.fallbacks},
          {"faults", r.faults},
          {"max_arm_step_rad", r.max_arm_step_rad},
          {"max_arm_speed_rad_s", r.max_arm_speed_rad_s},
          {"max_arm_step_time_s", r.max_arm_step_time_s},
          {"max_arm_step_arm", r.max_arm_step_arm},
          {"arm_speed_bound_rad_s", r.arm_speed_bound_rad_s},
          {"ticks_over_bound", r.ticks_over_bound},
          {"ticks_over_1_5_bound", r.ticks_over_1_5_bound},
          {"max_wrench_error", r.max_wrench_error},
          {"max_wrench_error_time_s", r.max_wrench_error_time_s}};
}

std::unique_ptr<Allocator> build(const std::string& name, const Airframe& af, AllocatorSettings s) {
  if (name == "sqp-paper") {
    s.variant = SqpVariant::Paper;
    return make_allocator(AllocatorKind::Sqp, af, s);
  }
  if (name == "sqp") {
    s.variant = SqpVariant::Guarded;
    return make_allocator(AllocatorKind::Sqp, af, s);
  }
  return make_allocator(parse_allocator_kind(name, "--allocators"), af, s);
}

void run(const Args& a) {
  const std::string path = io::resolve_data_file(a.geometry, "geometries", ".yaml");
  const AirframeFile file = read_airframe_file(path);
  const Airframe& af = file.airframe;
  const AllocatorSettings settings = allocator_settings(file);
  AllocatorSweepOptions opt;
  opt.trajectory = parse_trajectory_kind(a.trajectory);
  opt.arm_speed_bound_rad_s = settings.aph_rad_s;
  for (double r : a.rates) require_positive(r, "--rates");
  std::vector<std::unique_ptr<Allocator>> allocs;
  for (const auto& name : a.allocators) allocs.push_back(build(name, af, settings));
  io::install_interrupt_handler();
  nlohmann::json out = nlohmann::json::array();
  if (!a.json)
    std::cout << fmt::format("{:<10} {:>6} {:>8} {:>8} {:>8} {:>6} {:>5} {:>7} {:>9} {:>10} {:>8} {:>10}\n", "allocator",
                             "rate", "p50_us", "p99_us", "max_us", "it_avg", "it_mx", "maxiter", "fallbacks",
                             "arm_rad_s", ">bound", "wrench_err");
  for (double rate : a.rates) {
    for (auto& al : allocs) {
      opt.rate_hz = rate;
      // Everything but the timing is deterministic; the timing on a shared
      // machine is not (preemption): keep the repetition with the lowest p99.
      AllocatorSweepReport r = run_allocator_sweep(*al, af, opt);
      for (int k = 1; k < a.repeat; ++k) {
        const AllocatorSweepReport again = run_allocator_sweep(*al, af, opt);
        if (again.solve_p99_us < r.solve_p99_us) r = again;
      }
      if (a.json) {
        nlohmann::json j = report_json(r);
        j["geometry"] = af.source_file;
        j["trajectory"] = a.trajectory;
        j["repeat"] = a.repeat;
        out.push_back(j);
      } else {
        std::cout << fmt::format("{:<10} {:>6.0f} {:>8.2f} {:>8.2f} {:>8.1f} {:>6.2f} {:>5} {:>7} {:>9} {:>10.2f} {:>8} {:>10.2e}\n",
                                 r.allocator, r.rate_hz, r.solve_p50_us, r.solve_p99_us, r.solve_max_us,
                                 r.iterations_mean, r.iterations_max, r.max_iter_hits, r.fallbacks,
                                 r.max_arm_speed_rad_s, r.ticks_over_bound, r.max_wrench_error);
      }
    }
  }
  if (a.json) print_json(out);
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand(
      "allocator", "flight allocators along the paper's orientation sweep: solve time, iterations, fallbacks, arm speed");
  c->add_option("--geometry,--airframe", args->geometry, "airframe file with an allocator: section")->capture_default_str();
  c->add_option("--rates", args->rates, "loop rates, Hz")->delimiter(',')->capture_default_str();
  c->add_option("--allocators", args->allocators, "sqp (guarded), sqp-paper (Alg. 1 as written), pinv")
      ->delimiter(',')
      ->capture_default_str();
  c->add_option("--trajectory", args->trajectory, "orientation-sweep | position-sweep | roll-revolutions")
      ->capture_default_str();
  c->add_option("--repeat", args->repeat, "sweeps per allocator and rate; the timing of the one with the lowest p99 is shown")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  c->add_flag("--json", args->json, "print the results as JSON on stdout");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("bench", setup);
}  // namespace momav::cli
