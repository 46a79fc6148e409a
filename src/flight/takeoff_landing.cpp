#include "flight/takeoff_landing.hpp"

#include <algorithm>
#include <cmath>

#include "core/rotation.hpp"

namespace momav::flight {
using namespace momav::core;
namespace {
// Shortest cosine-profile duration for a move of size d: peak rate d pi / 2T, peak acceleration d pi^2 / 2T^2.
double move_time(double d, double vmax, double amax) {
  if (d < 1e-9) return 0.0;
  return std::max(d * M_PI / (2 * vmax), M_PI * std::sqrt(d / (2 * amax)));
}
Eigen::Quaterniond level(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d e = euler_zyx(q.toRotationMatrix());
  return quaternion_zyx(0, 0, e[2]);
}
}  // namespace

TakeoffLandingSetpoints::TakeoffLandingSetpoints(const SetpointSource& inner, const Eigen::Vector3d& rest,
                                                 TakeoffLandingOptions o)
    : inner_(inner), o_(o) {
  const Setpoint first = inner.at(0.0), last = inner.at(inner.duration_s());
  auto make = [&](double t0, const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Quaterniond& q0,
                  const Eigen::Quaterniond& q1) {
    Move m;
    m.t0 = t0;
    m.p0 = p0;
    m.p1 = p1;
    m.q0 = q0;
    m.q1 = q1;
    m.T = std::max(move_time((p1 - p0).norm(), o_.max_velocity_m_s, o_.max_acceleration_m_s2),
                   move_time(q0.angularDistance(q1), o_.max_angular_velocity_rad_s, o_.max_angular_acceleration_rad_s2));
    return m;
  };
  const Eigen::Vector3d start(first.position_m.x(), first.position_m.y(), rest.z());
  const Eigen::Quaterniond q_first_level = level(first.orientation);
  climb_ = make(0.0, start, first.position_m, q_first_level, q_first_level);
  turn_in_ = make(climb_.T, first.position_m, first.position_m, q_first_level, first.orientation);
  t_inner_ = turn_in_.t0 + turn_in_.T + o_.settle_s;
  const Eigen::Quaterniond q_last_level = level(last.orientation);
  turn_out_ = make(inner_end_s(), last.position_m, last.position_m, last.orientation, q_last_level);
  const Eigen::Vector3d down(last.position_m.x(), last.position_m.y(), rest.z() - o_.press_m);
  descend_ = make(turn_out_.t0 + turn_out_.T, last.position_m, down, q_last_level, q_last_level);
  t_end_ = descend_.t0 + descend_.T + o_.ground_hold_s;
}

Setpoint TakeoffLandingSetpoints::along(const Move& m, double t) const {
  Setpoint s;
  const double x = m.T > 0 ? std::clamp((t - m.t0) / m.T, 0.0, 1.0) : 1.0;
  const double u = 0.5 * (1 - std::cos(M_PI * x));
  const bool inside = m.T > 0 && x > 0 && x < 1;
  const double du = inside ? 0.5 * M_PI / m.T * std::sin(M_PI * x) : 0.0;
  const double ddu = inside ? 0.5 * M_PI * M_PI / (m.T * m.T) * std::cos(M_PI * x) : 0.0;
  s.position_m = m.p0 + u * (m.p1 - m.p0);
  s.velocity_m_s = du * (m.p1 - m.p0);
  s.acceleration_m_s2 = ddu * (m.p1 - m.p0);
  s.orientation = m.q0.slerp(u, m.q1);
  const Eigen::AngleAxisd aa(m.q1 * m.q0.conjugate());
  s.angular_velocity_rad_s = du * aa.angle() * aa.axis();
  s.angular_acceleration_rad_s2 = ddu * aa.angle() * aa.axis();
  s.rpy_deg = euler_zyx(s.orientation.toRotationMatrix()) * 180.0 / M_PI;
  return s;
}

Setpoint TakeoffLandingSetpoints::at(double t) const {
  if (t < turn_in_.t0) return along(climb_, t);
  if (t < t_inner_) return along(turn_in_, t);
  if (t <= inner_end_s()) return inner_.at(t - t_inner_);
  if (t < descend_.t0) return along(turn_out_, t);
  return along(descend_, t);
}

}  // namespace momav::flight
