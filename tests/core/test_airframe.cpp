// Airframe files: the shipped ones load; every kind of bad input gives one
// clear InputError naming the file and the field.
#include <gtest/gtest.h>

#include <cmath>

#include "core/airframe.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;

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

TEST(Airframe, PaperVectorsMatchTheReferenceFormulas) {
  // Rebuilt here from the formulas of paper-configurations.md, not from the files.
  auto dir = [](const Airframe& a, int i) { return a.arms[i].thrust_direction; };
  const double a = 0.5 + 1 / std::sqrt(12.0), b = 0.5 - 1 / std::sqrt(12.0), c = 1 / std::sqrt(3.0);
  const double cub_n[8][3] = {{-a, b, c}, {b, a, -c}, {-b, -a, -c}, {a, -b, c},
                              {a, -b, c}, {-b, -a, -c}, {b, a, -c}, {-a, b, c}};
  const double cub_p[8][3] = {{1, 1, 1},  {-1, 1, 1},  {1, -1, 1},  {-1, -1, 1},
                              {1, 1, -1}, {-1, 1, -1}, {1, -1, -1}, {-1, -1, -1}};
  const Airframe cub = load_airframe(test::geometry("cub_fix"));
  for (int i = 0; i < 8; ++i) {
    EXPECT_LT((dir(cub, i) - Eigen::Vector3d(cub_n[i][0], cub_n[i][1], cub_n[i][2]).normalized()).norm(), 1e-9) << i;
    EXPECT_LT((cub.arms[i].position_m.normalized() - Eigen::Vector3d(cub_p[i][0], cub_p[i][1], cub_p[i][2]).normalized()).norm(), 1e-9);
  }
  const Airframe o7 = load_airframe(test::geometry("o7p_fix"));
  for (int k = 0; k < 7; ++k) {
    const double t = 2 * 3.14159265358979323846 * k / 7;  // counter-clockwise from +x
    EXPECT_LT((o7.arms[k].position_m.normalized() - Eigen::Vector3d(std::cos(t), std::sin(t), 0)).norm(), 1e-9) << k;
  }
  EXPECT_LT((dir(o7, 6) - Eigen::Vector3d(0.10, -0.07, -0.99).normalized()).norm(), 1e-9);
  const Airframe hex = load_airframe(test::geometry("hex_fix"));
  for (int k = 0; k < 6; ++k) {
    const double t = 3.14159265358979323846 * k / 3, phi = (k % 2 == 0 ? 30.0 : -30.0) * 3.14159265358979323846 / 180;
    const Eigen::Vector3d radial(std::cos(t), std::sin(t), 0);
    const Eigen::Vector3d n = Eigen::AngleAxisd(phi, radial) * Eigen::Vector3d::UnitZ();
    EXPECT_LT((dir(hex, k) - n).norm(), 1e-9) << k;
    EXPECT_LT((hex.arms[k].position_m - radial).norm(), 1e-9) << k;
  }
  const Airframe oct = load_airframe(test::geometry("oct_fix"));
  const double oct_n[6][3] = {{0, -1, 0}, {std::sqrt(1.0 / 12), 0.5, std::sqrt(2.0 / 3)}, {std::sqrt(0.75), 0.5, 0},
                              {-std::sqrt(1.0 / 3), 0, std::sqrt(2.0 / 3)}, {-std::sqrt(0.75), 0.5, 0},
                              {std::sqrt(1.0 / 12), -0.5, std::sqrt(2.0 / 3)}};
  const double oct_p[6][3] = {{0.1543, 0.0000, 0.1091},  {0.0772, 0.1336, -0.1091}, {-0.0772, 0.1336, 0.1091},
                              {-0.1543, 0.0000, -0.1091}, {-0.0772, -0.1336, 0.1091}, {0.0772, -0.1336, -0.1091}};
  const Airframe octr = load_airframe(test::geometry("oct_rot"));
  for (int i = 0; i < 6; ++i) {
    EXPECT_LT((dir(oct, i) - Eigen::Vector3d(oct_n[i][0], oct_n[i][1], oct_n[i][2]).normalized()).norm(), 1e-9) << i;
    const Eigen::Vector3d p = Eigen::Vector3d(oct_p[i][0], oct_p[i][1], oct_p[i][2]).normalized();
    EXPECT_LT((oct.arms[i].position_m - p).norm(), 1e-9) << i;
    EXPECT_LT((octr.arms[i].position_m - p).norm(), 1e-9) << i;
  }
  const Airframe odar = load_airframe(test::geometry("odar_fix"));
  EXPECT_LT((dir(odar, 5) - Eigen::Vector3d(-0.68, 0.25, -0.68).normalized()).norm(), 1e-9);
  EXPECT_LT((odar.arms[5].position_m - Eigen::Vector3d(-0.40, 0.17, 0.17).normalized()).norm(), 1e-9);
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

TEST(Airframe, DirectoryIsNotAFile) {
  try {
    load_airframe(test::repo_dir() + "/geometries");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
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
  expect_error("name: [1, 2]\n" + rotating_hexagon(good0), "name", "text");
  expect_error("description: {a: 1}\n" + rotating_hexagon(good0), "description", "text");
  std::string many = "arms:\n";
  for (int k = 0; k < 13; ++k) many += good0;
  expect_error(many, "arms", "at most 12");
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
