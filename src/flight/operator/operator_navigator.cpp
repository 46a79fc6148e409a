#include "flight/operator/operator_navigator.hpp"

#include <algorithm>
#include <cmath>

#include "core/rotation.hpp"

namespace momav::flight {
using namespace momav::core;

void AxisLimiter::step(double target, double vmax, double amax, double dt) {
  if (!(dt > 0)) return;
  const double e = target - p;
  double vdes = std::copysign(std::min(vmax, std::sqrt(2.0 * amax * std::abs(e))), e);
  if (std::abs(vdes) * dt > std::abs(e)) vdes = e / dt;  // do not step past the target
  const double dv = std::clamp(vdes - v, -amax * dt, amax * dt);
  v += dv;
  a = dv / dt;
  p += v * dt;
}

namespace {
SetpointTrajectoryOptions trajectory_options(const RemoteConfig& c) {
  SetpointTrajectoryOptions o;
  o.move_s = c.step_s;
  o.angle_deg = c.step_deg;
  o.distance_m = c.step_m;
  o.revolutions = c.revolutions;
  o.revolution_s = c.revolution_s;
  o.rest_s = 0;
  o.origin_m = Eigen::Vector3d::Zero();
  return o;
}
}  // namespace

StickNavigator::StickNavigator(const RemoteConfig& c)
    : c_(c), traj_(TrajectoryKind::OrientationSweep, trajectory_options(c)) {}

void StickNavigator::stick_targets(const RemoteInput& in, Eigen::Vector3d& p, Eigen::Vector3d& rpy) const {
  p = Eigen::Vector3d(c_.stick[0].map(in.function(kRcX)), c_.stick[1].map(in.function(kRcY)),
                      c_.stick[2].map(in.function(kRcZ)));
  rpy = Eigen::Vector3d(c_.stick[5].map(in.function(kRcRoll)), c_.stick[4].map(in.function(kRcPitch)),
                        c_.stick[3].map(in.function(kRcYaw)));
}

Setpoint StickNavigator::target_setpoint(const RemoteInput& in) const {
  Setpoint s;
  Eigen::Vector3d rpy;
  stick_targets(in, s.position_m, rpy);
  s.orientation = quaternion_zyx(rpy[0], rpy[1], rpy[2]);
  s.rpy_deg = rpy * 180.0 / M_PI;
  return s;
}

TrajectoryKind StickNavigator::selected(const RemoteInput& in) const {
  const double v = in.function(kRcSelect);
  if (v < c_.select_position_below) return TrajectoryKind::PositionSweep;
  if (v < c_.select_orientation_below) return TrajectoryKind::OrientationSweep;
  return TrajectoryKind::RollRevolutions;
}

void StickNavigator::write_from_limiters() {
  for (int k = 0; k < 3; ++k) {
    sp_.position_m[k] = pos_[k].p;
    sp_.velocity_m_s[k] = pos_[k].v;
  }
  const double r = ang_[0].p, p = ang_[1].p, y = ang_[2].p;
  sp_.orientation = quaternion_zyx(r, p, y);
  sp_.rpy_deg = Eigen::Vector3d(r, p, y) * 180.0 / M_PI;
  // World angular velocity of R = Rz(y) Ry(p) Rx(r): yd e_z + pd Rz e_y + rd Rz Ry e_x.
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(p, Eigen::Vector3d::UnitY()).toRotationMatrix();
  sp_.angular_velocity_rad_s = ang_[2].v * Eigen::Vector3d::UnitZ() + ang_[1].v * (Rz * Eigen::Vector3d::UnitY()) +
                               ang_[0].v * (Rz * Ry * Eigen::Vector3d::UnitX());
}

void StickNavigator::sync_limiters_to_setpoint() {
  for (int k = 0; k < 3; ++k) pos_[k].reset(sp_.position_m[k], sp_.velocity_m_s[k]);
  const Eigen::Vector3d e = euler_zyx(sp_.orientation.toRotationMatrix());  // roll, pitch, yaw
  for (int k = 0; k < 3; ++k) ang_[k].reset(e[k], 0.0);
}

void StickNavigator::reset(const RemoteInput& in) {
  Eigen::Vector3d p, rpy;
  stick_targets(in, p, rpy);
  for (int k = 0; k < 3; ++k) {
    pos_[k].reset(p[k]);
    ang_[k].reset(rpy[k]);
  }
  mode_ = Mode::Sticks;
  run_prev_ = in.function(kRcRun) > c_.switch_threshold;
  write_from_limiters();
  ff_a_.setZero();
  ff_alpha_.setZero();
  sp_.acceleration_m_s2.setZero();
  sp_.angular_acceleration_rad_s2.setZero();
}

void StickNavigator::begin_landing() {
  if (mode_ == Mode::Landing) return;
  if (mode_ == Mode::Trajectory) sync_limiters_to_setpoint();
  mode_ = Mode::Landing;
}

void StickNavigator::update(double dt, const RemoteInput& in) {
  const Mode before = mode_;
  const Eigen::Vector3d w0 = sp_.angular_velocity_rad_s;
  advance(dt, in);
  // Raw accelerations: the trajectory's own while one runs (and in the tick it
  // ends); otherwise the limiters' (angular: the change of the world angular
  // velocity over the step); none in the tick the mode changes otherwise.
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), alpha = Eigen::Vector3d::Zero();
  if (mode_ == Mode::Trajectory || before == Mode::Trajectory) {
    a = traj_a_;
    alpha = traj_alpha_;
  } else if (mode_ == before && dt > 0) {
    a = Eigen::Vector3d(pos_[0].a, pos_[1].a, pos_[2].a);
    alpha = (sp_.angular_velocity_rad_s - w0) / dt;
  }
  const double f = c_.feedforward_filter;
  ff_a_ += f * (a - ff_a_);
  ff_alpha_ += f * (alpha - ff_alpha_);
  sp_.acceleration_m_s2 = ff_a_;
  sp_.angular_acceleration_rad_s2 = ff_alpha_;
}

