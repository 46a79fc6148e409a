// The flight's own judgement of how it came down (flight/flight_outcome.hpp, the ground rule): from
// the logged pose and the airframe's ground geometry. References: closed forms of the legs (tip-over
// 19.3 deg over an edge, 35.0 deg towards a leg; core/ground_geometry.hpp) and of the rest heights
// (level on the legs z = 0; upside down on the upper propellers z = -0.025 m, test_ground_contact).
#include <gtest/gtest.h>

#include <cmath>

#include "core/airframe_file.hpp"
#include "core/rotation.hpp"
#include "flight/arming_state.hpp"
#include "flight/flight_log.hpp"
#include "flight/flight_outcome.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::flight;

namespace {
// 2 s of armed rows resting at z with the orientation q (error columns non-zero: measured poses).
FlightOutcome judge(double z, const Eigen::Quaterniond& q, bool predicted = false) {
  FlightLog log;
  log.reserve(600);
  // Armed resting level at z = 0, then 2 s at (z, q), then level at z = 0 again and disarmed (the
  // motors stop on the ground).
  for (int k = 0; k < 531; ++k) {
    FlightLogRow r{};
    r.t_s = k / 250.0;
    r.state = std::uint8_t(k < 530 ? ArmState::Armed : ArmState::Disarmed);
    const bool posed = k > 0 && k < 500;
    r.position_m = {0.0f, 0.0f, posed ? float(z) : 0.0f};
    const Eigen::Quaterniond o = posed ? q : Eigen::Quaterniond::Identity();
    r.orientation_wxyz = {float(o.w()), float(o.x()), float(o.y()), float(o.z())};
    r.position_error_mm = predicted ? 0.0f : 3.0f;
    r.orientation_error_deg = predicted ? 0.0f : 0.5f;
    log.append(r);
  }
  FlightOutcome r;
  r.completed = true;
  classify_outcome(r, log, outcome_thresholds(read_airframe_file(test::geometry("momav"))));
  return r;
}
}  // namespace

TEST(FlightOutcomeGround, DownOffTheLegsIsCrashedOnTheLegsIsNot) {
  // Level on the legs, and a little tilted (within the support polygon): as the flight says.
  EXPECT_EQ(judge(0.0, Eigen::Quaterniond::Identity()).outcome, "completed");
  EXPECT_EQ(judge(0.01, quaternion_zyx(0, 15 * M_PI / 180, 0)).outcome, "completed");
  // Upside down on the propellers.
  FlightOutcome inv = judge(-0.025, quaternion_zyx(M_PI, 0, 0));
  EXPECT_EQ(inv.outcome, "crashed");
  EXPECT_EQ(inv.down_off_legs, "tipped");
  ASSERT_TRUE(inv.down_off_legs_at_s.has_value());
  EXPECT_NEAR(*inv.down_off_legs_at_s, 1 / 250.0, 1e-9);
  // Tilted beyond the edge angle (a pitch turns the origin's vertical towards x, where the two front
  // legs' edge is 0.0772 m away) with a leg on the ground: 25 deg > 19.3 deg; towards the single
  // rear leg (-x, 0.1543 m: 35.0 deg) 25 deg still stands.
  const double z_on_front = 0.22 - (std::sin(25 * M_PI / 180) * 0.0772 + std::cos(25 * M_PI / 180) * 0.22);
  EXPECT_EQ(judge(z_on_front, quaternion_zyx(0, 25 * M_PI / 180, 0)).down_off_legs, "tipped");
  EXPECT_EQ(judge(0.02, quaternion_zyx(0, -25 * M_PI / 180, 0)).outcome, "completed");
  // Tilted like that but high above the ground (flying): nothing touches.
  EXPECT_EQ(judge(0.5, quaternion_zyx(0, 25 * M_PI / 180, 0)).outcome, "completed");
  // Level but 0.1 m below the rest height: the legs are not under it.
  EXPECT_EQ(judge(-0.1, Eigen::Quaterniond::Identity()).down_off_legs, "sunk");
  // The open-loop descent's predicted rows (error columns 0) are not judged.
  EXPECT_EQ(judge(-0.025, quaternion_zyx(M_PI, 0, 0), true).outcome, "completed");
}

// A pose back during the stale-pose descent, far from the open-loop prediction: out of control while
// nobody could see it when a drift growing with the square of the time, E (t / T)^2 over the blind
// time T, was beyond the bound b for more than 0.5 s, i.e. T (1 - sqrt(b / E)) > 0.5 s.
TEST(FlightOutcomeGround, APoseBackFarFromThePredictionIsLostControlWhenTheDriftLastedLongEnough) {
  FlightLog log;
  log.reserve(10);
  for (int k = 0; k < 5; ++k) {
    FlightLogRow row{};
    row.t_s = k / 250.0;
    row.state = std::uint8_t(k < 4 ? ArmState::Armed : ArmState::Disarmed);
    row.position_error_mm = 3.0f;
    row.orientation_error_deg = 0.5f;
    log.append(row);
  }
  auto judge_blind = [&](double blind_s, double pe_m, double oe_deg) {
    FlightOutcome r;
    r.failsafe = "stale_pose";
    r.blind_s = blind_s;
    r.blind_position_error_m = pe_m;
    r.blind_orientation_error_deg = oe_deg;
    classify_outcome(r, log, OutcomeThresholds{});
    return r;
  };
  // 2 s blind, 2 m off (E / b = 4): beyond 0.5 m for 2 (1 - 1/2) = 1 s.
  EXPECT_EQ(judge_blind(2.0, 2.0, 5.0).outcome, "lost_control");
  // 2 s blind, 120 deg off (E / b = 4 on the 30 deg bound): 1 s.
  EXPECT_EQ(judge_blind(2.0, 0.1, 120.0).outcome, "lost_control");
  // 2 s blind, 0.605 m off (E / b = 1.21): beyond the bound for 2 (1 - 1/1.1) = 0.18 s only.
  const FlightOutcome short_excursion = judge_blind(2.0, 0.605, 5.0);
  EXPECT_EQ(short_excursion.outcome, "failsafe_landed");
  EXPECT_DOUBLE_EQ(short_excursion.max_position_error_m, 0.605);  // the evidence is reported
  // Within the bounds: the prediction held.
  EXPECT_EQ(judge_blind(3.0, 0.3, 20.0).outcome, "failsafe_landed");
  // 0.4 s blind: never 0.5 s beyond, whatever the error.
  EXPECT_EQ(judge_blind(0.4, 5.0, 170.0).outcome, "failsafe_landed");
}
