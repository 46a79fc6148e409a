// momav faults GEOMETRY: what the airframe can still do with a motor out or
// an arm jammed (analysis/fault_analysis.hpp). Exit 3 when some single
// failure (with --failures 2: or some pair) leaves it unable to hover at some
// orientation within the limits.
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "analysis/fault_analysis.hpp"
#include "analysis/fault_maps.hpp"
#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "cli/hover_limit_args.hpp"
#include "core/airframe.hpp"
#include "core/rotation.hpp"
#include "io/data_paths.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "render/fault_figure.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::analysis;
namespace {

struct Args : HoverLimitArgs {
  std::string geometry;
  bool file_limits = false;
  int failures = 1;
  bool arm_jam = false;
  bool drag = false;
  int jam_angle_steps = 36;
  std::string out;  // figure + per-case CSVs; "" = none
  std::string format = "png";
};

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json case_json(const FaultReport& r, const FaultCase& c) {
  const Orientation& w = r.grid.points[c.worst_index];
  nlohmann::json j;
  j["label"] = c.label();
  j["failed"] = c.failed;
  j["kind"] = to_string(c.kind);
  j["intact"] = c.intact();
  if (c.kind == FailureKind::ArmJam) j["jam_angle_deg"] = c.jam_angle_rad * 180.0 / kPi;
  j["fully_actuated"] = c.fully_actuated;
  j["rank"] = c.rank;
  j["orientations"] = c.orientations;
  j["feasible"] = c.feasible;
  j["feasible_fraction"] = c.feasible_fraction;
  j["solver_failures"] = c.solver_failures;
  j["X1_min"] = num(c.X1_min);
  j["X2_min"] = num(c.X2_min);
  j["max_thrust_needed_N"] = num(c.max_thrust_needed_N);
  j["max_thrust_needed_per_weight"] = num(c.max_thrust_needed_per_weight);
  j["hover_possible_unlimited"] = std::isfinite(c.max_thrust_needed_per_weight);
  j["worst_orientation"] = {{"roll_deg", w.roll_deg}, {"pitch_deg", w.pitch_deg}};
  j["force_margin_N"] = c.has_margins ? num(c.force_margin_N) : nlohmann::json(nullptr);
  j["torque_margin_Nm"] = c.has_margins ? num(c.torque_margin_Nm) : nlohmann::json(nullptr);
  return j;
}

std::string cell(double v, const char* fmt_spec) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(fmt_spec), v) : std::string(std::isinf(v) ? "inf" : "-");
}

