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
// grace_after_arming_s after arming, and none of telemetry that was not read
// this tick (a failed transfer: the last values are stale, so a stale angle would
// look like a stalled arm).
// A failure may also be declared from outside the telemetry (declare_jammed): an
// arm board whose link is lost keeps driving its arms to the last set-point it
// received (mcu_servo.ino has no I2C time-out), so its arms are jammed there. A detection is latched (failures do
// not heal in flight) and recorded with its onset (the first tick the
// symptom showed) and detection time. Fixed-size, no allocation.
#include <array>
#include <cstdint>

#include "core/actuator_failures.hpp"
#include "hardware/hardware_config.hpp"
#include "hardware/momav_link.hpp"

namespace momav::flight {

// How a failure was found: from the telemetry (the rules above), or from a lost I2C link to
// an arm board (the flight loop, flight/flight_loop.hpp).
enum class FailureSource { Telemetry, I2cLink };
// "telemetry" / "i2c_link" (the JSON spelling of `detected_failures[].reason`).
const char* to_string(FailureSource s);

struct DetectedFailure {
  core::FailureKind kind = core::FailureKind::MotorOut;
  int arm = 0;
  double onset_s = 0;        // first tick of the symptom
  double detected_at_s = 0;  // when the hold time was reached
  double jam_angle_rad = 0;  // arm jam: measured angle at detection (I2cLink: the last set-point delivered)
  FailureSource source = FailureSource::Telemetry;
  int address = -1;  // I2cLink: the arm board's I2C address
};

class FailureDetector {
 public:
  static constexpr int kMaxDetected = 2 * hw::kMaxArmSlots;
  explicit FailureDetector(const hw::FailureDetectionConfig& config = {}) : c_(config) {}

  void on_armed(double now_s) { armed_at_ = now_s; }
  // One tick's telemetry against what was commanded (throttles and arm
  // set-points written this tick and the tick before: the telemetry lags).
  // Returns true when a new failure was detected. stale_motors / stale_arms (bit i:
  // arm i): telemetry not read this tick (its transfer failed); those motors'
  // or arms' symptoms are not judged (their timers restart).
  bool update(double now_s, const hw::ArmArray& throttle_cmd, const hw::ArmArray& arm_setpoint,
              const hw::HardwareState& telemetry, bool stale_motors = false, std::uint32_t stale_arms = 0);
  // Arm `arm` jammed at angle_rad, known without the telemetry (source, address:
  // where from). Latched and listed as a detection. False (nothing changed) when
  // that arm is already jammed or its motor out, or the list is full.
  bool declare_jammed(int arm, double angle_rad, double onset_s, double now_s, FailureSource source, int address);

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
