// Radio-operated simulated flights (a scripted transmitter): the whole
// operator flow from the ground, arming preconditions inside the flight
// loop, and the link-loss reactions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "flight/operator/remote_script.hpp"
#include "flight/telemetry/telemetry_codec.hpp"
#include "simulation/sim_flight.hpp"
#include "hardware/momav_codec.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;
using namespace momav::simulation;

namespace {

struct Sticks {
  double x = 0.5, y = 0.5, z = 0.0, yaw = 0.5, pitch = 0.5, roll = 0.5, arm = 0, select = 0.5, run = 0;
  bool link = true;
};
RemoteScriptRow row(double t, const Sticks& s) {
  RemoteScriptRow r;
  r.t_s = t;
  r.ch.fill(0.5);
  r.ch[0] = s.z;
  r.ch[1] = s.y;
  r.ch[2] = s.x;
  r.ch[9] = s.arm;
  r.ch[10] = s.select;
  r.ch[11] = s.run;
  r.ch[12] = s.yaw;
  r.ch[13] = s.roll;
  r.ch[15] = s.pitch;
  r.link = s.link;
  return r;
}

struct Flight {
  RemoteConfig rc;
  RemoteScript script;
  std::unique_ptr<ScriptedRadio> radio;
  TrajectorySetpoints unused{SetpointTrajectory(TrajectoryKind::Hold)};
  SimFlightOptions opt;
  std::unique_ptr<SimFlight> f;
  explicit Flight(std::vector<RemoteScriptRow> rows, LinkLossReaction reaction = LinkLossReaction::Land) {
    rc.link_loss = reaction;
    script.rows = std::move(rows);
    radio = std::make_unique<ScriptedRadio>(script);
    opt.airframe = test::geometry("momav");
    opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
    opt.start_on_ground = true;
    opt.remote = &rc;
    opt.radio = radio.get();
    opt.max_duration_s = script.end_s();
    f = std::make_unique<SimFlight>(opt, unused);
  }
  hw::ArmArray wire_throttles() {
    std::uint8_t buf[64];
    if (f->plant().bus().last_write(0x09, buf) != 24) return {};
    hw::ThrottlePacket p{};
    std::memcpy(p.data(), buf, 24);
    return hw::MomavCodec(hw::load_hardware_config(opt.hardware)).decode_throttles(p);
  }
  FlightOutcome run(const std::function<void(double)>& on_tick = {}) {
    f->run(on_tick);
    return f->outcome();
  }
};

Sticks armed_up(double z = 1.0) {
  Sticks s;
  s.arm = 1;
  s.z = z;
  return s;
}
Sticks armed_low() {
  Sticks s;
  s.arm = 1;
  return s;
}

}  // namespace

