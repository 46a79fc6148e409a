// The flight loop (flight/flight_loop.hpp): tick() and its steps, in the order they run.
#include "flight/flight_loop.hpp"

#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "flight/operator/operator_logic.hpp"
#include "flight/operator/radio_link_state.hpp"
#include "flight/setpoint_relaxation.hpp"
#include "io/interrupt.hpp"

namespace momav::flight {
using namespace momav::core;

FlightLoop::FlightLoop(const Airframe& af, Allocator& alloc, PoseController& pid, hw::MomavLink& link,
                       PoseSource& pose, const SetpointSource& sp, FlightLog& log, FlightLoopOptions o)
    : af_(af), alloc_(alloc), pid_(pid), link_(link), pose_(pose), sp_(sp), log_(log), o_(o), est_(o.estimator),
      detector_(o.failure_detection), gate_(o.pose_gate), shaper_(o.shaper),
      stale_(o.stale_pose, af.mass_kg.value_or(0.0), af.gravity_m_s2,
             af.inertia_kg_m2.value_or(Eigen::Vector3d::Zero())) {}

// ---- tick ----

bool FlightLoop::tick(double now) {
  const auto wall0 = std::chrono::steady_clock::now();
  const double dt = tick_period(now);
  handle_signals(now);
  const bool fresh = poll_pose(now);
  pose_failsafe(now, fresh);
  apply_landing_request(now);
  arming_step(now, dt, fresh);
  Setpoint sp;
  FlightLogRow row;
  const bool open_loop = arming_.armed() && stale_.active();
  if (arming_.armed()) {
    if (stale_.descending()) {
      stale_pose_control(now, dt, row);
      sp.position_m = stale_.predicted_position();
      sp.orientation = stale_.orientation();
    } else {
      sp = flown_setpoint(now, dt);
      if (stale_.holding())
        stale_pose_control(now, dt, row);  // the pose is late: open-loop on the trim until it is back or stale
      else
        control(sp, now, dt, row);
      end_of_setpoints(now);
    }
  }
  outputs_and_telemetry(now);
  detect_failures(now);
  battery_check(now);
  watchdog_check(now);
  log_row(row, sp, open_loop, now, wall0);
  return keep_going(now);
}

double FlightLoop::tick_period(double now) {
  double dt = now - last_tick_t_;
  if (!(dt > 0) || dt > 10.0 / o_.rate_hz) dt = 1.0 / o_.rate_hz;
  last_tick_t_ = now;
  return dt;
}

// SIGINT/SIGTERM: the first one lands when airborne (else ends the flight), a
// second one cuts (fault signal). SIGHUP (the terminal is gone): with a
// transmitter the operator keeps control and the flight goes on; without one
// nobody can type `land` or press Ctrl-C any more, so it lands.
void FlightLoop::handle_signals(double now) {
  if (!o_.poll_interrupt) return;
  char d[160];
  const int n = io::interrupt_count() > 0 ? io::interrupt_count() : (io::interrupted() ? 1 : 0);
  if (n > signals_) {
    signals_ = n;
    if (n == 1 && airborne() && relax_) {
      log_event(now, "signal %d received", io::interrupt_signal());
      if (relaxation_landing() || stale_.descending())
        log_.event(now, "already landing: the landing goes on (a second signal cuts the motors)");
      else
        request_landing("signal received: landing (a second signal cuts the motors)");
    } else {
      std::snprintf(d, sizeof d, "signal %d received%s", io::interrupt_signal(), n > 1 ? " again" : "");
      latch(Fault::Signal, now, d);
    }
  }
  if (io::hangup_received() && !hangup_seen_) {
    hangup_seen_ = true;
    if (op_) {
      log_.event(now, "SIGHUP (terminal gone): the transmitter keeps control, flight goes on");
    } else {
      log_.event(now, "SIGHUP (terminal gone)");
      request_landing("SIGHUP: nobody can type commands any more: landing");
    }
  }
}

// Every pose passes the gate before the estimator; only a new, plausible pose is a measurement.
bool FlightLoop::poll_pose(double now) {
  PoseSample s;
  if (pose_.poll(s)) {
    const PoseRejection why = gate_.check(s, now);
    if (why == PoseRejection::None) {
      pose_sample_ = s;
      have_pose_ = true;
      last_pose_t_ = now;
      est_.add(s, now);
    } else if (!rejection_logged_[int(why)]) {
      rejection_logged_[int(why)] = true;  // the first of each kind; all are counted
      log_event(now, "pose rejected (%s): counted, not used (a pose not updated is stale)", to_string(why));
    }
  }
  return have_pose_ && now - last_pose_t_ <= o_.stale_pose_s + 1e-9;
}

// A late pose in the air (none for coast_after_s, frames missing): the open-loop hold of
// flight/stale_pose_descent.hpp from the last estimate, closed loop again when a pose is back. Stale
// (none for stale_pose_s) while armed: in the air the open-loop descent from that prediction,
// latched; on the ground (or with the descent disabled) throttle 0. A pose back during the descent:
// the failsafe stays latched and the drone lands under control from where it is.
void FlightLoop::pose_failsafe(double now, bool fresh) {
  if (!arming_.armed()) return;
  const double age = now - last_pose_t_;
  const bool can_descend = o_.stale_pose.enabled && af_.mass_kg && airborne();
  const bool polyfit = o_.estimator.kind == EstimatorKind::PolynomialFit;
  const StateEstimate& e = est_.estimate();
  if (fresh && age > o_.stale_pose.coast_after_s && !stale_.active() && can_descend)
    stale_.hold(now, polyfit ? e.position_m : pose_sample_.position_m, v_measured_,
                polyfit ? e.orientation : pose_sample_.orientation, w_measured_, age);
  if (fresh && age <= o_.stale_pose.coast_after_s && stale_.holding()) stale_.end();  // back in time
  if (!fresh && !stale_.descending()) {
    char d[160];
    std::snprintf(d, sizeof d, "no pose update for %.0f ms (limit %.0f ms)", 1e3 * age, 1e3 * o_.stale_pose_s);
    if (!can_descend) {
      stale_.end();
      latch(Fault::StalePose, now, d);
      return;
    }
    if (!stale_.holding())
      stale_.hold(now, polyfit ? e.position_m : pose_sample_.position_m, v_measured_,
                  polyfit ? e.orientation : pose_sample_.orientation, w_measured_, age);
    stale_.descend(now, z_armed_);
    blind_since_ = last_pose_t_;  // the last pose before the loss
    failsafe_ = "stale_pose";
    log_event(now,
              "FAILSAFE stale_pose: %s; descending open-loop at %.2f m/s from the predicted pose (rotation "
              "braked, attitude dead-reckoned), motors off %.1f s after the predicted touchdown (at most %.0f s); "
              "latched",
              d, o_.stale_pose.descent_rate_m_s, o_.stale_pose.ground_hold_s, o_.stale_pose.max_descent_s);
    return;
  }
  if (fresh && stale_.descending()) {
    // How far the open-loop prediction was from the drone when the pose came back: beyond the
    // outcome's bounds it was out of control while nobody could see it (flight_outcome.hpp).
    const double pe = (pose_sample_.position_m - stale_.predicted_position()).norm();
    const double oe = pose_sample_.orientation.angularDistance(stale_.orientation()) * 180.0 / M_PI;
    const double blind = now - blind_since_;
    if (!blind_return_.seen || pe > blind_return_.position_error_m || oe > blind_return_.orientation_error_deg)
      blind_return_ = {true, now, blind, pe, oe};
    log_event(now, "pose back after %.2f s without one: %.2f m and %.1f deg from the open-loop prediction", blind, pe,
              oe);
    stale_.end();
    shaper_.reset(pose_sample_.position_m, pose_sample_.orientation);
    if (relax_) {
      relax_->land(pose_sample_.position_m, now, log_, "pose back during the stale-pose descent (failsafe latched)");
    } else {
      log_.event(now, "pose back during the stale-pose descent: no landing available, disarmed");
      arming_.request_disarm();
      done_ = true;
    }
  }
}

void FlightLoop::request_landing(const char* why) { landing_request_ = why; }

void FlightLoop::apply_landing_request(double now) {
  if (!landing_request_) return;
  if (stale_.holding()) return;  // kept until the pose is back (landing from it) or the descent begins
  const char* why = landing_request_;
  landing_request_ = nullptr;
  if (relaxation_landing() || stale_.descending()) return;
  if (airborne() && relax_) {
    landing_requested_ = true;
    relax_->land(pose_sample_.position_m, now, log_, why);
    return;
  }
  if (arming_.armed()) arming_.request_disarm();
  done_ = true;
  log_event(now, "%s; not airborne: disarmed, flight ended", why);
}

void FlightLoop::arming_step(double now, double dt, bool fresh) {
  if (op_) {
    operator_step(now, dt, fresh);
  } else if ((arm_requested_ || (o_.auto_arm && !ever_armed_)) && arming_.state() == ArmState::Disarmed && !done_) {
    if (any_arm_board_lost()) {  // its arms are jammed wherever it holds them: not again before a restart
      if (!rearm_refusal_logged_) log_.event(now, "arming refused: an arm board was lost in flight (restart needed)");
      rearm_refusal_logged_ = true;
    } else if (arming_.request_arm(fresh)) {
      arm_now(now);
    }
  }
}

// Radio operation (flight/operator/operator_logic.hpp): arming by the switch, with the checks of
// operator_arming.hpp (the wrench set-point the drone would get is previewed while disarmed).
void FlightLoop::operator_step(double now, double dt, bool fresh) {
  ArmingChecks c;
  c.fault_latched = arming_.fault() != Fault::None || any_arm_board_lost();  // a lost arm board: restart needed
  c.pose_fresh = fresh;
  c.battery_V = hw_.motor.voltage_V;
  c.min_battery_V = o_.min_battery_V;
  if (!arming_.armed()) {
    const Setpoint pv = op_->preview_setpoint();
    const PoseTarget t{pv.position_m, pv.orientation, pv.velocity_m_s, pv.angular_velocity_rad_s,
                       pv.acceleration_m_s2, pv.angular_acceleration_rad_s2};
    pid_.preview(pose_sample_.position_m, pose_sample_.orientation, t, c.force_N, c.torque_Nm);
  }
  const OperatorStep st =
      op_->step(now, dt, c, arming_.armed(), pose_sample_.position_m, pid_.velocity_estimate(), log_,
                pose_sample_.orientation);
  if (st.cut) latch(Fault::RadioLinkLost, now, st.why);
  if (st.arm && arming_.state() == ArmState::Disarmed && !done_ && arming_.request_arm(fresh)) arm_now(now);
  if (st.disarm && arming_.armed()) {
    arming_.request_disarm();
    log_.event(now, st.why);
  }
  if (st.end_flight) done_ = true;
}

void FlightLoop::arm_now(double now) {
  t_armed_ = now;
  if (t_first_armed_ < 0) t_first_armed_ = now;
  z_armed_ = pose_sample_.position_m.z();
  if (relax_) relax_->set_rest_height(z_armed_);
  ever_armed_ = true;
  pid_.reset();
  shaper_.reset(pose_sample_.position_m, pose_sample_.orientation);  // set-points start where the drone is
  shaper_.set_floor(z_armed_ - o_.setpoint_floor_below_arming_m);
  stale_.reset();
  ArmVector a(af_.arm_count());
  for (int i = 0; i < af_.arm_count(); ++i) a[i] = hw_.arm_position_rad[i];
  alloc_.reset(a);
  detector_.on_armed(now);
  log_.event(now, "armed");
}

// The set-point flown this tick: the source's (the operator's navigator or the set-point source), the
// failure relaxation's (a relaxed orientation, or its landing), then the shaper's limits.
Setpoint FlightLoop::flown_setpoint(double now, double dt) {
  Setpoint sp = op_ ? op_->setpoint() : sp_.at(now - t_armed_);
  if (relax_) {
    const RelaxationStep st =
        relax_->step(sp, now, dt, pose_sample_.position_m, pid_.velocity_estimate(), log_, pose_sample_.orientation);
    if (st.disarm && arming_.armed()) {
      arming_.request_disarm();
      done_ = true;
      log_.event(now, st.why);
    }
    sp = st.setpoint;
  }
  // The event for a source that goes under the floor (by more than 1 cm: the sticks' lowest set-point, 0.15 m
  // under the motion capture's zero, lies on it within the arming height's noise).
  if (!floor_logged_ && !relaxation_landing() && sp.position_m.z() < shaper_.floor() - 0.01) {
    floor_logged_ = true;
    log_event(now, "position set-point below the ground (more than %.2f m under the arming height): held there",
              o_.setpoint_floor_below_arming_m);
  }
  return shaper_.step(sp, dt);
}

// Pose PID (on the estimator's state, or the PID's own differencing), then the allocator.
void FlightLoop::control(const Setpoint& sp, double now, double dt, FlightLogRow& row) {
  const PoseTarget target{sp.position_m, sp.orientation, sp.velocity_m_s, sp.angular_velocity_rad_s,
                          sp.acceleration_m_s2, sp.angular_acceleration_rad_s2};
  const bool polyfit = o_.estimator.kind == EstimatorKind::PolynomialFit;
  const StateEstimate& e = est_.estimate();
  const Eigen::Vector3d& p = polyfit ? e.position_m : pose_sample_.position_m;
  const Eigen::Quaterniond& q = polyfit ? e.orientation : pose_sample_.orientation;
  pid_.set_integral_active(!o_.gate_integrals_by_height || p.z() > z_armed_ + pid_.gains().integral_min_height_m);
  if (polyfit)
    pid_.update(p, q, e.velocity_m_s, e.angular_velocity_rad_s, target, dt);
  else
    pid_.update(p, q, target, dt);
  if (pid_.wrench_limited() && !wrench_prev_) {
    ++wrench_rejections_;
    log_event(now, "wrench set-point beyond %.1f N / %.2f N m rejected: clamped to the limits",
              pid_.gains().max_force_N, pid_.gains().max_torque_Nm);
  }
  wrench_prev_ = pid_.wrench_limited();
  // The stale-pose prediction starts from, and its trim learns from, ticks flown on a recent pose only.
  if (now - last_pose_t_ <= o_.stale_pose.coast_after_s) {
    v_measured_ = polyfit ? e.velocity_m_s : pid_.velocity_estimate();
    w_measured_ = polyfit ? e.angular_velocity_rad_s : pid_.angular_velocity_estimate();
    stale_.observe(pid_.force_world(), pid_.torque_world(), v_measured_, w_measured_, q, dt);
  }
  allocate(q, pid_.force_world(), pid_.torque_world(), now, dt, row);
}

// No recent pose: the open-loop hold or descent at the predicted attitude; the descent's time is bounded.
void FlightLoop::stale_pose_control(double now, double dt, FlightLogRow& row) {
  Eigen::Vector3d F, M;
  stale_.step(dt, F, M);
  allocate(stale_.orientation(), F, M, now, dt, row);
  if (stale_.expired(now) && arming_.armed()) {
    stale_.end();
    arming_.request_disarm();
    done_ = true;
    log_.event(now, "stale-pose descent over (predicted touchdown + hold, or its time limit): disarmed");
  }
}

// While a detected failure's reaction runs, a wrench the remaining actuators cannot produce is answered
// by the nearest one they can (AllocatorInput::degraded) instead of counting towards max_fail.
void FlightLoop::allocate(const Eigen::Quaterniond& q, const Eigen::Vector3d& F, const Eigen::Vector3d& M, double now,
                          double dt, FlightLogRow& row) {
  force_cmd_ = F;
  torque_cmd_ = M;
  AllocatorInput in;
  in.orientation = q;
  in.force_world_N = F;
  in.torque_world_Nm = M;
  in.dt_s = dt;
  in.degraded = detector_.detected_count() > 0;
  const AllocatorOutput& out = alloc_.allocate(in);
  row.allocator_status = std::uint8_t(out.status);
  row.iterations = std::uint8_t(std::min(out.iterations, 255));
  if (out.fault) {
    char d[160];
    std::snprintf(d, sizeof d, "allocator %s failed %d times in a row (max_fail)", alloc_.name(),
                  out.consecutive_failures);
    latch(Fault::AllocatorFault, now, d);
    return;
  }
  // With the thrust curve: the allocator's throttle is the thrust / thrust_scale_N_, sent as the
  // curve's throttle at the battery voltage last measured.
  const double v = curve_ ? curve_->supply_V(hw_.motor.voltage_V) : 0.0;
  for (int i = 0; i < af_.arm_count(); ++i) {
    throttle_[i] = curve_ ? curve_->throttle(out.throttle[i] * thrust_scale_N_, v) : out.throttle[i];
    arm_sp_[i] = out.arm_angle_rad[i];
  }
}

// The set-point source's end: land when in the air, else disarm.
void FlightLoop::end_of_setpoints(double now) {
  if (op_ || !arming_.armed() || now - t_armed_ < sp_.duration_s() || relaxation_landing()) return;
  if (airborne() && relax_) {
    landing_requested_ = completed_ = true;
    relax_->land(pose_sample_.position_m, now, log_, "set-points ended in the air");
  } else {
    arming_.request_disarm();
    done_ = true;
    completed_ = true;
    log_.event(now, "trajectory complete; disarmed");
  }
}

// Each board is written and read on its own, so one that fails keeps none of the others from their
// commands. A lost arm board is tried only every i2c_lost_board_retry_s.
void FlightLoop::outputs_and_telemetry(double now) {
  for (BoardLink& b : boards_) {
    b.failed_now = b.read_ok = false;
    b.skip = b.lost && now < b.next_retry - 1e-9;
    if (b.lost && !b.skip) b.next_retry = now + o_.i2c_lost_board_retry_s;
  }
  write_outputs(now);
  if (arming_.fault() != Fault::I2cFailure) read_telemetry(now);
  const auto& c = link_.codec().config();
  for (int board = 0; board <= c.arm_controller_count; ++board) {
    BoardLink& b = boards_[std::size_t(board)];
    if (b.failed_now) {
      ++b.failed_ticks;
    } else if (!b.skip && b.fail_since >= 0) {
      const int addr = board == 0 ? c.motor_address : c.arm_controllers[std::size_t(board - 1)].address;
      if (b.lost)
        log_event(now, "I2C arm board 0x%02x answers again after %d failed tick(s) (%.0f ms): its arms stay flown as "
                  "jammed (latched)", addr, b.failed_ticks, 1e3 * (now - b.fail_since));
      else
        log_event(now, "I2C transfers succeed again after %d failed tick(s) (%.0f ms) to 0x%02x", b.failed_ticks,
                  1e3 * (now - b.fail_since), addr);
      b.fail_since = -1;
      b.failed_ticks = 0;
    }
  }
}

void FlightLoop::read_telemetry(double now) {
  BoardLink& m = boards_[0];
  const hw::LinkError e = link_.read_motor_state(hw_);
  m.read_ok = !e.failed;
  check_link(0, e, now);
  for (int k = 0; k < link_.codec().config().arm_controller_count; ++k) {
    BoardLink& b = boards_[std::size_t(1 + k)];
    if (arming_.fault() == Fault::I2cFailure) return;
    if (b.skip) continue;
    const hw::LinkError ek = link_.read_arm_state(k, hw_);
    b.read_ok = !ek.failed;
    check_link(1 + k, ek, now);
  }
}

// Actuator failures: the allocator drops what the telemetry shows failed; the relaxation checks where
// the degraded airframe can still hover.
void FlightLoop::detect_failures(double now) {
  const int known = detector_.detected_count();
  const auto& c = link_.codec().config();
  std::uint32_t stale_arms = 0;
  for (int k = 0; k < c.arm_controller_count; ++k)
    if (!boards_[std::size_t(1 + k)].read_ok)
      for (int arm : c.arm_controllers[std::size_t(k)].slot_arms)
        if (arm >= 0) stale_arms |= 1u << arm;
  if (!(arming_.armed() && arming_.fault() == Fault::None &&
        detector_.update(now, throttle_, arm_sp_, hw_, !boards_[0].read_ok, stale_arms)))
    return;
  alloc_.set_failures(detector_.failures());
  if (relax_) relax_->on_failures(detector_.failures(), now, log_);
  for (int k = known; k < detector_.detected_count(); ++k) {
    const DetectedFailure& f = detector_.detected(k);
    log_event(now, "FAILURE %s on arm %d detected (symptom since %.3f s); allocator reconfigured",
              f.kind == FailureKind::MotorOut ? "motor out" : "arm jam", f.arm, f.onset_s);
  }
}

void FlightLoop::battery_check(double now) {
  if (arming_.fault() == Fault::I2cFailure) return;
  // With a transmitter, a low battery while disarmed only blocks arming (operator_arming.hpp).
  if (hw_.motor.voltage_V < o_.min_battery_V && (!op_ || arming_.armed())) {
    if (low_battery_since_ < 0) low_battery_since_ = now;
    if (now - low_battery_since_ >= o_.low_battery_hold_s - 1e-9) {
      char d[160];
      std::snprintf(d, sizeof d, "battery %.2f V below %.2f V", hw_.motor.voltage_V, o_.min_battery_V);
      latch(Fault::LowBattery, now, d);
    }
  } else {
    low_battery_since_ = -1;
  }
}

// A raised watchdog flag is logged; watchdog_max_raises rises within watchdog_window_s latch the fault.
void FlightLoop::watchdog_check(double now) {
  if (arming_.fault() == Fault::I2cFailure) return;
  const bool wd = hw_.any_watchdog();
  if (wd && !watchdog_prev_) {
    raise_t_[raise_head_] = now;
    raise_head_ = (raise_head_ + 1) % kMaxRaises;
    int recent = 0;
    for (double t : raise_t_)
      if (t > 0 && now - t <= o_.watchdog_window_s) ++recent;
    char who[64] = "";
    int used = std::snprintf(who, sizeof who, "%s", hw_.motor.watchdog ? "0x09 " : "");
    for (int k = 0; k < hw::kMaxArmControllers; ++k)
      if (hw_.arm_watchdog[k] && used >= 0 && used < int(sizeof who))
        used += std::snprintf(who + used, sizeof who - std::size_t(used), "arm%d ", k);
    char d[160];
    std::snprintf(d, sizeof d, "watchdog flag raised (%s), %d time(s) in %.1f s", who, recent, o_.watchdog_window_s);
    if (recent >= o_.watchdog_max_raises)
      latch(Fault::Watchdog, now, d);
    else
      log_.event(now, d);
  }
  watchdog_prev_ = wd;
}

// The tick's row: pose, flown set-point, the wrench sent to the allocator, outputs, telemetry, errors.
// While no pose arrives (the stale-pose descent) the pose columns are the dead-reckoned prediction and
// the error columns 0: there is nothing to measure them with.
void FlightLoop::log_row(FlightLogRow& row, const Setpoint& sp, bool open_loop, double now,
                         const std::chrono::steady_clock::time_point& wall0) {
  row.t_s = now;
  row.state = std::uint8_t(arming_.state());
  // Without a pose (the stale-pose descent) the pose columns hold the dead-reckoned prediction.
  const Eigen::Vector3d& p = open_loop ? stale_.predicted_position() : pose_sample_.position_m;
  const Eigen::Quaterniond& q = open_loop ? stale_.orientation() : pose_sample_.orientation;
  const bool armed = arming_.armed();
  for (int k = 0; k < 3; ++k) {
    row.position_m[k] = float(p[k]);
    row.setpoint_position_m[k] = float(sp.position_m[k]);
    row.force_world_N[k] = float(armed ? force_cmd_[k] : pid_.force_world()[k]);
    row.torque_world_Nm[k] = float(armed ? torque_cmd_[k] : pid_.torque_world()[k]);
  }
  row.orientation_wxyz = {float(q.w()), float(q.x()), float(q.y()), float(q.z())};
  row.setpoint_orientation_wxyz = {float(sp.orientation.w()), float(sp.orientation.x()), float(sp.orientation.y()),
                                   float(sp.orientation.z())};
  float vert = 0;
  for (int i = 0; i < af_.arm_count(); ++i) {
    row.throttle[i] = float(hw::safe_throttle(throttle_[i]));
    row.arm_setpoint_rad[i] = float(arm_sp_[i]);
    row.arm_angle_rad[i] = float(hw_.arm_position_rad[i]);
    row.current_A[i] = float(hw_.motor.current_A[i]);
    row.rpm[i] = float(hw_.motor.rpm[i]);
    if (af_.arms[i].kind == ArmKind::Rotating)
      vert = std::max(vert, float(std::abs((q * af_.arms[i].rotation_axis).z())));
  }
  row.max_axis_vertical = vert;
  row.radio_link = op_ ? std::uint8_t(radio_link_state(op_->input(), now)) : std::uint8_t(0);
  row.radio_link_quality_pct = op_ ? std::int16_t(op_->input().link_quality_pct()) : std::int16_t(-1);
  row.voltage_V = float(hw_.motor.voltage_V);
  row.position_error_mm = open_loop ? 0.0f : float(1e3 * (sp.position_m - p).norm());
  row.orientation_error_deg =
      open_loop ? 0.0f : float(rotation_vector(sp.orientation * q.conjugate()).norm() * 180.0 / M_PI);
  row.compute_us =
      float(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - wall0).count());
  if (observer_) {
    observer_->on_tick(FlightTick{row, arming_.fault(), log_, row.radio_link});
    // The logged compute time includes the observer (telemetry), so bench fly measures its cost.
    row.compute_us =
        float(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - wall0).count());
  }
  log_.append(row);
}

