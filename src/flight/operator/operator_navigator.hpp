#pragma once
// Set-points from the transmitter (operator-interface.md, the navigator):
// sticks map to absolute set-points (x, y, z in m; yaw, pitch, roll), which
// the set-point follows with velocity and acceleration limits (per axis:
// 1.0 m/s, 0.5 m/s^2; 1.571 rad/s, 0.785 rad/s^2). The trajectory run switch
// (rising above the threshold) starts the selected paper trajectory from the
// current set-point; lowering it, or the end of the trajectory, hands back
// to the sticks through the same limits. Landing (link lost, reaction land):
// x, y and yaw held, roll and pitch to level, z descending at the land rate.
// No allocation.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <optional>

#include "flight/operator/remote_input.hpp"
#include "flight/setpoint_trajectory.hpp"

namespace momav::flight {

// Follows a target with |v| <= vmax and |a| <= amax (brakes to stop on it).
struct AxisLimiter {
  double p = 0, v = 0, a = 0;  // a: the last step's acceleration
  void reset(double p0, double v0 = 0) {
    p = p0;
    v = v0;
    a = 0;
  }
  void step(double target, double vmax, double amax, double dt);
};

class StickNavigator {
 public:
  enum class Mode { Sticks, Trajectory, Landing };
  explicit StickNavigator(const RemoteConfig& c);

  // The set-point the sticks ask for right now (before the limits).
  void stick_targets(const RemoteInput& in, Eigen::Vector3d& p, Eigen::Vector3d& rpy) const;
  Setpoint target_setpoint(const RemoteInput& in) const;
  // At arming: the limited set-point starts at the stick targets, at rest.
  void reset(const RemoteInput& in);
  void begin_landing();
  // Landing: the height to hold (climbed or descended to at the land rate) while it levels; nullopt:
  // descend (flight/level_first_landing.hpp).
  void set_landing_hold(std::optional<double> z_m) { landing_hold_z_ = z_m; }
  // Roll and pitch of the set-point at 0 (the landing has levelled).
  bool level() const { return std::abs(ang_[0].p) < 1e-9 && std::abs(ang_[1].p) < 1e-9; }
  // Advances the set-point by dt (the remote's inputs as they are now). The
  // set-point's accelerations (the pose controller's feed-forward) pass the
  // moving-average filter of navigation.feedforward_filter (0.1: new = old +
  // 0.1 (raw - old) per update) against jerks, as on the paper's drone.
  void update(double dt, const RemoteInput& in);

  const Setpoint& setpoint() const { return sp_; }
  Mode mode() const { return mode_; }
  TrajectoryKind running_kind() const { return traj_.kind(); }

 private:
  TrajectoryKind selected(const RemoteInput& in) const;
  void sync_limiters_to_setpoint();
  void write_from_limiters();
  void advance(double dt, const RemoteInput& in);

  const RemoteConfig& c_;
  Mode mode_ = Mode::Sticks;
  AxisLimiter pos_[3], ang_[3];  // x, y, z; roll, pitch, yaw
  SetpointTrajectory traj_;
  double traj_t_ = 0;
  Eigen::Vector3d traj_origin_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond traj_q0_ = Eigen::Quaterniond::Identity();
  std::optional<double> landing_hold_z_;
  bool run_prev_ = true;  // a switch already up at arming does not start a trajectory
  Setpoint sp_;
  // Feed-forward accelerations: the running trajectory's (raw) and the filtered ones.
  Eigen::Vector3d traj_a_ = Eigen::Vector3d::Zero(), traj_alpha_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d ff_a_ = Eigen::Vector3d::Zero(), ff_alpha_ = Eigen::Vector3d::Zero();
};

}  // namespace momav::flight
