#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/errors.hpp"
#include "sizing/battery.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::sizing;

TEST(Battery, EnergyAndFlightTime) {
  const Battery b = parse_battery("cells_series: 6\npacks_parallel: 2\ncapacity_mAh: 2800\nusable_fraction: 0.8\n", "b.yaml");
  EXPECT_DOUBLE_EQ(b.voltage_V(), 6 * 3.7);
  EXPECT_NEAR(b.usable_energy_Wh(), 22.2 * 2 * 2.8 * 0.8, 1e-9);
  EXPECT_NEAR(b.flight_time_min(99.456), 60.0, 1e-9);
  EXPECT_EQ(b.name, "b");
}

TEST(Battery, BadFilesNameTheField) {
  auto err = [](const std::string& y) {
    try {
      parse_battery(y, "bat.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_THAT(err("capacity_mAh: 2800\n"), ::testing::HasSubstr("cells_series"));
  EXPECT_THAT(err("cells_series: 6\n"), ::testing::HasSubstr("capacity_mAh"));
  EXPECT_THAT(err("cells_series: 6.5\ncapacity_mAh: 2800\n"), ::testing::HasSubstr("whole"));
  EXPECT_THAT(err("cells_series: 6\ncapacity_mAh: -1\n"), ::testing::HasSubstr("capacity_mAh"));
  EXPECT_THAT(err("cells_series: 6\ncapacity_mAh: 2800\nusable_fraction: 1.5\n"), ::testing::HasSubstr("usable"));
  EXPECT_THAT(err("cells_series: 6\ncapacity_mAh: 2800\nvolts: 3\n"), ::testing::HasSubstr("volts"));
  EXPECT_THAT(err("name: [1, 2]\ncells_series: 6\ncapacity_mAh: 2800\n"), ::testing::HasSubstr("bat.yaml"));
}

TEST(Battery, ShippedPaperBatteryLoads) {
  const Battery b = load_battery(test::repo_dir() + "/configs/batteries/swaytronic_6s_2800_x2.yaml");
  EXPECT_EQ(b.cells_series, 6);
  EXPECT_EQ(b.packs_parallel, 2);
  EXPECT_DOUBLE_EQ(b.capacity_mAh, 2800);
}
