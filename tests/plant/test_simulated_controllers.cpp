// Firmware behaviour of the simulated controllers, and round trips through
// the flight side's codec and link.
#include <gtest/gtest.h>

#include "hardware/momav_link.hpp"
#include "plant/simulated_controllers.hpp"
#include "plant/momav_plant.hpp"
#include "core/airframe.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::plant;

namespace {
hw::HardwareConfig hwconfig() { return hw::load_hardware_config(test::repo_dir() + "/configs/hardware/momav.yaml"); }
}

TEST(SimMotorController, DiscardsWrongLengthsAndStopsAfter250ms) {
  SimMotorController c;
  hw::SimulatedI2cBus bus;
  bus.attach(0x09, &c);
  std::uint8_t p[24] = {};
  hw::put_f32(p, 0.5f);
  c.advance(0.0);
  EXPECT_EQ(bus.write(0x09, p, 24), 24);
  EXPECT_DOUBLE_EQ(c.esc_throttle(0), 0.5);
  hw::put_f32(p, 0.9f);
  EXPECT_EQ(bus.write(0x09, p, 23), 23);  // acknowledged but discarded
  EXPECT_EQ(bus.write(0x09, p, 20), 20);
  EXPECT_EQ(c.discarded_writes(), 2);
  EXPECT_DOUBLE_EQ(c.esc_throttle(0), 0.5);
  c.advance(0.249);
  EXPECT_DOUBLE_EQ(c.esc_throttle(0), 0.5);
  c.advance(0.251);
  EXPECT_TRUE(c.failsafe_active());
  EXPECT_DOUBLE_EQ(c.esc_throttle(0), 0.0);
  EXPECT_EQ(bus.write(0x09, p, 24), 24);  // a valid write resumes
  EXPECT_NEAR(c.esc_throttle(0), 0.9, 1e-7);
}

TEST(SimMotorController, EscOutputIsClampedAndWatchdogHolds200ms) {
  SimMotorController c;
  std::uint8_t p[24] = {};
  hw::put_f32(p, 1.5f);
  hw::put_f32(p + 4, -0.5f);
  c.on_write(p, 24);
  EXPECT_DOUBLE_EQ(c.esc_throttle(0), 1.0);
  EXPECT_DOUBLE_EQ(c.esc_throttle(1), 0.0);
  std::uint8_t t[56];
  c.raise_watchdog();
  c.advance(0.199);
  c.on_read(t, 56);
  EXPECT_EQ(t[52], 1);
  c.advance(0.201);
  c.on_read(t, 56);
  EXPECT_EQ(t[52], 0);
}

TEST(SimulatedControllers, RoundTripThroughTheLinkAndPermutation) {
  const Airframe af = load_airframe(test::geometry("momav"));
  MomavPlant plant(af, hwconfig());
  hw::MomavLink link(plant.bus(), hwconfig());
  const hw::ArmArray u{0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  const hw::ArmArray a{0.1, -0.2, 0.3, -0.4, 0.5, -0.6};
  ASSERT_FALSE(link.write_throttles(u).failed);
  ASSERT_FALSE(link.write_arm_setpoints(a).failed);
  // The hardware-protocol.md wiring, written out independently of the file:
  const int wire_slot_of_arm[6] = {1, 0, 5, 4, 3, 2};
  for (int arm = 0; arm < 6; ++arm) EXPECT_NEAR(plant.motor_controller().esc_throttle(wire_slot_of_arm[arm]), u[arm], 1e-7);
  EXPECT_NEAR(plant.arm_controller(0).setpoint(0), a[5], 1e-7);  // 0x10 slot 1 = arm 5
  EXPECT_NEAR(plant.arm_controller(1).setpoint(1), a[3], 1e-7);  // 0x11 slot 2 = arm 3
  EXPECT_NEAR(plant.arm_controller(2).setpoint(0), a[1], 1e-7);  // 0x12 slot 1 = arm 1
  for (int k = 0; k < 100; ++k) {
    link.write_throttles(u);
    plant.advance(0.004);
  }
  hw::HardwareState s;
  ASSERT_FALSE(link.read_state(s).failed);
  for (int arm = 0; arm < 6; ++arm) {
    EXPECT_NEAR(s.arm_position_rad[arm], a[arm], 1e-4) << arm;  // arms settled at their set-points
    EXPECT_NEAR(plant.motor(arm).effective_throttle(), u[arm], 1e-6);
  }
  // Current rises with throttle in arm order, so the permutation is undone.
  for (int arm = 1; arm < 6; ++arm) EXPECT_GT(s.motor.current_A[arm], s.motor.current_A[arm - 1]);
  EXPECT_LT(s.motor.voltage_V, 25.0);
  EXPECT_GT(s.motor.voltage_V, 23.0);
  EXPECT_FALSE(s.any_watchdog());
}

TEST(MomavPlant, HoverThrottlesHoldTheDroneStill) {
  // All arms at angle 0 with equal throttle: by symmetry of the octahedron the
  // thrusts z_i sum to 6 * 0.57735 * T along +z and the torques cancel.
  const Airframe af = load_airframe(test::geometry("momav"));
  MomavPlant plant(af, hwconfig());
  hw::MomavLink link(plant.bus(), hwconfig());
  const double u = 2.5 * 9.80665 / (6 * 0.57735 * 13.0);
  const hw::ArmArray uu{u, u, u, u, u, u};
  Eigen::Vector3d v_half = Eigen::Vector3d::Zero();
  for (int k = 0; k < 250; ++k) {
    link.write_throttles(uu);
    plant.advance(0.004);
    if (k == 124) v_half = plant.state().velocity_m_s;
  }
  // After the motors' spin-up (20 ms lag) the drone no longer accelerates.
  EXPECT_LT((plant.state().velocity_m_s - v_half).norm(), 1e-4);
  EXPECT_NEAR(v_half.z(), -9.80665 * 0.02, 0.01);  // the velocity lost while spinning up: g * tau
  EXPECT_LT(plant.state().angular_velocity_body_rad_s.norm(), 1e-3);
}
