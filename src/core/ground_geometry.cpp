// Where the airframe can touch the ground (core/ground_geometry.hpp).
#include "core/ground_geometry.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <fmt/format.h>

#include "core/airframe_file.hpp"
#include "io/errors.hpp"

namespace momav::core {
namespace {

double number(const YAML::Node& n, const std::string& file, const std::string& field) {
  double x;
  try {
    x = n.as<double>();
  } catch (const YAML::Exception&) {
    throw InputError(file, field, "not a number");
  }
  if (!std::isfinite(x)) throw InputError(file, field, "not finite");
  return x;
}

std::vector<Eigen::Vector3d> points(const YAML::Node& list, const std::string& file, const std::string& field,
                                    std::size_t min_n, std::size_t max_n, const char* what) {
  if (!list || !list.IsSequence() || list.size() < min_n || list.size() > max_n)
    throw InputError(file, field, fmt::format("expected a list of {} to {} {} [x, y, z]", min_n, max_n, what));
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string f = fmt::format("{}[{}]", field, i);
    if (!list[i].IsSequence() || list[i].size() != 3) throw InputError(file, f, "expected [x, y, z]");
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = number(list[i][k], file, f);
    if (v.norm() > 5) throw InputError(file, f, "more than 5 m from the body origin");
    out.push_back(v);
  }
  return out;
}

// Convex hull (counter-clockwise) of the legs' tips seen along body z.
std::vector<Eigen::Vector2d> support_polygon(const GroundGeometry& g) {
  std::vector<Eigen::Vector2d> p;
  for (const auto& r : g.legs_m) p.emplace_back(r.x(), r.y());
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // Andrew's monotone chain
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// Signed distances of q from the polygon's edges (positive inside); the smallest.
double inside_margin(const std::vector<Eigen::Vector2d>& h, const Eigen::Vector2d& q) {
  if (h.size() < 3) return -1;
  double m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < h.size(); ++i) {
    const Eigen::Vector2d a = h[i], b = h[(i + 1) % h.size()];
    const Eigen::Vector2d e = (b - a).normalized();
    m = std::min(m, e.x() * (q - a).y() - e.y() * (q - a).x());
  }
  return m;
}

}  // namespace

std::optional<GroundGeometry> parse_ground_geometry(const YAML::Node& s, const std::string& file) {
  if (!s) return std::nullopt;
  if (!s.IsMap()) throw InputError(file, "ground_contact", "expected a map");
  GroundGeometry g;
  g.legs_m = points(s["legs_m"], file, "ground_contact.legs_m", 3, 16, "leg tips");
  if (s["propeller_radius_m"]) {
    g.propeller_radius_m = number(s["propeller_radius_m"], file, "ground_contact.propeller_radius_m");
    if (g.propeller_radius_m < 0 || g.propeller_radius_m > 2)
      throw InputError(file, "ground_contact.propeller_radius_m", "must be from 0 to 2 (m)");
  }
  if (s["hull_m"]) g.hull_m = points(s["hull_m"], file, "ground_contact.hull_m", 1, 16, "hull points");
  return g;
}

std::optional<GroundGeometry> ground_geometry(const AirframeFile& file) {
  return parse_ground_geometry(file.section("ground_contact"), file.origin);
}

double leg_rest_depth_m(const GroundGeometry& g) {
  double z = 0;
  for (const auto& r : g.legs_m) z = std::min(z, r.z());
  return -z;
}

bool stands_on_legs(const GroundGeometry& g, const Eigen::Vector3d& up_b) {
  const double h = leg_rest_depth_m(g);
  if (!(up_b.z() > 1e-9) || !(h > 0)) return false;
  // The vertical through the origin, downwards along -up_b, meets z = -h at -up_b * h / up_b.z.
  const Eigen::Vector2d q = -h / up_b.z() * Eigen::Vector2d(up_b.x(), up_b.y());
  return inside_margin(support_polygon(g), q) > 0;
}

double tip_over_angle_rad(const GroundGeometry& g) {
  const double h = leg_rest_depth_m(g);
  const double d = inside_margin(support_polygon(g), Eigen::Vector2d::Zero());
  if (!(d > 0) || !(h > 0)) return 0;
  return std::atan2(d, h);
}

double frame_reach_m(const GroundGeometry& g, const Airframe& af) {
  double r = 0;
  for (const auto& p : g.legs_m) r = std::max(r, p.norm());
  for (const auto& p : g.hull_m) r = std::max(r, p.norm());
  for (const Arm& a : af.arms) r = std::max(r, a.position_m.norm() + g.propeller_radius_m);
  return r;
}

}  // namespace momav::core
