// Failure detection from telemetry (flight/failure_detector.hpp), on
// synthetic telemetry with known failure times.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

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

// A healthy motor leaving idle: commanded 0.05, then ramped up. Independent
// motor: first-order spin-up (tau 20 ms) of the effective throttle; no thrust
// below 0.098 (where the fitted T-Motor curve, extrapolated below its lowest
// stand step at 0.2 and scaled to 25 V, reaches zero), 16.8 N per unit
// throttle above it; rpm 17000 sqrt(T / 15.2 N), current 0.3 A/N; its
// telemetry 8 ms old (the motor board relays each ESC's KISS reply every 6 ms).
namespace {
struct IdleMotor {
  double u_eff = 0.05;
  double thrust_N() const { return u_eff > 0.098 ? 16.8 * (u_eff - 0.098) : 0.0; }
  double rpm() const { return 17000 * std::sqrt(thrust_N() / 15.2); }
  double current_A() const { return 0.3 * thrust_N(); }
};
// Ramps the command from 0.05 at `rate` /s up to `u_high` from 1 s (the motor failed from `fail_s`);
// the detection time or -1.
double leave_idle(const hw::FailureDetectionConfig& c, double u_high, double rate, double fail_s) {
  FailureDetector d(c);
  d.on_armed(0.0);
  Feed f;
  f.u[2] = 0.05;
  IdleMotor m;
  const double dt = 0.004, tau = 0.02, lag = 0.008;
  std::vector<std::pair<double, double>> rpm_cur;  // the motor's telemetry, one entry per tick
  for (double t = 0; t < 1.5; t += dt) {
    if (t >= 1.0) f.u[2] = std::min(u_high, 0.05 + rate * (t - 1.0));
    const double target = t >= fail_s ? 0.0 : f.u[2];
    m.u_eff += (target - m.u_eff) * (1 - std::exp(-dt / tau));
    rpm_cur.push_back({m.rpm(), m.current_A()});
    const std::size_t back = std::size_t(std::lround(lag / dt));
    const auto& tm = rpm_cur[rpm_cur.size() > back ? rpm_cur.size() - 1 - back : 0];
    f.tm.motor.rpm[2] = float(tm.first);
    f.tm.motor.current_A[2] = float(tm.second);
    if (d.update(t, f.u, f.sp, f.tm)) return t;
  }
  return -1;
}
}  // namespace

