// Opening something that is not an I2C adapter must give a clear InputError.
#include <gtest/gtest.h>

#include "hardware/linux_i2c_bus.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav::hw;

TEST(LinuxI2cBus, NonAdapterPathsGiveClearErrors) {
  try {
    LinuxI2cBus bus("/dev/null");
    FAIL() << "opened /dev/null as an I2C adapter";
  } catch (const momav::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not an I2C adapter"), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), "/dev/null");
  }
  try {
    LinuxI2cBus bus("/dev/i2c-does-not-exist");
    FAIL();
  } catch (const momav::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
  const std::string dir = momav::test::temp_dir("i2c");
  EXPECT_THROW(LinuxI2cBus(dir + "/"), momav::InputError);
}
