#include "plant/ground_contact.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "core/airframe_file.hpp"
#include "io/errors.hpp"
#include "io/yaml_keys.hpp"
#include "io/text_file.hpp"

namespace momav::plant {
using namespace momav::core;

std::optional<GroundContactParams> parse_ground_contact_section(const YAML::Node& g, const std::string& file) {
  if (!g) return std::nullopt;
  if (!g.IsMap()) throw InputError(file, "ground_contact", "expected a map");
  io::check_yaml_keys(g, {"legs_m", "stiffness_N_m", "damping_N_s_m", "friction"}, file, "ground_contact");
  GroundContactParams p;
  auto number = [&](const YAML::Node& n, const std::string& f) {
    double x;
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(file, f, "not a number");
    }
    if (!std::isfinite(x)) throw InputError(file, f, "not finite");
    return x;
  };
  const YAML::Node legs = g["legs_m"];
  if (!legs || !legs.IsSequence() || legs.size() < 3 || legs.size() > 16)
    throw InputError(file, "ground_contact.legs_m", "expected a list of 3 to 16 leg tips [x, y, z]");
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const std::string f = fmt::format("ground_contact.legs_m[{}]", i);
    if (!legs[i].IsSequence() || legs[i].size() != 3) throw InputError(file, f, "expected [x, y, z]");
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = number(legs[i][k], f);
    if (v.norm() > 5) throw InputError(file, f, "more than 5 m from the body origin");
    p.legs_m.push_back(v);
  }
  auto positive = [&](const char* key, double& into, bool allow_zero) {
    if (!g[key]) return;
    const double x = number(g[key], std::string("ground_contact.") + key);
    if (x < 0 || (!allow_zero && x == 0)) throw InputError(file, std::string("ground_contact.") + key, "must be > 0");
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

GroundContact::GroundContact(const GroundContactParams& p, double m, double g) : p_(p) {
  double zmin = 0;
  for (const auto& r : p_.legs_m) zmin = std::min(zmin, r.z());
  ground_z_ = zmin + m * g / (double(p_.legs_m.size()) * p_.stiffness_N_m);  // tips sink in by m g / (n k)
}

void GroundContact::add_wrench(const RigidBodyState& s, double t, Eigen::Vector3d& f_b, Eigen::Vector3d& m_b) {
  const Eigen::Matrix3d R = s.orientation.toRotationMatrix();
  const Eigen::Vector3d w_world = R * s.angular_velocity_body_rad_s;
  // Friction as a stick-slip spring at each tip's anchor (tangential stiffness k, damping c / 2),
  // limited to mu F_n: it holds still below that and slides at mu F_n above.
  const double kt = p_.stiffness_N_m, ct = 0.5 * p_.damping_N_s_m;
  int n = 0;
  for (std::size_t i = 0; i < p_.legs_m.size(); ++i) {
    const Eigen::Vector3d rw = R * p_.legs_m[i];
    const Eigen::Vector3d tip = s.position_m + rw;
    const double d = ground_z_ - tip.z();
    if (d <= 0) {
      touching_[i] = false;
      continue;
    }
    ++n;
    const Eigen::Vector2d xy(tip.x(), tip.y());
    if (!touching_[i]) anchor_[i] = xy;
    touching_[i] = true;
    const Eigen::Vector3d v = s.velocity_m_s + w_world.cross(rw);
    const double fn = std::max(0.0, p_.stiffness_N_m * d - p_.damping_N_s_m * v.z());
    Eigen::Vector2d ft = -kt * (xy - anchor_[i]) - ct * Eigen::Vector2d(v.x(), v.y());
    const double fmax = p_.friction * fn;
    if (ft.norm() > fmax) {
      ft *= fmax / ft.norm();
      anchor_[i] = xy + ft / kt;  // slide: the anchor follows
    }
    const Eigen::Vector3d fb = R.transpose() * Eigen::Vector3d(ft.x(), ft.y(), fn);
    f_b += fb;
    m_b += p_.legs_m[i].cross(fb);
  }
  if (in_contact_ >= 0 && (n > 0) != (in_contact_ > 0) && n_events_ < kMaxEvents)
    events_[std::size_t(n_events_++)] = {t, n > 0, s.velocity_m_s.z()};
  in_contact_ = n;
}

}  // namespace momav::plant
