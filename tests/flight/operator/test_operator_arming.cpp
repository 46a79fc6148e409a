// Arming by switch: each precondition rejected on its own, the latch until the
// switch goes down, disarm by switch, start-up with the switch up.
#include <gtest/gtest.h>

#include "flight/operator/operator_arming.hpp"

using namespace momav;
using namespace momav::flight;
using Action = ArmingGate::Action;
using State = ArmingGate::State;

namespace {
ArmingChecks good() {
  ArmingChecks c;
  c.link_ok = true;
  c.pose_fresh = true;
  c.battery_V = 24.0;
  c.min_battery_V = 21.0;
  c.x = c.y = c.yaw = c.pitch = c.roll = 0.5;
  c.z = 0.0;
  c.force_N = Eigen::Vector3d(0, 0, -15);  // pressing down for take-off: not checked
  return c;
}
ArmingGate ready() {
  ArmingGate g;
  g.update(false, good());
  EXPECT_EQ(g.state(), State::Ready);
  return g;
}
}  // namespace

TEST(ArmingGate, ArmsWhenEveryCheckHolds) {
  ArmingGate g = ready();
  EXPECT_EQ(g.update(true, good()), Action::Arm);
  EXPECT_EQ(g.state(), State::Armed);
  EXPECT_EQ(g.update(true, good()), Action::None);
  EXPECT_EQ(g.update(false, good()), Action::Disarm);  // disarm by switch
  EXPECT_EQ(g.state(), State::Ready);
}

TEST(ArmingGate, EachPreconditionIsRejectedOnItsOwn) {
  struct Case {
    const char* name;
    void (*spoil)(ArmingChecks&);
    ArmingRejection want;
  };
  const Case cases[] = {
      {"link", [](ArmingChecks& c) { c.link_ok = false; }, ArmingRejection::RadioLink},
      {"fault", [](ArmingChecks& c) { c.fault_latched = true; }, ArmingRejection::FaultLatched},
      {"pose", [](ArmingChecks& c) { c.pose_fresh = false; }, ArmingRejection::PoseNotFresh},
      {"battery", [](ArmingChecks& c) { c.battery_V = 20.9; }, ArmingRejection::BatteryLow},
      {"x stick", [](ArmingChecks& c) { c.x = 0.56; }, ArmingRejection::SticksNotNominal},
      {"y stick", [](ArmingChecks& c) { c.y = 0.44; }, ArmingRejection::SticksNotNominal},
      {"yaw stick", [](ArmingChecks& c) { c.yaw = 0.9; }, ArmingRejection::SticksNotNominal},
      {"pitch stick", [](ArmingChecks& c) { c.pitch = 0.1; }, ArmingRejection::SticksNotNominal},
      {"roll stick", [](ArmingChecks& c) { c.roll = 0.6; }, ArmingRejection::SticksNotNominal},
      {"z stick", [](ArmingChecks& c) { c.z = 0.05; }, ArmingRejection::SticksNotNominal},
      {"Fx", [](ArmingChecks& c) { c.force_N.x() = -5.0; }, ArmingRejection::WrenchSetpoint},
      {"Fy", [](ArmingChecks& c) { c.force_N.y() = 5.1; }, ArmingRejection::WrenchSetpoint},
      {"Fz up", [](ArmingChecks& c) { c.force_N.z() = 5.0; }, ArmingRejection::WrenchSetpoint},
      {"torque", [](ArmingChecks& c) { c.torque_Nm.y() = -0.5; }, ArmingRejection::WrenchSetpoint},
  };
  for (const Case& k : cases) {
    ArmingGate g = ready();
    ArmingChecks c = good();
    k.spoil(c);
    EXPECT_EQ(g.update(true, c), Action::Reject) << k.name;
    EXPECT_EQ(g.rejection(), k.want) << k.name;
    EXPECT_EQ(g.state(), State::Rejected) << k.name;
    EXPECT_GT(std::string(g.detail()).size(), 5u) << k.name;
  }
  // Just inside every limit arms.
  ArmingGate g = ready();
  ArmingChecks c = good();
  c.x = 0.45;
  c.y = 0.55;
  c.z = 0.049;
  c.battery_V = 21.0;
  c.force_N = Eigen::Vector3d(4.99, -4.99, 4.99);
  c.torque_Nm = Eigen::Vector3d(0.49, -0.49, 0.49);
  EXPECT_EQ(g.update(true, c), Action::Arm);
}

TEST(ArmingGate, RejectionIsLatchedUntilTheSwitchGoesDown) {
  ArmingGate g = ready();
  ArmingChecks bad = good();
  bad.x = 0.8;
  EXPECT_EQ(g.update(true, bad), Action::Reject);
  // The sticks come back to nominal while the switch stays up: still rejected.
  for (int k = 0; k < 100; ++k) EXPECT_EQ(g.update(true, good()), Action::None);
  EXPECT_EQ(g.state(), State::Rejected);
  EXPECT_EQ(g.update(false, good()), Action::None);
  EXPECT_EQ(g.state(), State::Ready);
  EXPECT_EQ(g.update(true, good()), Action::Arm);
}

TEST(ArmingGate, StartUpWaitsForTheSwitchDownAndExternalDisarmNeedsItAgain) {
  ArmingGate g;
  for (int k = 0; k < 10; ++k) EXPECT_EQ(g.update(true, good()), Action::None);  // switch up at start-up
  EXPECT_EQ(g.state(), State::WaitSwitchDown);
  ArmingChecks nolink = good();
  nolink.link_ok = false;
  EXPECT_EQ(g.update(false, nolink), Action::None);  // a switch reading without a link does not count
  EXPECT_EQ(g.state(), State::WaitSwitchDown);
  g.update(false, good());
  EXPECT_EQ(g.update(true, good()), Action::Arm);
  g.disarmed_externally();  // e.g. a fault
  EXPECT_EQ(g.update(true, good()), Action::None);
  EXPECT_EQ(g.state(), State::WaitSwitchDown);
}
