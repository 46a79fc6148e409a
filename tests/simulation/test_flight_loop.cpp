// The flight loop's arming state machine and every failsafe path, by fault
// injection on the simulated bus: each must end with throttle 0 on the wire,
// a latched fault and a log line.
#include <gtest/gtest.h>

#include <fstream>

#include <cstring>
#include <fstream>

#include "simulation/sim_flight.hpp"
#include "hardware/momav_codec.hpp"
#include "heap_counter.hpp"
#include "io/interrupt.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;
using namespace momav::simulation;

namespace {

SetpointTrajectoryOptions hold_options(double rest) {
  SetpointTrajectoryOptions o;
  o.rest_s = rest;
  o.origin_m = Eigen::Vector3d(0, 0, 1);
  return o;
}

struct Flight {
  TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::Hold, hold_options(1.5))};
  SimFlightOptions opt;
  std::unique_ptr<SimFlight> f;
  Flight() {
    opt.airframe = test::geometry("momav");
    opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
    f = std::make_unique<SimFlight>(opt, sp);
  }
  hw::ArmArray wire_throttles() {
    std::uint8_t buf[64];
    const int n = f->plant().bus().last_write(0x09, buf);
    EXPECT_EQ(n, 24);
    hw::ThrottlePacket p{};
    std::memcpy(p.data(), buf, 24);
    return hw::MomavCodec(hw::load_hardware_config(opt.hardware)).decode_throttles(p);
  }
  void expect_cut(Fault want) {
    EXPECT_EQ(f->loop().fault(), want);
    EXPECT_EQ(f->loop().arming().state(), ArmState::Faulted);
    for (double u : wire_throttles()) EXPECT_EQ(u, 0.0);
    bool logged = false;
    for (int k = 0; k < f->log().events(); ++k)
      if (std::strstr(f->log().event_text(k), (std::string("FAULT ") + to_string(want)).c_str())) logged = true;
    EXPECT_TRUE(logged) << "no log line for " << to_string(want);
    for (const auto& r : f->log().rows())
      for (float u : r.throttle) {
        EXPECT_GE(u, 0.0f);
        EXPECT_LE(u, 1.0f);
      }
  }
  double fault_time() const {
    for (const auto& r : f->log().rows())
      if (r.state == std::uint8_t(ArmState::Faulted)) return r.t_s;
    return -1;
  }
};

}  // namespace

TEST(FlightLoop, StartsDisarmedWithThrottleZeroAndArmsOnlyWithFreshPose) {
  Flight fl;
  fl.f->pose_source().frozen = true;  // no pose yet: must not arm
  const plant::RigidBodyState start = fl.f->plant().state();
  fl.f->run([&](double t) {
    if (t < 0.5) fl.f->plant().mutable_state() = start;  // held in place (there is no ground in the model)
    if (t >= 0.5) fl.f->pose_source().frozen = false;
  });
  const auto& rows = fl.f->log().rows();
  ASSERT_GT(rows.size(), 200u);
  for (const auto& r : rows) {
    if (r.t_s < 0.5) {
      EXPECT_EQ(r.state, std::uint8_t(ArmState::Disarmed)) << r.t_s;
      for (float u : r.throttle) EXPECT_EQ(u, 0.0f);
    }
  }
  EXPECT_NEAR(fl.f->loop().armed_time_s(), 0.5, 0.005);
  EXPECT_EQ(fl.f->loop().fault(), Fault::None);
  EXPECT_EQ(fl.f->loop().arming().state(), ArmState::Disarmed);  // trajectory complete
  for (double u : fl.wire_throttles()) EXPECT_EQ(u, 0.0);           // shutdown sent throttle 0
}

TEST(FlightLoop, DisarmsOnCommandAndHoldsArmSetpoints) {
  Flight fl;
  hw::ArmArray held{};
  fl.f->run([&](double t) {
    if (std::abs(t - 1.0) < 1e-9) {
      fl.f->loop().request_disarm();
    }
    if (t > 1.0 && t < 1.01) held = fl.f->loop().hardware_state().arm_position_rad;
  });
  const auto& rows = fl.f->log().rows();
  int disarmed_after = 0;
  for (const auto& r : rows)
    if (r.t_s > 1.0 + 1e-6) {
      EXPECT_EQ(r.state, std::uint8_t(ArmState::Disarmed));
      for (float u : r.throttle) EXPECT_EQ(u, 0.0f);
      ++disarmed_after;
    }
  EXPECT_GT(disarmed_after, 50);
  // Arm set-points stay where they were when disarmed.
  const auto& last = rows.back();
  const auto& at_disarm = rows[std::size_t(1.0 * 250)];
  for (int i = 0; i < 6; ++i) EXPECT_FLOAT_EQ(last.arm_setpoint_rad[i], at_disarm.arm_setpoint_rad[i]);
  EXPECT_EQ(fl.f->loop().fault(), Fault::None);
}