bool FlightLoop::keep_going(double now) const {
  if (done_) return false;
  return !(arming_.fault() != Fault::None && now - t_fault_ >= fault_linger_s - 1e-9);
}

// ---- the rest ----

void FlightLoop::log_event(double now, const char* fmt, ...) {
  char line[FlightLog::kEventChars];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(line, sizeof line, fmt, ap);
  va_end(ap);
  log_.event(now, line);
}

void FlightLoop::latch(Fault f, double now, const char* detail) {
  if (!arming_.latch(f)) return;
  t_fault_ = now;
  log_event(now, "FAULT %s: %s; throttle 0 sent, fault latched", to_string(f), detail);
  cut(now);
}

void FlightLoop::cut(double now) {
  throttle_.fill(0.0);
  const hw::LinkError e = link_.write_throttles(throttle_);
  if (e.failed && arming_.fault() != Fault::I2cFailure) {
    char d[120];
    e.describe(d, sizeof d);
    latch(Fault::I2cFailure, now, d);
  }
}

// A failed transfer: a fault at start-up or after i2c_failure_hold_s of failing ticks to that board;
// before that it is logged (the first of a run) and retried on the next tick. An arm board that fails
// for the hold time in the air is lost instead: its arms are flown as jammed (lose_arm_board).
void FlightLoop::check_link(int board, const hw::LinkError& e, double now) {
  if (!e.failed) return;
  BoardLink& b = boards_[std::size_t(board)];
  b.failed_now = true;
  if (b.lost) return;  // already flown as jammed arms; retried at its own rate
  char d[120];
  e.describe(d, sizeof d);
  if (starting_) return latch(Fault::I2cFailure, now, d);
  if (b.fail_since < 0) {
    b.fail_since = now;
    log_event(now, "%s: retried each tick, a fault if transfers fail for %.0f ms%s", d, 1e3 * o_.i2c_failure_hold_s,
              board > 0 && airborne() ? " (an arm board in the air: its arms are then flown as jammed)" : "");
  }
  if (now - b.fail_since >= o_.i2c_failure_hold_s - 1e-9) {
    char why[200];
    std::snprintf(why, sizeof why, "%s (transfers failing for %.0f ms)", d, 1e3 * (now - b.fail_since));
    if (board > 0 && airborne() && arming_.fault() == Fault::None) return lose_arm_board(board - 1, now);
    latch(Fault::I2cFailure, now, why);
  }
}

