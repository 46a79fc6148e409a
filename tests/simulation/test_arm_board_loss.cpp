// An arm board (0x10, 0x11, 0x12) whose I2C transfers keep failing in the air, flown as `momav fly
// --sim` flies (from the ground, fitted motors, OptiTrack-like motion capture, `--inject
// i2c-error:ADDR:N@T`). Its firmware (seed-firmware/mcu_servo/mcu_servo.ino: no I2C time-out) keeps
// driving its two arms to the last set-points it received, and the motor board still answers, so the
// flight goes on with two jammed arms: which arms (hardware-protocol.md's table), their jam angles (the
// set-points the simulated board holds: the bytes that last reached it), the feasibility the
// relaxation finds (against Ipopt on the degraded airframe), and that a short failure, the motor board
// and the ground keep their old, cutting behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include "core/hover_problem.hpp"
#include "flight/setpoint_relaxation.hpp"
#include "hardware/hardware_config.hpp"
#include "heap_counter.hpp"
#include "sim_flight_support.hpp"
#include "simulation/fault_injection.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;
namespace {

// hardware-protocol.md, "Which arm sits on which slot": slot 1, slot 2 of each arm board.
const std::map<int, std::array<int, 2>> kBoardArms = {{0x10, {5, 4}}, {0x11, {0, 3}}, {0x12, {1, 2}}};

SetpointTrajectoryOptions hold_at_1m(double rest_s) {
  SetpointTrajectoryOptions o;
  o.rest_s = rest_s;
  o.origin_m = Eigen::Vector3d(0, 0, 1);
  return o;
}

struct HoldFlight {
  TrajectorySetpoints sp;
  SimFlightOptions opt = test::as_momav_fly_sim();
  std::unique_ptr<SimFlight> f;
  explicit HoldFlight(const std::vector<std::string>& inject, double rest_s = 8.0)
      : sp(SetpointTrajectory(TrajectoryKind::Hold, hold_at_1m(rest_s))) {
    for (const std::string& s : inject) opt.injections.push_back(parse_injection(s, 6));
    f = std::make_unique<SimFlight>(opt, sp);
  }
  bool event(const std::string& text) const {
    for (int k = 0; k < f->log().events(); ++k)
      if (std::strstr(f->log().event_text(k), text.c_str())) return true;
    return false;
  }
  void expect_throttles_in_range() const {
    for (const FlightLogRow& r : f->log().rows())
      for (int i = 0; i < 6; ++i) ASSERT_TRUE(r.throttle[std::size_t(i)] >= 0.0f && r.throttle[std::size_t(i)] <= 1.0f);
  }
  // The arm controller index of an address in the hardware file the flight uses.
  int controller(int address) const {
    for (int k = 0; k < f->hardware().arm_controller_count; ++k)
      if (f->hardware().arm_controllers[std::size_t(k)].address == address) return k;
    return -1;
  }
};

// When the drone hovers at 1 m (take-off done, settled): from a clean flight.
double hover_time_s() {
  static const double t = [] {
    HoldFlight clean({});
    double at = -1;
    clean.f->run([&](double now) {
      if (at < 0 && clean.f->plant().state().position_m.z() > 0.95) at = now + 1.0;
    });
    return at;
  }();
  return t;
}

std::string at(double t) { return "@" + std::to_string(t); }

bool safe_outcome(const std::string& o) { return o == "completed" || o == "landed" || o == "failsafe_landed"; }

// Ipopt (an independent solver) on the degraded airframe at the relaxation's 128 sphere directions.
int ipopt_feasible(const ActuatorFailures& failures, const std::string& airframe = test::geometry("momav")) {
  return test::ipopt_feasible_directions(airframe, failures);
}

TEST(ArmBoardLoss, APersistentFailureInTheAirIsFlownAsItsTwoArmsJammedAtTheLastSetpoints) {
  const double t = hover_time_s();
  ASSERT_GT(t, 1.0);
  for (const auto& [address, arms] : kBoardArms) {
    char addr[8];
    std::snprintf(addr, sizeof addr, "0x%02x", address);
    HoldFlight fl({std::string("i2c-error:") + addr + ":100000" + at(t)});
    fl.f->run();
    const FlightOutcome out = fl.f->outcome();
    const GroundTruth truth = fl.f->ground_truth();
    EXPECT_TRUE(safe_outcome(out.outcome)) << addr << ": " << out.outcome;
    EXPECT_FALSE(truth.crashed) << addr;
    EXPECT_FALSE(truth.lost_control) << addr;
    EXPECT_EQ(fl.f->loop().fault(), Fault::None) << addr;
    fl.expect_throttles_in_range();
    const int k = fl.controller(address);
    ASSERT_GE(k, 0) << addr;
    EXPECT_TRUE(fl.f->loop().arm_board_lost(k)) << addr;
    EXPECT_TRUE(fl.event(std::string("FAILURE arm board ") + addr + " lost in the air")) << addr;
    EXPECT_TRUE(fl.event(std::string("I2C write to ") + addr + " failed")) << addr;
    // Exactly the board's two arms, jammed where the board holds them: the set-points that last reached it
    // (the simulated firmware keeps them; every write after the failure was refused on the bus).
    const FailureDetector& det = fl.f->loop().failure_detector();
    ASSERT_EQ(det.detected_count(), 2) << addr;
    for (int j = 0; j < 2; ++j) {
      const DetectedFailure& d = det.detected(j);
      EXPECT_EQ(d.kind, FailureKind::ArmJam) << addr;
      EXPECT_EQ(d.source, FailureSource::I2cLink) << addr;
      EXPECT_EQ(d.address, address);
      EXPECT_EQ(d.arm, arms[std::size_t(j)]) << addr << " slot " << j + 1;
      EXPECT_EQ(d.jam_angle_rad, double(float(fl.f->plant().arm_controller(k).setpoint(j)))) << addr;
      // The transfers failed from the injection time on, and the board was given up after the hold time.
      EXPECT_NEAR(d.onset_s, t, 0.0045) << addr;
      EXPECT_NEAR(d.detected_at_s - d.onset_s, FlightLoopOptions{}.i2c_failure_hold_s, 0.0045) << addr;
      // The arm did stay there (the plant's arm, not the telemetry, which is no longer read).
      EXPECT_NEAR(fl.f->plant().arm(d.arm).angle(), d.jam_angle_rad, 0.02) << addr;
    }
    // The relaxation's scan on the degraded airframe agrees with Ipopt's count (within the solvers' tolerance at
    // the feasibility boundary).
    const int scanned = fl.f->setpoint_relaxation().feasible_directions();
    EXPECT_NEAR(scanned, ipopt_feasible(det.failures()), 2) << addr;
    EXPECT_GT(scanned, 0) << addr;
    std::printf("%s lost at %.3f s: arms %d, %d jammed at %.4f, %.4f rad; hover feasible at %d of 128; %s, touchdown "
                "%.2f m/s, max position error %.3f m\n",
                addr, t, det.detected(0).arm, det.detected(1).arm, det.detected(0).jam_angle_rad,
                det.detected(1).jam_angle_rad, scanned, out.outcome.c_str(), truth.max_touchdown_speed_m_s,
                truth.max_position_error_m);
  }
}

// A failure shorter than the hold time is retried through: nothing jammed, no fault.
TEST(ArmBoardLoss, AFailureShorterThanTheHoldChangesNothing) {
  const double t = hover_time_s();
  // Two transfers (write, read) a tick at 250 Hz: 80 failing transfers are 0.16 s of failing ticks < 0.2 s.
  const int count = int(2 * 0.8 * FlightLoopOptions{}.i2c_failure_hold_s * 250);
  HoldFlight fl({"i2c-error:0x11:" + std::to_string(count) + at(t)});
  fl.f->run();
  EXPECT_EQ(fl.f->outcome().outcome, "completed");
  EXPECT_EQ(fl.f->loop().fault(), Fault::None);
  EXPECT_EQ(fl.f->loop().failure_detector().detected_count(), 0);
  EXPECT_FALSE(fl.f->loop().arm_board_lost(fl.controller(0x11)));
  EXPECT_EQ(fl.f->faulty_bus().failed_transfers(), count);
  EXPECT_TRUE(fl.event("I2C transfers succeed again"));
  fl.expect_throttles_in_range();
}

// The motor board cannot be flown without: its own failsafe stops the ESCs 250 ms after the last
// write. Still a cutting fault, and in the air the outcome says crashed.
TEST(ArmBoardLoss, TheMotorBoardFailingInTheAirStillCutsAndIsReportedCrashed) {
  HoldFlight fl({"i2c-error:0x09:100000" + at(hover_time_s())});
  fl.f->run();
  EXPECT_EQ(fl.f->loop().fault(), Fault::I2cFailure);
  EXPECT_EQ(fl.f->loop().failure_detector().detected_count(), 0);
  EXPECT_TRUE(fl.event("FAULT i2c_failure: I2C write to 0x09 failed"));
  EXPECT_TRUE(fl.f->plant().motor_controller().failsafe_active());
  EXPECT_TRUE(fl.f->ground_truth().crashed);
  EXPECT_EQ(fl.f->outcome().outcome, "crashed");
  fl.expect_throttles_in_range();
}

// On the ground (armed, before the take-off has lifted it) a board that fails is a fault, as before: cutting
// there is safe.
TEST(ArmBoardLoss, OnTheGroundAnArmBoardFailingIsStillAFault) {
  HoldFlight fl({"i2c-error:0x12:100000@0.05"});
  fl.f->run();
  EXPECT_EQ(fl.f->loop().fault(), Fault::I2cFailure);
  EXPECT_GE(fl.f->loop().first_armed_time_s(), 0.0);
  EXPECT_EQ(fl.f->loop().failure_detector().detected_count(), 0);
  EXPECT_FALSE(fl.f->loop().arm_board_lost(fl.controller(0x12)));
  EXPECT_TRUE(fl.event("FAULT i2c_failure: I2C write to 0x12 failed"));
  EXPECT_FALSE(fl.f->ground_truth().crashed);
  EXPECT_LT(fl.f->plant().state().position_m.z(), 0.1);
}

// At start-up any failure refuses: the probe names the board that did not answer, nothing arms.
TEST(ArmBoardLoss, AFailureAtStartUpRefusesToArmAndNamesTheBoard) {
  for (const char* addr : {"0x09", "0x10", "0x11", "0x12"}) {
    HoldFlight fl({std::string("i2c-error:") + addr + ":100000@0"});
    fl.f->run();
    EXPECT_EQ(fl.f->loop().fault(), Fault::I2cFailure) << addr;
    EXPECT_LT(fl.f->loop().first_armed_time_s(), 0.0) << addr;
    EXPECT_TRUE(fl.event(std::string("controller ") + addr + " did not answer the start-up probe")) << addr;
  }
  // A board that answers the probe but whose reads fail: the read names it.
  HoldFlight fl({});
  fl.f->plant().bus().inject(0x11, hw::BusOp::Read, hw::FaultKind::Error, -1);
  fl.f->run();
  EXPECT_EQ(fl.f->loop().fault(), Fault::I2cFailure);
  EXPECT_LT(fl.f->loop().first_armed_time_s(), 0.0);
  EXPECT_TRUE(fl.event("I2C read from 0x11 failed"));
}

// Two and three boards lost one after the other (four or six arms jammed), and a motor out before or
// after a board (on one of its arms, or another): the failures accumulate, the relaxation's scan of each
// combination agrees with Ipopt, and the flights end intact.
TEST(ArmBoardLoss, FurtherBoardsAndAMotorOutCompose) {
  const double t = hover_time_s();
  struct Case {
    std::vector<std::string> inject;
    int detections, failed;  // detections listed; actuators failed (a jammed arm whose motor is out counts once)
  };
  for (const Case& c : {Case{{"i2c-error:0x10:100000" + at(t), "i2c-error:0x12:100000" + at(t + 2)}, 4, 4},
                        Case{{"i2c-error:0x10:100000" + at(t), "i2c-error:0x12:100000" + at(t + 2),
                              "i2c-error:0x11:100000" + at(t + 4)}, 6, 6},
                        Case{{"i2c-error:0x11:100000" + at(t), "motor-out:0" + at(t + 2)}, 3, 2},
                        Case{{"motor-out:0" + at(t), "i2c-error:0x10:100000" + at(t + 2)}, 3, 3}}) {
    std::string what;
    for (const std::string& s : c.inject) what += s + " ";
    HoldFlight fl(c.inject, 6.0);
    fl.f->run();
    const FailureDetector& det = fl.f->loop().failure_detector();
    EXPECT_EQ(det.detected_count(), c.detections) << what;
    EXPECT_EQ(det.failures().count(), c.failed) << what;
    EXPECT_FALSE(fl.f->ground_truth().crashed) << what;
    EXPECT_TRUE(safe_outcome(fl.f->outcome().outcome)) << what << fl.f->outcome().outcome;
    fl.expect_throttles_in_range();
    const int scanned = fl.f->setpoint_relaxation().feasible_directions();
    const int ipopt = ipopt_feasible(det.failures());
    EXPECT_NEAR(scanned, ipopt, 2) << what;
    std::printf("%s-> %d detected, hover feasible at %d of 128 (Ipopt %d); %s, touchdown %.2f m/s\n", what.c_str(),
                det.detected_count(), scanned, ipopt, fl.f->outcome().outcome.c_str(),
                fl.f->ground_truth().max_touchdown_speed_m_s);
  }
}

// Where the analysis finds no orientation that can hover with the board's arms jammed (MOMAV rated 6 N per
// motor: 0.85 x 6 N usable; the simulated motors still give their 13 N), the drone lands under control
// instead of being cut.
TEST(ArmBoardLoss, WhereNoOrientationCanHoverItLands) {
  const std::string rated = test::momav_rated(6.0, "arm_board_loss_6N");
  ASSERT_FALSE(rated.empty());
  const double t = hover_time_s();
  TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::Hold, hold_at_1m(8.0))};
  SimFlightOptions o = test::as_momav_fly_sim(rated);
  o.injections.push_back(parse_injection("i2c-error:0x10:100000" + at(t), 6));
  SimFlight f(o, sp);
  f.run();
  // Ipopt finds none of the relaxation's 128 gravity directions feasible either (level hover itself is just in
  // reach: the feasible cap around it holds none of the 128 directions).
  EXPECT_EQ(ipopt_feasible(f.loop().failure_detector().failures(), rated), 0);
  EXPECT_EQ(f.loop().failure_detector().detected_count(), 2);
  EXPECT_EQ(f.setpoint_relaxation().feasible_directions(), 0);
  EXPECT_TRUE(f.loop().failure_landing());
  EXPECT_EQ(f.loop().fault(), Fault::None);
  EXPECT_EQ(f.outcome().outcome, "failsafe_landed");
  EXPECT_FALSE(f.ground_truth().crashed);
  EXPECT_LT(f.ground_truth().max_touchdown_speed_m_s, 0.5);
  EXPECT_LT(f.plant().state().position_m.z(), 0.05);
}

