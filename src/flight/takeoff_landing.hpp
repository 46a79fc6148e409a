#pragma once
// A set-point source that flies another one from the ground and back
// (simulated flights without a transmitter script): climb from the resting
// position straight to the first set-point, turn to its orientation, settle,
// fly the inner source, turn level, descend to settle_below_m under the
// resting height (legs pressed onto the ground), hold, end (the flight loop
// disarms). Each move is cosine-smoothed, its duration the shortest that
// keeps the navigation limits (velocity, acceleration; angular too).
#include "flight/setpoint_source.hpp"

namespace momav::flight {

struct TakeoffLandingOptions {
  double max_velocity_m_s = 1.0, max_acceleration_m_s2 = 0.5;
  double max_angular_velocity_rad_s = 1.571, max_angular_acceleration_rad_s2 = 0.785;
  double settle_s = 1.0;         // hold at the first set-point before the inner source starts
  double press_m = 0.05;         // final set-point this far below the resting height
  double ground_hold_s = 0.5;    // on the ground before the end
};

class TakeoffLandingSetpoints final : public SetpointSource {
 public:
  // `inner` must outlive this. rest_m: the body origin's resting position.
  TakeoffLandingSetpoints(const SetpointSource& inner, const Eigen::Vector3d& rest_m, TakeoffLandingOptions o = {});
  Setpoint at(double t_s) const override;
  double duration_s() const override { return t_end_; }
  double inner_start_s() const { return t_inner_; }
  double inner_end_s() const { return t_inner_ + inner_.duration_s(); }

 private:
  struct Move {
    double t0 = 0, T = 0;
    Eigen::Vector3d p0, p1;
    Eigen::Quaterniond q0, q1;
  };
  Setpoint along(const Move& m, double t) const;
  const SetpointSource& inner_;
  TakeoffLandingOptions o_;
  Move climb_, turn_in_, turn_out_, descend_;
  double t_inner_ = 0, t_end_ = 0;
};

}  // namespace momav::flight
