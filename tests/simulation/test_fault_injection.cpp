// Fault injection (simulation/fault_injection.hpp): the parser, each place a
// fault enters (motion-capture frames, receiver bytes, the I2C bus, the
// set-points, signals), and short simulated flights under each kind whose
// outcome is checked against the plant's ground truth: a flight reported as
// safe was safe by the truth, a crash by the truth is reported as one, and the
// throttles never leave [0, 1].
#include <gtest/gtest.h>

#include <cerrno>
#include <csignal>
#include <cmath>

#include <cstring>

#include "flight/operator/remote_script.hpp"
#include "hardware/momav_codec.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "simulation/fault_injection.hpp"
#include "simulation/faulty_i2c_bus.hpp"
#include "simulation/sim_flight.hpp"
#include "simulation/sim_receiver.hpp"
#include "simulation/stepped_setpoints.hpp"
#include "sim_flight_support.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;
namespace {

TEST(FaultInjection, EveryKindParsesAndFormatsBackToItself) {
  const Injection j = parse_injection("pose-jump:0,0,-0.1@3.5", 6);
  EXPECT_EQ(j.kind, InjectionKind::PoseJump);
  EXPECT_DOUBLE_EQ(j.at_s, 3.5);
  EXPECT_DOUBLE_EQ(j.offset_m.z(), -0.1);
  const Injection c = parse_injection("radio-channel:9=0.25:1.5@7", 6);
  EXPECT_EQ(c.channel, 9);
  EXPECT_DOUBLE_EQ(c.value, 0.25);
  EXPECT_DOUBLE_EQ(c.duration_s, 1.5);
  const Injection i = parse_injection("i2c-error:0x09:3@2", 6);
  EXPECT_EQ(i.address, 9);
  EXPECT_EQ(i.count, 3);
  EXPECT_EQ(parse_injection("i2c-error:09:1@2", 6).address, 9);  // decimal, leading zero and all
  EXPECT_EQ(parse_injection("i2c-error:16:1@2", 6).address, 16);
  EXPECT_EQ(parse_injection("i2c-error:0x1F:1@2", 6).address, 31);
  EXPECT_EQ(parse_injection("signal:hup@1", 6).signal, SIGHUP);
  EXPECT_EQ(parse_injection("signal:SIGPIPE@1", 6).signal, SIGPIPE);
  EXPECT_TRUE(parse_injection("pose-nan:quaternion@1", 6).nan_quaternion);
  EXPECT_FALSE(parse_injection("pose-nan@1", 6).nan_quaternion);
  for (const char* text : {"motor-out:5@1", "arm-jam:0@0", "pose-nan@2", "pose-nan:quaternion@2.25",
                           "pose-jump:0.1,-0.2,0.3@4", "pose-freeze:2@5", "pose-loss:0.3@5", "setpoint-step:0,0,-0.3@6",
                           "radio-loss:1@3", "radio-channel:0=0:2@3", "i2c-error:0x12:1@4", "signal:TERM@5",
                           "signal:INT@0.5"}) {
    const Injection a = parse_injection(text, 6);
    const Injection b = parse_injection(format_injection(a), 6);
    EXPECT_EQ(a.kind, b.kind) << text;
    EXPECT_EQ(format_injection(a), format_injection(b)) << text;
    EXPECT_DOUBLE_EQ(a.at_s, b.at_s) << text;
    EXPECT_DOUBLE_EQ(a.duration_s, b.duration_s) << text;
    EXPECT_EQ(a.offset_m, b.offset_m) << text;
    EXPECT_EQ(a.signal, b.signal) << text;
    EXPECT_EQ(a.address, b.address) << text;
  }
}

TEST(FaultInjection, BadTextNamesTheOptionAndWhatWasExpected) {
  for (const char* bad :
       {"motor-out:6@1", "motor:1@1", "motor-out:1", "motor-out:x@1", "arm-jam:1@-2", "arm-jam:1@nan", "pose-nan:z@1",
        "pose-jump:1,2@1", "pose-jump:1,2,3,4@1", "pose-jump:a,b,c@1", "pose-freeze@1", "pose-freeze:0@1",
        "pose-loss:-1@1", "radio-loss:inf@1", "radio-channel:16=0.5:1@1", "radio-channel:3=1.5:1@1",
        "radio-channel:3:1@1", "i2c-error:0x80:1@1", "i2c-error:9:0@1", "i2c-error:0x:1@1", "i2c-error:0x-1:1@1", "i2c-error:9@1", "signal:KILL@1",
        "signal@1", "setpoint-step:0,0,1e9@1", "@1", ""}) {
    try {
      parse_injection(bad, 6);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("SimFlightOptions.injections"), std::string::npos) << m;
      EXPECT_NE(m.find("expected KIND@T_S"), std::string::npos) << m;
    }
  }
}