TEST(OperatorFlight, FullScriptedFlightArmTakeOffOrientationSweepLandDisarm) {
  Sticks sweep = armed_up();
  sweep.run = 1;  // select 0.5: orientation sweep
  Sticks land = armed_low();
  Flight fl({row(0, Sticks{}), row(1, armed_low()), row(2, armed_up(0.5)), row(3, armed_up(1.0)), row(6, sweep),
             row(56, land), row(62, Sticks{}), row(63, Sticks{})});
  bool lifted = false, integral_seen = false;
  Eigen::Vector3d f_at_liftoff(1, 1, 1), m_at_liftoff(1, 1, 1);
  double max_angle = 0;
  const FlightOutcome o = fl.run([&](double) {
    const auto* g = fl.f->plant().ground();
    if (!lifted && fl.f->loop().arming().armed() && g->legs_in_contact() == 0) {
      lifted = true;
      f_at_liftoff = fl.f->controller().integral_force();
      m_at_liftoff = fl.f->controller().integral_torque();
    }
    if (fl.f->controller().integral_force().norm() > 0) integral_seen = true;
    max_angle = std::max(max_angle, Eigen::AngleAxisd(fl.f->plant().state().orientation).angle());
  });
  EXPECT_EQ(fl.f->loop().fault(), Fault::None);
  ASSERT_TRUE(o.armed_at_s.has_value());
  EXPECT_GT(*o.armed_at_s, 1.0);   // the switch is smoothed: crosses 0.5 a few frames after t = 1 s
  EXPECT_LT(*o.armed_at_s, 1.2);
  ASSERT_TRUE(o.takeoff_at_s.has_value());
  EXPECT_GT(*o.takeoff_at_s, 2.0);  // z stick above the ground's set-point from t = 2 s
  EXPECT_LT(*o.takeoff_at_s, 4.0);
  EXPECT_NEAR(o.max_height_m, 0.8, 0.03);  // full z stick: 0.8 m
  EXPECT_GT(max_angle, M_PI * 170 / 180);  // the sweep's 180 degree steps were flown
  EXPECT_TRUE(o.landed);
  ASSERT_TRUE(o.touchdown_speed_m_s.has_value());
  EXPECT_LT(*o.touchdown_speed_m_s, 0.5);
  EXPECT_TRUE(o.arming_rejections.empty());
  EXPECT_EQ(o.link_losses, 0);
  EXPECT_FALSE(o.failsafe.has_value());
  EXPECT_EQ(fl.f->loop().arming().state(), ArmState::Disarmed);  // by the switch at t = 62 s
  // No integral wind-up on the ground: zero at lift-off; running later (above 0.30 m over the arming height).
  EXPECT_TRUE(lifted);
  EXPECT_EQ(f_at_liftoff, Eigen::Vector3d::Zero());
  EXPECT_EQ(m_at_liftoff, Eigen::Vector3d::Zero());
  EXPECT_TRUE(integral_seen);
  // Tracking in the air is at least as good as the real drone's orientation sweep (3.3 deg).
  EXPECT_LE(fl.f->log().orientation_error().mean, 3.3);
  for (const auto& r : fl.f->log().rows())
    for (float u : r.throttle) ASSERT_TRUE(u >= 0.0f && u <= 1.0f);
}

TEST(OperatorFlight, EachArmingPreconditionRejectedInTheLoopAndLatched) {
  // Sticks not nominal at the request; back to nominal with the switch still up: still rejected (latch);
  // switch down and up again: arms.
  {
    Sticks bad = armed_low();
    bad.x = 0.7;
    Flight fl({row(0, Sticks{}), row(1, bad), row(2, armed_low()), row(3, Sticks{}), row(4, armed_low()),
               row(5, armed_low())});
    double armed_at = -1;
    const FlightOutcome o = fl.run();
    if (o.armed_at_s) armed_at = *o.armed_at_s;
    ASSERT_EQ(o.arming_rejections.size(), 1u);
    EXPECT_EQ(o.arming_rejections[0].reason, "sticks_not_nominal");
    EXPECT_NEAR(o.arming_rejections[0].t_s, 1.05, 0.1);
    EXPECT_GT(armed_at, 4.0);  // not at t = 2 s when the sticks came back
    EXPECT_LT(armed_at, 4.2);
  }
  // Battery below 21 V.
  {
    Flight fl({row(0, Sticks{}), row(1, armed_low()), row(2, armed_low())});
    fl.f->plant().set_battery_voltage(20.5);
    const FlightOutcome o = fl.run();
    ASSERT_EQ(o.arming_rejections.size(), 1u);
    EXPECT_EQ(o.arming_rejections[0].reason, "battery_low");
    EXPECT_FALSE(o.armed_at_s.has_value());
  }
  // No fresh pose.
  {
    Flight fl({row(0, Sticks{}), row(1, armed_low()), row(2, armed_low())});
    fl.f->pose_source().frozen = true;
    const FlightOutcome o = fl.run();
    ASSERT_EQ(o.arming_rejections.size(), 1u);
    EXPECT_EQ(o.arming_rejections[0].reason, "pose_not_fresh");
  }
  // Wrench set-point: the drone stands 0.1 m beside the sticks' x set-point (P 100: 10 N > 5 N).
  {
    Flight fl({row(0, Sticks{}), row(1, armed_low()), row(2, armed_low())});
    fl.f->plant().mutable_state().position_m.x() = 0.1;
    const FlightOutcome o = fl.run();
    ASSERT_EQ(o.arming_rejections.size(), 1u);
    EXPECT_EQ(o.arming_rejections[0].reason, "wrench_setpoint_too_large");
  }
  // A latched fault (I2C reads failing from 0.3 s: the fault after the 0.2 s hold, at 0.5 s; the request
  // comes within the 0.3 s the loop lingers).
  {
    Sticks up = armed_low();
    Flight fl({row(0, Sticks{}), row(0.6, up), row(2, up)});
    const FlightOutcome o = fl.run([&](double t) {
      if (std::abs(t - 0.3) < 1e-9) fl.f->plant().bus().inject(0x10, hw::BusOp::Read, hw::FaultKind::Error, -1);
    });
    ASSERT_EQ(o.arming_rejections.size(), 1u);
    EXPECT_EQ(o.arming_rejections[0].reason, "fault_latched");
  }
}

