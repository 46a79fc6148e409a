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
};
StalePoseConfig parse_stale_pose_section(const YAML::Node& node, const std::string& origin);
StalePoseConfig stale_pose_config(const core::AirframeFile& file);

class StalePoseDescent {
 public:
  StalePoseDescent(const StalePoseConfig& c, double mass_kg, double gravity_m_s2);
  // At arming: the trim starts at hover (m g up, no torque).
  void reset();
  // Every closed-loop armed tick: the pose controller's output (world frame).
  void observe(const Eigen::Vector3d& force_N, const Eigen::Vector3d& torque_Nm, double dt_s);
  // The loss: the last good estimate, and the arming height (the ground).
  void begin(double now_s, const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_m_s,
             const Eigen::Quaterniond& orientation, double ground_z_m);
  // One open-loop tick: the wrench to allocate (world frame, at orientation()).
  void step(double dt_s, Eigen::Vector3d& force_N, Eigen::Vector3d& torque_Nm);
  // Time to stop the motors (predicted touchdown + ground_hold_s, or max_descent_s).
  bool expired(double now_s) const;
  void end() { active_ = false; }
  bool active() const { return active_; }
  const Eigen::Quaterniond& orientation() const { return q_; }
  const Eigen::Vector3d& predicted_position() const { return p_; }
  const Eigen::Vector3d& predicted_velocity() const { return v_; }
  const Eigen::Vector3d& trim_force() const { return F_trim_; }
  const StalePoseConfig& config() const { return c_; }

 private:
  StalePoseConfig c_;
  double m_, g_;
  Eigen::Vector3d F_trim_, M_trim_;
  bool active_ = false;
  double t0_ = 0, ground_z_ = 0, t_ = 0, touchdown_t_ = -1;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
};

}  // namespace momav::flight
