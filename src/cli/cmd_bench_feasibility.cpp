// momav bench feasibility: the oct_fix (unidirectional) and oct_rot
// feasibility maps on the paper grid, timed (target: each under 10 s on 2
// cores). Prints wall time, CPU time and hover problems per second per map.
#include <chrono>
#include <ctime>
#include <fmt/format.h>
#include <iostream>

#include "analysis/feasibility.hpp"
#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "core/airframe.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::analysis;
namespace {

struct Args {
  std::string grid = "paper";
  std::string solver = "auto";
  double mass = 2.4;
  double max_thrust = 6.0;
  int threads = 0;
  bool no_margins = false;
  bool json = false;
};

void run(const Args& a) {
  const OrientationGrid grid = make_grid(a.grid);
  struct Case {
    const char* name;
    bool unidirectional;
  };
  const Case cases[] = {{"oct_fix", true}, {"oct_rot", false}};
  nlohmann::json out = nlohmann::json::array();
  for (const Case& c : cases) {
    const Airframe af = load_airframe(io::resolve_data_file(c.name, "geometries", ".yaml"));
    FeasibilityOptions opt;
    opt.mass_kg = require_positive(a.mass, "--mass");
    opt.max_thrust_N = require_positive(a.max_thrust, "--max-thrust");
    opt.unidirectional = c.unidirectional;
    opt.solver = a.solver == "ipopt" ? HoverSolver::Ipopt : HoverSolver::Auto;
    if (a.solver != "ipopt" && a.solver != "auto") throw InputError("", "--solver", "expected auto or ipopt");
    opt.threads = a.threads;
    opt.margins = !a.no_margins;
    opt.progress = false;
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const FeasibilityMap map = compute_feasibility(af, grid, opt);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    const FeasibilitySummary s = summarize(map);
    const double n = double(grid.points.size());
    if (a.json) {
      out.push_back({{"name", af.name}, {"unidirectional", c.unidirectional}, {"orientations", grid.points.size()},
                     {"feasible_fraction", s.feasible_fraction}, {"ipopt_solves", map.ipopt_solves},
                     {"failed", s.failed}, {"wall_time_s", wall}, {"cpu_time_s", cpu},
                     {"attainable_set_s", map.hull_seconds}, {"facets", map.hull_facets},
                     {"problems_per_second", n / wall}});
    } else {
      std::cout << fmt::format(
          "{}{}: {} orientations, feasible {:.1f}%, {} Ipopt solves, {} failures; wall {:.3f} s (attainable set "
          "{:.3f} s, {} facets), CPU {:.3f} s; {:.3g} problems/s\n",
          af.name, c.unidirectional ? " (unidirectional)" : "", grid.points.size(), 100 * s.feasible_fraction,
          map.ipopt_solves, s.failed, wall, map.hull_seconds, map.hull_facets, cpu, n / wall);
    }
  }
  if (a.json) print_json(out);
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("feasibility", "time the oct_fix (unidirectional) and oct_rot feasibility maps");
  c->add_option("--grid", args->grid, "grid (default: the paper's)")->capture_default_str();
  c->add_option("--solver", args->solver, "auto | ipopt")->capture_default_str();
  c->add_option("--mass", args->mass, "mass, kg")->capture_default_str();
  c->add_option("--max-thrust", args->max_thrust, "per-motor thrust limit, N")->capture_default_str();
  c->add_option("--threads", args->threads, "worker threads (0 = all cores)");
  c->add_flag("--no-margins", args->no_margins, "feasibility only (no attainable set)");
  c->add_flag("--json", args->json, "JSON on stdout");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("bench", setup);
}  // namespace momav::cli
