#include "render/map_figures.hpp"

#include <cstdio>
#include <filesystem>

#include "core/airframe.hpp"
#include "io/atomic_file.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "render/airframe_render.hpp"
#include "render/composite_figure.hpp"
#include "render/heatmap_plot.hpp"

namespace momav::render {
using namespace momav::core;
using namespace momav::analysis;

std::vector<std::string> plot_metrics(const OrientationMap& map, const PlotRequest& req) {
  if (!req.metrics.empty()) {
    for (const auto& m : req.metrics)
      if (!m.empty() && m != "status") map.metric(m);  // throws naming the file when absent
    std::vector<std::string> out;
    for (const auto& m : req.metrics) out.push_back(m == "status" ? "" : m);
    return out;
  }
  std::vector<std::string> out;
  for (const char* m : {"X1", "X2"})
    if (map.has_metric(m)) out.push_back(m);
  if (out.empty()) out.push_back("");
  return out;
}

ColorScale plot_scale(const OrientationMap& map, const std::string& metric, const PlotRequest& req) {
  auto it = req.ranges.find(metric);
  if (it != req.ranges.end()) return it->second;
  return scale_for(map, metric, req.auto_range);
}

std::string title_from_stem(const std::string& stem) {
  // The geometry name, then the run's options from the rest of the file name.
  const std::string name = map_name_from_path(stem + ".csv");
  const auto at = stem.find(name);
  std::string rest = at == std::string::npos ? "" : stem.substr(at + name.size());
  while (!rest.empty() && rest.front() == '_') rest.erase(rest.begin());
  for (auto& c : rest)
    if (c == '_') c = ' ';
  return rest.empty() ? name : name + " (" + rest + ")";
}

std::vector<std::string> write_map_figures(const OrientationMap& map, const std::string& stem, const PlotRequest& req) {
  io::ensure_directory(req.out_dir);
  std::vector<std::string> written;
  const std::string title = title_from_stem(stem);
  for (const std::string& metric : plot_metrics(map, req)) {
    io::throw_if_interrupted();
    const std::string mname = metric.empty() ? "status" : metric;
    const ColorScale scale = plot_scale(map, metric, req);
    const std::string t = title + ": " + (metric.empty() ? "feasibility" : metric_label(metric));
    if (req.heatmaps) {
      const std::string path =
          (std::filesystem::path(req.out_dir) / (stem + "_" + mname + extension(req.format))).string();
      const HeatmapLayout L = heatmap_layout();
      FigureCanvas canvas(path, req.format, L.width, L.height);
      draw_heatmap_figure(canvas, map, metric, scale, t);
      canvas.commit();
      written.push_back(path);
    }
    if (req.sphere) {
      const std::string path =
          (std::filesystem::path(req.out_dir) / (stem + "_" + mname + "_sphere" + extension(req.format))).string();
      const SphereLayout L = sphere_layout();
      FigureCanvas canvas(path, req.format, L.width, L.height);
      draw_sphere_figure(canvas, map, metric, scale, req.projection, t);
      canvas.commit();
      written.push_back(path);
    }
  }
  return written;
}

std::optional<RgbaImage> geometry_icon(const std::string& geometry, int size) {
  try {
    const Airframe af = load_airframe(io::resolve_data_file(geometry, "geometries", ".yaml"));
    RenderOptions opt;
    opt.width = opt.height = size;
    return render_airframe(af, opt);
  } catch (const InputError& e) {
    std::fprintf(stderr, "momav: note: no icon for '%s': %s\n", geometry.c_str(), e.what());
    return std::nullopt;
  }
}

void write_composite_figure(const std::vector<OrientationMap>& maps, const std::vector<std::string>& labels,
                            const std::vector<std::optional<RgbaImage>>& icons, const std::string& title,
                            const std::string& path, const PlotRequest& req) {
  if (maps.empty()) throw InputError("", "composite maps", "needs at least one CSV");
  // Rows: the requested metrics, or X1/X2 present in every map (status if none).
  std::vector<std::string> metrics = plot_metrics(maps.front(), req);
  for (const auto& m : maps) {
    const auto mm = plot_metrics(m, req);
    if (mm != metrics) {
      if (req.metrics.empty())
        throw InputError(m.source, "", "has other metric columns than " + maps.front().source +
                                           " (pass --metric to choose the rows)");
    }
  }
  std::vector<ColorScale> scales;
  for (const auto& metric : metrics) {
    ColorScale sc = plot_scale(maps.front(), metric, req);
    if (req.auto_range && !req.ranges.count(metric)) {  // one shared range per row
      for (const auto& m : maps) {
        const ColorScale s = plot_scale(m, metric, req);
        sc.lo = std::min(sc.lo, s.lo);
        sc.hi = std::max(sc.hi, s.hi);
      }
    }
    scales.push_back(sc);
  }
  std::vector<CompositeColumn> cols;
  for (std::size_t k = 0; k < maps.size(); ++k) {
    CompositeColumn c;
    c.map = &maps[k];
    c.label = k < labels.size() ? labels[k] : maps[k].name;
    if (k < icons.size()) c.icon = icons[k];
    cols.push_back(std::move(c));
  }
  bool any_icon = false;
  for (const auto& c : cols) any_icon = any_icon || c.icon.has_value();
  const CompositeLayout L = composite_layout(int(cols.size()), int(metrics.size()), any_icon);
  if (auto dir = std::filesystem::path(path).parent_path(); !dir.empty()) io::ensure_directory(dir.string());
  FigureCanvas canvas(path, req.format, L.width, L.height);
  draw_composite(canvas, cols, metrics, scales, title);
  canvas.commit();
}

}  // namespace momav::render