void StickNavigator::advance(double dt, const RemoteInput& in) {
  const double vmax = c_.max_velocity_m_s, amax = c_.max_acceleration_m_s2;
  const double wmax = c_.max_angular_velocity_rad_s, almax = c_.max_angular_acceleration_rad_s2;
  if (mode_ == Mode::Landing) {
    pos_[0].step(pos_[0].p, vmax, amax, dt);
    pos_[1].step(pos_[1].p, vmax, amax, dt);
    pos_[2].step(landing_hold_z_ ? *landing_hold_z_ : pos_[2].p - 10.0, std::min(vmax, c_.land_rate_m_s), amax, dt);
    ang_[0].step(0.0, wmax, almax, dt);
    ang_[1].step(0.0, wmax, almax, dt);
    ang_[2].step(ang_[2].p, wmax, almax, dt);
    write_from_limiters();
    return;
  }
  const bool run = in.function(kRcRun) > c_.switch_threshold;
  const bool rising = run && !run_prev_;
  run_prev_ = run;
  if (mode_ == Mode::Sticks && rising) {
    traj_ = SetpointTrajectory(selected(in), trajectory_options(c_));
    traj_t_ = 0;
    traj_origin_ = sp_.position_m;
    traj_q0_ = sp_.orientation;
    mode_ = Mode::Trajectory;
  }
  if (mode_ == Mode::Trajectory) {
    traj_t_ += dt;
    const Setpoint t = traj_.at(traj_t_);
    sp_.position_m = traj_origin_ + t.position_m;
    sp_.velocity_m_s = t.velocity_m_s;
    sp_.orientation = (traj_q0_ * t.orientation).normalized();
    sp_.angular_velocity_rad_s = traj_q0_ * t.angular_velocity_rad_s;
    traj_a_ = t.acceleration_m_s2;
    traj_alpha_ = traj_q0_ * t.angular_acceleration_rad_s2;
    sp_.rpy_deg = euler_zyx(sp_.orientation.toRotationMatrix()) * 180.0 / M_PI;
    if (!run || traj_t_ >= traj_.duration_s()) {
      sync_limiters_to_setpoint();
      mode_ = Mode::Sticks;
    }
    return;
  }
  Eigen::Vector3d p, rpy;
  stick_targets(in, p, rpy);
  for (int k = 0; k < 3; ++k) {
    pos_[k].step(p[k], vmax, amax, dt);
    ang_[k].step(rpy[k], wmax, almax, dt);
  }
  write_from_limiters();
}

}  // namespace momav::flight