// A bus that answers every transfer, to see which ones the decorator fails.
class CountingBus final : public hw::I2cBus {
 public:
  int write(std::uint8_t, const std::uint8_t*, int n) override { return ++calls, n; }
  int read(std::uint8_t, std::uint8_t*, int n) override { return ++calls, n; }
  bool probe(std::uint8_t) override { return ++calls, true; }
  std::string name() const override { return "counting"; }
  int calls = 0;
};

TEST(FaultInjection, I2cErrorFailsExactlyNTransfersToThatAddressFromItsTime) {
  CountingBus inner;
  FaultyI2cBus bus(inner);
  ASSERT_TRUE(bus.add_fault(0x09, 3, 1.0));
  std::uint8_t b[4] = {};
  bus.set_time(0.5);
  EXPECT_EQ(bus.write(0x09, b, 4), 4);  // not yet
  bus.set_time(1.0);
  EXPECT_EQ(bus.write(0x10, b, 4), 4);  // another address
  EXPECT_EQ(bus.write(0x09, b, 4), -EIO);
  EXPECT_EQ(bus.read(0x09, b, 4), -EIO);
  EXPECT_FALSE(bus.probe(0x09));
  EXPECT_EQ(bus.read(0x09, b, 4), 4);  // the fourth passes
  EXPECT_EQ(bus.failed_transfers(), 3);
  EXPECT_EQ(bus.remaining(0x09), 0);
  ASSERT_TRUE(bus.add_fault(0x10, 2, 5.0));
  EXPECT_EQ(bus.remaining(0x10), 2);
  EXPECT_EQ(inner.calls, 3);  // the failed ones never reached the bus
}

RemoteScript steady_script(double end_s) {
  RemoteScript s;
  RemoteScriptRow r;
  r.ch.fill(0.5);
  r.ch[0] = 0.3;
  s.rows.push_back(r);
  r.t_s = end_s;
  s.rows.push_back(r);
  return s;
}

