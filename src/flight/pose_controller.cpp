#include "flight/pose_controller.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/airframe_file.hpp"
#include "io/errors.hpp"
#include "io/text_file.hpp"
#include "io/yaml_keys.hpp"

namespace momav::flight {
using namespace momav::core;

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in;
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;
  const double angle = 2.0 * std::atan2(s, q.w());
  return v * (angle / s);
}

namespace {
PoseControllerGains gains_from(const YAML::Node& pc, const std::string& path) {
  PoseControllerGains g;
  if (!pc || pc.IsNull()) return g;
  if (!pc.IsMap()) throw InputError(path, "pose_controller", "expected a map with orientation and position");
  for (const char* part : {"orientation", "position"})
    if (pc[part] && !pc[part].IsNull() && !pc[part].IsMap())
      throw InputError(path, std::string("pose_controller.") + part, "expected a map of P, I, D and the integral limit");
  // Unknown or non-scalar keys are errors, not ignored: a misspelt gain would
  // otherwise fly with the default (fuzz_pose_controller_gains' complex keys
  // reach this check).
  io::check_yaml_keys(pc,
                      {"orientation", "position", "integral_saturation_s", "integral_min_height_m", "max_force_N",
                       "max_torque_Nm", "acceleration_feedforward"},
                      path, "pose_controller");
  if (pc["orientation"] && pc["orientation"].IsMap())
    io::check_yaml_keys(pc["orientation"], {"P", "I", "D", "integral_limit_Nm"}, path, "pose_controller.orientation");
  if (pc["position"] && pc["position"].IsMap())
    io::check_yaml_keys(pc["position"], {"P", "I", "D", "integral_limit_N"}, path, "pose_controller.position");
  // An absent or empty orientation/position part keeps its defaults.
  // One number: absent keeps the default; otherwise finite and >= 0.
  auto read_number = [&](const YAML::Node& n, const std::string& field, double& into) {
    if (!n) return;
    try {
      into = n.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(path, field, "not a number");
    }
    if (!std::isfinite(into) || into < 0) throw InputError(path, field, "must be a finite number >= 0");
  };
  auto read = [&](const char* part, const char* key, const std::string& field, double& into) {
    const YAML::Node p = pc[part];
    if (!p || p.IsNull()) return;
    read_number(p[key], field, into);
  };
  read("orientation", "P", "pose_controller.orientation.P", g.orientation.P);
  read("orientation", "I", "pose_controller.orientation.I", g.orientation.I);
  read("orientation", "D", "pose_controller.orientation.D", g.orientation.D);
  read("orientation", "integral_limit_Nm", "pose_controller.orientation.integral_limit_Nm",
       g.orientation.integral_limit);
  read("position", "P", "pose_controller.position.P", g.position.P);
  read("position", "I", "pose_controller.position.I", g.position.I);
  read("position", "D", "pose_controller.position.D", g.position.D);
  read("position", "integral_limit_N", "pose_controller.position.integral_limit_N", g.position.integral_limit);
  // Top-level scalars of pose_controller.
  auto read_top = [&](const char* key, const std::string& field, double& into) { read_number(pc[key], field, into); };
  read_top("integral_saturation_s", "pose_controller.integral_saturation_s", g.integral_saturation_s);
  read_top("integral_min_height_m", "pose_controller.integral_min_height_m", g.integral_min_height_m);
  read_top("max_force_N", "pose_controller.max_force_N", g.max_force_N);
  read_top("max_torque_Nm", "pose_controller.max_torque_Nm", g.max_torque_Nm);
  if (const YAML::Node ff = pc["acceleration_feedforward"]) {
    try {
      g.acceleration_feedforward = ff.as<bool>();
    } catch (const YAML::Exception&) {
      throw InputError(path, "pose_controller.acceleration_feedforward", "expected true or false");
    }
  }
  return g;
}

}  // namespace

// Anything yaml-cpp still throws on a strange document is bad input too.
PoseControllerGains parse_pose_controller_section(const YAML::Node& node, const std::string& origin) {
  try {
    return gains_from(node, origin);
  } catch (const YAML::Exception& e) {
    throw InputError(origin, "pose_controller", std::string("unexpected YAML structure: ") + e.what());
  }
}

PoseControllerGains pose_controller_gains(const AirframeFile& file) {
  return parse_pose_controller_section(file.section("pose_controller"), file.origin);
}

PoseControllerGains load_pose_controller_gains(const std::string& path) {
  return parse_pose_controller_gains(io::read_text_file(path, "airframe file"), path);
}

PoseControllerGains parse_pose_controller_gains(const std::string& yaml_text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(origin, "", std::string("cannot read: ") + e.what());
  }
  if (root && !root.IsNull() && !root.IsMap()) throw InputError(origin, "", "expected a YAML map at the top level");
  if (!root || root.IsNull()) return PoseControllerGains{};
  const YAML::Node& doc = root;
  return parse_pose_controller_section(doc["pose_controller"], origin);
}

