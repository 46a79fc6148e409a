// momav size as a user runs it: JSON contract, exit codes, bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.hpp"

using namespace momav;
using ::testing::HasSubstr;

namespace {
const std::string kPaper = "size --geometry momav --motor tmotor_f100_8331 --battery swaytronic_6s_2800_x2 ";
}

TEST(SizeCommand, PaperDroneJson) {
  const auto r = test::run_momav(kPaper + "--mass 2.4 --slipring after-esc --slipring-rating 30 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["hover_thrust_per_motor_N"]["min"].get<double>(), 4.8, 0.05);
  EXPECT_NEAR(j["hover_thrust_per_motor_N"]["max"].get<double>(), 5.9, 0.05);
  for (const char* k : {"hover_throttle", "hover_current_per_motor_A"}) {
    EXPECT_LT(j[k]["min"].get<double>(), j[k]["max"].get<double>()) << k;
    EXPECT_GT(j[k]["min"].get<double>(), 0) << k;
  }
  EXPECT_LT(j["hover_throttle"]["max"].get<double>(), 1.0);
  EXPECT_GT(j["slipring_current_A"].get<double>(), j["slipring_current_hover_A"].get<double>());
  EXPECT_FALSE(j["slipring_rating_exceeded"].get<bool>());
  EXPECT_GT(j["hover_power_W"].get<double>(), 0);
  EXPECT_NEAR(j["flight_time_min"].get<double>(), 11.0, 0.15 * 11.0);
  EXPECT_TRUE(j["motor_ok"].get<bool>());
  EXPECT_THAT(j["x2_source"].get<std::string>(), HasSubstr("grid:paper+sphere:2000"));
  EXPECT_EQ(j["slipring_current_kind"], "phase");
}

TEST(SizeCommand, TextReport) {
  const auto r = test::run_momav("-q " + kPaper + "--mass 2.4 --slipring before-esc");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("hover thrust per motor   4.80 .. 5.88 N"));
  EXPECT_THAT(r.out, HasSubstr("-> OK"));
  EXPECT_THAT(r.out, HasSubstr("DC current"));
}

TEST(SizeCommand, UnliftableMassExitsThree) {
  const auto r = test::run_momav(kPaper + "--mass 12 --json");
  EXPECT_EQ(r.status, 3);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["motor_ok"].get<bool>());
  EXPECT_TRUE(j["hover_throttle"]["min"].is_null());
  EXPECT_TRUE(j["flight_time_min"].is_null());
  EXPECT_THAT(r.err, HasSubstr("cannot hover"));
}

TEST(SizeCommand, BadInputExitsTwo) {
  for (const std::string& args :
       {std::string("size --geometry momav --motor nosuchmotor --mass 2"), kPaper + "--mass -1",
        kPaper + "--mass 2 --slipring sideways", kPaper + "--mass 2 --margin 0.5",
        std::string("size --geometry oct_rot --motor tmotor_f100_8331"),  // no mass anywhere
        kPaper + "--mass 2 --battery /nonexistent.yaml"}) {
    const auto r = test::run_momav(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty());
  }
}

TEST(SizeCommand, RatingExceededWarns) {
  const auto r = test::run_momav(kPaper + "--mass 2.4 --slipring after-esc --slipring-rating 8 --json");
  ASSERT_EQ(r.status, 0);
  EXPECT_TRUE(nlohmann::json::parse(r.out)["slipring_rating_exceeded"].get<bool>());
  EXPECT_THAT(r.err, HasSubstr("exceeds the rating"));
}
