// momav plot CSV...: heat maps, sphere views and composite figures from the
// CSV maps that `momav efficiency` (or a feasibility run) wrote.
#include <filesystem>
#include <functional>
#include <memory>
#include <fmt/format.h>
#include <iostream>

#include "analysis/efficiency_csv.hpp"
#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "io/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/interrupt.hpp"
#include "render/flight_figure.hpp"
#include "render/map_figures.hpp"

namespace momav::cli {
using namespace momav::analysis;
namespace {

struct Args {
  std::vector<std::string> csvs;
  std::string out = "results";
  std::string format = "png";
  std::vector<std::string> metrics;
  bool sphere = false;
  std::string projection = "equal-area";
  bool no_heatmap = false;
  std::string composite;
  std::string title;
  std::vector<std::string> geometries;
  std::vector<std::string> labels;
  bool no_icons = false;
  std::vector<std::string> ranges;
  bool auto_range = false;
  std::string scale = "paper";
  bool json = false;
  bool out_given = false;  // --out on the command line (flight figures go beside the log otherwise)
};

// "X1=0.5,1" -> ("X1", {0.5, 1})
std::pair<std::string, render::ColorScale> parse_range(const std::string& s) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("", "--range", "expected METRIC=LO,HI (e.g. X1=0.5,1), got '" + s + "'");
  const auto v = parse_numbers(s.substr(eq + 1), 2, "--range " + s.substr(0, eq));
  if (!(v[1] > v[0])) throw InputError("", "--range " + s.substr(0, eq), "needs LO < HI");
  return {s.substr(0, eq), {v[0], v[1]}};
}

// Flight logs (`momav fly --log`) become flight figures <stem>.<format>
// beside the log, or in --out when it is given. They are read (validated) here and drawn by the returned function,
// after every other CSV has been read too, so bad input writes nothing.
std::function<std::vector<std::string>()> read_flight_logs(const Args& a, std::vector<std::string>& csvs) {
  std::vector<std::string> logs, rest;
  for (const auto& f : csvs) (render::is_flight_log_csv(f) ? logs : rest).push_back(f);
  csvs = rest;
  if (logs.empty()) return [] { return std::vector<std::string>(); };
  if (!a.composite.empty()) throw InputError("", "--composite", "not for flight logs");
  const render::FigureFormat format = render::parse_figure_format(a.format);
  auto records = std::make_shared<std::vector<render::FlightRecord>>();
  for (const auto& f : logs) records->push_back(render::read_flight_log_csv(f));
  return [a, logs, records, format] {
    std::vector<std::string> written;
    if (a.out_given && !a.out.empty()) io::ensure_directory(a.out);
    for (std::size_t k = 0; k < logs.size(); ++k) {
      const std::filesystem::path log(logs[k]);
      const std::string stem = log.stem().string();
      const std::filesystem::path dir = a.out_given ? std::filesystem::path(a.out) : log.parent_path();
      const std::string path = (dir / (stem + render::extension(format))).string();
      const render::FlightRecord& rec = (*records)[k];
      render::write_flight_figure(rec, a.title.empty() ? render::flight_title(rec, stem) : a.title, path, format);
      written.push_back(path);
    }
    return written;
  };
}

void run(const Args& a_in) {
  Args a = a_in;
  const auto draw_flight_figures = read_flight_logs(a, a.csvs);
  if (a.csvs.empty()) {
    const std::vector<std::string> flight_figures = draw_flight_figures();
    if (a.json) {
      nlohmann::json j = nlohmann::json::array();
      for (const auto& p : flight_figures) j.push_back(p);
      print_json({{"files", j}});
    } else {
      for (const auto& p : flight_figures) std::cout << "wrote " << p << "\n";
    }
    return;
  }
  render::PlotRequest req;
  req.out_dir = a.out;
  req.format = render::parse_figure_format(a.format);
  req.metrics = a.metrics;
  req.sphere = a.sphere;
  req.projection = render::parse_projection(a.projection);
  if (a.scale != "paper" && a.scale != "auto")
    throw InputError("", "--scale", "expected paper or auto, got '" + a.scale + "'");
  req.auto_range = a.auto_range || a.scale == "auto";
  for (const auto& r : a.ranges) req.ranges.insert(parse_range(r));
  req.heatmaps = !a.no_heatmap;
  if (!a.composite.empty()) {
    if (a.composite.find('/') != std::string::npos)
      throw InputError("", "--composite", "a file name without directory (it goes into --out)");
    if (!a.geometries.empty() && a.geometries.size() != a.csvs.size())
      throw InputError("", "--geometry", fmt::format("{} given for {} CSV files", a.geometries.size(), a.csvs.size()));
    if (!a.labels.empty() && a.labels.size() != a.csvs.size())
      throw InputError("", "--label", fmt::format("{} given for {} CSV files", a.labels.size(), a.csvs.size()));
  } else if (!a.geometries.empty() || !a.labels.empty()) {
    throw InputError("", a.geometries.empty() ? "--label" : "--geometry", "only with --composite");
  }
  // Read (and so validate) every CSV before writing anything.
  std::vector<OrientationMap> maps;
  for (const auto& f : a.csvs) maps.push_back(read_orientation_csv(f));
  for (const auto& m : maps) render::plot_metrics(m, req);

  std::vector<std::string> written = draw_flight_figures();
  const bool per_map = a.composite.empty() || a.sphere;
  if (per_map) {
    render::PlotRequest r = req;
    r.heatmaps = req.heatmaps && (a.composite.empty());
    for (std::size_t k = 0; k < maps.size(); ++k) {
      const std::string stem = std::filesystem::path(a.csvs[k]).stem().string();
      for (auto& p : render::write_map_figures(maps[k], stem, r)) written.push_back(p);
    }
  }
  if (!a.composite.empty()) {
    std::vector<std::string> labels = a.labels;
    std::vector<std::optional<render::RgbaImage>> icons;
    for (std::size_t k = 0; k < maps.size(); ++k) {
      if (labels.size() < maps.size()) labels.push_back(maps[k].name);
      if (!a.no_icons) icons.push_back(render::geometry_icon(a.geometries.empty() ? maps[k].name : a.geometries[k], 600));
      io::throw_if_interrupted();
    }
    std::string title = a.title;
    if (title.empty()) title = "Flight efficiency X\u2081, X\u2082 over orientation";
    const std::string path =
        (std::filesystem::path(a.out) / (a.composite + render::extension(req.format))).string();
    render::write_composite_figure(maps, labels, icons, title, path, req);
    written.push_back(path);
  }
  if (a.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& p : written) j.push_back(p);
    print_json({{"files", j}});
  } else {
    for (const auto& p : written) std::cout << "wrote " << p << "\n";
  }
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand(
      "plot", "heat maps (roll x pitch), sphere views and the paper's composite figures from efficiency/feasibility CSVs");
  c->add_option("csv", args->csvs, "CSV maps written by `momav efficiency` (or with roll_deg,pitch_deg,status columns), or flight logs of `momav fly` (flight figure)")
      ->required();
  c->add_option("--out", args->out, "directory for the figures (flight figures: default beside the log)")
      ->capture_default_str();
  c->add_option("--format", args->format, "png | svg | pdf")->capture_default_str();
  c->add_option("--metric", args->metrics, "column to plot (repeatable; 'status' = feasibility only); default X1 and X2");
  c->add_flag("--sphere", args->sphere, "also draw sphere views of the gravity directions (<stem>_<metric>_sphere)");
  c->add_option("--projection", args->projection, "sphere views: equal-area | orthographic")->capture_default_str();
  c->add_option("--composite", args->composite,
                "write one composite figure NAME.<format> (icons, one row per metric, one column per CSV) "
                "instead of the per-map heat maps");
  c->add_option("--title", args->title, "composite figure title");
  c->add_option("--geometry", args->geometries, "composite: airframe of each CSV for its icon (default: from the CSV name)");
  c->add_option("--label", args->labels, "composite: column label of each CSV (default: geometry name)");
  c->add_flag("--no-icons", args->no_icons, "composite: no rendered airframe icons");
  c->add_option("--range", args->ranges, "color scale METRIC=LO,HI (default X1=0.6,1 X2=0.3,1, the paper's)");
  c->add_option("--scale", args->scale,
                "color scales: paper (fixed X1 0.6..1, X2 0.3..1, comparable across figures) | auto (each map's own range)")
      ->capture_default_str();
  c->add_flag("--auto-range", args->auto_range, "same as --scale auto");
  c->add_flag("--no-heatmap", args->no_heatmap, "with --sphere: only the sphere views");
  c->add_flag("--json", args->json, "print the written files as JSON on stdout");
  c->callback([args, c] {
    args->out_given = c->count("--out") > 0;
    run(*args);
  });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
