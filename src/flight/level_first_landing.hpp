#pragma once
// Level first, then down: the rule every controlled landing follows (the
// relaxation's landing, flight/setpoint_relaxation.hpp, for the time limit, the
// end of the set-points, a signal, `land`, a pose back during the stale-pose
// descent; the operator's link-loss landing, flight/operator/operator_logic.hpp).
// A landing that starts tilted (the orientation sweep, the roll revolutions: up
// to upside down) holds its height while its orientation set-point turns to
// level, and descends only once that set-point is level and the measured tilt
// (the angle between the measured and the set-point's body z axes) is at most
// level_tolerance_rad. Started lower than turn_clearance_m over the rest
// height and not level, it first climbs there: every point of the frame
// (legs, motors, propellers) stays within about 0.3 m of the body origin, the
// body origin rests 0.22 m above the ground, so a turn lower than that could
// put a propeller into the ground. A tilt beyond twice the tolerance during
// the descent holds the height again (the same rule). No allocation.
#include <Eigen/Geometry>

namespace momav::flight {

struct LevelFirstConfig {
  bool enabled = true;
  double level_tolerance_rad = 10.0 * M_PI / 180.0;  // measured tilt from the level set-point to descend
  double turn_clearance_m = 0.15;                     // over the rest height: climb here before turning
};

// Angle (rad) between the body z axes of two orientations (a tilt, blind to yaw).
double tilt_between_rad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);
// The level orientation nearest to q: q turned by the shortest rotation that brings its body z up
// (the heading kept). Upside down exactly: about an arbitrary horizontal axis.
Eigen::Quaterniond nearest_level(const Eigen::Quaterniond& q);

class LevelFirstLanding {
 public:
  enum class Phase { Leveling, Descending };
  explicit LevelFirstLanding(const LevelFirstConfig& c = {}) : c_(c) {}
  // At the landing's start: the set-point height now, the rest height (the arming height), the
  // measured tilt from level. Disabled, or already level: descending at once.
  void begin(double z_setpoint_m, double rest_z_m, double tilt_rad);
  // Each tick: the set-point's height, whether its orientation has reached level, the measured
  // tilt from it. True while the landing may descend; hold_z_m() is the height to hold otherwise.
  bool step(double z_setpoint_m, bool setpoint_level, double tilt_rad);
  Phase phase() const { return phase_; }
  double hold_z_m() const { return hold_z_; }
  const LevelFirstConfig& config() const { return c_; }

 private:
  LevelFirstConfig c_;
  Phase phase_ = Phase::Descending;
  double hold_z_ = 0, rest_z_ = 0;
};

}  // namespace momav::flight
