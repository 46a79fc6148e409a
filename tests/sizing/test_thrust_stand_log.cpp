#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/errors.hpp"
#include "sizing/thrust_stand_log.hpp"
#include "synthetic_stand_log.hpp"

using namespace momav;
using namespace momav::sizing;
using ::testing::HasSubstr;

namespace {
const std::string kHeader = "com_ts,esc_setp,esc_volt,esc_curr,esc_rpm,bota_fy,bota_fz\n";

std::string error_of(const std::string& text) {
  try {
    parse_thrust_stand_log(text, "log.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ThrustStandLog, ReadsColumnsByNameInAnyOrder) {
  const auto log = parse_thrust_stand_log(
      "bota_fz,esc_rpm,extra,com_ts,esc_setp,esc_volt,esc_curr,bota_fy\n3,4000,x,1.5,0.2,23.1,0.5,-2\n", "a.csv");
  ASSERT_EQ(log.size(), 1u);
  EXPECT_DOUBLE_EQ(log.time_s[0], 1.5);
  EXPECT_DOUBLE_EQ(log.throttle[0], 0.2);
  EXPECT_DOUBLE_EQ(log.voltage_V[0], 23.1);
  EXPECT_DOUBLE_EQ(log.current_A[0], 0.5);
  EXPECT_DOUBLE_EQ(log.rpm[0], 4000);
  EXPECT_DOUBLE_EQ(log.fy_N[0], -2);
  EXPECT_DOUBLE_EQ(log.fz_N[0], 3);
}

TEST(ThrustStandLog, SyntheticLogParsesCompletely) {
  test::SyntheticStand s;
  s.throttles = {0.3};
  const std::string csv = s.csv();
  const auto log = parse_thrust_stand_log(csv, "syn.csv");
  const auto lines = std::count(csv.begin(), csv.end(), '\n') - 1;
  EXPECT_EQ(long(log.size()), lines);
  EXPECT_EQ(log.dropped_lines, 0u);
}

TEST(ThrustStandLog, MissingColumnsAreNamed) {
  const std::string e = error_of("com_ts,esc_setp,esc_volt,esc_rpm,bota_fy\n1,0.2,23,4000,1\n");
  EXPECT_THAT(e, HasSubstr("log.csv"));
  EXPECT_THAT(e, HasSubstr("esc_curr"));
  EXPECT_THAT(e, HasSubstr("bota_fz"));
}

TEST(ThrustStandLog, TimeGoingBackwardsIsAnError) {
  const std::string e = error_of(kHeader + "1.0,0.2,23,0.5,4000,1,1\n1.1,0.2,23,0.5,4000,1,1\n1.05,0.2,23,0.5,4000,1,1\n");
  EXPECT_THAT(e, HasSubstr("com_ts"));
  EXPECT_THAT(e, HasSubstr("line 4"));
}

TEST(ThrustStandLog, EqualTimeStampsAreAccepted) {
  EXPECT_EQ(parse_thrust_stand_log(kHeader + "1.0,0.2,23,0.5,4000,1,1\n1.0,0.2,23,0.5,4000,1,1\n", "x").size(), 2u);
}

TEST(ThrustStandLog, FewNanLinesAreDroppedAndCounted) {
  std::string text = kHeader;
  for (int i = 0; i < 30; ++i) text += std::to_string(i * 0.01) + ",0.2,23,0.5,4000,1,1\n";
  text += "0.5,0.2,nan,0.5,4000,1,1\n0.51,0.2,23,,4000,1,1\n";
  const auto log = parse_thrust_stand_log(text, "x");
  EXPECT_EQ(log.size(), 30u);
  EXPECT_EQ(log.dropped_lines, 2u);
  EXPECT_EQ(log.first_dropped_line, 32u);
}

TEST(ThrustStandLog, MostlyNanIsAnError) {
  std::string text = kHeader + "0,0.2,23,0.5,4000,1,1\n";
  for (int i = 1; i < 5; ++i) text += std::to_string(i) + ",0.2,NaN,0.5,4000,1,1\n";
  EXPECT_THAT(error_of(text), HasSubstr("NaN"));
}

TEST(ThrustStandLog, TextInANumberFieldAndWrongFieldCountAreErrors) {
  EXPECT_THAT(error_of(kHeader + "1,0.2,23,abc,4000,1,1\n"), HasSubstr("esc_curr"));
  EXPECT_THAT(error_of(kHeader + "1,0.2,23,0.5,4000,1\n"), HasSubstr("line 2"));
  EXPECT_THAT(error_of(""), HasSubstr("empty"));
  EXPECT_THAT(error_of(kHeader), HasSubstr("no data"));
}

TEST(ThrustStandLog, MissingFileIsAnInputError) {
  EXPECT_THROW(read_thrust_stand_log("/nonexistent/log.csv"), InputError);
}
