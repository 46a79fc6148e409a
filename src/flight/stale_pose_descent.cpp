// The stale-pose failsafe's open-loop descent (flight/stale_pose_descent.hpp).
#include "flight/stale_pose_descent.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "core/airframe_file.hpp"
#include "flight/flight_section.hpp"

namespace momav::flight {
using namespace momav::core;

StalePoseConfig parse_stale_pose_section(const YAML::Node& s, const std::string& file) {
  StalePoseConfig c;
  read_flight_section(s, file, "flight.stale_pose", c.enabled,
                      {{"descent_rate_m_s", &c.descent_rate_m_s},
                       {"max_acceleration_m_s2", &c.max_acceleration_m_s2},
                       {"ground_press_m_s2", &c.ground_press_m_s2},
                       {"ground_hold_s", &c.ground_hold_s},
                       {"max_descent_s", &c.max_descent_s},
                       {"trim_time_constant_s", &c.trim_time_constant_s},
                       {"angular_deceleration_rad_s2", &c.angular_deceleration_rad_s2},
                       {"torque_lag_s", &c.torque_lag_s},
                       {"max_angular_velocity_rad_s", &c.max_angular_velocity_rad_s},
                       {"coast_after_s", &c.coast_after_s},
                       {"thrust_increment_gain", &c.thrust_increment_gain}});
  return c;
}

StalePoseConfig stale_pose_config(const AirframeFile& file) {
  const YAML::Node flight = file.section("flight");
  if (!flight || !flight.IsMap()) return StalePoseConfig{};
  const YAML::Node& f = flight;
  return parse_stale_pose_section(f["stale_pose"], file.origin);
}

namespace {
// exp of a world-frame rotation vector r, as a quaternion (left-multiplied: q <- exp(r) q).
Eigen::Quaterniond rotation_quaternion(const Eigen::Vector3d& r) {
  const double a = r.norm();
  if (a < 1e-12) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, r / a));
}
}  // namespace

void carry_forward(Eigen::Vector3d& p, Eigen::Quaterniond& q, const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                   double age_s) {
  const double age = std::isfinite(age_s) ? std::clamp(age_s, 0.0, 1.0) : 0.0;
  if (v.allFinite()) p += v * age;
  if (w.allFinite()) q = (rotation_quaternion(w * age) * q.normalized()).normalized();
}

StalePoseDescent::StalePoseDescent(const StalePoseConfig& c, double m, double g, const Eigen::Vector3d& inertia)
    : c_(c), m_(m), g_(g), J_(inertia.allFinite() ? Eigen::Vector3d(inertia.cwiseMax(0.0)) : Eigen::Vector3d::Zero()) {
  reset();
}

void StalePoseDescent::reset() {
  F_lp_ = Eigen::Vector3d(0, 0, m_ * g_);
  M_lp_.setZero();
  v_lp_.setZero();
  h_lp_.setZero();
  v_last_.setZero();
  h_last_.setZero();
  M_last_.setZero();
  F_trim_ = F_lp_;
  M_trim_.setZero();
  observed_ = false;
  active_ = false;
}

void StalePoseDescent::observe(const Eigen::Vector3d& F, const Eigen::Vector3d& M, const Eigen::Vector3d& v,
                               const Eigen::Vector3d& w, const Eigen::Quaterniond& q, double dt) {
  if (!F.allFinite() || !M.allFinite() || !v.allFinite() || !w.allFinite() || !q.coeffs().allFinite() || !(dt > 0))
    return;
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const Eigen::Vector3d h = R * J_.asDiagonal() * R.transpose() * w;
  if (!observed_) {  // the momenta's low-passes start where they are (no step at the first tick)
    v_lp_ = v;
    h_lp_ = h;
    observed_ = true;
  }
  const double k = 1.0 - std::exp(-dt / c_.trim_time_constant_s);
  F_lp_ += k * (F - F_lp_);
  M_lp_ += k * (M - M_lp_);
  v_lp_ += k * (v - v_lp_);
  h_lp_ += k * (h - h_lp_);
  v_last_ = v;
  h_last_ = h;
  M_last_ = M;
}

void StalePoseDescent::hold(double now, const Eigen::Vector3d& p, const Eigen::Vector3d& v, const Eigen::Quaterniond& q,
                            const Eigen::Vector3d& w, double age_s) {
  active_ = true;
  descending_ = false;
  // Trim: the low-passed command less the part of it that accelerated the drone. The low-pass of
  // the acceleration is the derivative of the low-passed velocity, (v - v_lp) / tau (the same for
  // the angular momentum), and a change of command moves the drone thrust_increment_gain times as much.
  const double kg = 1.0 / (c_.trim_time_constant_s * c_.thrust_increment_gain);
  F_trim_ = F_lp_ - m_ * kg * (v_last_ - v_lp_);
  M_trim_ = M_lp_ - kg * (h_last_ - h_lp_);
  t_ = now;
  t0_ = now;
  touchdown_t_ = -1;
  // The last estimate's velocities, at most what the drone flies (a wild estimate must not throw it).
  v_ = v.allFinite() ? Eigen::Vector3d(v.cwiseMax(-2.0).cwiseMin(2.0)) : Eigen::Vector3d::Zero();
  w_.setZero();
  if (J_.minCoeff() > 0 && w.allFinite()) {
    w_ = w;
    const double n = w_.norm();
    if (n > c_.max_angular_velocity_rad_s) w_ *= c_.max_angular_velocity_rad_s / n;
  }
  // From the last estimate to now at constant velocities.
  p_ = p;
  q_ = q;
  carry_forward(p_, q_, v_, w_, age_s);
  brake_axis_.setZero();
  brake_left_rad_s_ = 0;
  // The last command's torque beyond the trim is still being delivered (torque_lag_s): the angular
  // acceleration it gives decays from gain J_w^-1 (M_last - M_trim).
  alpha_brake_.setZero();
  alpha_carry_.setZero();
  if (J_.minCoeff() > 0 && observed_) {
    const Eigen::Matrix3d R = q_.toRotationMatrix();
    const Eigen::Matrix3d Jw_inv = R * J_.cwiseInverse().asDiagonal() * R.transpose();
    alpha_carry_ = c_.thrust_increment_gain * Jw_inv * (M_last_ - M_trim_);
    if (!alpha_carry_.allFinite()) alpha_carry_.setZero();
  }
}

