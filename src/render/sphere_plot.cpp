#include "render/sphere_plot.hpp"

#include <algorithm>
#include <cmath>

#include "io/errors.hpp"

namespace momav::render {
using namespace momav::analysis;

SphereProjection parse_projection(const std::string& s, const std::string& option) {
  if (s == "orthographic") return SphereProjection::Orthographic;
  if (s == "equal-area") return SphereProjection::EqualArea;
  throw InputError("", option, "expected orthographic or equal-area, got '" + s + "'");
}

const char* to_string(SphereProjection p) { return p == SphereProjection::Orthographic ? "orthographic" : "equal-area"; }

Eigen::Vector3d sphere_view_gravity(SphereProjection p, bool from_below, double u, double v) {
  const double rho = std::min(1.0, std::hypot(u, v));
  // Screen axes in the body frame and the direction towards the viewer.
  const Eigen::Vector3d right = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d up = from_below ? Eigen::Vector3d(-Eigen::Vector3d::UnitY()) : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d toward = from_below ? Eigen::Vector3d(-Eigen::Vector3d::UnitZ()) : Eigen::Vector3d::UnitZ();
  double s, c;  // sin and cos of the angle from the view axis
  if (p == SphereProjection::Orthographic) {
    s = rho;
    c = std::sqrt(std::max(0.0, 1 - rho * rho));
  } else {
    // Lambert azimuthal equal-area: radius 2 sin(theta/2), the hemisphere's rim (theta = 90 deg) at sqrt(2).
    const double theta = 2 * std::asin(std::min(1.0, rho * std::sqrt(2.0) / 2));
    s = std::sin(theta);
    c = std::cos(theta);
  }
  if (rho < 1e-12) return toward;
  return ((u / rho) * s * right + (v / rho) * s * up + c * toward).normalized();
}

void draw_sphere_views(cairo_t* cr, const MapSampler& sampler, const PanelOptions& opt, SphereProjection p,
                       double cx1, double cx2, double cy, double r) {
  const int n = std::max(2, int(std::lround(2 * r)));
  for (int view = 0; view < 2; ++view) {
    const bool below = view == 0;
    const double cx = below ? cx1 : cx2;
    cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, n, n);
    cairo_surface_flush(img);
    unsigned char* data = cairo_image_surface_get_data(img);
    const int stride = cairo_image_surface_get_stride(img);
    for (int py = 0; py < n; ++py) {
      auto* row = reinterpret_cast<std::uint32_t*>(data + std::size_t(py) * stride);
      const double v = 1 - 2 * (py + 0.5) / n;
      for (int px = 0; px < n; ++px) {
        const double u = 2 * (px + 0.5) / n - 1;
        if (u * u + v * v > 1) {
          row[px] = 0;
          continue;
        }
        const Eigen::Vector3d g = sphere_view_gravity(p, below, u, v);
        const Rgb c = value_color(sampler.interpolated_at_up(-g), opt);
        auto b8 = [](double x) { return std::uint32_t(std::lround(std::clamp(x, 0.0, 1.0) * 255)); };
        row[px] = 0xff000000u | (b8(c.r) << 16) | (b8(c.g) << 8) | b8(c.b);
      }
    }
    cairo_surface_mark_dirty(img);
    cairo_save(cr);
    cairo_translate(cr, cx - r, cy - r);
    cairo_scale(cr, 2 * r / n, 2 * r / n);
    cairo_set_source_surface(cr, img, 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);
    cairo_surface_destroy(img);
    // Rim, cross hairs and axis labels.
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.2);
    cairo_arc(cr, cx, cy, r, 0, 2 * 3.14159265358979);
    cairo_stroke(cr);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.6);
    cairo_set_line_width(cr, 0.8);
    cairo_move_to(cr, cx - r, cy);
    cairo_line_to(cr, cx + r, cy);
    cairo_move_to(cr, cx, cy - r);
    cairo_line_to(cr, cx, cy + r);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    set_font(cr, opt.font * 0.85);
    draw_text(cr, "+x", cx + r + 5, cy);
    draw_text(cr, below ? "\u2212y" : "+y", cx, cy - r - opt.font * 0.7, Align::Center);
    set_font(cr, opt.font);
    draw_text(cr, below ? "seen from body \u2212z (upright half)" : "seen from body +z (inverted half)", cx,
              cy + r + opt.font * 1.5, Align::Center);
  }
}

SphereLayout sphere_layout() { return {}; }

void draw_sphere_figure(FigureCanvas& canvas, const OrientationMap& map, const std::string& metric,
                        const ColorScale& scale, SphereProjection p, const std::string& title) {
  const SphereLayout L = sphere_layout();
  cairo_t* cr = canvas.cr();
  const MapSampler sampler(map, metric);
  PanelOptions opt;
  opt.metric = metric;
  opt.scale = scale;
  draw_sphere_views(cr, sampler, opt, p, L.cx1, L.cx2, L.cy, L.radius);
  cairo_set_source_rgb(cr, 0, 0, 0);
  set_font(cr, 16, true);
  draw_text(cr, title, (L.cx1 + L.cx2) / 2.0, 22, Align::Center);
  set_font(cr, 12);
  draw_text(cr, std::string("gravity direction in the body frame, ") + to_string(p) + " projection",
            (L.cx1 + L.cx2) / 2.0, 42, Align::Center);
  const MapStats st = map_stats(map, metric);
  double legend_y = L.cy - L.radius + 10;
  if (!metric.empty()) {
    const double h = L.radius * 1.4;
    draw_colorbar(cr, scale, metric_label(metric), L.bar_x, L.cy - L.radius + 24, L.bar_w, h, 13);
    legend_y = L.cy - L.radius + 24 + h + 22;
  }
  draw_status_legend(cr, st.infeasible > 0, st.failed > 0, metric.empty() && st.no_value > 0, L.bar_x - 30, legend_y, 13);
}

}  // namespace momav::render
