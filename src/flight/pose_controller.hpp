#pragma once
// The flight software's pose PID (momav-airframe.md): world-frame force and
// torque set-points from position and orientation errors.
//   F = m g e_z + m a_sp + P e_p + I int(e_p) + D d(e_p)/dt
//   M = J a_sp,rot + w_sp x (J w_sp) + P e_R + I int(e_R) + D (w_sp - w)
// The acceleration feed-forward (m a_sp and the rigid-body torque of the
// set-point's angular acceleration, J the inertia in the world frame at the
// measured orientation; zero without an inertia, set_inertia) makes a moving
// set-point followed without the PID having to build up an error first; off
// with pose_controller.acceleration_feedforward: false.
// e_p = p_sp - p; e_R = rotation vector of q_sp q^-1 (world frame); the
// velocity and angular velocity come from differencing successive poses
// (first-order low-pass, derivative_cutoff_hz). Each axis' integral term is
// clamped to the integral limit (0.8 Nm, 10 N) and rate-limited so that it
// takes at least integral_saturation_s (4 s) to saturate; the flight loop
// runs the integrals only above integral_min_height_m (0.30 m) over the
// arming height (set_integral_active). A wrench set-point beyond max_force_N
// (10 N, except -Z) or max_torque_Nm (1.5 N m, per axis), counted without the
// weight m g, is rejected: the output is clamped to the limits and
// wrench_limited() tells. Gains from the airframe file's pose_controller:
// section. No allocation.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace YAML {
class Node;
}

namespace momav::core {
struct AirframeFile;
}

namespace momav::flight {

struct PidGains {
  double P = 0, I = 0, D = 0, integral_limit = 0;
};

struct PoseControllerGains {
  PidGains orientation{1.80, 3.60, 0.25, 0.8};
  PidGains position{100, 200, 18, 10};
  double derivative_cutoff_hz = 40.0;
  double integral_saturation_s = 4.0;  // 0: no rate limit
  double integral_min_height_m = 0.30;
  double max_force_N = 10.0, max_torque_Nm = 1.5;
  bool acceleration_feedforward = true;
};

// The `pose_controller:` section of an airframe file (`node`: that section,
// undefined when absent); absent keys keep the defaults (the flight
// software's values). Throws InputError naming `origin` and the field.
PoseControllerGains parse_pose_controller_section(const YAML::Node& node, const std::string& origin);
// The section of an airframe file already read (core/airframe_file.hpp).
PoseControllerGains pose_controller_gains(const core::AirframeFile& file);
// The same from YAML text already in memory (fuzzing, tests); `origin` names it in messages.
PoseControllerGains parse_pose_controller_gains(const std::string& yaml_text, const std::string& origin);
// The same from a file read for nothing else.
PoseControllerGains load_pose_controller_gains(const std::string& path);

struct PoseTarget {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();  // world
  Eigen::Vector3d acceleration_m_s2 = Eigen::Vector3d::Zero();          // world
  Eigen::Vector3d angular_acceleration_rad_s2 = Eigen::Vector3d::Zero();  // world
};

class PoseController {
 public:
  PoseController(const PoseControllerGains& gains, double mass_kg, double gravity_m_s2);
  // Body-frame principal inertia (the airframe file's inertia_kg_m2) for the
  // torque feed-forward; without it the torque feed-forward is zero.
  void set_inertia(const Eigen::Vector3d& diagonal_kg_m2) { J_ = diagonal_kg_m2; }
  // The feed-forward force and torque (world) of a target at orientation q.
  void feedforward(const Eigen::Quaterniond& q, const PoseTarget& target, Eigen::Vector3d& force,
                   Eigen::Vector3d& torque) const;
  void reset();
  // pose measured now; dt = time since the previous call (s).
  void update(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const PoseTarget& target, double dt_s);
  // Same, with the velocity and world angular velocity given by a state
  // estimator (flight/pose_input/state_estimator.hpp) instead of differenced poses.
  void update(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const Eigen::Vector3d& v_m_s,
              const Eigen::Vector3d& w_rad_s, const PoseTarget& target, double dt_s);
  const Eigen::Vector3d& force_world() const { return F_; }
  const Eigen::Vector3d& torque_world() const { return M_; }
  const Eigen::Vector3d& velocity_estimate() const { return v_; }
  const Eigen::Vector3d& angular_velocity_estimate() const { return w_; }
  const PoseControllerGains& gains() const { return g_; }
  // Integrals run only while active (the flight loop: above the arming height + 0.30 m).
  void set_integral_active(bool on) { integral_active_ = on; }
  bool integral_active() const { return integral_active_; }
  Eigen::Vector3d integral_force() const { return g_.position.I * int_p_; }
  Eigen::Vector3d integral_torque() const { return g_.orientation.I * int_R_; }
  // True when the last update's wrench set-point was beyond the limits (and clamped).
  bool wrench_limited() const { return limited_; }
  // The wrench set-point without the weight that update() would give now, without changing any state.
  void preview(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const PoseTarget& target, Eigen::Vector3d& force,
               Eigen::Vector3d& torque) const;

 private:
  void control(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const PoseTarget& target, double dt_s);
  PoseControllerGains g_;
  double m_, grav_;
  bool have_prev_ = false, integral_active_ = true, limited_ = false;
  Eigen::Vector3d p_prev_, v_, w_, int_p_, int_R_, F_, M_;
  Eigen::Quaterniond q_prev_;
  Eigen::Vector3d J_ = Eigen::Vector3d::Zero();
};

// Rotation vector (axis * angle, angle in [0, pi]) of a unit quaternion.
Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q);

}  // namespace momav::flight
