#include <gtest/gtest.h>

#include "flight/arming_state.hpp"

using namespace momav;
using namespace momav::flight;

TEST(ArmingStateMachine, ArmsOnlyWithFreshPoseAndNoFault) {
  ArmingStateMachine m;
  EXPECT_EQ(m.state(), ArmState::Disarmed);
  EXPECT_FALSE(m.request_arm(false));
  EXPECT_EQ(m.state(), ArmState::Disarmed);
  EXPECT_TRUE(m.request_arm(true));
  EXPECT_TRUE(m.armed());
  m.request_disarm();
  EXPECT_EQ(m.state(), ArmState::Disarmed);
  EXPECT_TRUE(m.latch(Fault::LowBattery));
  EXPECT_EQ(m.state(), ArmState::Faulted);
  EXPECT_FALSE(m.request_arm(true));
  m.request_disarm();
  EXPECT_EQ(m.state(), ArmState::Faulted);  // a fault is latched for good
  EXPECT_FALSE(m.latch(Fault::StalePose));  // the first cause is kept
  EXPECT_EQ(m.fault(), Fault::LowBattery);
  EXPECT_STREQ(to_string(m.fault()), "low_battery");
}