void StalePoseDescent::descend(double now, double ground_z) {
  if (!active_) return;
  descending_ = true;
  t0_ = now;
  ground_z_ = ground_z;
  touchdown_t_ = -1;
  // Braking plan: the change that cancels the angular velocity the drone will have once the last
  // command's torque is delivered (w_ + alpha_carry torque_lag_s), at most angular_deceleration_rad_s2.
  const Eigen::Vector3d w_end = w_ + alpha_carry_ * c_.torque_lag_s;
  const double n = w_end.norm();
  brake_axis_ = n > 0 ? Eigen::Vector3d(w_end / n) : Eigen::Vector3d::Zero();
  brake_left_rad_s_ = n;
}

void StalePoseDescent::begin(double now, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                             const Eigen::Quaterniond& q, const Eigen::Vector3d& w, double age_s, double ground_z) {
  hold(now, p, v, q, w, age_s);
  descend(now, ground_z);
}

void StalePoseDescent::rotation_step(double dt, Eigen::Vector3d& M_brake) {
  M_brake.setZero();
  if (w_.squaredNorm() == 0 && alpha_brake_.squaredNorm() == 0 && alpha_carry_.squaredNorm() == 0) return;
  // Commanded angular acceleration (world): -alpha along the brake axis until the whole change is commanded.
  const double a = std::min(c_.angular_deceleration_rad_s2, brake_left_rad_s_ / dt);
  brake_left_rad_s_ = std::max(0.0, brake_left_rad_s_ - a * dt);
  const Eigen::Vector3d alpha_cmd = -a * brake_axis_;
  // Euler's equation in the world frame at the predicted attitude: M = J_w alpha + w x (J_w w).
  const Eigen::Matrix3d R = q_.toRotationMatrix();
  const Eigen::Matrix3d Jw = R * J_.asDiagonal() * R.transpose();
  M_brake = Jw * alpha_cmd + w_.cross(Jw * w_);
  // The actuators deliver a torque change with a first-order lag (torque_lag_s): the braking's
  // rises, the last closed-loop command's decays.
  const double decay = std::exp(-dt / c_.torque_lag_s);
  alpha_brake_ += (1.0 - decay) * (alpha_cmd - alpha_brake_);
  alpha_carry_ *= decay;
  const Eigen::Vector3d w_next = w_ + (alpha_brake_ + alpha_carry_) * dt;
  // Midpoint rotation: exact while the angular velocity changes linearly about a fixed world axis.
  q_ = (rotation_quaternion(0.5 * (w_ + w_next) * dt) * q_).normalized();
  w_ = w_next;
  // Braked: at rest once the whole change is delivered.
  const double rest = 1e-6 / c_.torque_lag_s;
  if (descending_ && brake_left_rad_s_ <= 0 && alpha_brake_.norm() < rest && alpha_carry_.norm() < rest) {
    alpha_brake_.setZero();
    alpha_carry_.setZero();
    w_.setZero();
  }
}

void StalePoseDescent::step(double dt, Eigen::Vector3d& F, Eigen::Vector3d& M) {
  t_ += dt;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  if (!descending_) {
    p_ += v_ * dt;  // hold: the velocities kept
  } else if (touchdown_t_ < 0) {
    const Eigen::Vector3d goal(0, 0, -c_.descent_rate_m_s);
    a = (goal - v_) / dt;
    const double n = a.norm(), amax = c_.max_acceleration_m_s2;
    if (n > amax) a *= amax / n;
    v_ += a * dt;
    p_ += v_ * dt;
    if (p_.z() <= ground_z_) {
      touchdown_t_ = t_;
      p_.z() = ground_z_;
      v_.setZero();
    }
  } else {
    a = Eigen::Vector3d(0, 0, -c_.ground_press_m_s2);  // predicted on the ground: press, do not float
  }
  Eigen::Vector3d M_brake;
  rotation_step(dt, M_brake);
  // Changes from the trim, scaled for the motors' true thrust change per modelled change.
  F = F_trim_ + m_ * a / c_.thrust_increment_gain;
  M = M_trim_ + M_brake / c_.thrust_increment_gain;
}

bool StalePoseDescent::expired(double now) const {
  if (!active_ || !descending_) return false;
  if (now - t0_ >= c_.max_descent_s - 1e-9) return true;
  return touchdown_t_ >= 0 && t_ - touchdown_t_ >= c_.ground_hold_s - 1e-9;
}

}  // namespace momav::flight
