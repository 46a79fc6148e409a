// The grid of feasibility / X2 maps of the cases of a fault analysis
// (render/fault_figure.hpp).
#include "render/fault_figure.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>

#include "analysis/fault_maps.hpp"
#include "io/atomic_file.hpp"
#include "render/color_scale.hpp"
#include "render/composite_figure.hpp"
#include "render/heatmap_plot.hpp"
#include "render/map_sampler.hpp"

namespace momav::render {
using namespace momav::core;
using namespace momav::analysis;

FaultFigureLayout fault_figure_layout(int cases) {
  FaultFigureLayout L;
  L.cases = cases;
  L.columns = std::max(1, std::min(L.cases, kFaultFigureColumns));
  L.case_rows = std::max(1, (L.cases + L.columns - 1) / L.columns);
  L.width = L.left + L.columns * (L.panel + L.gap) - L.gap + L.bar_area;
  L.height = L.top + L.case_rows * (L.block_height() + L.block_gap) - L.block_gap + 40;
  return L;
}

std::vector<std::string> fault_case_summary(const FaultReport& r, const FaultCase& c) {
  std::vector<std::string> lines;
  const double pct = c.orientations ? 100.0 * double(c.feasible) / double(c.orientations) : 0.0;
  if (c.feasible == c.orientations)
    lines.push_back(fmt::format("feasible at all {} orientations", c.orientations));
  else
    lines.push_back(fmt::format("feasible {:.1f}% ({} of {})", std::floor(pct * 10) / 10, c.feasible, c.orientations));
  if (!c.fully_actuated) lines.push_back(fmt::format("not fully actuated (rank {})", c.rank));
  if (c.has_margins && std::isfinite(c.force_margin_N))
    lines.push_back(fmt::format("margin {:.2f} N, {:.3f} N m", c.force_margin_N, c.torque_margin_Nm));
  if (std::isfinite(c.max_thrust_needed_N))
    lines.push_back(fmt::format("needs {:.2f} N per motor", c.max_thrust_needed_N));
  else
    lines.push_back("cannot hover everywhere");
  (void)r;
  return lines;
}

std::string fault_figure_title(const FaultReport& r) {
  std::string lim = "no thrust limit";
  if (r.limited)
    lim = r.options.max_thrust_N > 0 && !r.options.file_limits ? fmt::format("{:g} N per motor", r.options.max_thrust_N)
                                                                : std::string("file's motor limits");
  return fmt::format("{}: hover with failed actuators ({}, {:g} kg{})", r.name, lim, r.options.mass_kg,
                     r.options.objective == HoverObjective::MinMax ? ", min-max" : "");
}


void write_fault_figure(const FaultReport& r, const std::string& path, FigureFormat format) {
  std::vector<OrientationMap> maps;
  maps.reserve(r.cases.size());
  for (const FaultCase& c : r.cases) maps.push_back(fault_case_map(r, c));
  const std::vector<std::string>& metrics = fault_figure_metrics();
  const ColorScale x2 = default_scale("X2");
  const FaultFigureLayout L = fault_figure_layout(r);
  if (auto dir = std::filesystem::path(path).parent_path(); !dir.empty()) io::ensure_directory(dir.string());
  FigureCanvas canvas(path, format, L.width, L.height);
  cairo_t* cr = canvas.cr();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  set_font(cr, 18, true);
  draw_text(cr, fault_figure_title(r), L.width / 2.0, 20, Align::Center);
  bool any_infeasible = false, any_failed = false;
  for (int k = 0; k < L.cases; ++k) {
    const FaultCase& c = r.cases[std::size_t(k)];
    const double x = L.panel_x(k);
    const std::string letter = panel_letter(k);
    cairo_set_source_rgb(cr, 0, 0, 0);
    set_font(cr, 15, true);
    draw_text(cr, letter, x, L.heading_y(k));
    const double lw = text_width(cr, letter + "  ");
    set_font(cr, 13);
    draw_text(cr, c.label(), x + lw, L.heading_y(k));
    set_font(cr, 10.5);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    const std::vector<std::string> lines = fault_case_summary(r, c);
    for (std::size_t j = 0; j < lines.size() && j < 4; ++j) draw_text(cr, lines[j], x, L.summary_y(k, int(j)));
    for (int row = 0; row < 2; ++row) {
      const MapSampler sampler(maps[std::size_t(k)], metrics[std::size_t(row)]);
      PanelOptions opt;
      opt.metric = metrics[std::size_t(row)];
      opt.scale = row == 0 ? ColorScale{} : x2;
      opt.font = 11;
      opt.tick_labels_y = opt.axis_label_y = k % L.columns == 0;
      opt.axis_label_x = row == 1;
      draw_heatmap_panel(cr, maps[std::size_t(k)], sampler, opt, x, L.panel_y(k, row), L.panel);
    }
    any_infeasible = any_infeasible || c.feasible + c.solver_failures < c.orientations;
    any_failed = any_failed || c.solver_failures > 0;
  }
  const double bx = L.panel_x(L.columns - 1) + L.panel + 34;
  for (int b = 0; b < L.case_rows; ++b) {
    const int k = b * L.columns;
    const double h = L.panel * 0.8;
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_colorbar(cr, x2, metric_label("X2"), bx, L.panel_y(k, 1) + (L.panel - h) / 2 + 8, 16, h, 13);
    draw_status_legend(cr, any_infeasible, any_failed, true, bx - 10, L.panel_y(k, 0) + 20, 12);
  }
  canvas.commit();
}

}  // namespace momav::render
