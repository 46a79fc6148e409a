#pragma once
// The stale-pose failsafe's reaction in the air. Without a pose the pose
// controller has nothing to close the loop on (this drone has no other sensor
// of its attitude or position, no IMU), and cutting the motors drops it from
// wherever it is. So the flight goes OPEN-LOOP on a prediction from the last
// good estimate:
//  * hold: from the first tick the pose is late (none for coast_after_s,
//    0.02 s) the estimate is carried forward to now at its velocities
//    (p += v age, q = exp(w age) q, w the world angular velocity) and flown
//    open-loop on the trim at constant velocities (torque trim + w x (J_w w));
//    a pose back before the stale time-out returns to the PID (nothing latched).
//  * descent (the failsafe, at the stale time-out, latched): from the
//    prediction, the rotation is braked: commanded angular acceleration
//    alpha = -angular_deceleration_rad_s2 along w until the whole change -w is
//    commanded (time |w| / alpha, angle |w|^2 / (2 alpha)), with the torque
//    M = J_w alpha + w x (J_w w), J_w = R J R^T (J the body-frame diagonal
//    inertia_kg_m2, N m, world frame; the gyroscopic term keeps the rotation
//    about a fixed world axis). The actuators deliver a torque change with a
//    first-order lag torque_lag_s (tau): the prediction integrates the lagged
//    acceleration (braking angle |w|^2 / (2 alpha) + |w| tau), and the last
//    closed-loop command's torque beyond the trim, still being delivered,
//    decays with tau from gain J_w^-1 (M_last - M_trim). The orientation is
//    integrated every tick (midpoint rotation, exact for a linear w(t) about a
//    fixed axis) and the allocator is given the PREDICTED orientation, so the
//    world-frame force stays pointed up as the body turns. Then the braked
//    attitude is held: no open-loop turn to level (docs/flight.md: the thrust
//    model's error grows with the turn away from the attitude the trim was
//    learned at).
//  * trim: the wrench that holds the drone without acceleration, from the
//    closed-loop ticks before: the PID's world force and torque low-passed
//    with trim_time_constant_s (tau_t, 0.5 s), less the part that accelerated
//    the drone: F_trim = F_lp - m (v - v_lp) / (tau_t gain), M_trim = M_lp -
//    (h - h_lp) / (tau_t gain), h = J_w w the angular momentum ((x - x_lp) / tau_t
//    is the low-passed derivative). It carries the integrals' correction of the
//    thrust model, which an open-loop m g would not.
//  * changes from the trim (braking torque, m a) are divided by
//    thrust_increment_gain: the true thrust change per change the allocator
//    expects near hover (1 with the flight's thrust-curve map; the fitted
//    T-Motor behind a linear mu u output stage: about 1.8).
//  * velocity: dead-reckoned from the last estimate: the force is the trim plus
//    m a / gain, a the acceleration (<= max_acceleration_m_s2) that brings the
//    predicted velocity to (0, 0, -descent_rate_m_s); from the predicted
//    touchdown (the predicted height back at the arming height) the trim less
//    m ground_press_m_s2 / gain (a drone on its legs stays pressed down
//    instead of floating up on the legs' rebound; one still in the air goes on
//    down gently);
//  * the motors stop (disarm) ground_hold_s after the predicted touchdown, and
//    at the latest max_descent_s after the loss.
// Remaining open-loop errors: the angular velocity estimate at the loss (the
// polynomial fit over 0.1 s; ~0.1 rad/s), the trim's noise (~0.005 N m gives
// ~0.25 rad/s^2), and the thrust model's error where the attitude has moved
// away from where the trim was learned (several N at large tilts).
// A pose that comes back fresh during the descent does not resume the flight
// (the failsafe is latched, as PX4's): the flight loop lands under control
// from where the drone is (flight/setpoint_relaxation.hpp's landing).
// Without an inertia the rotation is not braked and the attitude is held.
// Numbers: the airframe file's `flight: stale_pose:` section. No allocation.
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

