#include "plant/ground_contact.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "core/airframe.hpp"
#include "core/airframe_file.hpp"
#include "core/ground_geometry.hpp"
#include "io/errors.hpp"
#include "io/yaml_keys.hpp"
#include "io/text_file.hpp"

namespace momav::plant {
using namespace momav::core;

std::optional<GroundContactParams> parse_ground_contact_section(const YAML::Node& g, const std::string& file) {
  if (!g) return std::nullopt;
  if (!g.IsMap()) throw InputError(file, "ground_contact", "expected a map");
  io::check_yaml_keys(g, {"legs_m", "propeller_radius_m", "hull_m", "stiffness_N_m", "damping_N_s_m", "friction"},
                      file, "ground_contact");
  const GroundGeometry geo = *parse_ground_geometry(g, file);
  GroundContactParams p;
  p.legs_m = geo.legs_m;
  p.propeller_radius_m = geo.propeller_radius_m;
  p.hull_m = geo.hull_m;
  auto positive = [&](const char* key, double& into, bool allow_zero) {
    if (!g[key]) return;
    const std::string f = std::string("ground_contact.") + key;
    double x;
    try {
      x = g[key].as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(file, f, "not a number");
    }
    if (!std::isfinite(x)) throw InputError(file, f, "not finite");
    if (x < 0 || (!allow_zero && x == 0)) throw InputError(file, f, "must be > 0");
    into = x;
  };
  positive("stiffness_N_m", p.stiffness_N_m, false);
  positive("damping_N_s_m", p.damping_N_s_m, true);
  positive("friction", p.friction, true);
  return p;
}

std::optional<GroundContactParams> parse_ground_contact(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) return std::nullopt;
  const YAML::Node& doc = root;
  return parse_ground_contact_section(doc["ground_contact"], file);
}

std::optional<GroundContactParams> ground_contact(const AirframeFile& file) {
  return parse_ground_contact_section(file.section("ground_contact"), file.origin);
}

std::optional<GroundContactParams> load_ground_contact(const std::string& path) {
  const std::string text = io::read_text_file(path, "airframe file");
  return parse_ground_contact(text, path);
}

const char* to_string(ContactPart p) {
  switch (p) {
    case ContactPart::Leg: return "leg";
    case ContactPart::Hull: return "hull";
    case ContactPart::Motor: return "motor";
    case ContactPart::Propeller: return "propeller";
  }
  return "?";
}

void GroundContact::add_point(const Eigen::Vector3d& r, ContactPart part, int index) {
  if (n_points_ >= kMaxPoints) return;
  points_[std::size_t(n_points_++)] = {r, part, index};
}

GroundContact::GroundContact(const GroundContactParams& p, double m, double g) : p_(p) {
  double zmin = 0;
  for (const auto& r : p_.legs_m) zmin = std::min(zmin, r.z());
  ground_z_ = zmin + m * g / (double(p_.legs_m.size()) * p_.stiffness_N_m);  // tips sink in by m g / (n k)
  for (std::size_t i = 0; i < p_.legs_m.size(); ++i) add_point(p_.legs_m[i], ContactPart::Leg, int(i));
  for (std::size_t i = 0; i < p_.hull_m.size(); ++i) add_point(p_.hull_m[i], ContactPart::Hull, int(i));
}

GroundContact::GroundContact(const GroundContactParams& p, const Airframe& af)
    : GroundContact(p, af.mass_kg.value_or(0.0), af.gravity_m_s2) {
  const int n = std::min(af.arm_count(), 12);
  for (int i = 0; i < n; ++i) {
    const Arm& a = af.arms[std::size_t(i)];
    add_point(a.position_m, ContactPart::Motor, i);
    prop_normal_[std::size_t(i)] = a.thrust_at_angle(0.0);
    if (p_.propeller_radius_m > 0) add_point(a.position_m, ContactPart::Propeller, i);
  }
}

void GroundContact::set_propeller_normal(int arm, const Eigen::Vector3d& n_b) {
  if (arm >= 0 && arm < 12 && n_b.norm() > 1e-9) prop_normal_[std::size_t(arm)] = n_b.normalized();
}

void GroundContact::add_wrench(const RigidBodyState& s, double t, Eigen::Vector3d& f_b, Eigen::Vector3d& m_b) {
  const Eigen::Matrix3d R = s.orientation.toRotationMatrix();
  const Eigen::Vector3d w_world = R * s.angular_velocity_body_rad_s;
  const Eigen::Vector3d down_b = R.transpose() * Eigen::Vector3d(0, 0, -1);
  // Friction as a stick-slip spring at each point's anchor (tangential stiffness k, damping c / 2),
  // limited to mu F_n: it holds still below that and slides at mu F_n above.
  const double kt = p_.stiffness_N_m, ct = 0.5 * p_.damping_N_s_m;
  int n = 0, legs = 0;
  for (int i = 0; i < n_points_; ++i) {
    const Point& pt = points_[std::size_t(i)];
    Eigen::Vector3d r = pt.r_b;
    if (pt.part == ContactPart::Propeller) {
      // The disc's lowest point: from the motor along the downward direction within the disc's plane.
      const Eigen::Vector3d& nrm = prop_normal_[std::size_t(pt.index)];
      const Eigen::Vector3d in_plane = down_b - down_b.dot(nrm) * nrm;
      if (in_plane.norm() > 1e-9) r += p_.propeller_radius_m * in_plane.normalized();
    }
    const Eigen::Vector3d rw = R * r;
    const Eigen::Vector3d tip = s.position_m + rw;
    const double d = ground_z_ - tip.z();
    if (d <= 0) {
      touching_[std::size_t(i)] = false;
      continue;
    }
    ++n;
    const Eigen::Vector3d v = s.velocity_m_s + w_world.cross(rw);
    if (pt.part == ContactPart::Leg) ++legs;
    const Eigen::Vector2d xy(tip.x(), tip.y());
    if (!touching_[std::size_t(i)]) {
      anchor_[std::size_t(i)] = xy;
      if (pt.part != ContactPart::Leg) {
        if (n_frame_ < kMaxEvents) frame_events_[std::size_t(n_frame_)] = {t, pt.part, pt.index, v.z()};
        ++n_frame_;
      }
    }
    touching_[std::size_t(i)] = true;
    const double fn = std::max(0.0, p_.stiffness_N_m * d - p_.damping_N_s_m * v.z());
    Eigen::Vector2d ft = -kt * (xy - anchor_[std::size_t(i)]) - ct * Eigen::Vector2d(v.x(), v.y());
    const double fmax = p_.friction * fn;
    if (ft.norm() > fmax) {
      ft *= fmax / ft.norm();
      anchor_[std::size_t(i)] = xy + ft / kt;  // slide: the anchor follows
    }
    const Eigen::Vector3d fb = R.transpose() * Eigen::Vector3d(ft.x(), ft.y(), fn);
    f_b += fb;
    m_b += r.cross(fb);
  }
  if (in_contact_ >= 0 && (n > 0) != (in_contact_ > 0) && n_events_ < kMaxEvents)
    events_[std::size_t(n_events_++)] = {t, n > 0, s.velocity_m_s.z()};
  in_contact_ = n;
  legs_in_contact_ = legs;
}

}  // namespace momav::plant
