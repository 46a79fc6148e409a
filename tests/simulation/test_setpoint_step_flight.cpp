// Set-point steps in a --setpoints file, flown as `momav fly --sim` flies
// them (from the ground, fitted motors, OptiTrack-like motion capture,
// polyfit estimator): the set-point shaper (flight/setpoint_shaper.hpp)
// turns each step into a move within the navigation limits, so the drone
// arrives at the new set-point without falling. Judged on the plant's true
// state, not on what the flight software believes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim_flight_support.hpp"

using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;

namespace momav {
namespace {

struct StepResult {
  FlightOutcome outcome;
  double min_z_after = 1e9, max_z_after = -1e9;  // true body height from the step to the end of the hold
  double z_end_hold = 0, x_end_hold = 0;
  double max_throttle = 0, min_throttle = 1;
  long shaped_ticks = 0;
};

// Hover at 1 m, a step of (dx, dz) at 3 s (1 ms apart in the file), hold 5 s.
StepResult fly_step(double dx, double dz) {
  std::ostringstream csv;
  csv << "t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,1,0,0,0\n3,0,0,1,0,0,0\n3.001," << dx << ",0," << 1 + dz
      << ",0,0,0\n8," << dx << ",0," << 1 + dz << ",0,0,0\n";
  const SetpointFile file = SetpointFile::from_text(csv.str(), "steps.csv");
  SimFlight f(test::as_momav_fly_sim(), file);
  f.run();
  StepResult r;
  // The step's time in the flight: where the flown (shaped) set-point first leaves the hover point.
  const auto& rows = f.log().rows();
  double t_step = -1;
  bool hovering = false;  // the flown set-point reached the hover point (after the climb)
  for (const FlightLogRow& row : rows) {
    if (row.state != std::uint8_t(ArmState::Armed)) continue;
    const double off = std::hypot(row.setpoint_position_m[2] - 1.0, row.setpoint_position_m[0]);
    if (off < 1e-5) hovering = true;
    if (hovering && off > 1e-3) {
      t_step = row.t_s;
      break;
    }
  }
  EXPECT_GT(t_step, 0);
  // The logged pose is the motion capture's (0.1 mm noise): good enough for centimetres.
  for (const FlightLogRow& row : rows)
    if (row.t_s >= t_step && row.t_s <= t_step + 4.9) {
      r.min_z_after = std::min(r.min_z_after, double(row.position_m[2]));
      r.max_z_after = std::max(r.max_z_after, double(row.position_m[2]));
      r.z_end_hold = row.position_m[2];
      r.x_end_hold = row.position_m[0];
    }
  r.outcome = f.outcome();
  for (const FlightLogRow& row : f.log().rows())
    for (int i = 0; i < f.airframe().arm_count(); ++i) {
      r.max_throttle = std::max(r.max_throttle, double(row.throttle[i]));
      r.min_throttle = std::min(r.min_throttle, double(row.throttle[i]));
    }
  r.shaped_ticks = f.loop().setpoint_shaper().shaped_ticks();
  return r;
}

}  // namespace

TEST(SetpointStepFlight, StepsDownInASetpointFileAreFlownWithoutAFall) {
  for (double dz : {-0.1, -0.25, -0.3, -0.5}) {
    const StepResult r = fly_step(0.0, dz);
    const std::string what = "step " + std::to_string(dz) + " m";
    EXPECT_EQ(r.outcome.outcome, "completed") << what;
    ASSERT_TRUE(r.outcome.impact_speed_m_s.has_value()) << what;
    EXPECT_LT(*r.outcome.impact_speed_m_s, 0.5) << what;  // the final landing, not a fall
    EXPECT_GE(r.min_throttle, 0.0) << what;
    EXPECT_LE(r.max_throttle, 1.0) << what;
    // Arrives at the new height and never sinks more than 3 cm below it (a time-optimal move within
    // 0.5 m/s^2 has no overshoot; the rest is the PID's following error).
    EXPECT_NEAR(r.z_end_hold, 1.0 + dz, 0.01) << what;
    EXPECT_GE(r.min_z_after, 1.0 + dz - 0.03) << what;
    EXPECT_LE(r.max_z_after, 1.0 + 0.03) << what;
    EXPECT_GT(r.shaped_ticks, 0) << what;
  }
}

TEST(SetpointStepFlight, StepsUpAndSidewaysAreFlownToo) {
  const StepResult up = fly_step(0.0, 0.3);
  EXPECT_EQ(up.outcome.outcome, "completed");
  EXPECT_NEAR(up.z_end_hold, 1.3, 0.01);
  EXPECT_LE(up.max_z_after, 1.3 + 0.03);
  const StepResult side = fly_step(0.5, 0.0);
  EXPECT_EQ(side.outcome.outcome, "completed");
  EXPECT_NEAR(side.x_end_hold, 0.5, 0.01);
  EXPECT_GE(side.min_z_after, 1.0 - 0.03);
  for (const StepResult* r : {&up, &side}) {
    EXPECT_GE(r->min_throttle, 0.0);
    EXPECT_LE(r->max_throttle, 1.0);
    ASSERT_TRUE(r->outcome.impact_speed_m_s.has_value());
    EXPECT_LT(*r->outcome.impact_speed_m_s, 0.5);
  }
}

TEST(SetpointStepFlight, ASetpointBelowTheGroundSetsTheDroneDownOnItsLegsInsteadOfPressingItIn) {
  // Hover at 1 m, then a step to 0.6 m under the ground (a file in another frame, a wrong sign).
  std::ostringstream csv;
  csv << "t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,1,0,0,0\n3,0,0,1,0,0,0\n3.001,0,0,-0.6,0,0,0\n"
         "9,0,0,-0.6,0,0,0\n";
  const SetpointFile file = SetpointFile::from_text(csv.str(), "below.csv");
  SimFlight f(test::as_momav_fly_sim(), file);
  f.run();
  const FlightOutcome& o = f.outcome();
  EXPECT_TRUE(o.outcome == "completed" || o.outcome == "landed") << o.outcome;
  // The shaper stops on the floor 0.15 m under the ground: passing the ground it is at most as fast as
  // the square-root law allows over the remaining 0.15 m at 0.9 x 0.5 m/s^2 (0.37 m/s), plus the PID's lag.
  ASSERT_TRUE(o.impact_speed_m_s.has_value());
  EXPECT_LT(*o.impact_speed_m_s, 0.45);
  // The set-point never went below the floor, so the error never exceeded its depth by much.
  double min_sp_z = 1e9;
  for (const FlightLogRow& row : f.log().rows())
    if (row.state == std::uint8_t(ArmState::Armed)) min_sp_z = std::min(min_sp_z, double(row.setpoint_position_m[2]));
  EXPECT_GE(min_sp_z, -0.15 - 1e-3);  // the floor is under the measured arming height (0.1 mm noise)
  EXPECT_LT(o.max_position_error_m, 0.2);
  bool logged = false;
  for (int k = 0; k < f.log().events(); ++k)
    logged = logged || std::string(f.log().event_text(k)).find("below the ground") != std::string::npos;
  EXPECT_TRUE(logged);
}

}  // namespace momav
