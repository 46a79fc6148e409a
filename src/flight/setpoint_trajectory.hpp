#pragma once
// The paper's test-flight set-point trajectories (paper Section VI,
// ../shared/reference/momav-airframe.md), as functions of time:
//   * OrientationSweep: 0, +yaw, 0, +pitch, 0, +roll, 0, -yaw, 0, -pitch, 0,
//     -roll, 0: 180 degree moves (amplitude configurable), 6 s each,
//     position fixed;
//   * PositionSweep: the same pattern in x, y, z with +-500 mm moves,
//     orientation fixed;
//   * RollRevolutions: 10 roll revolutions, 8 s each at full rate, position
//     fixed; the rate ramps up over the first 8 s and down over the last
//     (half a revolution each), so n revolutions take (n + 1) * 8 s.
// Each sweep move follows a cosine-smoothed profile s(t) = (1 - cos(pi t / T)) / 2
// (zero velocity at both ends). The sweeps return to 0 in between, so a
// sweep is 12 moves of 6 s (72 s); rest_s adds a hold at the start and end.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace momav::flight {

enum class TrajectoryKind { OrientationSweep, PositionSweep, RollRevolutions, Hold };

struct SetpointTrajectoryOptions {
  double move_s = 6.0;              // duration of one move of a sweep
  double angle_deg = 180.0;         // orientation sweep amplitude
  double distance_m = 0.5;          // position sweep amplitude
  int revolutions = 10;             // roll revolutions
  double revolution_s = 8.0;        // duration of one revolution
  double rest_s = 0.0;              // hold at the start and at the end
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();  // position (fixed or sweep centre)
};

struct Setpoint {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();  // roll, pitch, yaw of the set-point (sweep axes)
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();  // world frame
  // Of the set-point itself (feed-forward of the pose controller), world frame.
  Eigen::Vector3d acceleration_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration_rad_s2 = Eigen::Vector3d::Zero();
};

class SetpointTrajectory {
 public:
  SetpointTrajectory(TrajectoryKind kind, SetpointTrajectoryOptions options = {});
  // Set-point at time t (s); held at the ends outside [0, duration_s()].
  Setpoint at(double t_s) const;
  double duration_s() const;
  TrajectoryKind kind() const { return kind_; }
  const SetpointTrajectoryOptions& options() const { return opt_; }

 private:
  TrajectoryKind kind_;
  SetpointTrajectoryOptions opt_;
};

// "orientation-sweep", "position-sweep", "roll-revolutions", "hold";
// throws InputError(\"\", option, ...) for other names.
TrajectoryKind parse_trajectory_kind(const std::string& name, const std::string& option = "--trajectory");
const char* to_string(TrajectoryKind k);

}  // namespace momav::flight
