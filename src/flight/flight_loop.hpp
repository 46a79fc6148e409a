#pragma once
// One control tick of the flight software, at a fixed rate: pose -> pose PID
// -> allocator -> hardware (throttles and arm set-points out, telemetry in),
// with the arming state machine and the failsafes. Time is passed in (the
// simulator's clock or the steady clock), so the same code flies the model
// and the drone. tick() does not allocate.
//
// Failsafes (each latches a Fault, sends throttle 0 at once and on every
// later tick, and prints one log line):
//   I2C write/read failure or short transfer; stale pose (no update for
//   stale_pose_s while armed); allocator fault (max_fail); a controller's
//   watchdog flag raised watchdog_max_raises times within watchdog_window_s;
//   battery below min_battery_V for low_battery_hold_s; SIGINT/SIGTERM.
#include "core/airframe.hpp"
#include "flight/allocation/allocator.hpp"
#include "flight/arming_state.hpp"
#include "flight/failure_detector.hpp"
#include "flight/flight_log.hpp"
#include "flight/pose_controller.hpp"
#include "flight/pose_input/pose_gate.hpp"
#include "flight/pose_input/pose_source.hpp"
#include "flight/setpoint_source.hpp"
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
  // Plausibility of every pose before the estimator and the controllers see it (pose_input/pose_gate.hpp).
  PoseGateOptions pose_gate;
};

class OperatorLogic;
class SetpointRelaxation;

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
  // Poses rejected before the estimator (non-finite, outside the volume, not advancing, a jump).
  const PoseRejectionCounts& pose_rejections() const { return gate_.counts(); }
  // After a detected failure: relax the orientation set-point or land
  // (flight/setpoint_relaxation.hpp); nullptr = none. Before start().
  void set_setpoint_relaxation(SetpointRelaxation* r) { relax_ = r; }

  double fault_linger_s = 0.3;  // keep sending throttle 0 this long after a fault, then end

 private:
  void latch(Fault f, double now, const char* detail);
  void check_link(const hw::LinkError& e, double now);
  void write_outputs(double now);
  void cut(double now);
  void arm_now(double now);
  void handle_signals(double now);
  void apply_landing_request(double now);
  bool airborne() const;
  void operator_tick(double now, double dt, bool pose_fresh);  // flight_loop_operator.cpp
  Setpoint operator_setpoint() const;
  Setpoint relaxed_setpoint(const Setpoint& sp, double now, double dt);  // flight_loop_relaxation.cpp
  bool relaxation_landing() const;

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
  int wrench_rejections_ = 0;
  bool wrench_prev_ = false;
  FailureDetector detector_;
  SetpointRelaxation* relax_ = nullptr;
  const char* landing_request_ = nullptr;
  bool landing_requested_ = false, completed_ = false;
  int signals_ = 0;
  PoseGate gate_;
  bool rejection_logged_[8] = {};
  bool hangup_seen_ = false;
};

}  // namespace momav::flight
