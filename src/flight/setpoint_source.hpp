#pragma once
// What the flight loop follows: the paper's trajectories (setpoint_trajectory.hpp)
// or a CSV file of set-points (docs/flight.md):
//   t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg
// rows in increasing time; positions are interpolated linearly, orientations
// by slerp (ZYX angles, rotation.hpp); velocities from the interpolation.
#include <iosfwd>
#include <string>
#include <vector>

#include "flight/setpoint_trajectory.hpp"

namespace momav::flight {

class SetpointSource {
 public:
  virtual ~SetpointSource() = default;
  virtual Setpoint at(double t_s) const = 0;  // no allocation
  virtual double duration_s() const = 0;
};

class TrajectorySetpoints final : public SetpointSource {
 public:
  explicit TrajectorySetpoints(SetpointTrajectory t) : t_(std::move(t)) {}
  Setpoint at(double t) const override { return t_.at(t); }
  double duration_s() const override { return t_.duration_s(); }

 private:
  SetpointTrajectory t_;
};

class SetpointFile final : public SetpointSource {
 public:
  // Throws InputError naming the file and row.
  explicit SetpointFile(const std::string& path);
  // The same from text already in memory (fuzzing, tests); `origin` names it in messages.
  static SetpointFile from_text(const std::string& text, const std::string& origin);
  Setpoint at(double t) const override;
  double duration_s() const override { return t_.back(); }

 private:
  SetpointFile() = default;
  void read(std::istream& in, const std::string& origin);
  std::vector<double> t_;
  std::vector<Eigen::Vector3d> p_;
  std::vector<Eigen::Quaterniond> q_;
};

}  // namespace momav::flight