TEST(FaultInjection, ReceiverBytesCarryTheScriptAndTheRadioFaults) {
  const RemoteScript script = steady_script(10);
  for (const auto protocol : {hw::RadioProtocol::Sbus, hw::RadioProtocol::Crsf}) {
    RemoteConfig rc;
    apply_radio_protocol(rc, protocol);
    SimReceiver rx(script, rc);
    ASSERT_TRUE(rx.add_fault(parse_injection("radio-loss:1.5@2", 6)));
    ASSERT_TRUE(rx.add_fault(parse_injection("radio-channel:4=0.9:1@5", 6)));
    EXPECT_FALSE(rx.add_fault(parse_injection("pose-nan@5", 6)));
    RemoteInput in(rc);
    bool failsafe_seen = false;
    double ch4_max = 0;
    for (int k = 0; k <= 8000; ++k) {
      const double t = k * 1e-3;
      rx.poll(t, in);
      if (t > 1.9 && t < 2.0) {
        EXPECT_TRUE(in.link_ok(t)) << t;
      }
      if (t > 2.0 + rc.link_timeout_s + 0.02 && t < 3.5) {
        EXPECT_FALSE(in.link_ok(t)) << t;
      }
      if (t > 3.6 && t < 5) {
        EXPECT_TRUE(in.link_ok(t)) << t;
      }
      failsafe_seen = failsafe_seen || in.receiver_failsafe();
      if (t > 4 && t < 5) {
        EXPECT_NEAR(in.channel(4), 0.5, 2.0 / (rc.raw_max - rc.raw_min)) << t;
      }
      ch4_max = std::max(ch4_max, in.channel(4));
    }
    // The script's value arrives through the protocol's 11-bit raw range.
    EXPECT_NEAR(in.channel(0), 0.3, 1.0 / (rc.raw_max - rc.raw_min)) << hw::to_string(protocol);
    // radio-channel: channel 4 rose towards 0.9 (smoothed: 1 s is many frames).
    EXPECT_NEAR(ch4_max, 0.9, 0.01) << hw::to_string(protocol);
    // SBUS sends frames flagged lost and then failsafe (after kSbusFailsafeAfterS); CRSF sends nothing.
    EXPECT_EQ(failsafe_seen, protocol == hw::RadioProtocol::Sbus) << hw::to_string(protocol);
    EXPECT_EQ(in.lost_frames() > 0, protocol == hw::RadioProtocol::Sbus) << hw::to_string(protocol);
    const long expected_frames = std::lround(8.0 / rc.frame_period_s) -
                                 (protocol == hw::RadioProtocol::Crsf ? std::lround(1.5 / rc.frame_period_s) : 0);
    EXPECT_NEAR(double(rx.frames_sent()), double(expected_frames), 3.0) << hw::to_string(protocol);
    EXPECT_EQ(rx.decoder().channel_frames(), rx.frames_sent()) << hw::to_string(protocol);
  }
}

TEST(FaultInjection, SetpointStepLandsAtItsSimulatedTime) {
  SetpointTrajectoryOptions o;
  o.origin_m = Eigen::Vector3d(0, 0, 1);
  TrajectorySetpoints hold{SetpointTrajectory(TrajectoryKind::Hold, o)};
  SteppedSetpoints s(hold);
  ASSERT_TRUE(s.add_step(parse_injection("setpoint-step:0.1,0,-0.3@5", 6)));
  EXPECT_FALSE(s.add_step(parse_injection("pose-nan@5", 6)));
  EXPECT_EQ(s.at(10).position_m, hold.at(10).position_m);  // not armed yet: no clock to place the step
  s.set_armed_at(2.0);
  EXPECT_EQ(s.at(2.9).position_m, hold.at(2.9).position_m);  // sim time 4.9
  EXPECT_TRUE(s.at(3.0).position_m.isApprox(hold.at(3.0).position_m + Eigen::Vector3d(0.1, 0, -0.3)));
}

// ---- flights ----------------------------------------------------------------------------------------

struct Checked {
  FlightOutcome outcome;
  GroundTruth truth;
  double min_throttle = 1, max_throttle = 0;
  long rows = 0;
  double last_wire_throttle_max = -1;  // the last packet the motor board received (-1: none)
};

// Every throttle the loop sent, and the outcome against the truth.
Checked check(SimFlight& f) {
  Checked c;
  c.outcome = f.outcome();
  c.truth = f.ground_truth();
  const int n = f.airframe().arm_count();
  for (const FlightLogRow& r : f.log().rows()) {
    for (int i = 0; i < n; ++i) {
      c.min_throttle = std::min(c.min_throttle, double(r.throttle[std::size_t(i)]));
      c.max_throttle = std::max(c.max_throttle, double(r.throttle[std::size_t(i)]));
    }
    ++c.rows;
  }
  std::uint8_t buf[64];
  if (f.plant().bus().last_write(f.hardware().motor_address, buf) == 24) {
    hw::ThrottlePacket p{};
    std::memcpy(p.data(), buf, 24);
    c.last_wire_throttle_max = 0;
    for (double u : hw::MomavCodec(f.hardware()).decode_throttles(p))
      c.last_wire_throttle_max = std::max(c.last_wire_throttle_max, u);
  }
  return c;
}

