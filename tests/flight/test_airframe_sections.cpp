// The flight layer's sections of an airframe file read once
// (core/airframe_file.hpp): the allocator, pose-controller and set-point
// relaxation settings taken from the parsed document are the ones written in
// it, absent sections keep the defaults, and bad values name the file and field.
#include <gtest/gtest.h>

#include <string>

#include "core/airframe_file.hpp"
#include "flight/allocation/allocator_settings.hpp"
#include "flight/pose_controller.hpp"
#include "flight/setpoint_relaxation.hpp"
#include "io/errors.hpp"
#include "io/text_file.hpp"
#include "test_support.hpp"

using namespace momav::core;
using namespace momav::flight;

namespace momav {
namespace {

// Four rotating arms of an X quadrotor (fully actuated with rotating arms).
const char* kArms = R"(arms:
  - {position_m: [0.2, 0.2, 0], rotation_axis: [1, 1, 0]}
  - {position_m: [-0.2, 0.2, 0], rotation_axis: [-1, 1, 0]}
  - {position_m: [-0.2, -0.2, 0], rotation_axis: [-1, -1, 0]}
  - {position_m: [0.2, -0.2, 0], rotation_axis: [1, -1, 0]}
)";

TEST(AirframeSections, SectionsOfTheParsedDocumentHoldTheFileValues) {
  const std::string text = std::string("mass_kg: 1.5\n") + kArms + R"(allocator:
  uw: 2.5
  max_iter: 7
  variant: paper
pose_controller:
  position: {P: 42}
  max_force_N: 3.5
flight:
  setpoint_relaxation: {thrust_reserve: 0.2, bisection_steps: 12}
)";
  const AirframeFile f = parse_airframe_file(text, "quad.yaml");
  EXPECT_EQ(f.airframe.arm_count(), 4);
  const AllocatorSettings s = allocator_settings(f);
  EXPECT_DOUBLE_EQ(s.uw, 2.5);
  EXPECT_EQ(s.max_iter, 7);
  EXPECT_EQ(s.variant, SqpVariant::Paper);
  EXPECT_DOUBLE_EQ(s.upw, AllocatorSettings{}.upw);  // absent key: default
  const PoseControllerGains g = pose_controller_gains(f);
  EXPECT_DOUBLE_EQ(g.position.P, 42);
  EXPECT_DOUBLE_EQ(g.max_force_N, 3.5);
  EXPECT_DOUBLE_EQ(g.orientation.P, PoseControllerGains{}.orientation.P);
  const SetpointRelaxationConfig c = setpoint_relaxation_config(f);
  EXPECT_DOUBLE_EQ(c.thrust_reserve, 0.2);
  EXPECT_EQ(c.bisection_steps, 12);
  EXPECT_DOUBLE_EQ(c.max_rate_rad_s, SetpointRelaxationConfig{}.max_rate_rad_s);
}

TEST(AirframeSections, AbsentSectionsKeepTheDefaults) {
  const AirframeFile f = parse_airframe_file(kArms, "bare.yaml");
  const AllocatorSettings s = allocator_settings(f), d{};
  EXPECT_DOUBLE_EQ(s.uw, d.uw);
  EXPECT_EQ(s.max_iter, d.max_iter);
  EXPECT_EQ(s.variant, d.variant);
  EXPECT_DOUBLE_EQ(pose_controller_gains(f).position.P, PoseControllerGains{}.position.P);
  EXPECT_EQ(setpoint_relaxation_config(f).bisection_steps, SetpointRelaxationConfig{}.bisection_steps);
}

TEST(AirframeSections, BadSectionValuesNameTheFileAndField) {
  auto field_of = [](auto&& read) {
    try {
      read();
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.yaml") << e.what();
      return e.field();
    }
    return std::string("(no error)");
  };
  const AirframeFile a = parse_airframe_file(std::string(kArms) + "allocator: {uw: -1}\n", "bad.yaml");
  EXPECT_EQ(field_of([&] { allocator_settings(a); }), "allocator.uw");
  const AirframeFile b = parse_airframe_file(std::string(kArms) + "allocator: ~\n", "bad.yaml");
  EXPECT_EQ(field_of([&] { allocator_settings(b); }), "allocator");
  const AirframeFile c = parse_airframe_file(std::string(kArms) + "pose_controller: {position: {P: -3}}\n", "bad.yaml");
  EXPECT_EQ(field_of([&] { pose_controller_gains(c); }), "pose_controller.position.P");
  const AirframeFile d = parse_airframe_file(std::string(kArms) + "flight: {setpoint_relaxtion: {}}\n", "bad.yaml");
  EXPECT_EQ(field_of([&] { setpoint_relaxation_config(d); }), "flight.setpoint_relaxtion");
}

// The text entry points (the fuzz targets') read the same sections as the document.
TEST(AirframeSections, TextParsersAgreeWithTheReadOnceFile) {
  const AirframeFile f = read_airframe_file(test::geometry("momav"));
  const std::string text = io::read_text_file(f.origin, "airframe file");
  const AllocatorSettings a = allocator_settings(f), b = parse_allocator_settings(text, f.origin);
  EXPECT_DOUBLE_EQ(a.aph_rad_s, b.aph_rad_s);
  EXPECT_DOUBLE_EQ(a.uw, b.uw);
  EXPECT_DOUBLE_EQ(pose_controller_gains(f).position.P, parse_pose_controller_gains(text, f.origin).position.P);
  EXPECT_DOUBLE_EQ(setpoint_relaxation_config(f).thrust_reserve,
                   parse_setpoint_relaxation_config(text, f.origin).thrust_reserve);
}

}  // namespace
}  // namespace momav
