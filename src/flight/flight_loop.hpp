#pragma once
// One control tick of the flight software, at a fixed rate: pose -> pose PID
// -> allocator -> hardware (throttles and arm set-points out, telemetry in),
// with the arming state machine and the failsafes. Time is passed in (the
// simulator's clock or the steady clock), so the same code flies the model
// and the drone. tick() does not allocate. Its steps, in order, each a
// member function of flight_loop.cpp: signals, pose, pose failsafe, landing
// request, arming (or the operator's), set-point (source -> failure
// relaxation -> shaper), control (PID -> allocator, or the stale-pose
// descent), outputs and telemetry, failure detection, battery and watchdog,
// log row.
//
// Failsafes that cut (each latches a Fault, sends throttle 0 at once and on
// every later tick, and prints one log line):
//   I2C write/read failures or short transfers to a board on every tick for
//   i2c_failure_hold_s (a failed transfer is retried on the next tick; the
//   boards keep the last commands meanwhile, and each board is talked to on its
//   own), or any at start-up; except an arm board in the air (below); stale pose
//   while not airborne;
//   allocator fault (max_fail; while a detected failure's reaction runs, an
//   unproducible wrench is answered best-effort and does not count, so only
//   non-finite solves can reach it); a controller's watchdog flag raised
//   watchdog_max_raises times within watchdog_window_s; battery below
//   min_battery_V for low_battery_hold_s; SIGINT/SIGTERM.
// An arm board lost in the air (its transfers failing for i2c_failure_hold_s while
// airborne): its firmware keeps driving its two arms to the last set-point it
// received (mcu_servo.ino has no I2C time-out), and the motor board is a separate
// device, so the drone has two jammed arms at those set-points and all its motors.
// They are declared jammed there (a detected failure, source i2c_link), the
// allocator and the set-point relaxation take them as any jam (hover on where the
// degraded airframe can, else land). Latched: a board that answers again stays
// jammed (a link that failed for 0.2 s is not trusted, and the allocator is not
// switched back and forth by a loose connector); it is retried every
// i2c_lost_board_retry_s with the jam angles, which also brings the arms back there
// should the board have restarted (its set-points then start at 0).
// Failsafes that land (latched, logged, failsafe() names them):
//   stale pose in the air (no pose update for stale_pose_s while airborne): the
//   open-loop descent of flight/stale_pose_descent.hpp, then disarm; a pose
//   back during it lands under control (the relaxation's landing). Before
//   that, a pose late by stale_pose.coast_after_s is flown open-loop on the
//   same prediction (hold), the PID again when a pose is back in time.
#include <array>
#include <chrono>
#include <cstdint>

#include "core/airframe.hpp"
#include "flight/allocation/allocator.hpp"
#include "flight/allocation/thrust_curve_map.hpp"
#include "flight/arming_state.hpp"
#include "flight/failure_detector.hpp"
#include "flight/flight_log.hpp"
#include "flight/pose_controller.hpp"
#include "flight/pose_input/pose_gate.hpp"
#include "flight/pose_input/pose_source.hpp"
#include "flight/setpoint_shaper.hpp"
#include "flight/setpoint_source.hpp"
#include "flight/stale_pose_descent.hpp"
#include "flight/tick_observer.hpp"
#include "flight/pose_input/state_estimator.hpp"
#include "hardware/momav_link.hpp"

namespace momav::flight {

struct FlightLoopOptions {
  double rate_hz = 250.0;
  double stale_pose_s = 0.100;
  double min_battery_V = 21.0;
  double low_battery_hold_s = 0.2;
  int watchdog_max_raises = 3;
  double watchdog_window_s = 2.0;
  bool auto_arm = false;         // arm once, as soon as allowed (simulation, tests)
  bool poll_interrupt = true;    // treat io::interrupted() as a fault (SIGINT/SIGTERM)
  // Pose -> velocity estimation for the PID. Difference = the
  // PID's own differencing of successive ticks' poses (the old behaviour).
  StateEstimatorOptions estimator{};
  // Integrals only above the arming height + pose_controller.integral_min_height_m
  // (off for simulated flights that start in the air).
  bool gate_integrals_by_height = true;
  // Actuator failure detection (flight/failure_detector.hpp); a detected
  // failure is logged and handed to the allocator, which drops it.
  hw::FailureDetectionConfig failure_detection;
  // Below this height over the arming height the motors may simply stop (disarm,
  // the end of a flight); above it a flight ends with a controlled landing.
  double safe_disarm_height_m = 0.2;
  // I2C transfers may fail (EMI, a board's brown-out) on consecutive ticks for this long before the
  // I2cFailure fault: each tick retries, and the boards hold the last throttles and arm set-points in
  // between. Below the motor board's own signal-loss stop (250 ms, docs/hardware-protocol), which
  // stops the motors anyway once writes fail for longer.
  double i2c_failure_hold_s = 0.2;
  // A lost arm board (above) is retried this often, not every tick: a transfer that times out
  // instead of failing at once (a board holding the clock line) then costs one tick in 25.
  double i2c_lost_board_retry_s = 0.1;
  // Plausibility of every pose before the estimator and the controllers see it (pose_input/pose_gate.hpp).
  PoseGateOptions pose_gate;
  // Every set-point passes this shaper before the pose controller (flight/setpoint_shaper.hpp).
  SetpointShaperConfig shaper;
  // The stale-pose failsafe's descent in the air (flight/stale_pose_descent.hpp).
  StalePoseConfig stale_pose;
  // The ground: no position set-point lies lower than this below the arming height. A source that
  // goes below it (a --setpoints file, a set-point step that shifts the landing's last point
  // underground) is held there; the drone rests on its legs instead of being pressed into the ground
  // by an unbounded position error. Deeper than the take-off/landing's press (0.05 m) and than the
  // relaxation landing's touchdown gap (0.10 m), which both rely on a set-point below the legs.
  // Infinity: no floor (a simulated flight armed in the air, where the arming height is not the ground).
  double setpoint_floor_below_arming_m = 0.15;
};

class OperatorLogic;
class SetpointRelaxation;

// A pose back during the stale-pose descent, against the open-loop prediction it replaces (the
// largest such return of the flight).
struct BlindReturn {
  bool seen = false;
  double t_s = 0, blind_s = 0;  // when it came back, and how long there was none (since the last one)
  double position_error_m = 0, orientation_error_deg = 0;
};

class FlightLoop {
 public:
  FlightLoop(const core::Airframe& airframe, Allocator& allocator, PoseController& controller, hw::MomavLink& link,
             PoseSource& pose, const SetpointSource& setpoints, FlightLog& log, FlightLoopOptions options = {});