// A lost board is not read any more: a watchdog flag it had raised in its last reading must not stay up
// and hide the other boards' rises (three within 2 s latch the watchdog fault, a cutting fault).
TEST(ArmBoardLoss, ALostBoardsLastWatchdogFlagDoesNotHideTheOthers) {
  const double t = hover_time_s();
  HoldFlight fl({"i2c-error:0x12:100000" + at(t)});
  const int k12 = fl.controller(0x12), k10 = fl.controller(0x10);
  bool raised[4] = {};
  fl.f->run([&](double now) {
    if (!raised[0] && now >= t - 0.05) raised[0] = true, fl.f->plant().arm_controller(k12).raise_watchdog();
    for (int j = 1; j < 4; ++j)
      if (!raised[j] && now >= t + 1.0 + 0.3 * j) raised[j] = true, fl.f->plant().arm_controller(k10).raise_watchdog();
  });
  EXPECT_TRUE(fl.f->loop().arm_board_lost(k12));
  EXPECT_EQ(fl.f->loop().fault(), Fault::Watchdog);
  EXPECT_TRUE(fl.event("watchdog flag raised (arm" + std::to_string(k10) + " )"));
}

// With a transmitter the operator may arm again after a landing; with a lost arm board (its arms jammed
// wherever it holds them) that is refused until a restart. Script: arm at 1 s, z stick up at 2 s (about
// 0.56 m), down at 9 s, switch down at 13 s, up again at 14 s.
TEST(ArmBoardLoss, NoArmingAgainAfterALostBoard) {
  RemoteConfig rc;
  RemoteScript script;
  const auto row = test::stick_row;
  script.rows = {row(0, 0, 0), row(1, 0, 1), row(2, 0.75, 1), row(9, 0, 1), row(13, 0, 0), row(14, 0, 1),
                 row(16, 0, 1)};
  TrajectorySetpoints unused{SetpointTrajectory(TrajectoryKind::Hold)};
  SimFlightOptions o = test::as_momav_fly_sim();
  o.remote = &rc;
  o.remote_script = &script;
  o.max_duration_s = script.end_s();
  o.injections.push_back(parse_injection("i2c-error:0x11:100000@6", 6));
  SimFlight f(o, unused);
  f.run();
  int armed = 0;
  bool refused = false;
  for (int k = 0; k < f.log().events(); ++k) {
    const std::string e = f.log().event_text(k);
    armed += e.size() >= 7 && e.compare(e.size() - 7, 7, ": armed") == 0;
    refused = refused || std::strstr(f.log().event_text(k), "restart needed");
  }
  EXPECT_TRUE(f.loop().any_arm_board_lost());
  EXPECT_EQ(armed, 1);
  EXPECT_TRUE(refused);
  EXPECT_FALSE(f.loop().arming().armed());
  EXPECT_FALSE(f.ground_truth().crashed);
}

// Losing a board, reconfiguring the allocator and the relaxation's scan happen inside the loop: no heap.
TEST(ArmBoardLoss, NoHeapAllocationWhenABoardIsLost) {
  const double t = hover_time_s();
  HoldFlight fl({"i2c-error:0x11:100000" + at(t)});
  long before = -1, after = -1;
  fl.f->run([&](double now) {
    if (before < 0 && now >= t - 0.1) before = test::heap_allocations();
    if (after < 0 && now >= t + 1.0) after = test::heap_allocations();
  });
  ASSERT_GE(before, 0);
  ASSERT_GE(after, 0);
  EXPECT_TRUE(fl.f->loop().arm_board_lost(fl.controller(0x11)));
  EXPECT_EQ(after - before, 0);
}

}  // namespace
}  // namespace momav
