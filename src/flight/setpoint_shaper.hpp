#pragma once
// The one set-point shaper every set-point passes before the pose controller
// (the paper's trajectories, a --setpoints file, the sticks' navigator, the
// relaxation after a failure, every landing): the flown set-point keeps the
// reference's navigation limits (operator-interface.md), per position axis
// |v| <= max_velocity_m_s (1.0) and |a| <= max_acceleration_m_s2 (0.5), and
// for the orientation |w| <= max_angular_velocity_rad_s (1.571) and
// |dw/dt| <= max_angular_acceleration_rad_s2 (0.785) (norms of the world-frame
// angular velocity and acceleration).
//
// Two modes:
//  * following: a source that already keeps the limits is passed through
//    unchanged (position, velocity, acceleration feed-forward): each tick its
//    velocity must be within the limit, its velocity change within
//    a_max dt, and its position change consistent with that velocity (within
//    a_max dt^2), for each position axis and for the rotation. The paper's
//    trajectories, the take-off/landing moves and the navigator do.
//  * shaping: any other change (a step in a file, a jump of the landing's
//    hold point, a velocity step) is approached by a rate-limited set-point
//    that brakes in time to stop on the target: per axis the desired velocity
//    is the square-root law v = sqrt(2 a_max (|e| - d/2)) towards the target
//    (linear, k e, within d = a_max / k^2 of it), limited to v_max, and the
//    velocity moves towards it by at most a_max dt; the same for the rotation
//    vector of the orientation error (the braking curve uses 0.9 a_max, so a
//    set-point one tick behind it can still follow it). The target's own
//    velocity is not fed forward while shaping, so a target that stops at
//    once (a file's corner) is never overshot. Once the target is within
//    capture_m / capture_rad of where the shaped set-point would be, with a
//    velocity within a_max dt of its, it follows the target again.
// The ground (set_floor, at arming: a depth under the arming height): no
// set-point z lies below the floor z_f (a lower target is held at it), and
// the set-point never descends faster than it can stop there,
// v_z >= -sqrt(2 0.9 a_max (z - z_f)) (the same square-root law), in both
// modes: a source that plans its descent towards a ground lower than the real
// one (a file, a set-point step that shifted its landing) is braked in time.
// Numbers: the airframe file's `flight: setpoint_shaper:` section. No
// allocation.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <string>

#include "flight/setpoint_trajectory.hpp"

namespace YAML {
class Node;
}

namespace momav::core {
struct AirframeFile;
}

namespace momav::flight {

struct SetpointShaperConfig {
  bool enabled = true;
  double max_velocity_m_s = 1.0;
  double max_acceleration_m_s2 = 0.5;
  double max_angular_velocity_rad_s = 1.571;
  double max_angular_acceleration_rad_s2 = 0.785;
  double gain_1_s = 20.0;        // k of the square-root law's linear part (k dt < 1 at 250 Hz)
  double capture_m = 1e-5;       // back to following the target this close ...
  double capture_rad = 1e-4;     // ... and this close in orientation
};

// The `flight: setpoint_shaper:` section (all keys optional; `node` undefined
// when absent). InputError naming the file and field.
SetpointShaperConfig parse_setpoint_shaper_section(const YAML::Node& node, const std::string& origin);
SetpointShaperConfig setpoint_shaper_config(const core::AirframeFile& file);

// The square-root law of the shaping mode: the velocity towards a target at
// signed distance e that can still stop on it with deceleration a_max (linear
// gain k within a_max / k^2).
double braking_velocity(double e, double a_max, double k);

class SetpointShaper {
 public:
  explicit SetpointShaper(const SetpointShaperConfig& c = {}) : c_(c) {}
  // Start at rest at a pose (arming: the measured pose).
  void reset(const Eigen::Vector3d& position_m, const Eigen::Quaterniond& orientation);
  // The lowest set-point z (m, world); -infinity (the default) for none.
  void set_floor(double z_m) { floor_z_ = z_m; }
  double floor() const { return floor_z_; }
  // The set-point to fly this tick for the source's set-point `target`.
  Setpoint step(const Setpoint& target, double dt_s);
  bool following() const { return follow_p_[0] && follow_p_[1] && follow_p_[2] && follow_q_; }
  long shaped_ticks() const { return shaped_ticks_; }
  const SetpointShaperConfig& config() const { return c_; }

 private:
  bool axis_consistent(const Setpoint& t, int axis, double dt, double position_tol) const;
  bool orientation_consistent(const Setpoint& t, double dt, double angle_tol) const;
  void shape_axis(double target, int axis, double dt);
  // Fastest descent that still stops on the floor from the shaped set-point's height (m/s, >= 0).
  double floor_descent_limit(double dt) const;
  void shape_orientation(const Eigen::Quaterniond& target, double dt);

  SetpointShaperConfig c_;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero(), a_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_ = Eigen::Vector3d::Zero(), alpha_ = Eigen::Vector3d::Zero();
  bool follow_p_[3] = {false, false, false}, follow_q_ = false;
  double floor_z_ = -std::numeric_limits<double>::infinity();
  long shaped_ticks_ = 0;
};

}  // namespace momav::flight