  // Before the first tick: probe the controllers and read their state (arm
  // set-points are held at the measured angles). Returns false (fault
  // latched, logged) when a controller does not answer or a read fails.
  bool start(double now_s);
  // One tick. Returns false once the flight is over: trajectory complete
  // (disarmed), or a fault latched fault_linger_s ago.
  bool tick(double now_s);
  // Sends throttle 0 (on exit; also after a signal).
  void shutdown();

  void request_arm();
  void request_disarm();
  // Ends the flight with a controlled landing (the time limit, a signal, the
  // operator's `land`): x, y and yaw held, level, down at the relaxation's
  // land rate; touchdown disarms and ends the flight (flight/setpoint_relaxation.hpp).
  // Not airborne (disarmed, or armed below safe_disarm_height_m): disarms and ends.
  // `why` must outlive the next tick (a literal).
  void request_landing(const char* why);
  bool landing() const { return relaxation_landing(); }
  // SIGINT/SIGTERM seen by the loop (poll_interrupt): the first lands, a second cuts.
  int signals() const { return signals_; }
  bool completed() const { return completed_; }  // the set-points were flown to their end
  const BlindReturn& blind_return() const { return blind_return_; }
  // The landing that ran was the relaxation's reaction to a detected failure.
  bool failure_landing() const { return relaxation_landing() && !landing_requested_; }
  bool hangup_seen() const { return hangup_seen_; }
  const ArmingStateMachine& arming() const { return arming_; }
  Fault fault() const { return arming_.fault(); }
  const hw::HardwareState& hardware_state() const { return hw_; }
  const hw::ArmArray& commanded_throttle() const { return throttle_; }
  double armed_time_s() const { return t_armed_; }
  // Optional: called once per tick with the tick's row (telemetry); nullptr = none.
  void set_tick_observer(TickObserver* observer) { observer_ = observer; }
  const StateEstimator& estimator() const { return est_; }
  // Radio operation (operator_logic.hpp): arming by switch, set-points from the
  // sticks, link-loss reaction; `setpoints` is then not used. Before start().
  void set_operator(OperatorLogic* op) { op_ = op; }
  double first_armed_time_s() const { return t_first_armed_; }  // -1: never armed
  int wrench_rejections() const { return wrench_rejections_; }
  const FailureDetector& failure_detector() const { return detector_; }
  const SetpointShaper& setpoint_shaper() const { return shaper_; }
  // A failsafe that lands instead of cutting ("stale_pose"), latched; nullptr: none.
  const char* failsafe() const { return failsafe_; }
  bool stale_pose_descent() const { return stale_.descending(); }
  const StalePoseDescent& stale_descent() const { return stale_; }
  // Arm controller k (hardware file order) lost in the air and flown as two jammed arms (latched).
  bool arm_board_lost(int controller) const { return boards_[std::size_t(1 + controller)].lost; }
  // Any arm board lost: arming again is refused (its arms stay wherever it holds them) until a restart.
  bool any_arm_board_lost() const;
  // Poses rejected before the estimator (non-finite, outside the volume, not advancing, a jump).
  const PoseRejectionCounts& pose_rejections() const { return gate_.counts(); }
  // After a detected failure: relax the orientation set-point or land
  // (flight/setpoint_relaxation.hpp); nullptr = none. Before start().
  void set_setpoint_relaxation(SetpointRelaxation* r) { relax_ = r; }
  // The motors' thrust curve (flight/allocation/thrust_curve_map.hpp): the allocator's throttles are
  // thrusts in units of thrust_scale_N, sent as the curve's throttles at the measured battery voltage;
  // nullptr: sent as they are. Must outlive the loop. Before start().
  void set_thrust_curve(const ThrustCurveMap* curve, double thrust_scale_N) {
    curve_ = curve;
    thrust_scale_N_ = thrust_scale_N;
  }

