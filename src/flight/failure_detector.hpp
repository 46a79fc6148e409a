#pragma once
// Actuator failure detection from telemetry, for the flight loop:
//  * a motor has failed when, while commanded at least motor_min_throttle,
//    both its rpm and its ESC current stay below their per-throttle floors
//    for motor_hold_s (a stopped motor reports ~0 rpm and ~0 A; a healthy one
//    both grow with the throttle); a motor is checked only once its command
//    has stayed at or above motor_min_throttle for motor_spinup_s (coming up
//    from idle it spins up with a lag, and its telemetry lags too);
//  * an arm has jammed when its measured angle stays more than
//    arm_max_error_rad from its set-point while it turns slower than
//    arm_stalled_speed_rad_s, for arm_hold_s; its jam angle is the measured
//    angle at detection. (A healthy arm far from a set-point that jumped
//    turns at full speed once its delay has passed.)
// Thresholds and timings: the hardware file's `failure_detection:` section
// (hw::FailureDetectionConfig, docs/faults.md). No checks during
// grace_after_arming_s after arming. A detection is latched (failures do
// not heal in flight) and recorded with its onset (the first tick the
// symptom showed) and detection time. Fixed-size, no allocation.
#include <array>

#include "core/actuator_failures.hpp"
#include "hardware/hardware_config.hpp"
#include "hardware/momav_link.hpp"

namespace momav::flight {

struct DetectedFailure {
  core::FailureKind kind = core::FailureKind::MotorOut;
  int arm = 0;
  double onset_s = 0;        // first tick of the symptom
  double detected_at_s = 0;  // when the hold time was reached
  double jam_angle_rad = 0;  // arm jam: measured angle at detection
};

class FailureDetector {
 public:
  static constexpr int kMaxDetected = 2 * hw::kMaxArmSlots;
  explicit FailureDetector(const hw::FailureDetectionConfig& config = {}) : c_(config) {}

  void on_armed(double now_s) { armed_at_ = now_s; }
  // One tick's telemetry against what was commanded (throttles and arm
  // set-points written this tick and the tick before: the telemetry lags).
  // Returns true when a new failure was detected.
  bool update(double now_s, const hw::ArmArray& throttle_cmd, const hw::ArmArray& arm_setpoint,
              const hw::HardwareState& telemetry);

  const core::ActuatorFailures& failures() const { return failures_; }
  int detected_count() const { return count_; }
  const DetectedFailure& detected(int k) const { return detected_[std::size_t(k)]; }
  const hw::FailureDetectionConfig& config() const { return c_; }

 private:
  hw::FailureDetectionConfig c_;
  core::ActuatorFailures failures_;
  double armed_at_ = -1e9;
  bool have_prev_ = false;
  hw::ArmArray prev_throttle_{}, prev_setpoint_{}, prev_angle_{};
  double prev_t_ = 0;
  std::array<double, hw::kMaxArmSlots> motor_since_{}, arm_since_{};  // onset of the symptom, < 0 none
  std::array<double, hw::kMaxArmSlots> above_since_{};  // command >= motor_min_throttle since, < 0 not
  std::array<DetectedFailure, kMaxDetected> detected_{};
  int count_ = 0;
  bool init_ = false;
};

}  // namespace momav::flight
