// Airframe files: the shipped ones load; every kind of bad input gives one
// clear InputError naming the file and the field.
#include <gtest/gtest.h>

#include <cmath>

#include "core/airframe.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav;

namespace {
const char* kPaperNames[] = {"tet_rot", "oct_rot", "cub_rot", "hex_rot", "sqr_rot",
                             "oct_fix", "cub_fix", "odar_fix", "o7p_fix", "hex_fix"};

// Expects parse_airframe(text) to throw an InputError whose message names `field`.
void expect_error(const std::string& text, const std::string& field, const std::string& words = "") {
  try {
    parse_airframe(text, "bad.yaml");
    FAIL() << "no error for field " << field;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find(field), std::string::npos) << msg;
    if (!words.empty()) {
      EXPECT_NE(msg.find(words), std::string::npos) << msg;
    }
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

const std::string kTwoArmHead = "arms:\n";
std::string rotating_hexagon(const std::string& arm0) {
  std::string s = "arms:\n" + arm0;
  const double c = std::sqrt(3.0) / 2;
  const double p[5][2] = {{0.5, c}, {-0.5, c}, {-1, 0}, {-0.5, -c}, {0.5, -c}};
  for (auto& q : p) {
    s += "  - position_m: [" + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", 0]\n";
    s += "    rotation_axis: [" + std::to_string(q[0]) + ", " + std::to_string(q[1]) + ", 0]\n";
  }
  return s;
}
}  // namespace

TEST(Airframe, ShippedFilesLoad) {
  for (const char* n : kPaperNames) {
    const Airframe a = load_airframe(test::geometry(n));
    EXPECT_EQ(a.name, n);
    EXPECT_GE(a.arm_count(), 4);
    const bool rot = std::string(n).find("_rot") != std::string::npos;
    EXPECT_EQ(a.all_rotating(), rot) << n;
    EXPECT_EQ(a.all_fixed(), !rot) << n;
    for (const Arm& arm : a.arms) {
      if (rot) {
        EXPECT_NEAR(arm.rotation_axis.norm(), 1.0, 1e-12);
        EXPECT_NEAR(arm.rotation_axis.dot(arm.thrust_at_zero), 0.0, 1e-12);
        // Paper: the arm axis is the arm's direction.
        EXPECT_NEAR(arm.rotation_axis.dot(arm.position_m.normalized()), 1.0, 1e-9);
      } else {
        EXPECT_NEAR(arm.thrust_direction.norm(), 1.0, 1e-12);
      }
    }
  }
  EXPECT_EQ(load_airframe(test::geometry("tet_rot")).arm_count(), 4);
  EXPECT_EQ(load_airframe(test::geometry("cub_fix")).arm_count(), 8);
  EXPECT_EQ(load_airframe(test::geometry("o7p_fix")).arm_count(), 7);
}

TEST(Airframe, MomavMatchesReference) {
  const Airframe a = load_airframe(test::geometry("momav"));
  ASSERT_EQ(a.arm_count(), 6);
  EXPECT_DOUBLE_EQ(a.motor.thrust_constant_N, 13.0);
  EXPECT_DOUBLE_EQ(a.motor.torque_constant_Nm, 0.18);
  ASSERT_TRUE(a.mass_kg.has_value());
  EXPECT_DOUBLE_EQ(*a.mass_kg, 2.5);
  const int spins[6] = {-1, 1, -1, 1, -1, 1};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(a.arms[i].spin, spins[i]);
    EXPECT_EQ(a.arms[i].kind, ArmKind::Rotating);
    // Metric: arm length of the real drone is about 0.189 m.
    EXPECT_NEAR(a.arms[i].position_m.norm(), 0.189, 0.001);
  }
}

TEST(Airframe, MissingFile) {
  try {
    load_airframe("/nonexistent/x.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.yaml"), std::string::npos);
  }
}

TEST(Airframe, BadInputNamesFileAndField) {
  const std::string good0 = "  - position_m: [1, 0, 0]\n    rotation_axis: [1, 0, 0]\n";
  EXPECT_NO_THROW(parse_airframe(rotating_hexagon(good0), "ok.yaml"));
  expect_error("mass_kg: 1\n", "arms", "missing");
  expect_error("arms: 3\n", "arms");
  expect_error(rotating_hexagon("  - rotation_axis: [1, 0, 0]\n"), "arms[0].position_m", "missing");
  expect_error(rotating_hexagon("  - position_m: [1, 0]\n    rotation_axis: [1, 0, 0]\n"), "arms[0].position_m",
               "3 numbers");
  expect_error(rotating_hexagon("  - position_m: [1, 0, 0, 4]\n    rotation_axis: [1, 0, 0]\n"),
               "arms[0].position_m", "3 numbers");
  expect_error(rotating_hexagon("  - position_m: [1, 0, 0]\n    rotation_axis: [0, 0, 0]\n"),
               "arms[0].rotation_axis", "zero");
  expect_error(rotating_hexagon("  - position_m: [1, 0, 0]\n    rotation_axis: [.nan, 0, 0]\n"),
               "arms[0].rotation_axis", "finite");
  expect_error(rotating_hexagon("  - position_m: [1, x, 0]\n    rotation_axis: [1, 0, 0]\n"),
               "arms[0].position_m", "not a number");
  expect_error(rotating_hexagon("  - position_m: [1, 0, 0]\n    rotation_axis: [1, 0, 0]\n"
                                "    thrust_at_zero: [1, 0, 1]\n"),
               "arms[0].thrust_at_zero", "not orthogonal");
  expect_error(rotating_hexagon("  - position_m: [1, 0, 0]\n"), "arms[0].rotation_axis", "missing");
  expect_error(rotating_hexagon("  - position_m: [1, 0, 0]\n    rotation_axis: [1, 0, 0]\n"
                                "    thrust_direction: [0, 0, 1]\n"),
               "arms[0]", "not both");
  expect_error(rotating_hexagon(good0 + "    spin: 2\n"), "arms[0].spin");
  expect_error(rotating_hexagon(good0 + "    colour: red\n"), "arms[0].colour", "unknown field");
  expect_error("mass_kg: -1\n" + rotating_hexagon(good0), "mass_kg", "> 0");
  expect_error("motor:\n  torque_constant_Nm: 0.1\n  thrust_constant_N: 10\n" + rotating_hexagon(good0),
               "arms[0].spin", "missing");
  expect_error("arms: [\n", "", "YAML");
}

TEST(Airframe, NotFullyActuatedIsRejected) {
  // Six fixed arms all pushing along z: only 3 independent wrench directions
  // (fz, mx, my).
  std::string s = "arms:\n";
  for (int k = 0; k < 6; ++k) {
    const double a = k * 3.14159265358979 / 3;
    s += "  - position_m: [" + std::to_string(std::cos(a)) + ", " + std::to_string(std::sin(a)) + ", 0]\n";
    s += "    thrust_direction: [0, 0, 1]\n";
  }
  expect_error(s, "arms", "not fully actuated: only 3");
  // Two rotating arms: 4 force coordinates cannot span 6 wrench directions.
  expect_error("arms:\n  - position_m: [1, 0, 0]\n    rotation_axis: [1, 0, 0]\n"
               "  - position_m: [-1, 0, 0]\n    rotation_axis: [-1, 0, 0]\n",
               "arms", "not fully actuated");
}
