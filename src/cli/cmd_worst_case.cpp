// momav worst-case GEOMETRY --metric X1|X2: the exact worst orientation
// (global minimum over all gravity directions, analysis/worst_case.hpp).
#include <fmt/format.h>
#include <iostream>

#include "analysis/worst_case.hpp"
#include "analysis/worst_case_report.hpp"
#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "core/airframe.hpp"
#include "core/hover_option_names.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::analysis;
namespace {

struct Args {
  std::vector<std::string> geometries;
  std::string metric = "X2";
  std::string objective = "least-squares";
  std::string solver = "auto";
  std::string minmax_solver = "socp";
  std::string seed_grid = "paper";
  int direct_evaluations = 4000;
  std::string method = "fast";
  bool json = false;
};

void run(const Args& a) {
  WorstCaseOptions opt;
  opt.metric = parse_worst_metric(a.metric, "--metric");
  opt.objective = parse_hover_objective(a.objective, "--objective");
  opt.solver = parse_hover_solver(a.solver, "--solver", false);
  opt.minmax_method = parse_minmax_method(a.minmax_solver, "--minmax-solver");
  opt.seed_grid = a.seed_grid;
  opt.direct_evaluations = a.direct_evaluations;
  validate_worst_case_options(opt);
  std::vector<Airframe> frames;
  for (const auto& g : a.geometries) frames.push_back(load_airframe(io::resolve_data_file(g, "geometries", ".yaml")));
  const WorstCaseMethod method = parse_worst_case_method(a.method, "--method");
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& af : frames) {
    const WorstCaseRun run = run_worst_case(af, opt, method);
    if (a.json) {
      arr.push_back(worst_case_json(af, opt, run));
    } else {
      const WorstCaseResult& r = run.result;
      const Eigen::Vector3d g = -r.up_body;
      std::cout << fmt::format("{}: {} min {:.9f} at (roll, pitch) = ({:.4f}, {:.4f}) deg, gravity_body ({:.6f}, "
                               "{:.6f}, {:.6f}); grid {} min {:.9f}; {} evaluations\n",
                               af.name, a.metric, r.min, r.roll_deg, r.pitch_deg, g.x(), g.y(), g.z(), run.seed_grid,
                               r.grid_min, r.evaluations);
    }
  }
  if (a.json) print_json(arr.size() == 1 ? arr[0] : arr);
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("worst-case", "exact worst orientation for X1 or X2 (closed forms and the min-max dual; --method search: NLopt global search)");
  c->add_option("geometry,--airframe", args->geometries, "airframe files (or names in geometries/); also --airframe NAME")->required();
  c->add_option("--metric", args->metric, "X1 | X2")->capture_default_str();
  c->add_option("--objective", args->objective, "least-squares (paper) | minmax")->capture_default_str();
  c->add_option("--solver", args->solver, "auto | ipopt (min-max objective)")->capture_default_str();
  c->add_option("--minmax-solver", args->minmax_solver,
                 "socp (cone program, default) | bisection (the former method): the min-max per-orientation solver")
      ->capture_default_str();
  c->add_option("--seed-grid", args->seed_grid, "--method search: grid evaluated first (the result is never worse)")
      ->capture_default_str();
  c->add_option("--direct-evaluations", args->direct_evaluations, "--method search: DIRECT-L budget")->capture_default_str();
  c->add_option("--method", args->method,
                 "fast (default: exact, closed forms and the min-max dual; docs/design.md) | search (NLopt: seed grid + DIRECT-L + Nelder-Mead)")
      ->capture_default_str();
  c->add_flag("--json", args->json, "print the result as JSON on stdout (an array for several geometries)");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