TEST(FlightLoop, NoHeapAllocationInsideTheLoop) {
  Flight fl;
  long at1 = -1, at2 = -1;
  fl.f->run([&](double t) {
    if (at1 < 0 && t >= 0.5) at1 = test::heap_allocations();
    if (at2 < 0 && t >= 1.4) at2 = test::heap_allocations();
  });
  ASSERT_GE(at1, 0);
  EXPECT_EQ(at2 - at1, 0);
}

static bool has_event(SimFlight& f, const char* text) {
  for (int k = 0; k < f.log().events(); ++k)
    if (std::strstr(f.log().event_text(k), text)) return true;
  return false;
}

// One failed transfer (EMI, a brown-out) is retried on the next tick: no fault, logged, recovery logged.
TEST(FlightFailsafe, OneFailedI2cTransferIsRetriedNotAFault) {
  struct Case {
    int address;
    hw::BusOp op;
    hw::FaultKind kind;
  };
  for (const Case c : {Case{0x09, hw::BusOp::Write, hw::FaultKind::Error}, Case{0x10, hw::BusOp::Write, hw::FaultKind::Short},
                       Case{0x11, hw::BusOp::Read, hw::FaultKind::Error}, Case{0x11, hw::BusOp::Read, hw::FaultKind::Short}}) {
    Flight fl;
    fl.f->run([&](double t) {
      if (std::abs(t - 0.5) < 1e-9) fl.f->plant().bus().inject(c.address, c.op, c.kind, 3);
    });
    EXPECT_EQ(fl.f->loop().fault(), Fault::None) << c.address;
    EXPECT_TRUE(fl.f->loop().completed()) << c.address;
    EXPECT_TRUE(has_event(*fl.f, "retried each tick")) << c.address;
    EXPECT_TRUE(has_event(*fl.f, "I2C transfers succeed again")) << c.address;
    for (const auto& r : fl.f->log().rows())
      for (float u : r.throttle) ASSERT_TRUE(u >= 0.0f && u <= 1.0f);
  }
}

// Transfers failing on every tick for i2c_failure_hold_s (0.2 s) latch the fault and cut.
TEST(FlightFailsafe, I2cFailingForTheHoldTimeIsAFault) {
  for (auto kind : {hw::FaultKind::Error, hw::FaultKind::Short}) {
    Flight fl;
    fl.f->run([&](double t) {
      if (std::abs(t - 0.5) < 1e-9) fl.f->plant().bus().inject(0x11, hw::BusOp::Read, kind, -1);
    });
    fl.expect_cut(Fault::I2cFailure);
    const double hold = FlightLoopOptions{}.i2c_failure_hold_s;
    EXPECT_GE(fl.fault_time(), 0.5 + hold - 1e-6);
    EXPECT_LT(fl.fault_time(), 0.5 + hold + 0.0045);  // within one 250 Hz tick
  }
  Flight fl;  // a short write to an arm controller: the firmware drops it
  fl.f->run([&](double t) {
    if (std::abs(t - 0.5) < 1e-9) fl.f->plant().bus().inject(0x10, hw::BusOp::Write, hw::FaultKind::Short, -1);
  });
  fl.expect_cut(Fault::I2cFailure);
  EXPECT_GE(fl.f->plant().arm_controller(0).discarded_writes(), 1);
}

TEST(FlightFailsafe, PersistentI2cWriteFailureLeavesItToTheFirmwareFailsafe) {
  Flight fl;
  fl.f->run([&](double t) {
    if (std::abs(t - 0.5) < 1e-9) fl.f->plant().bus().inject(0x09, hw::BusOp::Write, hw::FaultKind::Error, -1);
  });
  EXPECT_EQ(fl.f->loop().fault(), Fault::I2cFailure);
  // No write can reach the motor controller; its 250 ms failsafe stops the ESCs.
  fl.f->plant().advance(0.3);
  EXPECT_TRUE(fl.f->plant().motor_controller().failsafe_active());
  for (int s = 0; s < 6; ++s) EXPECT_EQ(fl.f->plant().motor_controller().esc_throttle(s), 0.0);
}

TEST(FlightFailsafe, StalePoseAfter100ms) {
  Flight fl;
  fl.f->run([&](double t) {
    if (t >= 0.5) fl.f->pose_source().frozen = true;
  });
  fl.expect_cut(Fault::StalePose);
  // Last pose at t = 0.496; the fault latches on the first tick more than 100 ms later.
  EXPECT_GT(fl.fault_time(), 0.596);
  EXPECT_LT(fl.fault_time(), 0.596 + 0.0045);
}

namespace {
// Holds still, then demands an impossible jump of 50 m: the allocator cannot
// meet the force and fails every solve.
class JumpSetpoints final : public SetpointSource {
 public:
  Setpoint at(double t) const override {
    Setpoint s;
    s.position_m = Eigen::Vector3d(t < 0.5 ? 0.0 : 50.0, 0, 1);
    return s;
  }
  double duration_s() const override { return 2.0; }
};
}  // namespace

