// The remote file: the shipped file and the built-in defaults are the real
// setup's values (operator-interface.md), bad files are InputErrors naming
// the field.
#include <gtest/gtest.h>

#include <cmath>

#include "flight/operator/remote_config.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;

namespace {
void expect_reference_values(const RemoteConfig& c) {
  // operator-interface.md: channels (0-based) z 0, y 1, x 2, arm 9, select 10, run 11, yaw 12, roll 13, pitch 15.
  EXPECT_EQ(c.channel[kRcZ], 0);
  EXPECT_EQ(c.channel[kRcY], 1);
  EXPECT_EQ(c.channel[kRcX], 2);
  EXPECT_EQ(c.channel[kRcArm], 9);
  EXPECT_EQ(c.channel[kRcSelect], 10);
  EXPECT_EQ(c.channel[kRcRun], 11);
  EXPECT_EQ(c.channel[kRcYaw], 12);
  EXPECT_EQ(c.channel[kRcRoll], 13);
  EXPECT_EQ(c.channel[kRcPitch], 15);
  // (raw - 175) / (2000 - 2 * 175)
  EXPECT_DOUBLE_EQ(c.raw_min, 175);
  EXPECT_DOUBLE_EQ(c.raw_max - c.raw_min, 2000 - 2 * 175);
  EXPECT_DOUBLE_EQ(c.smooth_threshold, 0.002);
  EXPECT_DOUBLE_EQ(c.smooth_fast, 0.20);
  EXPECT_DOUBLE_EQ(c.smooth_slow, 0.02);
  EXPECT_EQ(c.serial.baud, 115200);
  EXPECT_EQ(c.serial.parity, 'N');
  EXPECT_EQ(c.serial.stop_bits, 1);
  EXPECT_DOUBLE_EQ(c.serial.read_timeout_s, 0.2);
  EXPECT_EQ(c.device, "/dev/ttyS3");
  EXPECT_DOUBLE_EQ(c.link_timeout_s, 0.1);
  EXPECT_DOUBLE_EQ(c.stick[0].at_min, -1.0);
  EXPECT_DOUBLE_EQ(c.stick[0].at_max, 1.0);
  EXPECT_DOUBLE_EQ(c.stick[1].at_min, 1.0);
  EXPECT_DOUBLE_EQ(c.stick[1].at_max, -1.0);
  EXPECT_DOUBLE_EQ(c.stick[2].at_min, -0.15);
  EXPECT_DOUBLE_EQ(c.stick[2].at_max, 0.8);
  EXPECT_NEAR(c.stick[3].at_min, M_PI / 2, 1e-12);   // yaw +90 .. -90
  EXPECT_NEAR(c.stick[3].at_max, -M_PI / 2, 1e-12);
  EXPECT_NEAR(c.stick[4].at_min, M_PI / 2, 1e-12);   // pitch +90 .. -90
  EXPECT_NEAR(c.stick[5].at_min, -M_PI / 2, 1e-12);  // roll -90 .. +90
  EXPECT_DOUBLE_EQ(c.centre_min, 0.45);
  EXPECT_DOUBLE_EQ(c.centre_max, 0.55);
  EXPECT_DOUBLE_EQ(c.z_max, 0.05);
  EXPECT_DOUBLE_EQ(c.switch_threshold, 0.5);
  EXPECT_DOUBLE_EQ(c.arm_max_force_xy_N, 5.0);
  EXPECT_DOUBLE_EQ(c.arm_max_force_up_N, 5.0);
  EXPECT_DOUBLE_EQ(c.arm_max_torque_Nm, 0.5);
  EXPECT_DOUBLE_EQ(c.max_velocity_m_s, 1.0);
  EXPECT_DOUBLE_EQ(c.max_acceleration_m_s2, 0.5);
  EXPECT_DOUBLE_EQ(c.max_angular_velocity_rad_s, 1.571);
  EXPECT_DOUBLE_EQ(c.max_angular_acceleration_rad_s2, 0.785);
  EXPECT_DOUBLE_EQ(c.select_position_below, 0.25);
  EXPECT_DOUBLE_EQ(c.select_orientation_below, 0.75);
  EXPECT_DOUBLE_EQ(c.step_m, 0.5);
  EXPECT_DOUBLE_EQ(c.step_deg, 180);
  EXPECT_DOUBLE_EQ(c.step_s, 4.0);
}
}  // namespace

TEST(RemoteConfig, ShippedFileAndDefaultsAreTheReferenceValues) {
  expect_reference_values(RemoteConfig{});
  const RemoteConfig c = load_remote_config(test::repo_dir() + "/configs/remote/taranis.yaml");
  expect_reference_values(c);
  EXPECT_EQ(c.link_loss, LinkLossReaction::Land);
  expect_reference_values(parse_remote_config("", "empty.yaml"));
}

TEST(RemoteConfig, DirectReceiverSettings) {
  const RemoteConfig c =
      parse_remote_config("serial: {baud: 100000, parity: even, stop_bits: 2}\nlink_loss: {reaction: cut}\n", "d.yaml");
  EXPECT_EQ(c.serial.baud, 100000);
  EXPECT_EQ(c.serial.parity, 'E');
  EXPECT_EQ(c.serial.stop_bits, 2);
  EXPECT_EQ(c.link_loss, LinkLossReaction::Cut);
}

TEST(RemoteConfig, BadFilesAreInputErrorsNamingTheField) {
  struct Case {
    const char* text;
    const char* field;
  };
  const Case cases[] = {
      {"channels: {x: 16}\n", "channels.x"},
      {"channels: {arm: -1}\n", "channels.arm"},
      {"channels: {arm: 2.5}\n", "channels.arm"},
      {"channels: {yaw: 0}\n", "channels.yaw"},  // z already uses channel 0
      {"channels: {throttle: 3}\n", "channels.throttle"},
      {"colour: red\n", "colour"},
      {"smoothing: {fast: 0.2}\n", "smoothing.fast"},
      {"smoothing: {fast_gain: 1.5}\n", "smoothing.fast_gain"},
      {"link_timeout_s: -1\n", "link_timeout_s"},
      {"link_timeout_s: .nan\n", "link_timeout_s"},
      {"link_loss: {reaction: hover}\n", "link_loss.reaction"},
      {"serial: {parity: mark}\n", "serial.parity"},
      {"serial: {stop_bits: 3}\n", "serial.stop_bits"},
      {"sticks: {z_m: [0.1]}\n", "sticks.z_m"},
      {"nominal: {centre_min: 0.6, centre_max: 0.5}\n", "nominal.centre_max"},
  };
  for (const Case& c : cases) {
    try {
      parse_remote_config(c.text, "r.yaml");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "r.yaml") << c.text;
      EXPECT_EQ(e.field(), c.field) << c.text << " -> " << e.what();
    }
  }
  for (const char* junk : {"[1, 2", "just text", "- a\n- b\n", "channels: [1, 2]\n", "\x01\x02: {"})
    EXPECT_THROW(parse_remote_config(junk, "r.yaml"), InputError) << junk;
  EXPECT_THROW(load_remote_config("/nonexistent/remote.yaml"), InputError);
}
