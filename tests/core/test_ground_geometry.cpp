// Where the airframe touches the ground (core/ground_geometry.hpp). References: MOMAV's three legs
// form an equilateral triangle of circumradius 0.1543 m, 0.22 m below the body origin: inradius
// 0.1543 / 2, tip-over angle atan(0.07715 / 0.22) = 19.32 deg over an edge, atan(0.1543 / 0.22) =
// 35.04 deg towards a leg; the static test against those closed forms in both directions.
#include <gtest/gtest.h>

#include <cmath>

#include "core/airframe_file.hpp"
#include "core/ground_geometry.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;

namespace {
// World up seen from a body tilted by `tilt` about the body axis that makes the origin's vertical
// move towards azimuth `az` in the legs' plane.
Eigen::Vector3d up_tilted_towards(double az, double tilt) {
  return Eigen::Vector3d(-std::sin(tilt) * std::cos(az), -std::sin(tilt) * std::sin(az), std::cos(tilt));
}
}  // namespace

TEST(GroundGeometry, MomavLegsTipOverAtTheClosedFormAngles) {
  const AirframeFile f = read_airframe_file(test::geometry("momav"));
  const GroundGeometry g = *ground_geometry(f);
  ASSERT_EQ(g.legs_m.size(), 3u);
  EXPECT_DOUBLE_EQ(g.propeller_radius_m, 0.105);
  EXPECT_DOUBLE_EQ(leg_rest_depth_m(g), 0.22);
  const double edge = std::atan(0.1543 / 2 / 0.22), vertex = std::atan(0.1543 / 0.22);
  EXPECT_NEAR(tip_over_angle_rad(g), edge, 2e-4);
  EXPECT_NEAR(edge * 180 / M_PI, 19.32, 0.01);
  // The legs are at azimuths 60, 180, 300 deg: the edges face 0, 120, 240 deg.
  for (double az_deg : {0.0, 120.0, 240.0}) {
    const double az = az_deg * M_PI / 180;
    EXPECT_TRUE(stands_on_legs(g, up_tilted_towards(az, edge - 0.01))) << az_deg;
    EXPECT_FALSE(stands_on_legs(g, up_tilted_towards(az, edge + 0.01))) << az_deg;
  }
  for (double az_deg : {60.0, 180.0, 300.0}) {
    const double az = az_deg * M_PI / 180;
    EXPECT_TRUE(stands_on_legs(g, up_tilted_towards(az, vertex - 0.01))) << az_deg;
    EXPECT_FALSE(stands_on_legs(g, up_tilted_towards(az, vertex + 0.01))) << az_deg;
  }
  EXPECT_TRUE(stands_on_legs(g, Eigen::Vector3d::UnitZ()));
  EXPECT_FALSE(stands_on_legs(g, -Eigen::Vector3d::UnitZ()));  // upside down
  EXPECT_FALSE(stands_on_legs(g, Eigen::Vector3d::UnitX()));   // on its side
  EXPECT_FALSE(ground_geometry(read_airframe_file(test::geometry("hex_rot"))).has_value());
}

TEST(GroundGeometry, BadKeysAreInputErrorsNamingTheField) {
  const std::string arms =
      "arms:\n  - {position_m: [1, 0, 0], rotation_axis: [1, 0, 0]}\n  - {position_m: [0, 1, 0], rotation_axis: [0, 1, 0]}\n"
      "  - {position_m: [-1, 0, 0], rotation_axis: [-1, 0, 0]}\n  - {position_m: [0, -1, 0], rotation_axis: [0, -1, 0]}\n";
  const std::string legs = "legs_m: [[0,0,-0.2],[0,1,-0.2],[1,0,-0.2]]";
  for (const auto& [section, field] : std::vector<std::pair<std::string, std::string>>{
           {"{" + legs + ", propeller_radius_m: -0.1}", "ground_contact.propeller_radius_m"},
           {"{" + legs + ", propeller_radius_m: x}", "ground_contact.propeller_radius_m"},
           {"{" + legs + ", hull_m: [[0, 0]]}", "ground_contact.hull_m[0]"},
           {"{" + legs + ", hull_m: [[0, 0, 9]]}", "ground_contact.hull_m[0]"},
           {"{legs_m: [[0,0,-0.2]]}", "ground_contact.legs_m"}}) {
    try {
      ground_geometry(parse_airframe_file(arms + "ground_contact: " + section + "\n", "g.yaml"));
      ADD_FAILURE() << section;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "g.yaml");
      EXPECT_EQ(e.field(), field) << section;
    }
  }
}
