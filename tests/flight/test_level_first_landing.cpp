// Level first, then down (flight/level_first_landing.hpp) and its numbers in the airframe file's
// `flight: setpoint_relaxation:` section. References: geometric identities (the nearest level
// orientation keeps the heading and is the tilt away), the rule's phases stepped by hand, the
// frame's reach from the airframe's own geometry (core/ground_geometry.hpp) for the turn clearance.
#include <gtest/gtest.h>

#include <cmath>

#include "core/airframe_file.hpp"
#include "core/ground_geometry.hpp"
#include "core/rotation.hpp"
#include "flight/level_first_landing.hpp"
#include "flight/setpoint_relaxation.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::flight;

TEST(LevelFirstLanding, NearestLevelKeepsTheHeadingAndIsTheTiltAway) {
  // Rz(yaw) Rx(roll): the nearest level orientation is Rz(yaw), |roll| away, for |roll| < pi.
  for (double yaw : {-2.0, 0.0, 0.7, 3.0})
    for (double roll : {0.0, 0.3, 1.5, 2.9}) {
      const Eigen::Quaterniond q = quaternion_zyx(roll, 0, yaw);
      const Eigen::Quaterniond l = nearest_level(q);
      EXPECT_NEAR(tilt_between_rad(l, Eigen::Quaterniond::Identity()), 0.0, 1e-9);
      EXPECT_NEAR(l.angularDistance(quaternion_zyx(0, 0, yaw)), 0.0, 1e-9) << roll << " " << yaw;
      EXPECT_NEAR(q.angularDistance(l), roll, 1e-9);
      EXPECT_NEAR(tilt_between_rad(q, l), roll, 1e-9);
    }
  // Upside down: some level orientation, half a turn away.
  const Eigen::Quaterniond inv = quaternion_zyx(M_PI, 0, 0.4);
  EXPECT_NEAR(tilt_between_rad(nearest_level(inv), Eigen::Quaterniond::Identity()), 0.0, 1e-9);
  EXPECT_NEAR(inv.angularDistance(nearest_level(inv)), M_PI, 1e-9);
}

TEST(LevelFirstLanding, HoldsUntilLevelClimbsWhenLowDescendsWhenLevel) {
  LevelFirstConfig c;  // 10 deg, 0.15 m
  const double tol = c.level_tolerance_rad, rest = 0.0;
  LevelFirstLanding a(c);
  a.begin(1.0, rest, M_PI);  // upside down at 1 m: hold 1 m
  EXPECT_EQ(a.phase(), LevelFirstLanding::Phase::Leveling);
  EXPECT_DOUBLE_EQ(a.hold_z_m(), 1.0);
  EXPECT_FALSE(a.step(1.0, false, 0.5));        // still turning
  EXPECT_FALSE(a.step(1.0, true, tol + 0.01));  // set-point level, the drone not yet
  EXPECT_FALSE(a.step(1.0, false, 0.0));        // the drone level, the set-point not yet
  EXPECT_TRUE(a.step(1.0, true, tol));          // both: down
  EXPECT_TRUE(a.step(0.8, true, 1.5 * tol));    // within twice the tolerance it goes on down
  EXPECT_FALSE(a.step(0.7, true, 2.0 * tol + 0.01));  // beyond: hold again where it is
  EXPECT_DOUBLE_EQ(a.hold_z_m(), 0.7);
  // Tilted 40 deg just 0.05 m over the rest height: climb to the turn clearance first.
  LevelFirstLanding low(c);
  low.begin(0.05, rest, 40 * M_PI / 180);
  EXPECT_FALSE(low.step(0.05, false, 0.6));
  EXPECT_DOUBLE_EQ(low.hold_z_m(), rest + 0.15);
  // Already level: down at once, wherever it is.
  LevelFirstLanding lvl(c);
  lvl.begin(0.05, rest, 0.5 * tol);
  EXPECT_TRUE(lvl.step(0.05, true, 0.5 * tol));
  // Disabled (the failure landing that cannot hold its height): always down.
  LevelFirstConfig off = c;
  off.enabled = false;
  LevelFirstLanding f(off);
  f.begin(1.0, rest, M_PI);
  EXPECT_TRUE(f.step(1.0, false, M_PI));
}

TEST(LevelFirstLanding, AirframeNumbersAreReadCheckedAndClearTheFrame) {
  const AirframeFile file = read_airframe_file(test::geometry("momav"));
  const SetpointRelaxationConfig c = setpoint_relaxation_config(file);
  EXPECT_TRUE(c.level_first.enabled);
  EXPECT_NEAR(c.level_first.level_tolerance_rad, 10.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.level_first.turn_clearance_m, 0.15);
  // The clearance lets the farthest point of the frame (a propeller's edge: |r_i| + radius) pass over
  // the ground in any turn: the body origin rests the legs' depth over it.
  const GroundGeometry g = *ground_geometry(file);
  const double reach = std::hypot(0.1543, 0.1091) + 0.105;  // momav-airframe.md arm 0, the 8331 propeller
  EXPECT_NEAR(frame_reach_m(g, file.airframe), reach, 1e-4);
  EXPECT_GT(leg_rest_depth_m(g) + c.level_first.turn_clearance_m, reach);
  // The tolerance is within the legs' tip-over angle.
  EXPECT_LT(c.level_first.level_tolerance_rad, tip_over_angle_rad(g));
  // Bad values: one InputError naming the file and field.
  for (const char* bad : {"flight: {setpoint_relaxation: {level_tolerance_deg: 0}}",
                          "flight: {setpoint_relaxation: {level_tolerance_deg: 60}}",
                          "flight: {setpoint_relaxation: {level_tolerance_deg: .nan}}",
                          "flight: {setpoint_relaxation: {level_tolerance_deg: ten}}",
                          "flight: {setpoint_relaxation: {turn_clearance_m: -0.1}}",
                          "flight: {setpoint_relaxation: {turn_clearance_m: 9}}",
                          "flight: {setpoint_relaxation: {level_first: sometimes}}"}) {
    try {
      parse_setpoint_relaxation_config(bad, "f.yaml");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "f.yaml");
      EXPECT_EQ(e.field().rfind("flight.setpoint_relaxation.", 0), 0u) << e.field();
    }
  }
  const SetpointRelaxationConfig d =
      parse_setpoint_relaxation_config("flight: {setpoint_relaxation: {level_tolerance_deg: 5, turn_clearance_m: 0}}", "f");
  EXPECT_NEAR(d.level_first.level_tolerance_rad, 5.0 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(d.level_first.turn_clearance_m, 0.0);
}
