// `pose_controller:` sections of the wrong shape (fuzz_pose_controller_gains):
// each is an InputError naming the field (they used to escape as yaml-cpp
// exceptions). An empty section still means the defaults.
#include <gtest/gtest.h>

#include "flight/pose_controller.hpp"
#include "fuzz_findings.hpp"

using namespace momav;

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

TEST(PoseControllerGainsFindings, WrongShapesNameTheField) {
  EXPECT_EQ(field_of("5\n"), "");
  EXPECT_EQ(field_of("pose_controller: 3\n"), "pose_controller");
  EXPECT_EQ(field_of("pose_controller: {orientation: 1}\n"), "pose_controller.orientation");
  EXPECT_EQ(field_of("pose_controller: {position: [1, 2]}\n"), "pose_controller.position");
}

TEST(PoseControllerGainsFindings, EmptySectionsKeepTheDefaults) {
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

TEST(PoseControllerGainsFindings, KeptFuzzInputsAreRejectedCleanly) {
  const int n = momav::test::expect_findings_fixed(
      "pose_controller_gains", [](const std::string& t) { parse_pose_controller_gains(t, "finding.yaml"); });
  EXPECT_GE(n, 1);
}