TEST(FailureDetector, HealthyMotorLeavingIdleIsNotAFailureButAFailedOneStillIs) {
  hw::FailureDetectionConfig c;
  // At 1.1 /s (the SITL flight's ramp) u_eff lags u by tau x 1.1 = 0.022: when
  // u passes 0.10 the motor is still in its dead band; its rpm passes the
  // floor (8000 u) ~20 ms later and is seen 8 ms later still: beyond the 20 ms hold.
  for (const auto& [u_high, rate] : {std::pair{0.11, 1.1}, {0.12, 0.5}, {0.11, 3.0}, {0.3, 100.0}})
    EXPECT_LT(leave_idle(c, u_high, rate, 1e9), 0) << u_high << " " << rate;
  // Without the spin-up allowance the same healthy motor is declared out.
  hw::FailureDetectionConfig no_spinup = c;
  no_spinup.motor_spinup_s = 0;
  EXPECT_GT(leave_idle(no_spinup, 0.11, 1.1, 1e9), 0);
  EXPECT_GT(leave_idle(no_spinup, 0.11, 100.0, 1e9), 0);
  // A motor that fails while idling is still found once it should have spun
  // up: spin-up allowance plus hold after the command passed 0.10 (at 1 s + 0.05 / 1.1).
  const double found = leave_idle(c, 0.3, 1.1, 0.5), crossed = 1.0 + 0.05 / 1.1;
  EXPECT_GE(found - crossed, c.motor_spinup_s + c.motor_hold_s - 1e-9);
  EXPECT_LE(found - crossed, c.motor_spinup_s + c.motor_hold_s + 2 * 0.004 + 1e-9);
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

// Telemetry not read this tick (a failed transfer) holds its last values: a stale angle looks like a
// stalled arm and stale rpm like a dead motor once the command changes, so neither is judged.
TEST(FailureDetector, StaleTelemetryIsNotJudged) {
  hw::FailureDetectionConfig c;
  FailureDetector d(c);
  d.on_armed(0.0);
  Feed f;
  const double dt = 0.004;
  double t = 0;
  for (; t < 1.0; t += dt) d.update(t, f.u, f.sp, f.tm);
  // The set-points move far away, the stale angle stays; the rpm reads 0 (the last read of a board
  // that was answering garbage): for 0.5 s, far past both hold times, with the telemetry marked stale.
  f.sp.fill(2.0);
  f.tm.motor.rpm.fill(0);
  f.tm.motor.current_A.fill(0);
  for (; t < 1.5; t += dt) EXPECT_FALSE(d.update(t, f.u, f.sp, f.tm, true, 0xfffu)) << t;  // all 12 slots
  EXPECT_EQ(d.detected_count(), 0);
  // Fresh again and still wrong: detected after the hold times, counted from the first fresh tick.
  const double t_fresh = t;
  for (; t < 2.0; t += dt) d.update(t, f.u, f.sp, f.tm);
  ASSERT_EQ(d.detected_count(), hw::kMaxArmSlots);  // every motor out (a motor-out arm is not also reported jammed)
  for (int k = 0; k < d.detected_count(); ++k) {
    EXPECT_EQ(d.detected(k).kind, FailureKind::MotorOut);
    EXPECT_GE(d.detected(k).onset_s, t_fresh - 1e-9);
  }
}

TEST(FailureDetector, ADeclaredJamIsLatchedListedAndNotRepeated) {
  FailureDetector d;
  d.on_armed(0.0);
  EXPECT_TRUE(d.declare_jammed(1, -1.25, 3.0, 3.2, FailureSource::I2cLink, 0x12));
  EXPECT_TRUE(d.declare_jammed(2, 0.5, 3.0, 3.2, FailureSource::I2cLink, 0x12));
  EXPECT_FALSE(d.declare_jammed(1, 0.0, 3.0, 3.3, FailureSource::I2cLink, 0x12));  // already jammed
  EXPECT_TRUE(d.failures().jammed(1));
  EXPECT_TRUE(d.failures().jammed(2));
  EXPECT_DOUBLE_EQ(d.failures().jam_angle_rad[1], -1.25);
  EXPECT_EQ(d.failures().count(), 2);
  ASSERT_EQ(d.detected_count(), 2);
  const DetectedFailure& f = d.detected(0);
  EXPECT_EQ(f.kind, FailureKind::ArmJam);
  EXPECT_EQ(f.arm, 1);
  EXPECT_EQ(f.source, FailureSource::I2cLink);
  EXPECT_EQ(f.address, 0x12);
  EXPECT_DOUBLE_EQ(f.onset_s, 3.0);
  EXPECT_DOUBLE_EQ(f.detected_at_s, 3.2);
  EXPECT_STREQ(to_string(f.source), "i2c_link");
  EXPECT_STREQ(to_string(FailureSource::Telemetry), "telemetry");
  // The telemetry rules leave a declared arm alone (its angle far from its set-point is no new symptom),
  // and a motor already out is not declared jammed on top.
  Feed fd;
  fd.tm.arm_position_rad[1] = 3.0;
  for (double t = 3.3; t < 4.0; t += 0.004) EXPECT_FALSE(d.update(t, fd.u, fd.sp, fd.tm));
  EXPECT_EQ(d.detected_count(), 2);
  fd.tm.motor.rpm[4] = 0;
  fd.tm.motor.current_A[4] = 0;
  for (double t = 4.0; t < 4.5; t += 0.004) d.update(t, fd.u, fd.sp, fd.tm);
  ASSERT_EQ(d.detected_count(), 3);
  EXPECT_EQ(d.detected(2).source, FailureSource::Telemetry);
  EXPECT_FALSE(d.declare_jammed(4, 0.0, 4.5, 4.5, FailureSource::I2cLink, 0x10));
  EXPECT_FALSE(d.failures().jammed(4));
}

}  // namespace
}  // namespace momav
