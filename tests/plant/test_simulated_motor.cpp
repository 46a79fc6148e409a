#include <gtest/gtest.h>

#include <cmath>

#include "plant/simulated_motor.hpp"
#include "sizing/motor_model.hpp"
#include "test_support.hpp"

using namespace momav;

TEST(SimulatedMotor, LinearConstantsAndFirstOrderLag) {
  plant::MotorParams p;
  p.time_constant_s = 0.02;
  plant::SimulatedMotor m(p);
  for (int k = 0; k < 20; ++k) m.step(0.5, 0.001);  // one time constant
  EXPECT_NEAR(m.effective_throttle(), 0.5 * (1 - std::exp(-1.0)), 1e-9);
  p.time_constant_s = 0;
  plant::SimulatedMotor n(p);
  n.step(0.4, 0.001);
  EXPECT_DOUBLE_EQ(n.thrust_N(), 13.0 * 0.4);
  EXPECT_DOUBLE_EQ(n.torque_Nm(), 0.18 * 0.4);
  n.step(std::nan(""), 0.001);
  EXPECT_EQ(n.thrust_N(), 0.0);
  n.step(3.0, 0.001);
  EXPECT_DOUBLE_EQ(n.thrust_N(), 13.0);
}

TEST(SimulatedMotor, FittedModelGivesTheStandsThrustAndCurrent) {
  const sizing::MotorModel fitted =
      sizing::load_motor_model(test::repo_dir() + "/configs/motors/tmotor_f100_8331.yaml");
  plant::MotorParams p;
  p.time_constant_s = 0;
  p.fitted = &fitted;
  plant::SimulatedMotor m(p);
  m.step(0.5, 0.001);
  // The file's table at throttle 0.5: 7.69179 N, 6.44534 A (stand, 23.1 V).
  EXPECT_NEAR(m.thrust_N(), 7.69179, 1e-4);
  EXPECT_NEAR(m.current_A(), 6.44534, 1e-3);
  EXPECT_NEAR(m.torque_Nm(), 7.69179 * 0.18 / 13.0, 1e-5);
  m.step(0.0, 0.001);
  EXPECT_EQ(m.thrust_N(), 0.0);
  EXPECT_EQ(m.current_A(), 0.0);
}
