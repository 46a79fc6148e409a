// Line plots and heat maps of parameter sweeps (see sweep_plot.hpp).
#include "render/sweep_plot.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <limits>

#include "io/atomic_file.hpp"
#include "render/color_scale.hpp"
#include "render/heatmap_plot.hpp"

namespace momav::render {
namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  void finish() {
    if (!(hi >= lo)) lo = 0, hi = 1;
    if (hi - lo < 1e-12) lo -= 0.05, hi += 0.05;
  }
};

double nice_step(double span) {
  const double raw = span / 5;
  const double p10 = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * p10 >= raw * 0.99) return m * p10;
  return p10 * 10;
}

std::string tick(double v, double step) {
  const int dec = std::max(0, int(std::ceil(-std::log10(step) - 1e-9)));
  return fmt::format("{:.{}f}", std::abs(v) < 1e-12 * step ? 0.0 : v, dec);
}

void axes_ticks(cairo_t* cr, const Range& rx, const Range& ry, double px, double py, double w, double h) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, px + 0.5, py + 0.5, w, h);
  cairo_stroke(cr);
  set_font(cr, 12);
  const double sx = nice_step(rx.hi - rx.lo), sy = nice_step(ry.hi - ry.lo);
  for (double v = std::ceil(rx.lo / sx - 1e-9) * sx; v <= rx.hi + 1e-9 * sx; v += sx) {
    const double X = px + (v - rx.lo) / (rx.hi - rx.lo) * w;
    cairo_move_to(cr, X, py + h);
    cairo_line_to(cr, X, py + h + 5);
    cairo_stroke(cr);
    draw_text(cr, tick(v, sx), X, py + h + 16, Align::Center);
  }
  for (double v = std::ceil(ry.lo / sy - 1e-9) * sy; v <= ry.hi + 1e-9 * sy; v += sy) {
    const double Y = py + h - (v - ry.lo) / (ry.hi - ry.lo) * h;
    cairo_move_to(cr, px - 5, Y);
    cairo_line_to(cr, px, Y);
    cairo_stroke(cr);
    draw_text(cr, tick(v, sy), px - 8, Y, Align::Right);
  }
}

void ensure_parent(const std::string& path) {
  if (auto dir = std::filesystem::path(path).parent_path(); !dir.empty()) io::ensure_directory(dir.string());
}

}  // namespace

void write_sweep_line_plot(const std::string& path, FigureFormat format, const std::string& title,
                           const std::string& x_label, const std::string& y_label, const std::vector<double>& x,
                           const std::vector<SweepSeries>& series) {
  ensure_parent(path);
  const int W = 720, H = 480, px = 80, py = 50, pw = 600, ph = 360;
  FigureCanvas canvas(path, format, W, H);
  cairo_t* cr = canvas.cr();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  Range rx, ry;
  for (double v : x) rx.add(v);
  for (const auto& s : series)
    for (double v : s.y) ry.add(v);
  rx.finish();
  ry.finish();
  const double pad = 0.05 * (ry.hi - ry.lo);
  ry.lo -= pad, ry.hi += pad;
  axes_ticks(cr, rx, ry, px, py, pw, ph);
  const Rgb colors[] = {{0.27, 0.00, 0.33}, {0.13, 0.57, 0.55}, {0.99, 0.60, 0.10}, {0.80, 0.10, 0.20}};
  for (std::size_t k = 0; k < series.size(); ++k) {
    set_color(cr, colors[k % 4]);
    cairo_set_line_width(cr, 2);
    bool pen = false;
    for (std::size_t i = 0; i < x.size() && i < series[k].y.size(); ++i) {
      const double v = series[k].y[i];
      if (!std::isfinite(v)) {
        pen = false;
        continue;
      }
      const double X = px + (x[i] - rx.lo) / (rx.hi - rx.lo) * pw, Y = py + ph - (v - ry.lo) / (ry.hi - ry.lo) * ph;
      if (pen) cairo_line_to(cr, X, Y);
      else cairo_move_to(cr, X, Y);
      pen = true;
      if (x.size() == 1) cairo_arc(cr, X, Y, 3, 0, 2 * 3.14159265358979);
    }
    cairo_stroke(cr);
    set_font(cr, 12);
    cairo_rectangle(cr, px + pw - 150, py + 12 + 18 * double(k) - 5, 14, 10);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, series[k].label, px + pw - 130, py + 12 + 18 * double(k));
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  set_font(cr, 15, true);
  draw_text(cr, title, W / 2.0, 24, Align::Center);
  set_font(cr, 13);
  draw_text(cr, x_label, px + pw / 2.0, py + ph + 38, Align::Center);
  draw_text_vertical(cr, y_label, 22, py + ph / 2.0);
  canvas.commit();
}

