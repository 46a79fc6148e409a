#include "flight/failure_detector.hpp"

#include <algorithm>
#include <cmath>

namespace momav::flight {
using namespace momav::core;

const char* to_string(FailureSource s) { return s == FailureSource::I2cLink ? "i2c_link" : "telemetry"; }

bool FailureDetector::declare_jammed(int arm, double angle, double onset, double now, FailureSource source,
                                     int address) {
  if (arm < 0 || arm >= hw::kMaxArmSlots || failures_.jammed(arm) || failures_.motor_failed(arm) ||
      count_ >= kMaxDetected)
    return false;
  failures_.jam_arm(arm, angle);
  detected_[std::size_t(count_++)] = {FailureKind::ArmJam, arm, onset, now, angle, source, address};
  return true;
}

bool FailureDetector::update(double now, const hw::ArmArray& u_cmd, const hw::ArmArray& sp,
                             const hw::HardwareState& tm, bool stale_motors, std::uint32_t stale_arms) {
  if (!init_) {
    motor_since_.fill(-1);
    arm_since_.fill(-1);
    above_since_.fill(-1);
    init_ = true;
  }
  bool found = false;
  const bool check = c_.enabled && now - armed_at_ >= c_.grace_after_arming_s - 1e-9;
  for (int i = 0; i < hw::kMaxArmSlots; ++i) {  // slots past the arm count are all 0: never a symptom
    const std::size_t k = std::size_t(i);
    // Motor: the smaller of this and the previous tick's command (telemetry lags).
    const double u = have_prev_ ? std::min(u_cmd[k], prev_throttle_[k]) : u_cmd[k];
    if (u < c_.motor_min_throttle) above_since_[k] = -1;
    else if (above_since_[k] < 0) above_since_[k] = now;
    const bool spun_up = above_since_[k] >= 0 && now - above_since_[k] >= c_.motor_spinup_s - 1e-9;
    const bool motor_bad = check && !stale_motors && !failures_.motor_failed(i) && spun_up &&
                           tm.motor.rpm[k] < c_.motor_min_rpm_per_throttle * u &&
                           tm.motor.current_A[k] < c_.motor_min_current_per_throttle_A * u;
    if (!motor_bad) {
      motor_since_[k] = -1;
    } else {
      if (motor_since_[k] < 0) motor_since_[k] = now;
      if (now - motor_since_[k] >= c_.motor_hold_s - 1e-9 && count_ < kMaxDetected) {
        failures_.fail_motor(i);
        detected_[std::size_t(count_++)] = {FailureKind::MotorOut, i, motor_since_[k], now, 0.0};
        found = true;
      }
    }
    // Arm: the measured angle away from both this and the previous set-point.
    const double a = tm.arm_position_rad[k];
    double err = std::abs(sp[k] - a);
    if (have_prev_) err = std::min(err, std::abs(prev_setpoint_[k] - a));
    const double speed =
        have_prev_ && now > prev_t_ ? std::abs(a - prev_angle_[k]) / (now - prev_t_) : 0.0;
    const bool arm_stale = (stale_arms >> i) & 1u;
    const bool arm_bad = check && !arm_stale && !failures_.jammed(i) && !failures_.motor_failed(i) && std::isfinite(a) &&
                         err > c_.arm_max_error_rad && speed < c_.arm_stalled_speed_rad_s;
    if (!arm_bad) {
      arm_since_[k] = -1;
    } else {
      if (arm_since_[k] < 0) arm_since_[k] = now;
      if (now - arm_since_[k] >= c_.arm_hold_s - 1e-9 && count_ < kMaxDetected) {
        failures_.jam_arm(i, a);
        detected_[std::size_t(count_++)] = {FailureKind::ArmJam, i, arm_since_[k], now, a};
        found = true;
      }
    }
  }
  prev_throttle_ = u_cmd;
  prev_setpoint_ = sp;
  prev_angle_ = tm.arm_position_rad;
  prev_t_ = now;
  have_prev_ = true;
  return found;
}

}  // namespace momav::flight
