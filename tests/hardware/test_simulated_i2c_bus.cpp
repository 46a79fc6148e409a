#include <gtest/gtest.h>

#include <cerrno>
#include <vector>

#include "hardware/simulated_i2c_bus.hpp"

using namespace momav::hw;

namespace {
struct Echo : I2cDevice {
  std::vector<std::uint8_t> got;
  bool on_write(const std::uint8_t* d, int n) override {
    got.assign(d, d + n);
    return true;
  }
  int on_read(std::uint8_t* d, int n) override {
    for (int k = 0; k < n; ++k) d[k] = std::uint8_t(k + 1);
    return n;
  }
};
}  // namespace

TEST(SimulatedI2cBus, TransfersReachTheDeviceAndAreRecorded) {
  SimulatedI2cBus bus;
  Echo dev;
  bus.attach(0x20, &dev);
  const std::uint8_t msg[3] = {7, 8, 9};
  EXPECT_EQ(bus.write(0x20, msg, 3), 3);
  EXPECT_EQ(dev.got, (std::vector<std::uint8_t>{7, 8, 9}));
  std::uint8_t wire[64];
  EXPECT_EQ(bus.last_write(0x20, wire), 3);
  EXPECT_EQ(wire[2], 9);
  std::uint8_t in[4] = {};
  EXPECT_EQ(bus.read(0x20, in, 4), 4);
  EXPECT_EQ(in[3], 4);
  EXPECT_TRUE(bus.probe(0x20));
  EXPECT_FALSE(bus.probe(0x21));
  EXPECT_EQ(bus.write(0x21, msg, 3), -ENXIO);
}

TEST(SimulatedI2cBus, InjectedFaultsFailOrShortenTransfers) {
  SimulatedI2cBus bus;
  Echo dev;
  bus.attach(0x20, &dev);
  const std::uint8_t msg[3] = {1, 2, 3};
  bus.inject(0x20, BusOp::Write, FaultKind::Error, 1);
  EXPECT_EQ(bus.write(0x20, msg, 3), -EIO);
  EXPECT_EQ(bus.write(0x20, msg, 3), 3);  // count exhausted
  bus.inject(0x20, BusOp::Write, FaultKind::Short);
  EXPECT_EQ(bus.write(0x20, msg, 3), 2);
  EXPECT_EQ(dev.got.size(), 2u);
  bus.inject(0x20, BusOp::Read, FaultKind::Short);
  std::uint8_t in[4];
  EXPECT_EQ(bus.read(0x20, in, 4), 3);
  bus.inject(0x20, BusOp::Read, FaultKind::Error);
  EXPECT_EQ(bus.read(0x20, in, 4), -EIO);
  bus.clear_faults();
  EXPECT_EQ(bus.read(0x20, in, 4), 4);
  EXPECT_EQ(bus.write(0x20, msg, 3), 3);
}
