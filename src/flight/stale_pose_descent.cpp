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
                       {"trim_time_constant_s", &c.trim_time_constant_s}});
  return c;
}

StalePoseConfig stale_pose_config(const AirframeFile& file) {
  const YAML::Node flight = file.section("flight");
  if (!flight || !flight.IsMap()) return StalePoseConfig{};
  const YAML::Node& f = flight;
  return parse_stale_pose_section(f["stale_pose"], file.origin);
}

StalePoseDescent::StalePoseDescent(const StalePoseConfig& c, double m, double g) : c_(c), m_(m), g_(g) { reset(); }

void StalePoseDescent::reset() {
  F_trim_ = Eigen::Vector3d(0, 0, m_ * g_);
  M_trim_.setZero();
  active_ = false;
}

void StalePoseDescent::observe(const Eigen::Vector3d& F, const Eigen::Vector3d& M, double dt) {
  if (!F.allFinite() || !M.allFinite() || !(dt > 0)) return;
  const double k = 1.0 - std::exp(-dt / c_.trim_time_constant_s);
  F_trim_ += k * (F - F_trim_);
  M_trim_ += k * (M - M_trim_);
}

void StalePoseDescent::begin(double now, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                             const Eigen::Quaterniond& q, double ground_z) {
  active_ = true;
  t0_ = now;
  t_ = now;
  ground_z_ = ground_z;
  touchdown_t_ = -1;
  p_ = p;
  // The last estimate's velocity, at most what the drone flies (a wild estimate must not throw it).
  v_ = v.allFinite() ? Eigen::Vector3d(v.cwiseMax(-2.0).cwiseMin(2.0)) : Eigen::Vector3d::Zero();
  q_ = q.normalized();
}

void StalePoseDescent::step(double dt, Eigen::Vector3d& F, Eigen::Vector3d& M) {
  t_ += dt;
  Eigen::Vector3d a;
  if (touchdown_t_ < 0) {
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
  F = F_trim_ + m_ * a;
  M = M_trim_;
}

bool StalePoseDescent::expired(double now) const {
  if (!active_) return false;
  if (now - t0_ >= c_.max_descent_s - 1e-9) return true;
  return touchdown_t_ >= 0 && t_ - touchdown_t_ >= c_.ground_hold_s - 1e-9;
}

}  // namespace momav::flight
