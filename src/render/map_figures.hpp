#pragma once
// The figure files of `momav plot` and `momav efficiency --plot`: per map and
// metric a heat map (and optionally a sphere view), and composite figures of
// several maps with rendered airframe icons. All files are written atomically.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/efficiency_csv.hpp"
#include "render/color_scale.hpp"
#include "render/figure_canvas.hpp"
#include "render/image.hpp"
#include "render/sphere_plot.hpp"

namespace momav::render {

struct PlotRequest {
  std::string out_dir = "results";
  FigureFormat format = FigureFormat::Png;
  std::vector<std::string> metrics;  // empty: X1 and X2 when present, else the status map
  bool heatmaps = true;
  bool sphere = false;
  SphereProjection projection = SphereProjection::EqualArea;
  bool auto_range = false;                    // data range instead of the fixed paper scales
  std::map<std::string, ColorScale> ranges;   // explicit scale per metric (wins over both)
};

// Metrics to draw for a map ("" = status map).
std::vector<std::string> plot_metrics(const analysis::OrientationMap& map, const PlotRequest& req);
ColorScale plot_scale(const analysis::OrientationMap& map, const std::string& metric, const PlotRequest& req);
// "efficiency_oct_rot_unidirectional" -> title "oct_rot (unidirectional)".
std::string title_from_stem(const std::string& stem);

// Writes <out>/<stem>_<metric>.<ext> (and <stem>_<metric>_sphere.<ext>); returns the paths.
std::vector<std::string> write_map_figures(const analysis::OrientationMap& map, const std::string& stem, const PlotRequest& req);

// Icon of a geometry (name in geometries/ or file): a render at hover in the
// upright orientation, or nullopt (with a note on stderr) if it cannot be loaded.
std::optional<RgbaImage> geometry_icon(const std::string& geometry, int size);

// Writes the composite figure of the maps to `path` (labels: column names; icons may be empty).
void write_composite_figure(const std::vector<analysis::OrientationMap>& maps, const std::vector<std::string>& labels,
                            const std::vector<std::optional<RgbaImage>>& icons, const std::string& title,
                            const std::string& path, const PlotRequest& req);

}  // namespace momav::render