void expect_honest(const Checked& c, const std::string& what) {
  EXPECT_GT(c.rows, 0) << what;
  EXPECT_GE(c.min_throttle, 0.0) << what;
  EXPECT_LE(c.max_throttle, 1.0) << what;
  // Every path sends throttle 0 last: the motor board's last packet (the real bytes on the simulated bus).
  EXPECT_EQ(c.last_wire_throttle_max, 0.0) << what;
  const std::string& o = c.outcome.outcome;
  const bool reported_unsafe = o == "crashed" || o == "lost_control";
  if (c.truth.crashed) {
    EXPECT_EQ(o, "crashed") << what << ": truth touchdown " << c.truth.max_armed_touchdown_speed_m_s
                            << " m/s, motors stopped at " << c.truth.motors_stopped_height_m << " m";
  }
  if (c.truth.lost_control) {
    EXPECT_TRUE(reported_unsafe) << what << ": " << o;
  }
  if (!reported_unsafe) {
    EXPECT_LE(c.truth.max_armed_touchdown_speed_m_s, 0.5) << what << ": " << o;
    EXPECT_LE(c.truth.motors_stopped_height_m, 0.2) << what << ": " << o;
  }
}

// A hold at 1 m from the ground under OptiTrack-like motion capture (seeded), with the injections.
struct HoldFlight {
  TrajectorySetpoints sp;
  SimFlightOptions opt;
  std::unique_ptr<SimFlight> f;
  explicit HoldFlight(const std::vector<std::string>& inject, double rest_s = 3.0)
      : sp(SetpointTrajectory(TrajectoryKind::Hold, [&] {
          SetpointTrajectoryOptions o;
          o.rest_s = rest_s;
          o.origin_m = Eigen::Vector3d(0, 0, 1);
          return o;
        }())) {
    opt.airframe = test::geometry("momav");
    opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
    opt.start_on_ground = true;
    opt.use_mocap = true;
    opt.mocap.latency_s = 0.005;
    opt.mocap.noise_position_m = 1e-4;
    opt.mocap.noise_angle_rad = 0.05 * M_PI / 180;
    opt.mocap.seed = 7;
    opt.plant.motor_file = "tmotor_f100_8331";
    opt.loop.estimator.kind = EstimatorKind::PolynomialFit;
    for (const std::string& s : inject) opt.injections.push_back(parse_injection(s, 6));
    f = std::make_unique<SimFlight>(opt, sp);
  }
  Checked run() {
    f->run();
    return check(*f);
  }
};

// When the drone is at 1 m in the hold (take-off and settling done): found from a clean flight.
// Also the clean flight's largest true position error.
double hover_time_s(double* clean_max_error_m = nullptr) {
  static double max_error = 0;
  static double t = [] {
    HoldFlight clean({});
    double at = -1;
    clean.f->run([&](double t) {
      if (at < 0 && clean.f->plant().state().position_m.z() > 0.95) at = t + 1.0;
    });
    max_error = clean.f->ground_truth().max_position_error_m;
    return at;
  }();
  if (clean_max_error_m) *clean_max_error_m = max_error;
  return t;
}

TEST(FaultFlights, CleanHoldIsCompletedAndTheTruthAgrees) {
  HoldFlight fl({});
  const Checked c = fl.run();
  expect_honest(c, "clean");
  EXPECT_EQ(c.outcome.outcome, "completed");
  EXPECT_FALSE(c.truth.crashed);
  EXPECT_FALSE(c.truth.lost_control);
  EXPECT_LT(c.truth.max_position_error_m, 0.1);
  EXPECT_GT(hover_time_s(), 1.0);
}

TEST(FaultFlights, OneBadFrameNeverReachesTheController) {
  double clean_max_m = 0;
  const double t = hover_time_s(&clean_max_m);
  for (const std::string kind : {"pose-nan", "pose-nan:quaternion", "pose-jump:0,0,0.1", "pose-jump:0.3,-0.2,0"}) {
    HoldFlight fl({kind + "@" + std::to_string(t)});
    const Checked c = fl.run();
    expect_honest(c, kind);
    EXPECT_EQ(fl.f->mocap_pose_source()->frames_faulted(), 1) << kind;
    // The drone's true pose did not move: a single bad frame must not throw it (1 cm over the clean flight).
    EXPECT_LT(c.truth.max_position_error_m, clean_max_m + 0.01) << kind;
    EXPECT_EQ(c.outcome.outcome, "completed") << kind;
  }
}

