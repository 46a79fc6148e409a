// Failure detection from telemetry (flight/failure_detector.hpp), on
// synthetic telemetry with known failure times.
#include <gtest/gtest.h>

#include "flight/failure_detector.hpp"
#include "hardware/hardware_config.hpp"
#include "io/errors.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
namespace {

struct Feed {
  hw::ArmArray u{}, sp{};
  hw::HardwareState tm;
  Feed() {
    u.fill(0.4);
    sp.fill(1.0);
    tm.arm_position_rad.fill(1.0);
    tm.motor.rpm.fill(10000);
    tm.motor.current_A.fill(8.0);
  }
};

TEST(FailureDetector, StoppedMotorIsDetectedAfterTheHoldTime) {
  hw::FailureDetectionConfig c;
  FailureDetector d(c);
  d.on_armed(0.0);
  Feed f;
  const double dt = 0.004;
  double t = 0;
  for (; t < 1.0; t += dt) EXPECT_FALSE(d.update(t, f.u, f.sp, f.tm)) << t;
  const double t_fail = t;
  f.tm.motor.rpm[3] = 0;
  f.tm.motor.current_A[3] = 0.05;
  double found = -1;
  for (; t < 1.5; t += dt)
    if (d.update(t, f.u, f.sp, f.tm)) {
      found = t;
      break;
    }
  ASSERT_GT(found, 0);
  EXPECT_GE(found - t_fail, c.motor_hold_s - 1e-9);
  EXPECT_LE(found - t_fail, c.motor_hold_s + dt + 1e-9);
  EXPECT_TRUE(d.failures().motor_failed(3));
  EXPECT_EQ(d.failures().motor_out, 1u << 3);
  ASSERT_EQ(d.detected_count(), 1);
  EXPECT_EQ(d.detected(0).kind, FailureKind::MotorOut);
  EXPECT_NEAR(d.detected(0).onset_s, t_fail, 1e-12);
  // Latched: no second report.
  for (int k = 0; k < 50; ++k) EXPECT_FALSE(d.update(t += dt, f.u, f.sp, f.tm));
}

TEST(FailureDetector, RpmAloneOrLowThrottleOrGraceIsNotAFailure) {
  FailureDetector d;
  d.on_armed(0.0);
  Feed f;
  double t = 0;
  // Within the grace period after arming: nothing is checked.
  f.tm.motor.rpm[0] = 0;
  f.tm.motor.current_A[0] = 0;
  for (; t < 0.25; t += 0.004) EXPECT_FALSE(d.update(t, f.u, f.sp, f.tm));
  // rpm reading lost but current normal (a telemetry glitch): not a failure.
  f.tm.motor.current_A[0] = 8.0;
  for (; t < 1.0; t += 0.004) EXPECT_FALSE(d.update(t, f.u, f.sp, f.tm));
  // Commanded below motor_min_throttle: cannot tell, not checked.
  f.u[0] = 0.05;
  f.tm.motor.current_A[0] = 0;
  for (; t < 2.0; t += 0.004) EXPECT_FALSE(d.update(t, f.u, f.sp, f.tm));
  EXPECT_FALSE(d.failures().any());
}

TEST(FailureDetector, ArmThatStopsFollowingItsSetpointIsJammedAtItsMeasuredAngle) {
  hw::FailureDetectionConfig c;
  FailureDetector d(c);
  d.on_armed(0.0);
  Feed f;
  const double dt = 0.004;
  double t = 0;
  // A set-point moving at 2 rad/s, followed with a lag of 0.1 rad: fine.
  for (; t < 1.0; t += dt) {
    f.sp[5] = 1.0 + 2 * t;
    f.tm.arm_position_rad[5] = f.sp[5] - 0.1;
    EXPECT_FALSE(d.update(t, f.u, f.sp, f.tm));
  }
  const double jam = f.tm.arm_position_rad[5];
  double found = -1, departed = -1;
  for (; t < 2.0; t += dt) {
    f.sp[5] = 1.0 + 2 * t;
    if (departed < 0 && f.sp[5] - jam > c.arm_max_error_rad) departed = t;
    if (d.update(t, f.u, f.sp, f.tm)) {
      found = t;
      break;
    }
  }
  ASSERT_GT(found, 0);
  EXPECT_LE(found - departed, c.arm_hold_s + 2 * dt + 1e-9);
  EXPECT_TRUE(d.failures().jammed(5));
  EXPECT_DOUBLE_EQ(d.failures().jam_angle_rad[5], jam);
  EXPECT_EQ(d.detected(0).kind, FailureKind::ArmJam);
}

TEST(FailureDetector, HardwareFileSectionIsParsedAndChecked) {
  const std::string base = R"(motor_controller: {address: 0x09, slot_arms: [1, 0, 5, 4, 3, 2]}
arm_controllers:
  - {address: 0x10, slot_arms: [5, 4]}
  - {address: 0x11, slot_arms: [0, 3]}
  - {address: 0x12, slot_arms: [1, 2]}
)";
  const hw::HardwareConfig c =
      hw::parse_hardware_config(base + "failure_detection: {motor_hold_s: 0.05, arm_max_error_rad: 0.3}\n", "t.yaml");
  EXPECT_DOUBLE_EQ(c.failure_detection.motor_hold_s, 0.05);
  EXPECT_DOUBLE_EQ(c.failure_detection.arm_max_error_rad, 0.3);
  EXPECT_DOUBLE_EQ(c.failure_detection.arm_hold_s, hw::FailureDetectionConfig{}.arm_hold_s);
  EXPECT_THROW(hw::parse_hardware_config(base + "failure_detection: {motor_hold: 1}\n", "t.yaml"), InputError);
  EXPECT_THROW(hw::parse_hardware_config(base + "failure_detection: {arm_hold_s: -1}\n", "t.yaml"), InputError);
}

}  // namespace
}  // namespace momav