TEST(OperatorFlight, LinkLossLandTouchesDownSlowlyAndDisarms) {
  Sticks lost = armed_up();
  lost.link = false;
  Flight fl({row(0, Sticks{}), row(1, armed_low()), row(2, armed_up(0.5)), row(3, armed_up()), row(8, lost),
             row(20, lost)});
  const FlightOutcome o = fl.run();
  EXPECT_EQ(o.link_losses, 1);
  ASSERT_TRUE(o.failsafe.has_value());
  EXPECT_EQ(*o.failsafe, "link_loss_land");
  ASSERT_TRUE(o.touchdown_speed_m_s.has_value());
  EXPECT_LT(*o.touchdown_speed_m_s, 0.5);
  EXPECT_GT(*o.touchdown_speed_m_s, 0.1);  // it did descend (0.3 m/s)
  EXPECT_TRUE(o.landed);
  EXPECT_EQ(fl.f->loop().arming().state(), ArmState::Disarmed);
  EXPECT_EQ(fl.f->loop().fault(), Fault::None);
  EXPECT_LT(fl.f->log().rows().back().t_s, 14.0);  // ended at touchdown: 0.8 m at 0.3 m/s after 8.1 s
  for (double u : fl.wire_throttles()) EXPECT_EQ(u, 0.0);
}

TEST(OperatorFlight, LinkLossCutSendsThrottleZeroWithinOnePeriodOfTheTimeout) {
  Sticks lost = armed_up();
  lost.link = false;
  Flight fl({row(0, Sticks{}), row(1, armed_low()), row(2, armed_up(0.5)), row(3, armed_up()), row(8, lost),
             row(20, lost)},
            LinkLossReaction::Cut);
  // The wire as each tick left it (read before the next tick).
  std::vector<std::pair<double, double>> wire;  // (time of the tick that wrote it, sum of throttles)
  double prev_t = -1;
  const FlightOutcome o = fl.run([&](double t) {
    if (prev_t >= 0) {
      double sum = 0;
      for (double u : fl.wire_throttles()) sum += u;
      wire.emplace_back(prev_t, sum);
    }
    prev_t = t;
  });
  ASSERT_TRUE(o.failsafe.has_value());
  EXPECT_EQ(*o.failsafe, "link_loss_cut");
  EXPECT_EQ(fl.f->loop().fault(), Fault::RadioLinkLost);
  const double last_frame = fl.f->operator_logic()->input().last_valid_s();
  EXPECT_LE(last_frame, 8.0);
  EXPECT_GT(last_frame, 8.0 - 0.015);
  const double deadline = last_frame + fl.rc.link_timeout_s;
  double first_zero = -1;
  for (const auto& [t, sum] : wire) {
    if (t > 4.0 && t < deadline - 1e-9) {
      EXPECT_GT(sum, 0.5) << t;  // flying until the time-out
    }
    if (first_zero < 0 && t > 4.0 && sum == 0.0) first_zero = t;
  }
  ASSERT_GE(first_zero, 0);
  EXPECT_LE(first_zero, deadline + 1.0 / 250 + 1e-9);
  EXPECT_GE(first_zero, deadline - 1e-9);
}