struct StalePoseConfig {
  bool enabled = true;                // false: throttle 0 at once (the old reaction)
  double descent_rate_m_s = 0.2;
  double max_acceleration_m_s2 = 0.5;
  double ground_press_m_s2 = 0.3;
  double ground_hold_s = 2.0;
  double max_descent_s = 10.0;
  double trim_time_constant_s = 0.5;
  double angular_deceleration_rad_s2 = 0.785;  // braking of the last estimated rotation
  double torque_lag_s = 0.03;                  // the actuators' delivery of a torque change (first order)
  double max_angular_velocity_rad_s = 3.0;     // a larger estimate is clipped to this
  double thrust_increment_gain = 1.0;  // true thrust change / the allocator's linear model's, near hover
  double coast_after_s = 0.02;  // a pose older than this is carried forward to now (flight loop)
};
StalePoseConfig parse_stale_pose_section(const YAML::Node& node, const std::string& origin);
StalePoseConfig stale_pose_config(const core::AirframeFile& file);

// The pose carried forward by age_s at constant velocities (world frame):
// p += v age, q = exp(w age) q. age is clamped to [0, 1] s.
void carry_forward(Eigen::Vector3d& position_m, Eigen::Quaterniond& orientation, const Eigen::Vector3d& velocity_m_s,
                   const Eigen::Vector3d& angular_velocity_rad_s, double age_s);

class StalePoseDescent {
 public:
  // inertia_kg_m2: the body-frame principal inertia (zero: the rotation is not braked, the attitude held).
  StalePoseDescent(const StalePoseConfig& c, double mass_kg, double gravity_m_s2,
                   const Eigen::Vector3d& inertia_kg_m2 = Eigen::Vector3d::Zero());
  // At arming: the trim starts at hover (m g up, no torque).
  void reset();
  // Every closed-loop armed tick: the pose controller's output and the estimated velocities (world
  // frame) at the estimated orientation.
  void observe(const Eigen::Vector3d& force_N, const Eigen::Vector3d& torque_Nm, const Eigen::Vector3d& velocity_m_s,
               const Eigen::Vector3d& angular_velocity_rad_s, const Eigen::Quaterniond& orientation, double dt_s);
  // The pose is late: open-loop prediction from the last good estimate (world-frame velocities)
  // carried forward by its age (the time since that pose arrived); the velocities are held.
  void hold(double now_s, const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_s,
            const Eigen::Quaterniond& orientation, const Eigen::Vector3d& angular_velocity_rad_s, double age_s);
  // The failsafe, from the prediction: brake the rotation, descend to the arming height (the ground).
  void descend(double now_s, double ground_z_m);
  // hold() and descend() at once.
  void begin(double now_s, const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_s,
             const Eigen::Quaterniond& orientation, const Eigen::Vector3d& angular_velocity_rad_s, double age_s,
             double ground_z_m);
  // One open-loop tick: the wrench to allocate (world frame, at orientation()).
  void step(double dt_s, Eigen::Vector3d& force_N, Eigen::Vector3d& torque_Nm);
  // Time to stop the motors (predicted touchdown + ground_hold_s, or max_descent_s).
  bool expired(double now_s) const;
  void end() { active_ = false; }
  bool active() const { return active_; }
  bool holding() const { return active_ && !descending_; }
  bool descending() const { return active_ && descending_; }
  const Eigen::Quaterniond& orientation() const { return q_; }
  const Eigen::Vector3d& predicted_position() const { return p_; }
  const Eigen::Vector3d& predicted_velocity() const { return v_; }
  const Eigen::Vector3d& predicted_angular_velocity() const { return w_; }  // world frame
  // The wrench that holds the drone without acceleration (below), as begin() took it.
  const Eigen::Vector3d& trim_force() const { return F_trim_; }
  const Eigen::Vector3d& trim_torque() const { return M_trim_; }
  const StalePoseConfig& config() const { return c_; }

 private:
  void rotation_step(double dt_s, Eigen::Vector3d& braking_torque_Nm);
  StalePoseConfig c_;
  double m_, g_;
  Eigen::Vector3d J_;
  Eigen::Vector3d F_trim_, M_trim_;
  // Low-passed: commanded force and torque, velocity, angular momentum J_w w (world).
  Eigen::Vector3d F_lp_, M_lp_, v_lp_, h_lp_, v_last_, h_last_, M_last_;
  bool observed_ = false;
  bool active_ = false, descending_ = false;
  double t0_ = 0, ground_z_ = 0, t_ = 0, touchdown_t_ = -1;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_ = Eigen::Vector3d::Zero(), brake_axis_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d alpha_brake_ = Eigen::Vector3d::Zero(), alpha_carry_ = Eigen::Vector3d::Zero();
  double brake_left_rad_s_ = 0;
};

}  // namespace momav::flight
