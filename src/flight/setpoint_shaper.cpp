// The set-point shaper (flight/setpoint_shaper.hpp).
#include "flight/setpoint_shaper.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "core/airframe_file.hpp"
#include "core/rotation.hpp"
#include "flight/pose_controller.hpp"
#include "flight/flight_section.hpp"

namespace momav::flight {
using namespace momav::core;

SetpointShaperConfig parse_setpoint_shaper_section(const YAML::Node& s, const std::string& file) {
  SetpointShaperConfig c;
  read_flight_section(s, file, "flight.setpoint_shaper", c.enabled,
                      {{"max_velocity_m_s", &c.max_velocity_m_s},
                       {"max_acceleration_m_s2", &c.max_acceleration_m_s2},
                       {"max_angular_velocity_rad_s", &c.max_angular_velocity_rad_s},
                       {"max_angular_acceleration_rad_s2", &c.max_angular_acceleration_rad_s2},
                       {"gain_1_s", &c.gain_1_s},
                       {"capture_m", &c.capture_m},
                       {"capture_rad", &c.capture_rad}});
  return c;
}

SetpointShaperConfig setpoint_shaper_config(const AirframeFile& file) {
  const YAML::Node flight = file.section("flight");
  if (!flight || !flight.IsMap()) return SetpointShaperConfig{};
  const YAML::Node& f = flight;
  return parse_setpoint_shaper_section(f["setpoint_shaper"], file.origin);
}

double braking_velocity(double e, double a_max, double k) {
  const double linear = a_max / (k * k);
  const double m = std::abs(e);
  const double v = m <= linear ? k * m : std::sqrt(2.0 * a_max * (m - 0.5 * linear));
  return std::copysign(v, e);
}

namespace {
// The braking curve asks for this share of a_max, so a set-point a tick behind it can still follow it.
constexpr double kBrakingShare = 0.9;
Eigen::Quaterniond exp_rotation(const Eigen::Vector3d& r) {
  const double a = r.norm();
  if (a < 1e-15) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, r / a));
}
Eigen::Vector3d clamp_norm(const Eigen::Vector3d& x, double m) {
  const double n = x.norm();
  return n > m ? Eigen::Vector3d(x * (m / n)) : x;
}
}  // namespace

void SetpointShaper::reset(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  p_ = p;
  v_.setZero();
  a_.setZero();
  q_ = q.normalized();
  w_.setZero();
  alpha_.setZero();
  follow_p_[0] = follow_p_[1] = follow_p_[2] = follow_q_ = false;
}

// The target's next state is reachable within the limits from the shaper's: its velocity within v_max
// and within a_max dt of the shaper's, its position where that velocity change takes it (within
// `position_tol`: a_max dt^2 while following, capture_m when catching up).
bool SetpointShaper::axis_consistent(const Setpoint& t, int i, double dt, double position_tol) const {
  const double vmax = c_.max_velocity_m_s * (1 + 1e-6) + 1e-9;
  const double dv = c_.max_acceleration_m_s2 * dt * (1 + 1e-3) + 1e-9;
  const double vt = t.velocity_m_s[i];
  const double moved = t.position_m[i] - p_[i] - 0.5 * (v_[i] + vt) * dt;
  return std::abs(vt) <= vmax && std::abs(vt - v_[i]) <= dv && std::abs(moved) <= position_tol + 1e-9;
}

bool SetpointShaper::orientation_consistent(const Setpoint& t, double dt, double angle_tol) const {
  const double wmax = c_.max_angular_velocity_rad_s * (1 + 1e-6) + 1e-9;
  const double dw = c_.max_angular_acceleration_rad_s2 * dt * (1 + 1e-3) + 1e-9;
  const Eigen::Quaterniond predicted = exp_rotation(0.5 * (w_ + t.angular_velocity_rad_s) * dt) * q_;
  return t.angular_velocity_rad_s.norm() <= wmax && (t.angular_velocity_rad_s - w_).norm() <= dw &&
         predicted.angularDistance(t.orientation) <= angle_tol + 1e-9;
}

double SetpointShaper::floor_descent_limit(double dt) const {
  if (!std::isfinite(floor_z_)) return std::numeric_limits<double>::infinity();
  const double k = std::min(c_.gain_1_s, 0.5 / dt);
  return braking_velocity(std::max(0.0, p_[2] - floor_z_), kBrakingShare * c_.max_acceleration_m_s2, k);
}