// The flight log (and through it the telemetry, flight/telemetry/telemetry_sender.cpp)
// carries the radio link state: ok while the script's frames arrive, timed_out
// from one link time-out after the last frame; a flight without a
// transmitter reports not_used throughout.
TEST(OperatorFlight, LogReportsTheRadioLinkStateTickByTick) {
  Sticks lost = armed_up();
  lost.link = false;
  Flight fl({row(0, Sticks{}), row(1, armed_low()), row(2, armed_up(0.5)), row(3, armed_up()), row(8, lost),
             row(20, lost)});
  fl.run();
  const double last_frame = fl.f->operator_logic()->input().last_valid_s();
  const double deadline = last_frame + fl.rc.link_timeout_s;
  int ok = 0, timed_out = 0;
  for (const FlightLogRow& r : fl.f->log().rows()) {
    if (r.t_s > 0.05 && r.t_s <= deadline - 1e-6) {
      EXPECT_EQ(r.radio_link, std::uint8_t(TelemetryRadioLink::Ok)) << r.t_s;
      ++ok;
    }
    if (r.t_s > deadline + 1e-6) {
      EXPECT_EQ(r.radio_link, std::uint8_t(TelemetryRadioLink::TimedOut)) << r.t_s;
      ++timed_out;
    }
  }
  EXPECT_GT(ok, 1500);        // 0.05..8.1 s at 250 Hz
  EXPECT_GT(timed_out, 100);  // the landing after the loss

  SimFlightOptions o;
  o.airframe = test::geometry("momav");
  o.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
  o.max_duration_s = 1.0;
  TrajectorySetpoints hold{SetpointTrajectory(TrajectoryKind::Hold)};
  SimFlight plain(o, hold);
  plain.run();
  ASSERT_FALSE(plain.log().rows().empty());
  for (const FlightLogRow& r : plain.log().rows()) ASSERT_EQ(r.radio_link, 0) << r.t_s;
}

namespace {
double row_tilt(const FlightLogRow& r) {
  const Eigen::Quaterniond q(r.orientation_wxyz[0], r.orientation_wxyz[1], r.orientation_wxyz[2], r.orientation_wxyz[3]);
  return std::acos(std::clamp((q.normalized() * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0)) * 180.0 / M_PI;
}
}  // namespace

// The link lost with the roll stick at full (90 deg, taranis.yaml): the landing holds its height while
// the navigator turns roll to 0 (at least 90 deg / 1.571 rad/s = 1 s), then descends; it touches
// down level on its legs and nothing else touches the ground.
TEST(OperatorFlight, LinkLossLandingRolledNinetyDegreesLevelsFirst) {
  Sticks rolled = armed_up();
  rolled.roll = 1.0;
  Sticks lost = rolled;
  lost.link = false;
  Flight fl({row(0, Sticks{}), row(1, armed_low()), row(2, armed_up(0.5)), row(3, armed_up()), row(5, rolled),
             row(10, lost), row(25, lost)});
  const FlightOutcome o = fl.run();
  ASSERT_TRUE(o.failsafe.has_value());
  EXPECT_EQ(*o.failsafe, "link_loss_land");
  EXPECT_EQ(o.outcome, "failsafe_landed");
  const GroundTruth g = fl.f->ground_truth();
  EXPECT_FALSE(g.crashed) << g.frame_contact;
  EXPECT_EQ(fl.f->plant().ground()->frame_contacts(), 0);
  ASSERT_TRUE(o.impact_speed_m_s.has_value());
  EXPECT_LT(*o.impact_speed_m_s, 0.5);
  double loss_t = -1, descend_t = -1;
  for (int k = 0; k < fl.f->log().events(); ++k) {
    const char* e = fl.f->log().event_text(k);
    if (loss_t < 0 && std::strstr(e, "radio link lost")) loss_t = std::atof(e + 2);
    if (descend_t < 0 && std::strstr(e, "landing: level (tilt")) descend_t = std::atof(e + 2);
  }
  ASSERT_GT(loss_t, 0);
  ASSERT_GT(descend_t, loss_t);
  EXPECT_GE(descend_t - loss_t, (M_PI / 2) / 1.571 - 0.05);
  double z_loss = -1, min_z_tilted = 1e9, max_tilt_low = 0, tilt_loss = 0;
  for (const FlightLogRow& r : fl.f->log().rows()) {
    if (r.t_s < loss_t || r.state != std::uint8_t(ArmState::Armed)) continue;
    if (z_loss < 0) z_loss = r.position_m[2], tilt_loss = row_tilt(r);
    if (row_tilt(r) > 20.0) min_z_tilted = std::min(min_z_tilted, double(r.position_m[2]));
    if (r.position_m[2] < 0.1) max_tilt_low = std::max(max_tilt_low, row_tilt(r));
  }
  EXPECT_GT(tilt_loss, 80.0);
  EXPECT_GT(min_z_tilted, z_loss - 0.05);  // tilted, the height was held
  EXPECT_LE(max_tilt_low, 11.0);           // down level
}