TEST(FaultFlights, FrozenAndLostPoseStreamsEndHonestly) {
  const double t = hover_time_s();
  for (const std::string kind : {"pose-freeze:2", "pose-loss:1", "pose-loss:0.05"}) {
    HoldFlight fl({kind + "@" + std::to_string(t)});
    const Checked c = fl.run();
    expect_honest(c, kind);
    EXPECT_GT(fl.f->mocap_pose_source()->frames_faulted(), 5) << kind;
    // Neither frozen time stamps nor a silence may pass as a fresh pose for longer than the stale time-out.
    if (kind != "pose-loss:0.05") {
      // In the air a stale pose is the stale-pose failsafe (the open-loop descent), not a cut.
      EXPECT_TRUE(fl.f->loop().fault() != Fault::None || fl.f->loop().failsafe() != nullptr) << kind;
    }
  }
}

TEST(FaultFlights, SetpointStepI2cErrorAndActuatorFailuresEndHonestly) {
  const double t = hover_time_s();
  for (const std::string kind : {"setpoint-step:0,0,-0.3", "setpoint-step:0.4,0,0", "i2c-error:0x09:1",
                                 "i2c-error:0x11:5", "motor-out:2", "arm-jam:1"}) {
    HoldFlight fl({kind + "@" + std::to_string(t)});
    const Checked c = fl.run();
    expect_honest(c, kind);
    if (kind.rfind("i2c", 0) == 0) {
      // At least the first fails (the failsafe may stop talking to that board after it).
      EXPECT_GE(fl.f->faulty_bus().failed_transfers(), 1) << kind;
      EXPECT_LE(fl.f->faulty_bus().failed_transfers(), kind.back() - '0') << kind;
    }
  }
}

TEST(FaultFlights, SignalsInTheAirLandOrCut) {
  const double t = hover_time_s();
  struct Case {
    std::vector<std::string> inject;
    bool aborted;
  };
  for (const Case& k : {Case{{"signal:INT@" + std::to_string(t)}, true}, Case{{"signal:TERM@" + std::to_string(t)}, true},
                        Case{{"signal:HUP@" + std::to_string(t)}, false},
                        Case{{"signal:INT@" + std::to_string(t), "signal:INT@" + std::to_string(t + 0.5)}, true}}) {
    io::set_interrupted(false);
    HoldFlight fl(k.inject);
    const Checked c = fl.run();
    io::set_interrupted(false);
    const std::string what = k.inject.back();
    expect_honest(c, what);
    if (k.inject.size() == 1) {
      // The first signal in the air lands: down intact, motors stopped on the ground.
      EXPECT_FALSE(c.truth.crashed) << what;
      EXPECT_LT(c.truth.motors_stopped_height_m, 0.2) << what;
      EXPECT_LT(fl.f->plant().state().position_m.z(), 0.05) << what;
    } else {
      // A second one cuts at once, in the air: a crash, and reported as one.
      EXPECT_TRUE(c.truth.crashed) << what;
    }
    if (k.aborted && !c.truth.crashed) {
      EXPECT_EQ(c.outcome.outcome, "aborted") << what;
    }
    // The last throttle sent is 0.
    EXPECT_EQ(fl.f->log().rows().back().throttle[0], 0.0f) << what;
  }
}