  double fault_linger_s = 0.3;  // keep sending throttle 0 this long after a fault, then end

 private:
  // The steps of tick(), in order.
  double tick_period(double now);
  void handle_signals(double now);
  bool poll_pose(double now);                  // true: the pose is fresh
  void pose_failsafe(double now, bool fresh);  // stale pose: descend (in the air) or cut
  void apply_landing_request(double now);
  void arming_step(double now, double dt, bool fresh);
  void operator_step(double now, double dt, bool fresh);
  Setpoint flown_setpoint(double now, double dt);  // source -> failure relaxation -> shaper
  void control(const Setpoint& sp, double now, double dt, FlightLogRow& row);
  void stale_pose_control(double now, double dt, FlightLogRow& row);
  void allocate(const Eigen::Quaterniond& q, const Eigen::Vector3d& F, const Eigen::Vector3d& M, double now,
                double dt, FlightLogRow& row);
  void end_of_setpoints(double now);
  void outputs_and_telemetry(double now);
  void detect_failures(double now);
  void battery_check(double now);
  void watchdog_check(double now);
  void log_row(FlightLogRow& row, const Setpoint& sp, bool open_loop, double now,
               const std::chrono::steady_clock::time_point& wall0);
  bool keep_going(double now) const;

  void latch(Fault f, double now, const char* detail);
  // board: 0 the motor controller, 1 + k arm controller k.
  void check_link(int board, const hw::LinkError& e, double now);
  void lose_arm_board(int controller, double now);
  void read_telemetry(double now);
  void write_outputs(double now);
  void cut(double now);
  void arm_now(double now);
  bool airborne() const;
  bool relaxation_landing() const;
  void log_event(double now, const char* fmt, ...) __attribute__((format(printf, 3, 4)));

  const core::Airframe& af_;
  Allocator& alloc_;
  PoseController& pid_;
  hw::MomavLink& link_;
  PoseSource& pose_;
  const SetpointSource& sp_;
  FlightLog& log_;
  FlightLoopOptions o_;
  ArmingStateMachine arming_;
  bool arm_requested_ = false;
  bool ever_armed_ = false;

  StateEstimator est_;
  PoseSample pose_sample_;
  bool have_pose_ = false;
  double last_pose_t_ = -1e9, last_tick_t_ = -1e9, t_armed_ = 0, t_fault_ = 0;
  double low_battery_since_ = -1;
  bool watchdog_prev_ = false;
  static constexpr int kMaxRaises = 16;
  double raise_t_[kMaxRaises] = {};
  int raise_head_ = 0;
  hw::HardwareState hw_;
  hw::ArmArray throttle_{}, arm_sp_{};
  bool have_arm_sp_ = false;
  bool done_ = false;
  TickObserver* observer_ = nullptr;
  OperatorLogic* op_ = nullptr;
  double z_armed_ = 0, t_first_armed_ = -1;
  // The velocities (world) at the last tick flown on a measured pose: the stale-pose prediction starts from them.
  Eigen::Vector3d v_measured_ = Eigen::Vector3d::Zero(), w_measured_ = Eigen::Vector3d::Zero();
  int wrench_rejections_ = 0;
  bool wrench_prev_ = false;
  bool floor_logged_ = false;  // the set-point floor's event, once per flight
  double blind_since_ = 0;     // the last pose before the stale-pose descent began
  BlindReturn blind_return_;
  FailureDetector detector_;
  SetpointRelaxation* relax_ = nullptr;
  const char* landing_request_ = nullptr;
  bool landing_requested_ = false, completed_ = false;
  int signals_ = 0;
  PoseGate gate_;
  SetpointShaper shaper_;
  bool rejection_logged_[8] = {};
  bool hangup_seen_ = false;
  struct BoardLink {
    bool failed_now = false;  // a transfer failed this tick
    bool read_ok = false;     // its telemetry was read this tick
    bool skip = false;        // lost and not due for a retry this tick
    double fail_since = -1;   // first tick of the current run of failed transfers; -1: none
    int failed_ticks = 0;
    bool lost = false;        // an arm board flown as jammed arms (latched)
    double next_retry = 0;
  };
  std::array<BoardLink, 1 + hw::kMaxArmControllers> boards_{};
  hw::ArmArray wire_arm_sp_{};  // the last arm set-points delivered to the boards
  std::uint32_t wire_arm_sp_known_ = 0;  // bit i: arm i's has been
  bool rearm_refusal_logged_ = false;
  bool starting_ = false;        // start(): a failure is a fault at once
  StalePoseDescent stale_;
  const char* failsafe_ = nullptr;
  const ThrustCurveMap* curve_ = nullptr;
  double thrust_scale_N_ = 0;
  Eigen::Vector3d force_cmd_ = Eigen::Vector3d::Zero(), torque_cmd_ = Eigen::Vector3d::Zero();  // to the allocator
};

}  // namespace momav::flight
