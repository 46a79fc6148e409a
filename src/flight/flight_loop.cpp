#include "flight/flight_loop.hpp"

#include <chrono>
#include <cmath>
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
      detector_(o.failure_detection), gate_(o.pose_gate) {}

void FlightLoop::latch(Fault f, double now, const char* detail) {
  if (!arming_.latch(f)) return;
  t_fault_ = now;
  char line[FlightLog::kEventChars];
  std::snprintf(line, sizeof line, "FAULT %s: %s; throttle 0 sent, fault latched", to_string(f), detail);
  log_.event(now, line);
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

void FlightLoop::check_link(const hw::LinkError& e, double now) {
  if (!e.failed) return;
  char d[120];
  e.describe(d, sizeof d);
  latch(Fault::I2cFailure, now, d);
}

bool FlightLoop::start(double now) {
  last_tick_t_ = now;
  const int missing = link_.probe_all();
  if (missing >= 0) {
    char d[120];
    std::snprintf(d, sizeof d, "controller 0x%02x did not answer the start-up probe", missing);
    latch(Fault::I2cFailure, now, d);
    return false;
  }
  check_link(link_.read_state(hw_), now);
  if (arming_.fault() != Fault::None) return false;
  arm_sp_ = hw_.arm_position_rad;
  have_arm_sp_ = true;
  write_outputs(now);
  log_.event(now, "controllers answered; disarmed, throttle 0, arm set-points held");
  return arming_.fault() == Fault::None;
}

void FlightLoop::arm_now(double now) {
  t_armed_ = now;
  if (t_first_armed_ < 0) t_first_armed_ = now;
  z_armed_ = pose_sample_.position_m.z();
  ever_armed_ = true;
  pid_.reset();
  ArmVector a(af_.arm_count());
  for (int i = 0; i < af_.arm_count(); ++i) a[i] = hw_.arm_position_rad[i];
  alloc_.reset(a);
  detector_.on_armed(now);
  log_.event(now, "armed");
}

void FlightLoop::request_arm() { arm_requested_ = true; }

void FlightLoop::request_disarm() {
  arm_requested_ = false;
  if (arming_.armed()) {
    arming_.request_disarm();
    log_.event(last_tick_t_, "disarmed on command");
  }
}

void FlightLoop::write_outputs(double now) {
  if (arming_.state() != ArmState::Armed) throttle_.fill(0.0);
  check_link(link_.write_throttles(throttle_), now);
  if (arming_.fault() == Fault::I2cFailure) return;
  check_link(link_.write_arm_setpoints(arm_sp_), now);
}

void FlightLoop::shutdown() {
  throttle_.fill(0.0);
  link_.write_throttles(throttle_);
}

bool FlightLoop::airborne() const {
  return arming_.armed() && pose_sample_.position_m.z() > z_armed_ + o_.safe_disarm_height_m;
}

void FlightLoop::request_landing(const char* why) { landing_request_ = why; }

void FlightLoop::apply_landing_request(double now) {
  if (!landing_request_) return;
  const char* why = landing_request_;
  landing_request_ = nullptr;
  if (relaxation_landing()) return;
  if (airborne() && relax_) {
    landing_requested_ = true;
    relax_->land(pose_sample_.position_m, now, log_, why);
    return;
  }
  char d[160];
  std::snprintf(d, sizeof d, "%s; not airborne: disarmed, flight ended", why);
  if (arming_.armed()) arming_.request_disarm();
  done_ = true;
  log_.event(now, d);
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
      std::snprintf(d, sizeof d, "signal %d received", io::interrupt_signal());
      log_.event(now, d);
      if (relaxation_landing())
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

bool FlightLoop::tick(double now) {
  const auto wall0 = std::chrono::steady_clock::now();
  double dt = now - last_tick_t_;
  if (!(dt > 0) || dt > 10.0 / o_.rate_hz) dt = 1.0 / o_.rate_hz;
  last_tick_t_ = now;
  char d[160];

  handle_signals(now);

  // Pose.
  PoseSample s;
  if (pose_.poll(s)) {
    const PoseRejection why = gate_.check(s, now);
    if (why == PoseRejection::None) {
      pose_sample_ = s;
      have_pose_ = true;
      last_pose_t_ = now;
      est_.add(s, now);  // only a new, plausible pose is a measurement
    } else if (!rejection_logged_[int(why)]) {
      rejection_logged_[int(why)] = true;  // the first of each kind; all are counted
      std::snprintf(d, sizeof d, "pose rejected (%s): counted, not used (a pose not updated is stale)", to_string(why));
      log_.event(now, d);
    }
  }
  const bool fresh = have_pose_ && now - last_pose_t_ <= o_.stale_pose_s + 1e-9;
  if (arming_.armed() && !fresh) {
    std::snprintf(d, sizeof d, "no pose update for %.0f ms (limit %.0f ms)", 1e3 * (now - last_pose_t_),
                  1e3 * o_.stale_pose_s);
    latch(Fault::StalePose, now, d);
  }

  apply_landing_request(now);

  // Arming.
  if (op_) {
    operator_tick(now, dt, fresh);
  } else if ((arm_requested_ || (o_.auto_arm && !ever_armed_)) && arming_.state() == ArmState::Disarmed && !done_) {
    if (arming_.request_arm(fresh)) arm_now(now);
  }

  // Control.
  Setpoint sp;
  FlightLogRow row;
  if (arming_.armed()) {
    const double tt = now - t_armed_;
    sp = op_ ? operator_setpoint() : sp_.at(tt);
    if (relax_) sp = relaxed_setpoint(sp, now, dt);
    PoseTarget target{sp.position_m, sp.orientation, sp.velocity_m_s, sp.angular_velocity_rad_s,
                      sp.acceleration_m_s2, sp.angular_acceleration_rad_s2};
    const bool polyfit = o_.estimator.kind == EstimatorKind::PolynomialFit;
    const StateEstimate& e = est_.estimate();
    const double z_now = polyfit ? e.position_m.z() : pose_sample_.position_m.z();
    pid_.set_integral_active(!o_.gate_integrals_by_height ||
                             z_now > z_armed_ + pid_.gains().integral_min_height_m);
    if (polyfit)
      pid_.update(e.position_m, e.orientation, e.velocity_m_s, e.angular_velocity_rad_s, target, dt);
    else
      pid_.update(pose_sample_.position_m, pose_sample_.orientation, target, dt);
    if (pid_.wrench_limited() && !wrench_prev_) {
      ++wrench_rejections_;
      std::snprintf(d, sizeof d, "wrench set-point beyond %.1f N / %.2f N m rejected: clamped to the limits",
                    pid_.gains().max_force_N, pid_.gains().max_torque_Nm);
      log_.event(now, d);
    }
    wrench_prev_ = pid_.wrench_limited();
    AllocatorInput in;
    in.orientation = polyfit ? e.orientation : pose_sample_.orientation;
    in.force_world_N = pid_.force_world();
    in.torque_world_Nm = pid_.torque_world();
    in.dt_s = dt;
    const AllocatorOutput& out = alloc_.allocate(in);
    row.allocator_status = std::uint8_t(out.status);
    row.iterations = std::uint8_t(std::min(out.iterations, 255));
    if (out.fault) {
      std::snprintf(d, sizeof d, "allocator %s failed %d times in a row (max_fail)", alloc_.name(),
                    out.consecutive_failures);
      latch(Fault::AllocatorFault, now, d);
    } else {
      for (int i = 0; i < af_.arm_count(); ++i) {
        throttle_[i] = out.throttle[i];
        arm_sp_[i] = out.arm_angle_rad[i];
      }
    }
    if (!op_ && tt >= sp_.duration_s() && !relaxation_landing()) {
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
  }

  // Hardware: outputs, then telemetry.
  write_outputs(now);
  if (arming_.fault() != Fault::I2cFailure) check_link(link_.read_state(hw_), now);

  // Actuator failures: the allocator drops what the telemetry shows failed.
  const int known_failures = detector_.detected_count();
  if (arming_.armed() && arming_.fault() == Fault::None && detector_.update(now, throttle_, arm_sp_, hw_)) {
    alloc_.set_failures(detector_.failures());
    if (relax_) relax_->on_failures(detector_.failures(), now, log_);
    for (int k = known_failures; k < detector_.detected_count(); ++k) {
      const DetectedFailure& f = detector_.detected(k);
      std::snprintf(d, sizeof d, "FAILURE %s on arm %d detected (symptom since %.3f s); allocator reconfigured",
                    f.kind == FailureKind::MotorOut ? "motor out" : "arm jam", f.arm, f.onset_s);
      log_.event(now, d);
    }
  }

  // Battery and watchdog.
  if (arming_.fault() != Fault::I2cFailure) {
    // With a transmitter, a low battery while disarmed only blocks arming (operator_arming.hpp).
    if (hw_.motor.voltage_V < o_.min_battery_V && (!op_ || arming_.armed())) {
      if (low_battery_since_ < 0) low_battery_since_ = now;
      if (now - low_battery_since_ >= o_.low_battery_hold_s - 1e-9) {
        std::snprintf(d, sizeof d, "battery %.2f V below %.2f V", hw_.motor.voltage_V, o_.min_battery_V);
        latch(Fault::LowBattery, now, d);
      }
    } else {
      low_battery_since_ = -1;
    }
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
      std::snprintf(d, sizeof d, "watchdog flag raised (%s), %d time(s) in %.1f s", who, recent,
                    o_.watchdog_window_s);
      if (recent >= o_.watchdog_max_raises)
        latch(Fault::Watchdog, now, d);
      else
        log_.event(now, d);
    }
    watchdog_prev_ = wd;
  }

  // Log row.
  row.t_s = now;
  row.state = std::uint8_t(arming_.state());
  const Eigen::Vector3d& p = pose_sample_.position_m;
  const Eigen::Quaterniond& q = pose_sample_.orientation;
  for (int k = 0; k < 3; ++k) {
    row.position_m[k] = float(p[k]);
    row.setpoint_position_m[k] = float(sp.position_m[k]);
    row.force_world_N[k] = float(pid_.force_world()[k]);
    row.torque_world_Nm[k] = float(pid_.torque_world()[k]);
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
  row.position_error_mm = float(1e3 * (sp.position_m - p).norm());
  row.orientation_error_deg = float(rotation_vector(sp.orientation * q.conjugate()).norm() * 180.0 / M_PI);
  row.compute_us =
      float(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - wall0).count());
  if (observer_) {
    observer_->on_tick(FlightTick{row, arming_.fault(), log_, row.radio_link});
    // The logged compute time includes the observer (telemetry), so bench fly measures its cost.
    row.compute_us =
        float(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - wall0).count());
  }
  log_.append(row);

  if (done_) return false;
  if (arming_.fault() != Fault::None && now - t_fault_ >= fault_linger_s - 1e-9) return false;
  return true;
}

}  // namespace momav::flight
