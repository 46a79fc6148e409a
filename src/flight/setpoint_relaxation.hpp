#pragma once
// What the flight does when a detected actuator failure (flight/failure_detector.hpp)
// leaves the commanded orientation without a hover allocation (docs/faults.md):
//  * the degraded airframe is derived as in `momav faults` (apply_failures,
//    degraded_limits, WrenchMap, HoverProblem and the exact dual Newton solver
//    of core/, the same code): hover at a gravity direction is feasible when
//    an allocation reaches m g up with zero torque within
//    (1 - thrust_reserve) x each motor's max thrust (the file's max_thrust_N,
//    at most the thrust constant: throttle 1), jammed arms pushing only. The
//    reserve keeps authority for control.
//  * after the failure a sphere of 128 gravity directions is checked,
//    checks_per_tick per tick (16 ticks at the default 8). No feasible
//    direction, or the remaining actuators no longer span the six wrench
//    directions: **land** (below).
//  * otherwise the orientation set-point is **relaxed**: every check_period_s
//    (the first right after the scan) the commanded orientation is
//    tested; where it is infeasible, the set-point is the orientation on the
//    geodesic from the commanded one towards the nearest feasible sphere
//    direction (a pure tilt: yaw kept) closest to the commanded one, found by
//    bisection on the feasibility test (bisection_steps halvings; the
//    returned end is always feasible). A check is spread over ticks, at most
//    checks_per_tick feasibility tests per tick, so no tick does more than
//    that many tests (the deadline, docs/faults.md). The flown set-point turns towards that
//    target at most max_rate_rad_s, and back to the commanded orientation at
//    the same rate once that is feasible again: the flown orientation is the
//    command times a body-frame tilt, and the rate limit applies to the tilt,
//    so the command's own motion and angular-velocity feed-forward are
//    followed unchanged. Position set-points are not changed.
//  * **land**: x, y and the heading held, the orientation set-point turned to
//    the nearest level one at max_rate_rad_s (after a failure whose scan found
//    feasible orientations: relaxed from level as above), z by the navigator's
//    axis limiter (flight/operator/operator_navigator.hpp) at land_rate_m_s.
//    Level first (flight/level_first_landing.hpp): the height is held (or
//    climbed to the turn clearance) until the set-point is level and the
//    measured tilt from it is within level_tolerance; then down. A failure
//    landing where hover is feasible nowhere (or the actuators no longer span
//    six degrees of freedom) cannot hold its height: it turns while it
//    descends. Touchdown (the set-point touchdown_gap_m below the drone while
//    |vz| < touchdown_speed_m_s for touchdown_hold_s, the rule of
//    flight/operator/operator_logic.hpp) disarms and ends the flight. Latched.
// Numbers: the airframe file's `flight: setpoint_relaxation:` section.
// No heap allocation after construction (fixed-size types throughout; the
// per-tick cost is at most checks_per_tick feasibility tests).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "core/actuator_failures.hpp"
#include "core/airframe.hpp"
#include "core/hover_problem.hpp"
#include "core/wrench_map.hpp"
#include "flight/flight_log.hpp"
#include "flight/level_first_landing.hpp"
#include "flight/operator/operator_navigator.hpp"
#include "flight/setpoint_trajectory.hpp"

namespace YAML {
class Node;
}

namespace momav::core {
struct AirframeFile;
}

namespace momav::flight {

struct SetpointRelaxationConfig {
  bool enabled = true;
  double thrust_reserve = 0.15;    // hover must fit in (1 - reserve) x max thrust per motor
  double max_rate_rad_s = 0.5;     // the flown orientation set-point turns at most this fast
  double check_period_s = 0.1;     // re-check of the commanded orientation
  int bisection_steps = 10;        // along the geodesic (1/1024 of the way)
  int checks_per_tick = 8;         // feasibility tests per control tick at most (scan and checks)
  double land_rate_m_s = 0.3;
  double max_acceleration_m_s2 = 0.5;
  double touchdown_gap_m = 0.10, touchdown_speed_m_s = 0.05, touchdown_hold_s = 0.3;
  // Level first, then down (keys level_first, level_tolerance_deg, turn_clearance_m).
  LevelFirstConfig level_first;
};
// The airframe file's `flight: setpoint_relaxation:` section (all keys
// optional; absent section: defaults). InputError naming file and field.
// From the `flight:` section node (undefined when absent):
SetpointRelaxationConfig parse_flight_section(const YAML::Node& flight, const std::string& origin);
// From an airframe file already read (core/airframe_file.hpp):
SetpointRelaxationConfig setpoint_relaxation_config(const core::AirframeFile& file);
// From YAML text (fuzz_setpoint_relaxation) or a file read for nothing else:
SetpointRelaxationConfig load_setpoint_relaxation_config(const std::string& airframe_path);
SetpointRelaxationConfig parse_setpoint_relaxation_config(const std::string& yaml_text, const std::string& origin);

// Hover feasibility of the airframe with failed actuators, in the flight
// loop: set_failures() and feasible() do not allocate.
class HoverFeasibility {
 public:
  // thrust_fraction: share of each motor's max thrust hover may use.
  HoverFeasibility(const core::Airframe& intact, double thrust_fraction);
  HoverFeasibility(const HoverFeasibility&) = delete;
  HoverFeasibility& operator=(const HoverFeasibility&) = delete;
  void set_failures(const core::ActuatorFailures& f);
  bool fully_actuated() const { return d_.fully_actuated(); }
  // Hover (m g along up, zero torque) at the gravity direction up_body (unit, body frame).
  bool feasible(const Eigen::Vector3d& up_body) const;
  long checks() const { return checks_; }
  const core::DegradedAirframe& degraded() const { return d_; }
  const core::HoverLimits& limits() const { return limits_; }  // units of the weight

