#pragma once
// Heat maps of a metric over roll and pitch (-pi..pi), paper Figs. 2-3 style:
// axis ticks and labels, a color bar with its scale, the min/max box, a
// title, and infeasible / failed orientations in distinct labeled colors.
#include <cairo.h>
#include <optional>
#include <string>

#include "analysis/efficiency_csv.hpp"
#include "render/color_scale.hpp"
#include "render/figure_canvas.hpp"
#include "render/map_sampler.hpp"

namespace momav::render {

// Value range and status counts of one metric of a map.
struct MapStats {
  std::size_t values = 0, infeasible = 0, failed = 0, no_value = 0;
  double min = 0, max = 0;
};
MapStats map_stats(const analysis::OrientationMap& map, const std::string& metric);
// The fixed default scale of the metric, or the data range when it has none (or `auto_range`).
ColorScale scale_for(const analysis::OrientationMap& map, const std::string& metric, bool auto_range);

struct PanelOptions {
  std::string metric;  // "" = status map (feasible / infeasible / failed)
  ColorScale scale;
  bool tick_labels_x = true, tick_labels_y = true;
  bool axis_label_x = true, axis_label_y = true;
  bool minmax_box = true;
  double font = 13;
};

// Color of one map value (status colors when the point has no value).
Rgb value_color(const MapValue& v, const PanelOptions& opt);

// The map inside the square (x, y, size), ticks and labels outside it.
void draw_heatmap_panel(cairo_t* cr, const analysis::OrientationMap& map, const MapSampler& sampler, const PanelOptions& opt,
                        double x, double y, double size);
// Vertical color bar in (x, y, w, h) with ticks every 0.1 (or 5 nice steps) and a label.
void draw_colorbar(cairo_t* cr, const ColorScale& scale, const std::string& label, double x, double y, double w,
                   double h, double font);
// Swatches "infeasible" / "solver failed" / "feasible" stacked from (x, y); returns the height used.
double draw_status_legend(cairo_t* cr, bool infeasible, bool failed, bool feasible, double x, double y, double font);
// "X1" -> "X₁" for labels.
std::string metric_label(const std::string& metric);

// One stand-alone heat map figure.
struct HeatmapLayout {
  int width = 600, height = 500;
  int plot_x = 80, plot_y = 56, plot_size = 380;
  int bar_x = 490, bar_w = 20;
};
HeatmapLayout heatmap_layout();
void draw_heatmap_figure(FigureCanvas& canvas, const analysis::OrientationMap& map, const std::string& metric,
                         const ColorScale& scale, const std::string& title);

}  // namespace momav::render
