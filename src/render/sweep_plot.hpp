#pragma once
// Figures of `momav sweep`: a line plot of worst-case (and best) metric values
// over one parameter, or a heat map over two. Plain data in, so the render
// layer does not depend on the design layer. Points without a value (not a
// valid airframe) are gaps / gray cells.
#include <string>
#include <vector>

#include "render/figure_canvas.hpp"

namespace momav::render {

struct SweepSeries {
  std::string label;        // legend, e.g. "X2 worst"
  std::vector<double> y;    // NaN = no value
};

// Line plot: x values, several series; written atomically to `path`.
void write_sweep_line_plot(const std::string& path, FigureFormat format, const std::string& title,
                           const std::string& x_label, const std::string& y_label, const std::vector<double>& x,
                           const std::vector<SweepSeries>& series);

// Heat map of z over the grid x (columns) and y (rows); z[row * x.size() + col], NaN = no value.
// The best cell (largest z) is outlined.
void write_sweep_heatmap(const std::string& path, FigureFormat format, const std::string& title,
                         const std::string& x_label, const std::string& y_label, const std::string& z_label,
                         const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z);

}  // namespace momav::render
