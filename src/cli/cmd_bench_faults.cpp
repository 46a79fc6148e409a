// momav bench faults: the fault analysis of `momav` (the intact case and
// every single and double motor failure) on the paper grid, timed. Targets
// (2 cores): least squares at most 2 s, --objective minmax at most 30 s.
#include <chrono>
#include <ctime>
#include <fmt/format.h>
#include <iostream>

#include "analysis/fault_analysis.hpp"
#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "core/airframe.hpp"
#include "core/hover_minmax_socp.hpp"
#include "core/hover_option_names.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::analysis;
namespace {

struct Args {
  std::string geometry = "momav";
  std::string grid = "paper";
  std::string objective = "least-squares";
  std::string minmax_solver = "socp";
  int threads = 0;
  bool no_margins = false;
  bool json = false;
};

void run(const Args& a) {
  const OrientationGrid grid = make_grid(a.grid);
  const Airframe af = load_airframe(io::resolve_data_file(a.geometry, "geometries", ".yaml"));
  FaultOptions opt;
  opt.objective = parse_hover_objective(a.objective, "--objective");
  opt.minmax_method = parse_minmax_method(a.minmax_solver, "--minmax-solver");
  reset_minmax_fast_counts();
  if (!af.mass_kg) throw InputError(af.source_file, "mass_kg", "missing (needed by the bench)");
  opt.mass_kg = *af.mass_kg;
  opt.file_limits = true;
  opt.failures = 2;
  opt.margins = !a.no_margins;
  opt.threads = a.threads;
  opt.progress = false;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  const FaultReport r = analyze_faults(af, grid, opt);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double problems = double(r.cases.size()) * double(grid.points.size());
  const double target = opt.objective == HoverObjective::MinMax ? 30.0 : 2.0;
  std::size_t failures = 0;
  for (const auto& c : r.cases) failures += c.solver_failures;
  const MinMaxFastCounts mc = minmax_fast_counts();
  const bool mm = opt.objective == HoverObjective::MinMax;
  if (a.json) {
    print_json({{"name", af.name},
                {"grid", grid.spec},
                {"objective", a.objective},
                {"cases", r.cases.size()},
                {"orientations", grid.points.size()},
                {"margins", opt.margins},
                {"solver_failures", failures},
                {"minmax_solver", mm ? a.minmax_solver : std::string("none")},
                {"minmax_socp_certified", mc.socp},
                {"minmax_bisection_fallbacks", mc.bisection_fallbacks},
                {"minmax_ipopt_fallbacks", mc.ipopt_fallbacks},
                {"wall_time_s", wall},
                {"cpu_time_s", cpu},
                {"target_s", target},
                {"within_target", wall <= target},
                {"problems_per_second", problems / wall}});
  } else {
    std::cout << fmt::format(
        "faults {} ({} objective): {} cases (intact, single and double motor failures) x {} orientations, {} solver "
        "failures; wall {:.3f} s (target {:.0f} s: {}), CPU {:.3f} s; {:.3g} cases x orientations/s\n",
        af.name, a.objective, r.cases.size(), grid.points.size(), failures, wall, target,
        wall <= target ? "met" : "MISSED", cpu, problems / wall);
    if (mm)
      std::cout << fmt::format("min-max solver {}: {} certified by the cone program, {} bisection fallbacks ({} ended in Ipopt)\n",
                               a.minmax_solver, mc.socp, mc.bisection_fallbacks, mc.ipopt_fallbacks);
  }
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("faults", "time the fault analysis of momav: intact + every single and double motor failure");
  c->add_option("--geometry,--airframe", args->geometry, "airframe (default momav, its mass and motor limits)")->capture_default_str();
  c->add_option("--grid", args->grid, "grid (default: the paper's)")->capture_default_str();
  c->add_option("--objective", args->objective, "least-squares | minmax")->capture_default_str();
  c->add_option("--minmax-solver", args->minmax_solver, "socp (cone program, default) | bisection (the former method)")
      ->capture_default_str();
  c->add_option("--threads", args->threads, "worker threads (0 = all cores)");
  c->add_flag("--no-margins", args->no_margins, "skip the control margins");
  c->add_flag("--json", args->json, "JSON on stdout");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("bench", setup);
}  // namespace momav::cli
