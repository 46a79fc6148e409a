// The airframe file read once (core/airframe_file.hpp) and its writer: a
// written file reads back to the same model, field by field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/airframe_file.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

using namespace momav::core;

namespace momav {
namespace {

void expect_vec_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const char* what) {
  EXPECT_LT((a - b).norm(), 1e-11) << what << ": " << a.transpose() << " vs " << b.transpose();
}

// Every field of the model, compared one by one.
void expect_same_airframe(const Airframe& a, const Airframe& b) {
  EXPECT_EQ(a.title, b.title);
  EXPECT_EQ(a.description, b.description);
  ASSERT_EQ(a.mass_kg.has_value(), b.mass_kg.has_value());
  if (a.mass_kg) {
    EXPECT_DOUBLE_EQ(*a.mass_kg, *b.mass_kg);
  }
  ASSERT_EQ(a.inertia_kg_m2.has_value(), b.inertia_kg_m2.has_value());
  if (a.inertia_kg_m2) {
    expect_vec_near(*a.inertia_kg_m2, *b.inertia_kg_m2, "inertia_kg_m2");
  }
  EXPECT_DOUBLE_EQ(a.gravity_m_s2, b.gravity_m_s2);
  EXPECT_EQ(a.motor.has_thrust(), b.motor.has_thrust());
  if (a.motor.has_thrust()) {
    EXPECT_DOUBLE_EQ(a.motor.thrust_constant_N, b.motor.thrust_constant_N);
  }
  EXPECT_EQ(a.motor.has_torque(), b.motor.has_torque());
  if (a.motor.has_torque()) {
    EXPECT_DOUBLE_EQ(a.motor.torque_constant_Nm, b.motor.torque_constant_Nm);
  }
  EXPECT_EQ(a.motor.model, b.motor.model);
  ASSERT_EQ(a.arm_count(), b.arm_count());
  for (int i = 0; i < a.arm_count(); ++i) {
    SCOPED_TRACE(i);
    const Arm &x = a.arms[i], &y = b.arms[i];
    EXPECT_EQ(x.kind, y.kind);
    expect_vec_near(x.position_m, y.position_m, "position_m");
    if (x.kind == ArmKind::Rotating) {
      expect_vec_near(x.rotation_axis, y.rotation_axis, "rotation_axis");
      expect_vec_near(x.thrust_at_zero, y.thrust_at_zero, "thrust_at_zero");
    } else {
      expect_vec_near(x.thrust_direction, y.thrust_direction, "thrust_direction");
    }
    EXPECT_EQ(x.spin, y.spin);
    EXPECT_EQ(std::isfinite(x.max_thrust_N), std::isfinite(y.max_thrust_N));
    if (std::isfinite(x.max_thrust_N)) {
      EXPECT_DOUBLE_EQ(x.max_thrust_N, y.max_thrust_N);
    }
  }
}

TEST(AirframeFile, WrittenRotatingAirframeReadsBackFieldByField) {
  Airframe a = load_airframe(test::geometry("momav"));
  // Fields the shipped file leaves at their defaults or shares between arms, set apart here.
  a.title = "MOMAV \"copy\" \\ one";
  a.description = "written and read back";
  a.gravity_m_s2 = 9.81;
  a.arms[0].max_thrust_N = 7.5;
  a.arms[3].max_thrust_N = std::numeric_limits<double>::infinity();
  const Airframe b = parse_airframe(airframe_yaml(a, "a comment\nover two lines"), "copy.yaml");
  expect_same_airframe(a, b);
  EXPECT_EQ(b.name, "copy");
  EXPECT_EQ(b.motor.model, "tmotor_f100_8331");
  EXPECT_EQ(b.arms[0].spin, -1);
}

TEST(AirframeFile, WrittenFixedAirframeWithoutOptionalFieldsReadsBack) {
  Airframe a = load_airframe(test::geometry("hex_fix"));
  a.title = "hex";
  a.mass_kg.reset();
  a.inertia_kg_m2.reset();
  a.motor = MotorConstants{};
  for (Arm& arm : a.arms) arm.spin = 0, arm.max_thrust_N = std::numeric_limits<double>::infinity();
  a.arms[2].spin = 1;
  const std::string text = airframe_yaml(a);
  EXPECT_EQ(text.find("motor:"), std::string::npos);
  EXPECT_EQ(text.find("mass_kg"), std::string::npos);
  EXPECT_EQ(text.find("gravity_m_s2"), std::string::npos);  // the standard value is the default
  expect_same_airframe(a, parse_airframe(text, "hex.yaml"));
}

TEST(AirframeFile, ReadOnceGivesTheModelAndTheSections) {
  const AirframeFile f = read_airframe_file(test::geometry("momav"));
  EXPECT_EQ(f.origin, test::geometry("momav"));
  EXPECT_EQ(f.airframe.source_file, f.origin);
  EXPECT_EQ(f.airframe.arm_count(), 6);
  ASSERT_TRUE(f.airframe.mass_kg.has_value());
  EXPECT_DOUBLE_EQ(*f.airframe.mass_kg, 2.50);  // geometries/momav.yaml
  EXPECT_TRUE(f.section("allocator").IsMap());
  EXPECT_TRUE(f.section("ground_contact").IsMap());
  EXPECT_FALSE(f.section("no_such_section"));
}

TEST(AirframeFile, BadFilesAreInputErrorsNamingTheFile) {
  try {
    read_airframe_file("/nonexistent/dir/frame.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/frame.yaml"), std::string::npos) << e.what();
  }
  try {
    parse_airframe_file("arms: [\n", "broken.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "broken.yaml");
  }
  try {
    parse_airframe_file("arms:\n  - position_m: [1, 0]\n", "short.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "short.yaml");
    EXPECT_EQ(e.field(), "arms[0].position_m");
  }
}

}  // namespace
}  // namespace momav
