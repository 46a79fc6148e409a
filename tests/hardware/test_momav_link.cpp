#include <gtest/gtest.h>

#include <cstring>

#include "hardware/momav_link.hpp"
#include "hardware/simulated_i2c_bus.hpp"
#include "test_support.hpp"

using namespace momav::hw;

namespace {
struct Fixed : I2cDevice {
  std::uint8_t reply[64] = {};
  int reply_len = 0;
  int last_len = 0;
  bool on_write(const std::uint8_t*, int n) override {
    last_len = n;
    return true;
  }
  int on_read(std::uint8_t* d, int n) override {
    std::memcpy(d, reply, std::size_t(n));
    return n;
  }
};
struct Rig {
  HardwareConfig cfg = load_hardware_config(momav::test::repo_dir() + "/configs/hardware/momav.yaml");
  SimulatedI2cBus bus;
  Fixed motor, arm[3];
  MomavLink link{bus, cfg};
  Rig() {
    bus.attach(0x09, &motor);
    for (int k = 0; k < 3; ++k) bus.attach(cfg.arm_controllers[k].address, &arm[k]);
  }
};
}  // namespace

TEST(MomavLink, FullCycleWithExactLengths) {
  Rig r;
  EXPECT_EQ(r.link.probe_all(), -1);
  EXPECT_FALSE(r.link.write_throttles({0.1, 0.2, 0.3, 0.4, 0.5, 0.6}).failed);
  EXPECT_EQ(r.motor.last_len, 24);
  EXPECT_FALSE(r.link.write_arm_setpoints({}).failed);
  for (auto& a : r.arm) EXPECT_EQ(a.last_len, 8);
  put_f32(&r.arm[1].reply[0], 0.75f);  // 0x11 slot 1 = arm 0
  put_f32(&r.arm[1].reply[8], -1.0f);  // 0x11 slot 2 = arm 3
  r.arm[2].reply[16] = 1;
  put_f32(&r.motor.reply[0], 23.0f);
  HardwareState s;
  EXPECT_FALSE(r.link.read_state(s).failed);
  EXPECT_DOUBLE_EQ(s.arm_position_rad[0], 0.75);
  EXPECT_DOUBLE_EQ(s.arm_position_rad[3], -1.0);
  EXPECT_TRUE(s.arm_watchdog[2]);
  EXPECT_TRUE(s.any_watchdog());
  EXPECT_DOUBLE_EQ(s.motor.voltage_V, 23.0);
}

TEST(MomavLink, ShortAndFailedTransfersAreReportedWithTheirAddress) {
  Rig r;
  r.bus.inject(0x10, BusOp::Read, FaultKind::Short, 1);
  HardwareState s;
  LinkError e = r.link.read_state(s);
  ASSERT_TRUE(e.failed);
  EXPECT_EQ(e.address, 0x10);
  EXPECT_FALSE(e.write);
  EXPECT_EQ(e.result, 19);
  EXPECT_EQ(e.expected, 20);
  char msg[128];
  e.describe(msg, sizeof msg);
  EXPECT_STREQ(msg, "I2C short read from 0x10: 19 of 20 bytes");
  r.bus.inject(0x09, BusOp::Write, FaultKind::Error, 1);
  e = r.link.write_throttles({});
  ASSERT_TRUE(e.failed);
  EXPECT_EQ(e.address, 0x09);
  EXPECT_LT(e.result, 0);
  e.describe(msg, sizeof msg);
  EXPECT_NE(std::string(msg).find("write to 0x09 failed"), std::string::npos);
}

// One board at a time: a board that fails leaves the others' set-points and readings alone, and a failed
// read leaves that board's arms as they were.
TEST(MomavLink, PerBoardTransfersGoOnPastAFailingBoard) {
  Rig r;
  r.bus.inject(0x10, BusOp::Write, FaultKind::Error, -1);
  r.bus.inject(0x10, BusOp::Read, FaultKind::Error, -1);
  ArmArray a{};
  for (int i = 0; i < 6; ++i) a[std::size_t(i)] = 0.1 * (i + 1) + 1e-9;  // not a float: the wire rounds it
  int failed = 0;
  for (int k = 0; k < 3; ++k) {
    std::array<double, 2> sent{};
    const LinkError e = r.link.write_arm_setpoints(k, a, &sent);
    if (e.failed) {
      ++failed;
      EXPECT_EQ(e.address, 0x10);
      continue;
    }
    // hardware-protocol.md: 0x11 slot 1 = arm 0, slot 2 = arm 3; 0x12 slot 1 = arm 1, slot 2 = arm 2.
    const int addr = r.cfg.arm_controllers[std::size_t(k)].address;
    const int arm1 = addr == 0x11 ? 0 : 1, arm2 = addr == 0x11 ? 3 : 2;
    EXPECT_EQ(sent[0], double(float(a[std::size_t(arm1)])));
    EXPECT_EQ(sent[1], double(float(a[std::size_t(arm2)])));
    std::uint8_t wire[64];
    ASSERT_EQ(r.bus.last_write(std::uint8_t(addr), wire), 8);
    float f1, f2;
    std::memcpy(&f1, wire, 4);
    std::memcpy(&f2, wire + 4, 4);
    EXPECT_EQ(f1, float(a[std::size_t(arm1)]));
    EXPECT_EQ(f2, float(a[std::size_t(arm2)]));
  }
  EXPECT_EQ(failed, 1);
  put_f32(&r.arm[1].reply[0], 0.75f);  // 0x11 slot 1 = arm 0
  HardwareState s;
  s.arm_position_rad[5] = 9.0;  // 0x10 slot 1 = arm 5: the failed read keeps it
  for (int k = 0; k < 3; ++k) {
    const LinkError e = r.link.read_arm_state(k, s);
    EXPECT_EQ(e.failed, r.cfg.arm_controllers[std::size_t(k)].address == 0x10);
  }
  EXPECT_DOUBLE_EQ(s.arm_position_rad[0], 0.75);
  EXPECT_DOUBLE_EQ(s.arm_position_rad[5], 9.0);
  EXPECT_FALSE(r.link.read_motor_state(s).failed);
}
