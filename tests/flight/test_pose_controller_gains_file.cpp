// `pose_controller:` sections of the wrong shape (fuzz_pose_controller_gains):
// each is an InputError naming the field (they used to escape as yaml-cpp
// exceptions). An empty section still means the defaults.
#include <gtest/gtest.h>

#include "flight/pose_controller.hpp"
#include "fuzz_regressions.hpp"

using namespace momav;
using namespace momav::flight;

namespace {
std::string field_of(const std::string& text) {
  try {
    parse_pose_controller_gains(text, "af.yaml");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "af.yaml");
    return e.field();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "?";
}
}  // namespace

TEST(PoseControllerGainsMalformedInput, WrongShapesNameTheField) {
  EXPECT_EQ(field_of("5\n"), "");
  EXPECT_EQ(field_of("pose_controller: 3\n"), "pose_controller");
  EXPECT_EQ(field_of("pose_controller: {orientation: 1}\n"), "pose_controller.orientation");
  EXPECT_EQ(field_of("pose_controller: {position: [1, 2]}\n"), "pose_controller.position");
}

TEST(PoseControllerGainsMalformedInput, EmptySectionsKeepTheDefaults) {
  const PoseControllerGains d;
  for (const char* text : {"", "pose_controller:\n", "pose_controller: {orientation: , position: {P: 5}}\n"}) {
    const PoseControllerGains g = parse_pose_controller_gains(text, "af.yaml");
    EXPECT_DOUBLE_EQ(g.orientation.P, d.orientation.P) << text;
    EXPECT_DOUBLE_EQ(g.orientation.integral_limit, d.orientation.integral_limit) << text;
  }
  // The first finding: a section without `orientation` threw YAML::InvalidNode.
  const PoseControllerGains p = parse_pose_controller_gains("pose_controller: {position: {P: 5}}\n", "af.yaml");
  EXPECT_DOUBLE_EQ(p.position.P, 5.0);
  EXPECT_DOUBLE_EQ(p.position.I, d.position.I);
  EXPECT_DOUBLE_EQ(p.orientation.D, d.orientation.D);
  EXPECT_DOUBLE_EQ(parse_pose_controller_gains("pose_controller: {orientation: {D: 0.5}}\n", "af.yaml").orientation.D, 0.5);
}

TEST(PoseControllerGainsMalformedInput, KeptFuzzInputsAreRejectedCleanly) {
  const int n = momav::test::expect_findings_fixed(
      "pose_controller_gains", [](const std::string& t) { parse_pose_controller_gains(t, "finding.yaml"); });
  EXPECT_GE(n, 1);
}

// A misspelt gain used to be ignored silently (the drone then flew with the
// default); every key of the section and of its two parts is checked.
TEST(PoseControllerGainsMalformedInput, UnknownOrNonScalarKeysAreErrorsNotIgnored) {
  EXPECT_EQ(field_of("pose_controller: {orientaton: {P: 2}}\n"), "pose_controller.orientaton");
  EXPECT_EQ(field_of("pose_controller: {orientation: {p: 2}}\n"), "pose_controller.orientation.p");
  EXPECT_EQ(field_of("pose_controller: {position: {integral_limit_Nm: 2}}\n"), "pose_controller.position.integral_limit_Nm");
  EXPECT_EQ(field_of("pose_controller: {orientation: {integral_limit_N: 2}}\n"), "pose_controller.orientation.integral_limit_N");
  EXPECT_EQ(field_of("pose_controller:\n  ? [P]\n  : 1\n"), "pose_controller");
  EXPECT_EQ(field_of("pose_controller: {position: {? {P: 1} : 2}}\n"), "pose_controller.position");
  // Every documented key still reads.
  const PoseControllerGains g = parse_pose_controller_gains(
      "pose_controller:\n  integral_saturation_s: 2\n  integral_min_height_m: 0.1\n  max_force_N: 9\n"
      "  max_torque_Nm: 1.2\n  acceleration_feedforward: false\n"
      "  orientation: {P: 1, I: 2, D: 3, integral_limit_Nm: 0.5}\n  position: {P: 4, I: 5, D: 6, integral_limit_N: 7}\n",
      "af.yaml");
  EXPECT_DOUBLE_EQ(g.max_force_N, 9);
  EXPECT_DOUBLE_EQ(g.position.integral_limit, 7);
  EXPECT_DOUBLE_EQ(g.orientation.integral_limit, 0.5);
  EXPECT_FALSE(g.acceleration_feedforward);
}