PoseController::PoseController(const PoseControllerGains& g, double m, double grav) : g_(g), m_(m), grav_(grav) {
  reset();
}

void PoseController::reset() {
  have_prev_ = false;
  v_.setZero();
  w_.setZero();
  int_p_.setZero();
  int_R_.setZero();
  limited_ = false;
  F_ = Eigen::Vector3d(0, 0, m_ * grav_);
  M_.setZero();
}

void PoseController::update(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const PoseTarget& t, double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) dt = 1e-3;
  if (have_prev_) {
    const double alpha = 1.0 - std::exp(-2.0 * M_PI * g_.derivative_cutoff_hz * dt);
    v_ += alpha * ((p - p_prev_) / dt - v_);
    w_ += alpha * (rotation_vector(q * q_prev_.conjugate()) / dt - w_);
  }
  p_prev_ = p;
  q_prev_ = q;
  have_prev_ = true;
  control(p, q, t, dt);
}

void PoseController::update(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const Eigen::Vector3d& v,
                            const Eigen::Vector3d& w, const PoseTarget& t, double dt) {
  if (!(dt > 0) || !std::isfinite(dt)) dt = 1e-3;
  v_ = v;
  w_ = w;
  p_prev_ = p;
  q_prev_ = q;
  have_prev_ = true;
  control(p, q, t, dt);
}

void PoseController::control(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const PoseTarget& t, double dt) {
  const Eigen::Vector3d ep = t.position_m - p;
  const Eigen::Vector3d eR = rotation_vector(t.orientation * q.conjugate());
  // Integrals, each axis' contribution clamped to the integral limit.
  const double lp = g_.position.I > 0 ? g_.position.integral_limit / g_.position.I : 0;
  const double lR = g_.orientation.I > 0 ? g_.orientation.integral_limit / g_.orientation.I : 0;
  if (integral_active_) {
    // Rate limit: from 0 to the limit in no less than integral_saturation_s.
    const double T = g_.integral_saturation_s;
    const double sp = T > 0 ? lp * dt / T : 1e300, sR = T > 0 ? lR * dt / T : 1e300;
    int_p_ = (int_p_ + (ep * dt).cwiseMax(-sp).cwiseMin(sp)).cwiseMax(-lp).cwiseMin(lp);
    int_R_ = (int_R_ + (eR * dt).cwiseMax(-sR).cwiseMin(sR)).cwiseMax(-lR).cwiseMin(lR);
  }

  Eigen::Vector3d f = g_.position.P * ep + g_.position.I * int_p_ + g_.position.D * (t.velocity_m_s - v_);
  M_ = g_.orientation.P * eR + g_.orientation.I * int_R_ + g_.orientation.D * (t.angular_velocity_rad_s - w_);
  Eigen::Vector3d ff, mf;
  feedforward(q, t, ff, mf);
  f += ff;
  M_ += mf;
  // Wrench set-point limits (without the weight; -Z unlimited, for take-off and landing).
  const double fl = g_.max_force_N, tl = g_.max_torque_Nm;
  limited_ = std::abs(f.x()) > fl || std::abs(f.y()) > fl || f.z() > fl || M_.cwiseAbs().maxCoeff() > tl;
  if (limited_) {
    f.x() = std::clamp(f.x(), -fl, fl);
    f.y() = std::clamp(f.y(), -fl, fl);
    f.z() = std::min(f.z(), fl);
    M_ = M_.cwiseMax(-tl).cwiseMin(tl);
  }
  F_ = Eigen::Vector3d(0, 0, m_ * grav_) + f;
}

void PoseController::preview(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const PoseTarget& t,
                             Eigen::Vector3d& force, Eigen::Vector3d& torque) const {
  const Eigen::Vector3d ep = t.position_m - p;
  const Eigen::Vector3d eR = rotation_vector(t.orientation * q.conjugate());
  force = g_.position.P * ep + g_.position.I * int_p_ + g_.position.D * (t.velocity_m_s - v_);
  torque = g_.orientation.P * eR + g_.orientation.I * int_R_ + g_.orientation.D * (t.angular_velocity_rad_s - w_);
  Eigen::Vector3d ff, mf;
  feedforward(q, t, ff, mf);
  force += ff;
  torque += mf;
}

void PoseController::feedforward(const Eigen::Quaterniond& q, const PoseTarget& t, Eigen::Vector3d& force,
                                 Eigen::Vector3d& torque) const {
  force.setZero();
  torque.setZero();
  if (!g_.acceleration_feedforward) return;
  force = m_ * t.acceleration_m_s2;
  // World-frame inertia at the measured orientation: J_w = R J R^T; Euler's
  // equation in the world frame: M = J_w a + w x (J_w w).
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Matrix3d Jw = R * J_.asDiagonal() * R.transpose();
  const Eigen::Vector3d& w = t.angular_velocity_rad_s;
  torque = Jw * t.angular_acceleration_rad_s2 + w.cross(Jw * w);
}

}  // namespace momav::flight