 private:
  const core::Airframe& intact_;
  core::HoverLimits intact_limits_;  // units of the weight, scaled by thrust_fraction
  core::DegradedAirframe d_;
  core::HoverLimits limits_;
  core::WrenchMap map_;
  core::HoverProblem problem_;
  mutable long checks_ = 0;
};

enum class RelaxationMode { Off, Scanning, Relaxing, Landing };
const char* to_string(RelaxationMode m);

struct RelaxationStep {
  Setpoint setpoint;  // what to fly
  bool disarm = false;  // touchdown: disarm and end the flight
  const char* why = "";
};

class SetpointRelaxation {
 public:
  static constexpr int kSphere = 128;
  SetpointRelaxation(const core::Airframe& intact, const SetpointRelaxationConfig& config = {});

  // In the tick a new failure was detected (failures: all detected so far).
  void on_failures(const core::ActuatorFailures& failures, double now_s, FlightLog& log);
  // Every armed tick: the commanded set-point in, the one to fly out.
  // orientation: the measured one (the landing descends only once it is level).
  RelaxationStep step(const Setpoint& commanded, double now_s, double dt_s, const Eigen::Vector3d& position_m,
                      const Eigen::Vector3d& velocity_m_s, FlightLog& log,
                      const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity());
  // The height the drone rests at (the arming height): the landing's turn clearance counts from it.
  void set_rest_height(double z_m) { rest_z_ = z_m; }

  // A controlled landing for another reason (time limit, end of the set-points, a signal, the
  // operator's `land`): the landing below from `position_m`; `why` starts the log line. No-op when
  // already landing.
  void land(const Eigen::Vector3d& position_m, double now_s, FlightLog& log, const char* why);

  RelaxationMode mode() const { return mode_; }
  bool landing() const { return mode_ == RelaxationMode::Landing; }
  // Landing: still holding its height to turn level (false once descending, or not landing).
  bool leveling() const { return landing() && level_.phase() == LevelFirstLanding::Phase::Leveling; }
  // Largest angle between the flown and the commanded orientation so far (rad).
  double max_relaxation_rad() const { return max_relax_; }
  // Ticks in which the flown orientation differed from the commanded one.
  long relaxed_ticks() const { return relaxed_ticks_; }
  int feasible_directions() const { return n_feasible_; }  // of kSphere, after the scan
  bool touched_down() const { return touched_down_; }
  const HoverFeasibility& feasibility() const { return feas_; }
  const SetpointRelaxationConfig& config() const { return c_; }
  // Where hover is infeasible at the commanded up (body frame): the relaxed
  // up found by the geodesic bisection (for tests; allocation-free; the
  // whole check at once, as the flight does it over ticks).
  Eigen::Quaterniond relax_target(const Eigen::Quaterniond& commanded) const;
  // Most feasibility tests done in one step() so far.
  int max_checks_per_step() const { return max_checks_per_step_; }

 private:
  // One check of the commanded orientation, spread over ticks.
  struct Check {
    bool active = false, bisecting = false;
    Eigen::Quaterniond q_cmd = Eigen::Quaterniond::Identity();
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), axis = Eigen::Vector3d::UnitX();
    double angle = 0, lo = 0, hi = 1;
    int steps = 0;
  };
  void begin_check(Check& k, const Eigen::Quaterniond& commanded) const;
  // Up to `budget` feasibility tests; true when the check is done (target set).
  bool advance_check(Check& k, int& budget, Eigen::Quaterniond& target) const;

  // level_first false: a failure landing that cannot hold its height (turns while descending).
  void begin_landing(const Eigen::Vector3d& position_m, double now_s, FlightLog& log, const char* why,
                     bool level_first);
  // The relaxed orientation for the command q_cmd (Relaxing, and a landing after a failure).
  Eigen::Quaterniond relaxed(const Eigen::Quaterniond& q_cmd, double now_s, double dt_s, long checks0);
  void landing_step(RelaxationStep& out, double now_s, double dt_s, const Eigen::Vector3d& position_m,
                    const Eigen::Vector3d& velocity_m_s, const Eigen::Quaterniond& orientation, long checks0,
                    FlightLog& log);
  Eigen::Quaterniond turn_towards(const Eigen::Quaterniond& from, const Eigen::Quaterniond& to, double dt) const;

  SetpointRelaxationConfig c_;
  HoverFeasibility feas_;
  std::array<Eigen::Vector3d, kSphere> sphere_{};
  std::array<bool, kSphere> ok_{};
  int scanned_ = 0, n_feasible_ = 0;
  RelaxationMode mode_ = RelaxationMode::Off;
  Eigen::Quaterniond out_q_ = Eigen::Quaterniond::Identity();       // flown orientation
  Eigen::Quaterniond correction_ = Eigen::Quaterniond::Identity();  // target body-frame tilt of the command
  Eigen::Quaterniond correction_out_ = Eigen::Quaterniond::Identity();  // flown tilt (rate-limited towards the target)
  double next_check_ = 0;
  Check check_;
  int max_checks_per_step_ = 0;
  double max_relax_ = 0;
  long relaxed_ticks_ = 0;
  // Landing.
  AxisLimiter z_;
  Eigen::Vector3d land_xy_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond land_q_ = Eigen::Quaterniond::Identity();       // turning towards land_target_
  Eigen::Quaterniond land_target_ = Eigen::Quaterniond::Identity();  // level, the heading kept
  LevelFirstLanding level_;
  bool level_started_ = false, relax_landing_ = false;
  double rest_z_ = 0, touchdown_since_ = -1;
  bool touched_down_ = false;
  char touchdown_why_[FlightLog::kEventChars] = "touchdown: disarmed";
};

}  // namespace momav::flight
