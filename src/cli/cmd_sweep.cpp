// momav sweep FAMILY --arms N --param NAME=LO:HI:STEP ...: worst-case and best
// X1/X2 over a grid of family parameters (design/parameter_sweep.hpp), a CSV
// and a figure (line plot for one swept parameter, heat map for two).
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "cli/design_args.hpp"
#include "design/parameter_sweep.hpp"
#include "io/atomic_file.hpp"
#include "render/sweep_plot.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::analysis;
namespace {

struct Args {
  std::string family;
  int arms = 6;
  std::vector<std::string> params;
  std::string metric = "X2";
  std::string objective = "least-squares";
  bool unidirectional = false;
  std::string out = "results";
  std::string symmetry = "none";
  bool independent_axes = false;
  int threads = 0;
  bool mpi = false;
  bool no_figure = false;
  bool json = false;
};

void run(const Args& a) {
  const WorstMetric metric = parse_worst_metric(a.metric);
  const FamilyParams fp = parse_family_params(a.family, a.arms, a.symmetry, a.independent_axes, a.params);
  const design::FamilySpec& spec = fp.spec;
  const std::vector<design::ParameterRange>& ranges = fp.params;
  if (a.threads < 0) throw InputError("", "--threads", "must be >= 0");
  design::SweepOptions so;
  so.objective = parse_objective(a.objective);
  so.unidirectional = a.unidirectional;
  so.threads = a.threads;
  const design::Ranks& ranks = design::Ranks::world(a.mpi);
  const design::SweepResult r = design::run_sweep(spec, ranges, so, ranks);
  if (!ranks.root()) return;

  const std::string stem = fmt::format("sweep_{}_{}{}{}", spec.family, spec.arms,
                                       so.objective == HoverObjective::MinMax ? "_minmax" : "",
                                       a.unidirectional ? "_unidirectional" : "");
  io::ensure_directory(a.out);
  const std::string csv = (std::filesystem::path(a.out) / (stem + ".csv")).string();
  io::write_file_atomic(csv, design::sweep_csv(r));
  std::string figure;
  const char* m = metric_name(metric);
  auto value = [&](const design::SweepRow& row, bool worst) {
    if (!row.result.valid) return std::numeric_limits<double>::quiet_NaN();
    if (metric == WorstMetric::X1) return worst ? row.result.X1_min.min : row.result.X1_max;
    return worst ? row.result.X2_min.min : row.result.X2_max;
  };
  const std::string title = fmt::format("{} ({} arms{}): worst-case {}", spec.family, spec.arms,
                                        so.objective == HoverObjective::MinMax ? ", min-max" : "", m);
  if (!a.no_figure && (r.swept.size() == 1 || r.swept.size() == 2)) {
    figure = (std::filesystem::path(a.out) / (stem + "_" + m + ".png")).string();
    if (r.swept.size() == 1) {
      std::vector<render::SweepSeries> s(2);
      s[0].label = fmt::format("{} worst", m);
      s[1].label = fmt::format("{} best", m);
      for (const auto& row : r.rows) s[0].y.push_back(value(row, true)), s[1].y.push_back(value(row, false));
      render::write_sweep_line_plot(figure, render::FigureFormat::Png, title, r.swept[0], m, r.axes[0], s);
    } else {
      std::vector<double> z;
      // rows: first parameter outermost -> heat map rows = first parameter (y), columns = second (x).
      for (const auto& row : r.rows) z.push_back(value(row, true));
      render::write_sweep_heatmap(figure, render::FigureFormat::Png, title, r.swept[1], r.swept[0], m, r.axes[1],
                                  r.axes[0], z);
    }
  }
  // The best point (largest worst case of the metric).
  int best = -1;
  for (int k = 0; k < int(r.rows.size()); ++k) {
    const double v = value(r.rows[k], true);
    if (std::isfinite(v) && (best < 0 || v > value(r.rows[best], true))) best = k;
  }
  auto row_json = [&](const design::SweepRow& row) {
    nlohmann::json j = nlohmann::json::object();
    for (std::size_t i = 0; i < r.swept.size(); ++i) j[r.swept[i]] = row.values[i];
    const auto& c = row.result;
    j["status"] = c.valid ? "ok" : "not_fully_actuated";
    if (c.valid) {
      j["X1_min"] = c.X1_min.min;
      j["X1_min_roll_deg"] = c.X1_min.roll_deg;
      j["X1_min_pitch_deg"] = c.X1_min.pitch_deg;
      j["X2_min"] = c.X2_min.min;
      j["X2_min_roll_deg"] = c.X2_min.roll_deg;
      j["X2_min_pitch_deg"] = c.X2_min.pitch_deg;
      j["X1_max"] = c.X1_max;
      j["X2_max"] = c.X2_max;
    }
    return j;
  };
  if (a.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& row : r.rows) rows.push_back(row_json(row));
    nlohmann::json j = {{"family", spec.family},
                        {"arms", spec.arms},
                        {"metric", m},
                        {"objective", a.objective},
                        {"unidirectional", a.unidirectional},
                        {"parameters", r.swept},
                        {"points", r.rows.size()},
                        {"rows", rows},
                        {"csv", csv},
                        {"figure", figure.empty() ? nlohmann::json(nullptr) : nlohmann::json(figure)},
                        {"wall_s", r.wall_s},
                        {"ranks", r.ranks},
                        {"threads", r.threads}};
    j["best"] = best >= 0 ? row_json(r.rows[best]) : nlohmann::json(nullptr);
    print_json(j);
    return;
  }
  std::cout << fmt::format("{} with {} arms, {} point(s), {} allocation{}: {:.2f} s on {} rank(s) x {} thread(s)\n",
                           spec.family, spec.arms, r.rows.size(), a.objective,
                           a.unidirectional ? ", unidirectional" : "", r.wall_s, r.ranks, r.threads);
  std::string head;
  for (const auto& n : r.swept) head += fmt::format("{:>14} ", n);
  std::cout << head << fmt::format("{:>11} {:>11} {:>11} {:>11}\n", "X1 worst", "X2 worst", "X1 best", "X2 best");
  for (const auto& row : r.rows) {
    std::string line;
    for (double v : row.values) line += fmt::format("{:>14.6g} ", v);
    if (!row.result.valid) {
      std::cout << line << "not fully actuated\n";
      continue;
    }
    std::cout << line << fmt::format("{:>11.6f} {:>11.6f} {:>11.6f} {:>11.6f}\n", row.result.X1_min.min,
                                     row.result.X2_min.min, row.result.X1_max, row.result.X2_max);
  }
  if (best >= 0) {
    std::string where;
    for (std::size_t i = 0; i < r.swept.size(); ++i) where += fmt::format(" {}={:.6g}", r.swept[i], r.rows[best].values[i]);
    std::cout << fmt::format("best worst-case {}: {:.6f} at{}\n", m, value(r.rows[best], true), where);
  }
  std::cout << "CSV: " << csv << "\n";
  if (!figure.empty()) std::cout << "figure: " << figure << "\n";
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("sweep", "worst-case and best X1/X2 over a grid of family parameters");
  c->add_option("family", args->family,
                "tilted-polygon | rotating-polygon | rotating-ring | rotating-free | fixed-free")
      ->required();
  c->add_option("--arms", args->arms, "number of arms (4..12)")->capture_default_str();
  c->add_option("--param", args->params, "NAME=LO:HI:STEP (swept) or NAME=VALUE (fixed); repeatable");
  c->add_option("--metric", args->metric, "X1 | X2 (figure and best point)")->capture_default_str();
  c->add_option("--objective", args->objective, "least-squares (paper) | minmax")->capture_default_str();
  c->add_flag("--unidirectional", args->unidirectional, "fixed-tilt propellers only push (thrust >= 0)");
  c->add_option("--out", args->out, "output directory (CSV, figure)")->capture_default_str();
  c->add_option("--symmetry", args->symmetry, "none | central (free families)")->capture_default_str();
  c->add_flag("--independent-axes", args->independent_axes, "rotation axes independent of the arm directions");
  c->add_option("--threads", args->threads, "worker threads per rank (0 = the cores / local ranks)");
  c->add_flag("--mpi", args->mpi, "require MPI (mpirun -np K momav sweep ... uses it automatically)");
  c->add_flag("--no-figure", args->no_figure, "CSV only");
  c->add_flag("--json", args->json, "JSON on stdout");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
