// momav efficiency GEOMETRY...: X1/X2 maps over orientations (paper Eqs. 1-3).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "analysis/efficiency.hpp"
#include "analysis/efficiency_csv.hpp"
#include "analysis/efficiency_report.hpp"
#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "core/airframe.hpp"
#include "core/hover_option_names.hpp"
#include "io/atomic_file.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "render/map_figures.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::analysis;
namespace {

struct Args {
  std::vector<std::string> geometries;
  std::string grid = "paper";
  std::string solver = "auto";
  std::string objective = "least-squares";
  std::string out = "results";
  bool unidirectional = false;
  double max_thrust = 0;
  double mass = 0;
  bool drag = false;
  bool file_limits = false;
  bool json = false;
  bool no_csv = false;
  bool plot = false;  // --plot: heat maps of what was computed, into --out
  int threads = 0;
};

void run(const Args& a) {
  const OrientationGrid grid = make_grid(a.grid);
  EfficiencyOptions opt;
  opt.solver = parse_hover_solver(a.solver, "--solver", true);
  opt.objective = parse_hover_objective(a.objective, "--objective");
  opt.unidirectional = a.unidirectional;
  if (a.max_thrust != 0) opt.max_thrust_N = require_positive(a.max_thrust, "--max-thrust");
  if (a.mass != 0) opt.mass_kg = require_positive(a.mass, "--mass");
  opt.drag_torque = a.drag;
  opt.threads = a.threads;
  // Load every file first: a bad one fails before any work is done.
  std::vector<Airframe> frames;
  for (const auto& g : a.geometries) frames.push_back(load_airframe(io::resolve_data_file(g, "geometries", ".yaml")));
  // Per-geometry options: with --max-thrust and no --mass each file's own mass_kg is used.
  std::vector<EfficiencyOptions> frame_opts;
  for (const auto& f : frames) {
    EfficiencyOptions o = opt;
    o.file_limits = a.file_limits;
    if ((o.max_thrust_N > 0 || o.file_limits) && !(o.mass_kg > 0)) {
      if (!f.mass_kg) throw InputError(f.source_file, "mass_kg", "missing (needed with --max-thrust or --file-limits unless --mass is given)");
      o.mass_kg = *f.mass_kg;
    }
    frame_opts.push_back(o);
    if (opt.drag_torque && !(f.motor.has_thrust() && f.motor.has_torque()))
      throw InputError(f.source_file, "motor.torque_constant_Nm", "missing (needed with --drag)");
  }
  if (!a.no_csv) io::ensure_directory(a.out);

  std::vector<EfficiencySummary> summaries;
  std::vector<std::string> csv_paths;
  std::vector<std::vector<std::string>> plot_paths;
  std::vector<OrientationGrid> grids;
  for (std::size_t fi = 0; fi < frames.size(); ++fi) {
    const Airframe& f = frames[fi];
    const EfficiencyOptions& fopt = frame_opts[fi];
    const EfficiencyMap map = compute_efficiency(f, grid, fopt);
    std::string path;
    if (!a.no_csv) {
      path = (std::filesystem::path(a.out) / efficiency_csv_name(f.name, fopt)).string();
      write_efficiency_csv(map, path);
    }
    summaries.push_back(summarize(map));
    plot_paths.emplace_back();
    if (a.plot) {
      render::PlotRequest req;
      req.out_dir = a.out;
      const std::string stem = std::filesystem::path(efficiency_csv_name(f.name, fopt)).stem().string();
      plot_paths.back() = render::write_map_figures(orientation_map_from(map), stem, req);
    }
    csv_paths.push_back(path);
  }
  if (a.json) {
    nlohmann::json arr = nlohmann::json::array();
    for (std::size_t k = 0; k < summaries.size(); ++k) {
      nlohmann::json j = summary_json(summaries[k], grid, frame_opts[k]);
      j["file"] = frames[k].source_file;
      if (!csv_paths[k].empty()) j["csv"] = csv_paths[k];
      if (a.plot) j["plots"] = plot_paths[k];
      arr.push_back(j);
    }
    print_json(arr);
  } else {
    std::cout << summary_table(summaries, grid);
    if (!a.no_csv) std::cout << "maps written to " << a.out << "/\n";
    if (a.plot) std::cout << "heat maps (efficiency_<name>_X1.png, _X2.png) written to " << a.out << "/\n";
  }
  // A solver failure is not an answer: say so and exit non-zero.
  std::size_t failed = 0;
  for (const auto& s : summaries) failed += s.failed;
  if (failed > 0) {
    std::fprintf(stderr, "momav: warning: the hover solver failed at %zu orientations (status solver_failed in the CSV)\n",
                 failed);
    set_exit_status(kExitFailure);
  }
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("efficiency", "X1/X2 flight efficiency maps over orientations (paper Eqs. 1-3)");
  c->add_option("geometry,--airframe", args->geometries, "airframe files (or names in geometries/); also --airframe NAME")->required();
  c->add_option("--grid", args->grid, "paper | paper:STEP_DEG | sphere:N")->capture_default_str();
  c->add_option("--solver", args->solver, "auto (closed form where no bound is active, else Ipopt) | closed-form | ipopt")
      ->capture_default_str();
  c->add_option("--objective", args->objective, "least-squares (paper) | minmax (minimize the largest thrust)")
      ->capture_default_str();
  c->add_option("--out", args->out, "directory for the CSV maps")->capture_default_str();
  c->add_flag("--unidirectional", args->unidirectional, "fixed-tilt propellers push only (thrust >= 0)");
  c->add_option("--max-thrust", args->max_thrust, "per-motor thrust limit, N (needs --mass or mass_kg in the file)");
  c->add_option("--mass", args->mass, "mass, kg (with --max-thrust or --file-limits)");
  c->add_flag("--file-limits", args->file_limits,
              "per-arm thrust limits from the file (arms[i].max_thrust_N, motor.max_thrust_N); with --max-thrust the smaller");
  c->add_flag("--drag", args->drag, "include propeller drag torque (needs the file's motor constants)");
  c->add_flag("--json", args->json, "print the summary as JSON on stdout");
  c->add_flag("--no-csv", args->no_csv, "do not write the CSV maps");
  c->add_flag("--plot", args->plot, "also draw X1/X2 heat maps (PNG, as `momav plot`) into --out");
  c->add_option("--threads", args->threads, "worker threads (0 = all cores)");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