void SetpointShaper::shape_axis(double target, int i, double dt) {
  const double vmax = c_.max_velocity_m_s, amax = c_.max_acceleration_m_s2;
  const double k = std::min(c_.gain_1_s, 0.5 / dt);
  double vdes = std::clamp(braking_velocity(target - p_[i], kBrakingShare * amax, k), -vmax, vmax);
  if (i == 2) vdes = std::max(vdes, -floor_descent_limit(dt));
  const double a = std::clamp((vdes - v_[i]) / dt, -amax, amax);
  const double v1 = v_[i] + a * dt;
  p_[i] += 0.5 * (v_[i] + v1) * dt;
  v_[i] = v1;
  a_[i] = a;
}

void SetpointShaper::shape_orientation(const Eigen::Quaterniond& target, double dt) {
  const double wmax = c_.max_angular_velocity_rad_s, amax = c_.max_angular_acceleration_rad_s2;
  const double k = std::min(c_.gain_1_s, 0.5 / dt);
  const Eigen::Vector3d e = rotation_vector(target * q_.conjugate());  // world frame
  const double m = e.norm();
  Eigen::Vector3d wdes = Eigen::Vector3d::Zero();
  if (m > 1e-15) wdes = e * (std::min(wmax, braking_velocity(m, kBrakingShare * amax, k)) / m);
  const Eigen::Vector3d alpha = clamp_norm((wdes - w_) / dt, amax);
  const Eigen::Vector3d w1 = w_ + alpha * dt;
  q_ = (exp_rotation(0.5 * (w_ + w1) * dt) * q_).normalized();
  w_ = w1;
  alpha_ = alpha;
}

Setpoint SetpointShaper::step(const Setpoint& t, double dt) {
  if (!c_.enabled || !(dt > 0) || !std::isfinite(dt)) {
    p_ = t.position_m;
    v_ = t.velocity_m_s;
    q_ = t.orientation;
    w_ = t.angular_velocity_rad_s;
    return t;
  }
  Setpoint out = t;
  bool shaped = false;
  // The floor: a lower target is held at it (the shaper then brakes onto it), and a descent faster
  // than the one that stops there is shaped instead of followed.
  Setpoint target = t;
  if (target.position_m.z() < floor_z_) {
    target.position_m.z() = floor_z_;
    target.velocity_m_s.z() = std::max(0.0, target.velocity_m_s.z());
    target.acceleration_m_s2.z() = std::max(0.0, target.acceleration_m_s2.z());
  }
  const double descent_limit = floor_descent_limit(dt);
  // Position, per axis: follow the target while it keeps the limits (or catch it when within capture_m),
  // else shape.
  const double amax = c_.max_acceleration_m_s2;
  for (int i = 0; i < 3; ++i) {
    const bool above_floor = i != 2 || target.velocity_m_s.z() >= -descent_limit - 1e-9;
    if (above_floor && axis_consistent(target, i, dt, follow_p_[i] ? amax * dt * dt : c_.capture_m)) {
      a_[i] = follow_p_[i] ? std::clamp(target.acceleration_m_s2[i], -amax, amax)
                           : (target.velocity_m_s[i] - v_[i]) / dt;
      follow_p_[i] = true;
      p_[i] = target.position_m[i];
      v_[i] = target.velocity_m_s[i];
      continue;
    }
    follow_p_[i] = false;
    shaped = true;
    shape_axis(target.position_m[i], i, dt);
  }
  out.position_m = p_;
  out.velocity_m_s = v_;
  out.acceleration_m_s2 = a_;
  // Orientation, the same on the rotation.
  const double alpha_max = c_.max_angular_acceleration_rad_s2;
  if (orientation_consistent(t, dt, follow_q_ ? alpha_max * dt * dt : c_.capture_rad)) {
    alpha_ = follow_q_ ? clamp_norm(t.angular_acceleration_rad_s2, alpha_max)
                       : Eigen::Vector3d((t.angular_velocity_rad_s - w_) / dt);
    follow_q_ = true;
    q_ = t.orientation.normalized();
    w_ = t.angular_velocity_rad_s;
  } else {
    follow_q_ = false;
    shaped = true;
    shape_orientation(t.orientation, dt);
    out.rpy_deg = euler_zyx(q_.toRotationMatrix()) * (180.0 / kPi);
  }
  out.orientation = q_;
  out.angular_velocity_rad_s = w_;
  out.angular_acceleration_rad_s2 = alpha_;
  if (shaped) ++shaped_ticks_;
  return out;
}

}  // namespace momav::flight
