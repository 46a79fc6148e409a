#pragma once
// The stale-pose failsafe's reaction in the air: no pose for the stale time-out
// while airborne. Without a pose the pose controller has nothing to close the
// loop on (this drone has no other sensor of its attitude or position), and
// cutting the motors drops it from wherever it is. So the drone descends
// OPEN-LOOP from the last good estimate:
//  * the wrench that held it is the trim: the pose controller's world force and
//    torque, low-passed with trim_time_constant_s (0.5 s) during the closed-loop
//    flight before the loss (it holds the integrals' correction of the thrust
//    model's error, which an open-loop m g would not);
//  * the attitude is held: the allocator is given the last estimated
//    orientation and the trim torque;
//  * the velocity is dead-reckoned from the last estimate: the force is the
//    trim plus m a, a the acceleration that brings the predicted velocity to
//    (0, 0, -descent_rate_m_s) within max_acceleration_m_s2 (the horizontal
//    motion braked, then a steady descent on the trim);
//  * from the predicted touchdown (the predicted height back at the arming
//    height) the force is the trim less m ground_press_m_s2: a drone on its
//    legs stays pressed on the ground instead of floating up on the legs'
//    rebound with a weight-balancing thrust, and one still in the air (a
//    descent slower than predicted) goes on down gently;
//  * the motors stop (disarm) ground_hold_s after the predicted touchdown, and
//    at the latest max_descent_s after the loss.
// Open-loop errors: the trim holds the drone's weight exactly, so only the
// braking's velocity change can be off (thrust model error: a motor whose
// thrust grows faster than linearly with the throttle makes the descent
// faster, e.g. the fitted T-Motor at about 1.8 x the commanded change); the
// slow default rate keeps even that below the outcome's 0.5 m/s.
// A pose that comes back fresh during the descent does not resume the flight
// (the failsafe is latched, as PX4's): the flight loop lands under control
// from where the drone is (flight/setpoint_relaxation.hpp's landing).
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