void run(const Args& a) {
  const OrientationGrid grid = make_grid(a.grid);
  const Airframe af = load_airframe(io::resolve_data_file(a.geometry, "geometries", ".yaml"));
  FaultOptions opt;
  opt.objective = parse_objective(a.objective);
  opt.mass_kg = mass_from(af, a.mass);
  if (a.max_thrust != 0) opt.max_thrust_N = require_positive(a.max_thrust, "--max-thrust");
  opt.file_limits = a.file_limits;
  if (!a.file_limits && a.max_thrust == 0) {
    // Neither given: the file's limits when every arm has one.
    bool all = true;
    for (const Arm& arm : af.arms) all = all && std::isfinite(arm.max_thrust_N);
    opt.file_limits = all;
  }
  opt.failures = a.failures;
  opt.arm_jam = a.arm_jam;
  opt.drag_torque = a.drag;
  opt.unidirectional = a.unidirectional;
  opt.margins = !a.no_margins;
  opt.polygon_sides = a.polygon_sides;
  opt.jam_angle_steps = a.jam_angle_steps;
  opt.threads = a.threads;
  const render::FigureFormat format = render::parse_figure_format(a.format, "--format");
  if (!a.out.empty()) io::ensure_directory(a.out);
  const FaultReport r = analyze_faults(af, grid, opt);
  const bool singles_ok = r.survives_single_failures();
  const int pairs = r.pair_cases(), pairs_ok = r.pairs_surviving();
  // With --failures 2 the answer is "yes" only when every pair hovers everywhere too.
  const bool ok = singles_ok && pairs_ok == pairs;

  // --out: the side-by-side figure and one CSV per case.
  std::string figure;
  std::vector<std::string> csvs;
  if (!a.out.empty()) {
    const std::string stem = "faults_" + af.name + (opt.objective == HoverObjective::MinMax ? "_minmax" : "");
    for (const FaultCase& c : r.cases) {
      csvs.push_back((std::filesystem::path(a.out) / (stem + "_" + fault_case_slug(c) + ".csv")).string());
      write_fault_case_csv(r, c, csvs.back());
    }
    figure = (std::filesystem::path(a.out) / (stem + render::extension(format))).string();
    render::write_fault_figure(r, figure, format);
  }

  if (a.json) {
    nlohmann::json j;
    j["name"] = af.name;
    j["file"] = af.source_file;
    j["grid"] = grid.spec;
    j["mass_kg"] = opt.mass_kg;
    j["weight_N"] = r.weight_N;
    j["max_thrust_N"] = opt.max_thrust_N > 0 ? nlohmann::json(opt.max_thrust_N) : nlohmann::json(nullptr);
    j["file_limits"] = opt.file_limits;
    j["limited"] = r.limited;
    j["objective"] = a.objective;
    j["drag"] = a.drag;
    j["failures"] = opt.failures;
    j["arm_jam"] = opt.arm_jam;
    j["polygon_sides"] = opt.polygon_sides;
    j["survives_single_failures"] = singles_ok;
    j["survives_double_failures"] = opt.failures >= 2 ? nlohmann::json(pairs_ok == pairs) : nlohmann::json(nullptr);
    j["pairs"] = opt.failures >= 2 ? nlohmann::json({{"analysed", pairs}, {"surviving", pairs_ok}})
                                   : nlohmann::json(nullptr);
    j["seconds"] = r.seconds;
    nlohmann::json cases = nlohmann::json::array();
    for (std::size_t k = 0; k < r.cases.size(); ++k) {
      cases.push_back(case_json(r, r.cases[k]));
      if (!csvs.empty()) cases.back()["csv"] = csvs[k];
    }
    j["cases"] = cases;
    if (!figure.empty()) j["figure"] = figure;
    print_json(j);
  } else {
    std::cout << fmt::format("{}: mass {:g} kg (weight {:.3f} N), {}, {} objective, grid {} ({} orientations)\n",
                             af.name, opt.mass_kg, r.weight_N,
                             !r.limited ? std::string("no thrust limit")
                             : opt.max_thrust_N > 0 && !opt.file_limits
                                 ? fmt::format("max thrust {:g} N per motor", opt.max_thrust_N)
                                 : std::string("per-arm limits from the file"),
                             a.objective, grid.spec, grid.points.size());
    for (const FaultCase& c : r.cases) {
      const Orientation& w = grid.points[c.worst_index];
      std::cout << fmt::format(
          "{}: {}fully actuated, hover feasible at {:.2f}% of orientations, X2 min {}, needs up to {} N per motor "
          "({} x weight) at roll {:.0f} pitch {:.0f}{}\n",
          c.label(), c.fully_actuated ? "" : "NOT ", 100 * c.feasible_fraction, cell(c.X2_min, "{:.3f}"),
          cell(c.max_thrust_needed_N, "{:.2f}"), cell(c.max_thrust_needed_per_weight, "{:.3f}"), w.roll_deg,
          w.pitch_deg,
          c.has_margins ? fmt::format(", margins there {} N / {} Nm", cell(c.force_margin_N, "{:.2f}"),
                                      cell(c.torque_margin_Nm, "{:.3f}"))
                        : std::string());
    }
    std::cout << fmt::format("\n{:<26} {:>5} {:>9} {:>7} {:>7} {:>9} {:>8} {:>14} {:>9} {:>9}\n", "case", "full",
                             "feasible", "X1 min", "X2 min", "needed N", "x weight", "worst r,p deg", "F marg N",
                             "M marg Nm");
    for (const FaultCase& c : r.cases) {
      const Orientation& w = grid.points[c.worst_index];
      std::cout << fmt::format("{:<26} {:>5} {:>8.2f}% {:>7} {:>7} {:>9} {:>8} {:>14} {:>9} {:>9}\n", c.label(),
                               c.fully_actuated ? "yes" : "no", 100 * c.feasible_fraction, cell(c.X1_min, "{:.3f}"),
                               cell(c.X2_min, "{:.3f}"), cell(c.max_thrust_needed_N, "{:.2f}"),
                               cell(c.max_thrust_needed_per_weight, "{:.3f}"),
                               fmt::format("{:.0f},{:.0f}", w.roll_deg, w.pitch_deg),
                               c.has_margins ? cell(c.force_margin_N, "{:.2f}") : "-",
                               c.has_margins ? cell(c.torque_margin_Nm, "{:.3f}") : "-");
    }
    std::cout << (singles_ok ? "every single failure leaves hover feasible at every orientation"
                             : "some single failure leaves the airframe unable to hover at some orientation");
    if (opt.failures >= 2)
      std::cout << fmt::format("; {} of {} motor pairs leave hover feasible at every orientation{}", pairs_ok, pairs,
                               pairs_ok == pairs ? "" : " (exit 3)");
    std::cout << "\n";
    if (!figure.empty())
      std::cout << fmt::format("figure written to {} ({} per-case CSVs beside it)\n", figure, csvs.size());
  }
  set_exit_status(ok ? kExitOk : kExitAnswerNo);
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("faults", "what the airframe can still do with a motor out or an arm jammed");
  c->add_option("geometry,--airframe", args->geometry, "airframe file (or name in geometries/); also --airframe NAME")->required();
  add_hover_limit_options(c, *args, false);
  c->add_flag("--file-limits", args->file_limits,
              "per-arm limits from the file (default when neither --max-thrust nor this is given and the file has them)");
  c->add_option("--failures", args->failures,
                "1: single motor failures; 2: also every pair (then exit 3 unless every pair hovers everywhere too)")
      ->capture_default_str();
  c->add_flag("--arm-jam", args->arm_jam, "also every single arm jammed at its worst angle (push-only)");
  c->add_flag("--drag", args->drag, "include the propeller drag torque (needs motor constants and spins)");
  c->add_option("--jam-angle-steps", args->jam_angle_steps, "coarse jam-angle sweep steps (then refined)")
      ->capture_default_str();
  c->add_option("--out", args->out,
                "directory for the figure faults_<name>.<format> (feasibility and X2 maps of every case, a grid of at most six cases per row) "
                "and one CSV per case");
  c->add_option("--format", args->format, "figure format: png | svg | pdf")->capture_default_str();
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