// The board's firmware drives its two arms to the last set-points it received for as long as it is
// powered: they are jammed there (the last set-points delivered; before any, the last measured angles).
void FlightLoop::lose_arm_board(int k, double now) {
  BoardLink& b = boards_[std::size_t(1 + k)];
  b.lost = true;
  b.next_retry = now + o_.i2c_lost_board_retry_s;
  const hw::ArmControllerConfig& c = link_.codec().config().arm_controllers[std::size_t(k)];
  hw_.arm_watchdog[k] = false;  // not read any more: a stale flag would hide the others' rises
  int arms[2] = {-1, -1};
  double angle[2] = {0, 0};
  int n = 0;
  for (int arm : c.slot_arms) {
    if (arm < 0 || arm >= af_.arm_count()) continue;
    const double a = (wire_arm_sp_known_ >> arm) & 1u ? wire_arm_sp_[std::size_t(arm)] : hw_.arm_position_rad[std::size_t(arm)];
    detector_.declare_jammed(arm, a, b.fail_since, now, FailureSource::I2cLink, c.address);
    arms[n] = arm;
    angle[n++] = a;
  }
  log_event(now,
            "FAILURE arm board 0x%02x lost in the air (failing for %.0f ms): its firmware holds arms %d, %d at the last "
            "set-points %.4f, %.4f rad: flown as jammed (latched), retried every %.0f ms",
            c.address, 1e3 * (now - b.fail_since), arms[0], arms[1], angle[0], angle[1], 1e3 * o_.i2c_lost_board_retry_s);
  alloc_.set_failures(detector_.failures());
  if (relax_) relax_->on_failures(detector_.failures(), now, log_);
}

