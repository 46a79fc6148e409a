#include "render/heatmap_plot.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace momav::render {
using namespace momav::analysis;
namespace {

// Degrees, as the command line and the CSV columns (roll_deg, pitch_deg) give them.
const char* kAngleTicks[5] = {"\u2212180\u00b0", "\u221290\u00b0", "0\u00b0", "90\u00b0", "180\u00b0"};

}  // namespace

std::string metric_label(const std::string& metric) {
  if (metric == "X1") return "X\u2081";
  if (metric == "X2") return "X\u2082";
  if (metric.empty()) return "status";
  return metric;
}

MapStats map_stats(const OrientationMap& map, const std::string& metric) {
  MapStats s;
  const std::vector<double>* v = metric.empty() ? nullptr : &map.metric(metric);
  bool first = true;
  for (std::size_t k = 0; k < map.samples.size(); ++k) {
    const PointStatus st = map.samples[k].status;
    if (st == PointStatus::Infeasible) {
      ++s.infeasible;
      continue;
    }
    if (st == PointStatus::Failed) {
      ++s.failed;
      continue;
    }
    if (!v || !std::isfinite((*v)[k])) {
      ++s.no_value;
      continue;
    }
    const double x = (*v)[k];
    ++s.values;
    if (first || x < s.min) s.min = x;
    if (first || x > s.max) s.max = x;
    first = false;
  }
  return s;
}

ColorScale scale_for(const OrientationMap& map, const std::string& metric, bool auto_range) {
  ColorScale sc = default_scale(metric);
  if (!auto_range && sc.hi > sc.lo) return sc;
  if (metric.empty()) return {0, 1};
  const MapStats st = map_stats(map, metric);
  if (st.values == 0) return {0, 1};
  if (st.max - st.min < 1e-9) return {st.min - 0.05, st.max + 0.05};
  return {st.min, st.max};
}

Rgb value_color(const MapValue& v, const PanelOptions& opt) {
  if (v.status == PointStatus::Infeasible) return kInfeasibleColor;
  if (v.status == PointStatus::Failed) return kFailedColor;
  if (!std::isfinite(v.value)) return opt.metric.empty() ? kFeasibleColor : kFailedColor;
  return opt.scale(v.value);
}

void draw_heatmap_panel(cairo_t* cr, const OrientationMap& map, const MapSampler& sampler, const PanelOptions& opt,
                        double x, double y, double size) {
  const int n = std::max(1, int(std::lround(size)));
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, n, n);
  cairo_surface_flush(img);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  for (int py = 0; py < n; ++py) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + std::size_t(py) * stride);
    const double pitch = 180.0 - (py + 0.5) * 360.0 / n;
    for (int px = 0; px < n; ++px) {
      const double roll = -180.0 + (px + 0.5) * 360.0 / n;
      const Rgb c = value_color(sampler.at_roll_pitch(roll, pitch), opt);
      auto b8 = [](double v) { return std::uint32_t(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
      row[px] = 0xff000000u | (b8(c.r) << 16) | (b8(c.g) << 8) | b8(c.b);
    }
  }
  cairo_surface_mark_dirty(img);
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_scale(cr, size / n, size / n);
  cairo_set_source_surface(cr, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr, 0, 0, n, n);
  cairo_fill(cr);
  cairo_restore(cr);
  cairo_surface_destroy(img);

  // Frame and ticks.
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x + 0.5, y + 0.5, size - 1, size - 1);
  cairo_stroke(cr);
  set_font(cr, opt.font * 0.85);
  const double tick = 5;
  for (int k = 0; k < 5; ++k) {
    const double t = k / 4.0;
    const double tx = std::round(x + t * (size - 1)) + 0.5;
    const double ty = std::round(y + (1 - t) * (size - 1)) + 0.5;
    cairo_move_to(cr, tx, y + size);
    cairo_line_to(cr, tx, y + size + tick);
    cairo_move_to(cr, x, ty);
    cairo_line_to(cr, x - tick, ty);
    cairo_stroke(cr);
    if (opt.tick_labels_x) draw_text(cr, kAngleTicks[k], tx, y + size + tick + opt.font * 0.7, Align::Center);
    if (opt.tick_labels_y) draw_text(cr, kAngleTicks[k], x - tick - 3, ty, Align::Right);
  }
  set_font(cr, opt.font);
  if (opt.axis_label_x) draw_text(cr, "roll \u03c6 (deg)", x + size / 2, y + size + tick + opt.font * 2.0, Align::Center);
  if (opt.axis_label_y) draw_text_vertical(cr, "pitch \u03b8 (deg)", x - tick - opt.font * 4.2, y + size / 2);

  if (opt.minmax_box && !opt.metric.empty()) {
    const MapStats st = map_stats(map, opt.metric);
    std::string l1, l2;
    if (st.values > 0) {
      l1 = fmt::format("max {:.2f}", st.max);
      l2 = fmt::format("min {:.2f}", st.min);
    } else {
      l1 = "no feasible";
      l2 = "orientation";
    }
    const double fs = opt.font * 0.85;
    set_font(cr, fs);
    const double w = std::max(text_width(cr, l1), text_width(cr, l2)) + fs * 0.9;
    const double h = fs * 2.7;
    const double bx = std::round(x + fs * 0.5) + 0.5, by = std::round(y + fs * 0.5) + 0.5;
    cairo_rectangle(cr, bx, by, std::round(w), std::round(h));
    cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_stroke(cr);
    draw_text(cr, l1, bx + fs * 0.45, by + h * 0.30);
    draw_text(cr, l2, bx + fs * 0.45, by + h * 0.72);
  }
}