// A set-point beyond the motors (the 50 m jump) is brought back
// inside (torque kept, force scaled) and no longer faults; the allocator
// fault is kept for a wrench that cannot be produced at all: an airframe file
// of 100 kg (981 N > 6 x 13 N), which cannot even hover.
TEST(FlightFailsafe, JumpBeyondTheMotorsIsLimitedNotAFault) {
  JumpSetpoints sp;
  SimFlightOptions opt;
  // The pose controller rejects wrench set-points beyond 10 N / 1.5 N m (clamps them), which keeps
  // this jump feasible; lift the limits so that the allocator sees the impossible demand.
  {
    std::ifstream in(test::geometry("momav"));
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto at = text.find("pose_controller:\n");
    ASSERT_NE(at, std::string::npos);
    text.insert(at + 17, "  max_force_N: 1.0e6\n  max_torque_Nm: 1.0e6\n");
    // And the set-point shaper, which would turn the jump into a move within the navigation limits.
    const auto fl = text.find("\nflight:\n");
    ASSERT_NE(fl, std::string::npos);
    text.insert(fl + 9, "  setpoint_shaper: {enabled: false}\n");
    opt.airframe = test::temp_dir("jump") + "/momav_unlimited.yaml";
    std::ofstream(opt.airframe) << text;
  }
  opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
  opt.max_duration_s = 0.8;
  SimFlight f(opt, sp);
  f.run();
  EXPECT_EQ(f.loop().fault(), Fault::None);
  EXPECT_GT(f.allocator().stats().limited, 0);
}

TEST(FlightFailsafe, AllocatorFaultAfterMaxFail) {
  JumpSetpoints sp;
  const std::string dir = test::temp_dir("flight_heavy");
  {
    std::ifstream in(test::geometry("momav"));
    std::ofstream out(dir + "/heavy.yaml");
    std::string line;
    while (std::getline(in, line)) out << (line.rfind("mass_kg:", 0) == 0 ? std::string("mass_kg: 100.0") : line) << "\n";
  }
  SimFlightOptions opt;
  opt.airframe = dir + "/heavy.yaml";
  opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
  SimFlight f(opt, sp);
  f.run();
  EXPECT_EQ(f.loop().fault(), Fault::AllocatorFault);
  double t_fault = -1;
  for (const auto& r : f.log().rows())
    if (t_fault < 0 && r.state == std::uint8_t(ArmState::Faulted)) t_fault = r.t_s;
  // max_fail = 4 consecutive failures from the first armed tick (t = 0): the 4th tick.
  EXPECT_GE(t_fault, 0.0);
  EXPECT_LE(t_fault, 3 * 0.004 + 1e-9);
  std::uint8_t buf[64];
  ASSERT_EQ(f.plant().bus().last_write(0x09, buf), 24);
  for (int k = 0; k < 24; ++k) EXPECT_EQ(buf[k], 0);
}

TEST(FlightFailsafe, RepeatedWatchdogFlag) {
  Flight fl;
  fl.f->run([&](double t) {
    for (double at : {0.3, 0.6, 0.9})
      if (std::abs(t - at) < 1e-9) fl.f->plant().arm_controller(1).raise_watchdog();
  });
  fl.expect_cut(Fault::Watchdog);
  EXPECT_NEAR(fl.fault_time(), 0.9, 0.0045);
}

TEST(FlightFailsafe, SingleWatchdogFlagIsOnlyReported) {
  Flight fl;
  fl.f->run([&](double t) {
    if (std::abs(t - 0.3) < 1e-9) fl.f->plant().motor_controller().raise_watchdog();
  });
  EXPECT_EQ(fl.f->loop().fault(), Fault::None);
  bool logged = false;
  for (int k = 0; k < fl.f->log().events(); ++k)
    if (std::strstr(fl.f->log().event_text(k), "watchdog flag raised (0x09")) logged = true;
  EXPECT_TRUE(logged);
}

TEST(FlightFailsafe, LowBattery) {
  Flight fl;
  fl.f->run([&](double t) {
    if (std::abs(t - 0.5) < 1e-9) fl.f->plant().set_battery_voltage(20.5);
  });
  fl.expect_cut(Fault::LowBattery);
  EXPECT_NEAR(fl.fault_time(), 0.7, 0.009);
}

TEST(FlightFailsafe, SignalSendsThrottleZeroAndEnds) {
  Flight fl;
  fl.f->run([&](double t) {
    if (std::abs(t - 0.5) < 1e-9) io::set_interrupted(true);
  });
  io::set_interrupted(false);
  fl.expect_cut(Fault::Signal);
  EXPECT_NEAR(fl.f->log().rows().back().t_s, 0.5, 1e-6);  // ended on that tick
}

TEST(FlightLoop, RefusesToStartWhenAControllerDoesNotAnswerTheProbe) {
  Flight fl;
  fl.f->plant().bus().attach(0x12, nullptr);  // controller 0x12 missing
  fl.f->run();
  EXPECT_EQ(fl.f->loop().fault(), Fault::I2cFailure);
  EXPECT_TRUE(fl.f->log().rows().empty());  // never ticked
  ASSERT_GE(fl.f->log().events(), 1);
  EXPECT_NE(std::string(fl.f->log().event_text(0)).find("0x12 did not answer the start-up probe"), std::string::npos)
      << fl.f->log().event_text(0);
  for (double u : fl.wire_throttles()) EXPECT_EQ(u, 0.0);
}
