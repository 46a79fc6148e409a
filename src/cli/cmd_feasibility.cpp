// momav feasibility GEOMETRY --mass KG --max-thrust N [--unidirectional]:
// can it hover at every orientation within the motor limits, and with what
// control margin (analysis/feasibility.hpp)? Exit 0 all feasible, 3 not.
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "analysis/efficiency_report.hpp"
#include "analysis/feasibility.hpp"
#include "analysis/feasibility_report.hpp"
#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "cli/hover_limit_args.hpp"
#include "core/airframe.hpp"
#include "core/hover_option_names.hpp"
#include "io/atomic_file.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::analysis;
namespace {

struct Args : HoverLimitArgs {
  std::string geometry;
  std::string solver = "auto";
  std::string out = "results";
  bool no_csv = false;
  std::string hull = "enumerate";
};

void run(const Args& a) {
  const OrientationGrid grid = make_grid(a.grid);
  FeasibilityOptions opt;
  opt.solver = parse_hover_solver(a.solver, "--solver", false);
  opt.objective = parse_hover_objective(a.objective, "--objective");
  opt.unidirectional = a.unidirectional;
  opt.margins = !a.no_margins;
  opt.polygon_sides = a.polygon_sides;
  if (a.hull == "cgal") opt.cgal_hull = true;
  else if (a.hull != "enumerate") throw InputError("", "--hull", "expected enumerate or cgal, got '" + a.hull + "'");
  opt.threads = a.threads;
  const Airframe af = load_airframe(io::resolve_data_file(a.geometry, "geometries", ".yaml"));
  opt.mass_kg = mass_from(af, a.mass);
  opt.max_thrust_N = require_positive(a.max_thrust, "--max-thrust");
  validate_feasibility_options(af, opt);
  if (!a.no_csv) io::ensure_directory(a.out);

  const FeasibilityMap map = compute_feasibility(af, grid, opt);
  const FeasibilitySummary s = summarize(map);
  std::string path;
  if (!a.no_csv) {
    std::string name = "feasibility_" + af.name;
    if (opt.unidirectional) name += "_unidirectional";
    name += fmt::format("_m{:g}kg_max{:g}N", opt.mass_kg, opt.max_thrust_N);
    if (opt.objective == HoverObjective::MinMax) name += "_minmax";
    path = (std::filesystem::path(a.out) / (name + ".csv")).string();
    write_feasibility_csv(map, path);
  }
  const nlohmann::json summary = feasibility_summary_json(af, grid, opt, map, s);
  if (a.json) {
    nlohmann::json j = summary;
    if (!path.empty()) j["csv"] = path;
    print_json(j);
  } else {
    std::cout << fmt::format("{}: mass {:g} kg (weight {:.3f} N), max thrust {:g} N per motor{}, grid {}\n", af.name,
                             opt.mass_kg, map.weight_N, opt.max_thrust_N,
                             opt.unidirectional ? " (unidirectional)" : "", grid.spec);
    std::cout << fmt::format("feasible: {} of {} orientations ({:.2f}%), infeasible {}, solver failures {}\n",
                             s.feasible, s.orientations, 100.0 * s.feasible_fraction, s.infeasible, s.failed);
    if (s.feasible && opt.margins) {
      const auto& pf = grid.points[s.argmin_force];
      const auto& pt = grid.points[s.argmin_torque];
      std::cout << fmt::format("min force margin  {:.4f} N  at (roll, pitch) = ({:.1f}, {:.1f}) deg  (error <= {:.2g} N)\n",
                               s.min_force_margin_N, pf.roll_deg, pf.pitch_deg, s.force_margin_error_N);
      std::cout << fmt::format("min torque margin {:.4f} Nm at (roll, pitch) = ({:.1f}, {:.1f}) deg  (error <= {:.2g} Nm)\n",
                               s.min_torque_margin_Nm, pt.roll_deg, pt.pitch_deg, s.torque_margin_error_Nm);
      std::cout << fmt::format("attainable set: zonotope, {} generators, {} facets ({})\n", map.hull_generators,
                               map.hull_facets,
                               map.hull_exact ? "exact" : fmt::format("disks sampled by inscribed {}-gons, inner; "
                                                                      "contains {:.5f} x the true set",
                                                                      opt.polygon_sides, map.hull_shrink));
    }
    if (s.feasible) std::cout << fmt::format("X2 min {:.4f}, X1 min {:.4f}\n", s.X2.min, s.X1.min);
    if (!path.empty()) std::cout << "map written to " << path << "\n";
  }
  for (const auto& f : summary["failed"])
    std::cerr << fmt::format("warning: solver failure at roll {} pitch {}: {}\n", f["roll_deg"].get<double>(),
                             f["pitch_deg"].get<double>(), f["message"].get<std::string>());
  set_exit_status(s.all_feasible() ? kExitOk : kExitAnswerNo);
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand(
      "feasibility", "can it hover at every orientation within the motor limits, and with what control margin?");
  c->add_option("geometry,--airframe", args->geometry, "airframe file (or name in geometries/); also --airframe NAME")->required();
  add_hover_limit_options(c, *args, true);
  c->add_option("--solver", args->solver, "auto (closed form / exact dual Newton, Ipopt fallback) | ipopt")
      ->capture_default_str();
  c->add_option("--out", args->out, "directory for the CSV map")->capture_default_str();
  c->add_option("--hull", args->hull,
                 "attainable set: enumerate (exact zonotope facets) | cgal (CGAL exact hull of the thrust-box corners; fixed-tilt arms)")
      ->capture_default_str();
  c->add_flag("--no-csv", args->no_csv, "do not write the CSV map");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
