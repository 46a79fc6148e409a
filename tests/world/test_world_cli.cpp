// momav world / sitl / arm-fit: bad input gets one line naming the option or file, exit 2.
#include <gtest/gtest.h>

#include "test_support.hpp"

using momav::test::run_momav;

TEST(WorldCli, BadInputNamesTheOptionOrFile) {
  auto r = run_momav("world --i2c /tmp/momav_cli_test.sock --natnet tcp://x:1 --duration 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--natnet"), std::string::npos) << r.err;
  r = run_momav("world --i2c /tmp/momav_cli_test.sock --firmware /nonexistent/dir --duration 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent/dir/libmomav_fw_mcu_esc.so"), std::string::npos) << r.err;
  r = run_momav("world --i2c /tmp/momav_cli_test.sock --absent 0x42 --duration 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("0x42"), std::string::npos) << r.err;
  r = run_momav("world --duration 1");  // --i2c is required
  EXPECT_EQ(r.status, 2);
  r = run_momav("sitl --bus /dev/i2c-1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--bus"), std::string::npos) << r.err;
  r = run_momav("sitl --nice 30 --remote-script /nonexistent.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--nice"), std::string::npos) << r.err;
  r = run_momav("bench sitl --duration 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--duration"), std::string::npos) << r.err;
  r = run_momav("arm-fit --log /nonexistent.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent.csv"), std::string::npos) << r.err;
}