bool FlightLoop::start(double now) {
  last_tick_t_ = now;
  starting_ = true;
  struct Started {
    bool& flag;
    ~Started() { flag = false; }
  } started{starting_};
  const int missing = link_.probe_all();
  if (missing >= 0) {
    char d[120];
    std::snprintf(d, sizeof d, "controller 0x%02x did not answer the start-up probe", missing);
    latch(Fault::I2cFailure, now, d);
    return false;
  }
  read_telemetry(now);
  if (arming_.fault() != Fault::None) return false;
  arm_sp_ = hw_.arm_position_rad;
  have_arm_sp_ = true;
  write_outputs(now);
  log_.event(now, "controllers answered; disarmed, throttle 0, arm set-points held");
  return arming_.fault() == Fault::None;
}

void FlightLoop::request_arm() { arm_requested_ = true; }

void FlightLoop::request_disarm() {
  arm_requested_ = false;
  if (arming_.armed()) {
    arming_.request_disarm();
    stale_.end();
    log_.event(last_tick_t_, "disarmed on command");
  }
}

void FlightLoop::write_outputs(double now) {
  if (arming_.state() != ArmState::Armed) throttle_.fill(0.0);
  check_link(0, link_.write_throttles(throttle_), now);
  const auto& c = link_.codec().config();
  const core::ActuatorFailures& f = detector_.failures();
  for (int k = 0; k < c.arm_controller_count; ++k) {
    if (arming_.fault() == Fault::I2cFailure) return;
    BoardLink& b = boards_[std::size_t(1 + k)];
    if (b.skip) continue;
    const auto& arms = c.arm_controllers[std::size_t(k)].slot_arms;
    if (b.lost)  // the jam angles (the allocator holds jammed arms there too)
      for (int arm : arms)
        if (arm >= 0 && f.jammed(arm)) arm_sp_[std::size_t(arm)] = f.jam_angle_rad[std::size_t(arm)];
    std::array<double, 2> sent{};
    const hw::LinkError e = link_.write_arm_setpoints(k, arm_sp_, &sent);
    if (!e.failed)
      for (int slot = 0; slot < 2; ++slot)
        if (arms[std::size_t(slot)] >= 0) {
          wire_arm_sp_[std::size_t(arms[std::size_t(slot)])] = sent[std::size_t(slot)];
          wire_arm_sp_known_ |= 1u << arms[std::size_t(slot)];
        }
    check_link(1 + k, e, now);
  }
}

void FlightLoop::shutdown() {
  throttle_.fill(0.0);
  link_.write_throttles(throttle_);
}

bool FlightLoop::airborne() const {
  return arming_.armed() && pose_sample_.position_m.z() > z_armed_ + o_.safe_disarm_height_m;
}

bool FlightLoop::any_arm_board_lost() const {
  for (const BoardLink& b : boards_)
    if (b.lost) return true;
  return false;
}

bool FlightLoop::relaxation_landing() const { return relax_ && relax_->landing(); }

}  // namespace momav::flight