void draw_colorbar(cairo_t* cr, const ColorScale& scale, const std::string& label, double x, double y, double w,
                   double h, double font) {
  cairo_pattern_t* g = cairo_pattern_create_linear(0, y + h, 0, y);
  for (int k = 0; k <= 40; ++k) {
    const Rgb c = viridis(k / 40.0);
    cairo_pattern_add_color_stop_rgb(g, k / 40.0, c.r, c.g, c.b);
  }
  cairo_rectangle(cr, x, y, w, h);
  cairo_set_source(cr, g);
  cairo_fill(cr);
  cairo_pattern_destroy(g);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, std::round(x) + 0.5, std::round(y) + 0.5, std::round(w) - 1, std::round(h) - 1);
  cairo_stroke(cr);
  // Ticks at multiples of a nice step (at least 5 of them).
  const double span = scale.hi - scale.lo;
  int decimals = 0;
  const std::vector<double> ticks = colorbar_ticks(scale, &decimals);
  set_font(cr, font * 0.85);
  for (double v : ticks) {
    const double ty = std::round(y + h - (v - scale.lo) / span * h) + 0.5;
    cairo_move_to(cr, x + w, ty);
    cairo_line_to(cr, x + w + 4, ty);
    cairo_stroke(cr);
    draw_text(cr, fmt::format("{:.{}f}", v, decimals), x + w + 7, ty);
  }
  set_font(cr, font, true);
  draw_text(cr, label, x + w / 2, y - font, Align::Center);
}

double draw_status_legend(cairo_t* cr, bool infeasible, bool failed, bool feasible, double x, double y, double font) {
  double dy = 0;
  auto item = [&](const Rgb& c, const char* text) {
    const double s = font;
    cairo_rectangle(cr, x + 0.5, std::round(y + dy) + 0.5, s, s);
    set_color(cr, c);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
    set_font(cr, font * 0.85);
    draw_text(cr, text, x + s + 5, y + dy + s / 2);
    dy += s * 1.6;
  };
  if (feasible) item(kFeasibleColor, "feasible");
  if (infeasible) item(kInfeasibleColor, "infeasible");
  if (failed) item(kFailedColor, "solver failed");
  return dy;
}

HeatmapLayout heatmap_layout() { return {}; }

void draw_heatmap_figure(FigureCanvas& canvas, const OrientationMap& map, const std::string& metric,
                         const ColorScale& scale, const std::string& title) {
  const HeatmapLayout L = heatmap_layout();
  cairo_t* cr = canvas.cr();
  const MapSampler sampler(map, metric);
  PanelOptions opt;
  opt.metric = metric;
  opt.scale = scale;
  draw_heatmap_panel(cr, map, sampler, opt, L.plot_x, L.plot_y, L.plot_size);
  cairo_set_source_rgb(cr, 0, 0, 0);
  set_font(cr, 16, true);
  draw_text(cr, title, L.plot_x + L.plot_size / 2.0, 24, Align::Center);
  const MapStats st = map_stats(map, metric);
  double legend_y = L.plot_y + L.plot_size - 10;
  if (!metric.empty()) {
    const double bar_h = L.plot_size * 0.72;
    draw_colorbar(cr, scale, metric_label(metric), L.bar_x, L.plot_y + 22, L.bar_w, bar_h, 13);
    legend_y = L.plot_y + 22 + bar_h + 22;
  } else {
    legend_y = L.plot_y + 10;
  }
  draw_status_legend(cr, st.infeasible > 0, st.failed > 0, metric.empty() && st.no_value > 0, L.bar_x, legend_y, 13);
}

}  // namespace momav::render
