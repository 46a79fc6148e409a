#pragma once
// The flight software's pose PID (momav-airframe.md): world-frame force and
// torque set-points from position and orientation errors.
//   F = m g e_z + P e_p + I int(e_p) + D d(e_p)/dt
//   M = P e_R + I int(e_R) + D (w_sp - w)
// e_p = p_sp - p; e_R = rotation vector of q_sp q^-1 (world frame); the
// velocity and angular velocity come from differencing successive poses
// (first-order low-pass, derivative_cutoff_hz). Each axis' integral term is
// clamped to the integral limit (0.8 Nm, 10 N). Gains from the airframe
// file's pose_controller: section. No allocation.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace momav {

struct PidGains {
  double P = 0, I = 0, D = 0, integral_limit = 0;
};

struct PoseControllerGains {
  PidGains orientation{1.80, 3.60, 0.25, 0.8};
  PidGains position{100, 200, 18, 10};
  double derivative_cutoff_hz = 40.0;
};

// Reads `pose_controller:` of an airframe file; absent keys keep the defaults
// (the flight software's values). Throws InputError naming file and field.
PoseControllerGains load_pose_controller_gains(const std::string& path);
// The same from YAML text already in memory (fuzzing, tests); `origin` names it in messages.
PoseControllerGains parse_pose_controller_gains(const std::string& yaml_text, const std::string& origin);

struct PoseTarget {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();  // world
};

class PoseController {
 public:
  PoseController(const PoseControllerGains& gains, double mass_kg, double gravity_m_s2);
  void reset();
  // pose measured now; dt = time since the previous call (s).
  void update(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const PoseTarget& target, double dt_s);
  const Eigen::Vector3d& force_world() const { return F_; }
  const Eigen::Vector3d& torque_world() const { return M_; }
  const Eigen::Vector3d& velocity_estimate() const { return v_; }
  const Eigen::Vector3d& angular_velocity_estimate() const { return w_; }

 private:
  PoseControllerGains g_;
  double m_, grav_;
  bool have_prev_ = false;
  Eigen::Vector3d p_prev_, v_, w_, int_p_, int_R_, F_, M_;
  Eigen::Quaterniond q_prev_;
};

// Rotation vector (axis * angle, angle in [0, pi]) of a unit quaternion.
Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q);

}  // namespace momav
