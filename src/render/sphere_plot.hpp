#pragma once
// Sphere views of a map: the value at each gravity direction in the body
// frame (hover depends on nothing else), as two discs - the half seen from
// body -z (gravity along -z at the centre: upright hover) and the half seen
// from body +z (upside down) - in an orthographic or a Lambert equal-area
// azimuthal projection. Unlike the roll/pitch square, each orientation class
// appears once, and equal-area discs show how much of the sphere a region covers.
#include <Eigen/Core>
#include <string>

#include "render/figure_canvas.hpp"
#include "render/heatmap_plot.hpp"

namespace momav::render {

enum class SphereProjection { Orthographic, EqualArea };
SphereProjection parse_projection(const std::string& s, const std::string& option = "--projection");
const char* to_string(SphereProjection p);

// Gravity direction (unit, body frame) shown at disc coordinates (u right, v up),
// u^2 + v^2 <= 1 inside the disc; from_below: the view from body -z.
// View from -z: screen right = body +x, screen up = body -y; from +z: right +x, up +y.
Eigen::Vector3d sphere_view_gravity(SphereProjection p, bool from_below, double u, double v);

// The two discs of radius r, centred at (cx1, cy) (from -z) and (cx2, cy) (from +z).
void draw_sphere_views(cairo_t* cr, const MapSampler& sampler, const PanelOptions& opt, SphereProjection p,
                       double cx1, double cx2, double cy, double r);

struct SphereLayout {
  int width = 960, height = 470;
  int radius = 185, cx1 = 215, cx2 = 640, cy = 250;
  int bar_x = 870, bar_w = 20;
};
SphereLayout sphere_layout();
void draw_sphere_figure(FigureCanvas& canvas, const analysis::OrientationMap& map, const std::string& metric,
                        const ColorScale& scale, SphereProjection p, const std::string& title);

}  // namespace momav::render