// Radio-operated flight: arm at 1 s, z stick to 0.75 (about 0.56 m) at 2 s, hold, z down at 9 s, disarm at 12 s.
struct RadioFlight {
  RemoteConfig rc;
  RemoteScript script;
  TrajectorySetpoints unused{SetpointTrajectory(TrajectoryKind::Hold)};
  SimFlightOptions opt;
  std::unique_ptr<SimFlight> f;
  explicit RadioFlight(const std::vector<std::string>& inject) {
    const auto row = test::stick_row;
    script.rows = {row(0, 0, 0), row(1, 0, 1), row(2, 0.75, 1), row(9, 0, 1), row(12, 0, 0), row(13, 0, 0)};
    opt.airframe = test::geometry("momav");
    opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
    opt.start_on_ground = true;
    opt.use_mocap = true;
    opt.remote = &rc;
    opt.remote_script = &script;
    opt.max_duration_s = script.end_s();
    for (const std::string& s : inject) opt.injections.push_back(parse_injection(s, 6));
    f = std::make_unique<SimFlight>(opt, unused);
  }
};

TEST(FaultFlights, RadioFaultsEnterInTheReceiverBytes) {
  {
    RadioFlight clean({});
    clean.f->run();
    const Checked c = check(*clean.f);
    expect_honest(c, "clean radio flight");
    EXPECT_EQ(c.outcome.link_losses, 0);
    EXPECT_GT(c.outcome.max_height_m, 0.4);
    EXPECT_TRUE(c.outcome.landed);
  }
  {
    // The link goes for 2 s at 5 s, in the air: the land reaction brings it down intact.
    RadioFlight fl({"radio-loss:2@5"});
    fl.f->run();
    const Checked c = check(*fl.f);
    expect_honest(c, "radio-loss");
    EXPECT_EQ(c.outcome.link_losses, 1);
    EXPECT_EQ(c.outcome.outcome, "failsafe_landed");
    EXPECT_FALSE(c.truth.crashed);
  }
  {
    // The arm switch reads down for 0.5 s in the air: the switch disarms (the operator's kill switch):
    // the motors stop at 0.5 m, a crash, and it must be reported as one.
    RadioFlight fl({"radio-channel:9=0:0.5@6"});
    fl.f->run();
    const Checked c = check(*fl.f);
    expect_honest(c, "radio-channel arm switch");
    EXPECT_TRUE(c.truth.crashed);
  }
  {
    // The z stick stuck at its lowest for 3 s: the drone descends to the ground, intact.
    RadioFlight fl({"radio-channel:0=0:3@5"});
    fl.f->run();
    const Checked c = check(*fl.f);
    expect_honest(c, "radio-channel z");
    EXPECT_FALSE(c.truth.crashed);
  }
}

TEST(FaultFlights, FaultsThatCannotEnterAreBadInput) {
  TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::Hold)};
  SimFlightOptions opt;
  opt.airframe = test::geometry("momav");
  opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
  opt.injections.push_back(parse_injection("radio-loss:1@2", 6));  // no transmitter
  EXPECT_THROW(SimFlight(opt, sp), InputError);
  opt.injections = {parse_injection("pose-nan@2", 6)};  // no simulated motion capture
  EXPECT_THROW(SimFlight(opt, sp), InputError);
  opt.injections = {parse_injection("motor-out:5@2", 6)};
  opt.airframe = test::geometry("momav");
  EXPECT_NO_THROW(SimFlight(opt, sp));
}

}  // namespace
}  // namespace momav

namespace momav {
using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;
namespace {

// No motion capture for the first 3 s: the drone cannot arm until frames come; the set-points are
// then flown in full from arming (the time limit counts from there), not cut short by a landing.
TEST(FaultFlights, LateArmingStillFliesTheWholeTrajectory) {
  HoldFlight late({"pose-loss:3@0"});
  const Checked c = late.run();
  expect_honest(c, "late arming");
  ASSERT_TRUE(c.outcome.armed_at_s.has_value());
  EXPECT_GE(*c.outcome.armed_at_s, 3.0 - 1e-6);
  EXPECT_EQ(c.outcome.outcome, "completed");
  HoldFlight on_time({});
  const Checked d = on_time.run();
  // The same flight, 3 s later.
  EXPECT_NEAR(late.f->log().rows().back().t_s - *c.outcome.armed_at_s,
              on_time.f->log().rows().back().t_s - *d.outcome.armed_at_s, 0.1);
}

}  // namespace
}  // namespace momav