void write_sweep_heatmap(const std::string& path, FigureFormat format, const std::string& title,
                         const std::string& x_label, const std::string& y_label, const std::string& z_label,
                         const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z) {
  ensure_parent(path);
  const int W = 640, H = 520, px = 80, py = 50, pw = 420, ph = 400;
  FigureCanvas canvas(path, format, W, H);
  cairo_t* cr = canvas.cr();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  Range rz;
  for (double v : z) rz.add(v);
  rz.finish();
  const ColorScale scale{rz.lo, rz.hi};
  const std::size_t nx = x.size(), ny = y.size();
  // Cells centred on the values.
  auto edge = [](const std::vector<double>& v, std::size_t i, bool upper) {
    const double h = v.size() > 1 ? (v.back() - v.front()) / double(v.size() - 1) : 1.0;
    return v[i] + (upper ? 0.5 : -0.5) * h;
  };
  Range rx, ry;
  rx.lo = edge(x, 0, false), rx.hi = edge(x, nx - 1, true);
  ry.lo = edge(y, 0, false), ry.hi = edge(y, ny - 1, true);
  std::size_t best = 0;
  double bestv = -std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < ny; ++r)
    for (std::size_t c = 0; c < nx; ++c) {
      const double v = z[r * nx + c];
      const double x0 = px + (edge(x, c, false) - rx.lo) / (rx.hi - rx.lo) * pw;
      const double x1 = px + (edge(x, c, true) - rx.lo) / (rx.hi - rx.lo) * pw;
      const double y0 = py + ph - (edge(y, r, true) - ry.lo) / (ry.hi - ry.lo) * ph;
      const double y1 = py + ph - (edge(y, r, false) - ry.lo) / (ry.hi - ry.lo) * ph;
      set_color(cr, std::isfinite(v) ? scale(v) : kFailedColor);
      cairo_rectangle(cr, x0, y0, x1 - x0 + 0.5, y1 - y0 + 0.5);
      cairo_fill(cr);
      if (std::isfinite(v) && v > bestv) bestv = v, best = r * nx + c;
    }
  if (std::isfinite(bestv)) {
    const std::size_t r = best / nx, c = best % nx;
    const double x0 = px + (edge(x, c, false) - rx.lo) / (rx.hi - rx.lo) * pw;
    const double x1 = px + (edge(x, c, true) - rx.lo) / (rx.hi - rx.lo) * pw;
    const double y0 = py + ph - (edge(y, r, true) - ry.lo) / (ry.hi - ry.lo) * ph;
    const double y1 = py + ph - (edge(y, r, false) - ry.lo) / (ry.hi - ry.lo) * ph;
    cairo_set_source_rgb(cr, 1, 0.2, 0.2);
    cairo_set_line_width(cr, 2);
    cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
    cairo_stroke(cr);
  }
  axes_ticks(cr, rx, ry, px, py, pw, ph);
  draw_colorbar(cr, scale, metric_label(z_label), px + pw + 30, py + 20, 20, ph - 40, 13);
  cairo_set_source_rgb(cr, 0, 0, 0);
  set_font(cr, 15, true);
  draw_text(cr, title, W / 2.0, 24, Align::Center);
  set_font(cr, 12);
  if (std::isfinite(bestv))
    draw_text(cr, fmt::format("best {:.4f} at ({:.4g}, {:.4g})", bestv, x[best % nx], y[best / nx]), px, py + ph + 50);
  set_font(cr, 13);
  draw_text(cr, x_label, px + pw / 2.0, py + ph + 32, Align::Center);
  draw_text_vertical(cr, y_label, 22, py + ph / 2.0);
  canvas.commit();
}

}  // namespace momav::render
