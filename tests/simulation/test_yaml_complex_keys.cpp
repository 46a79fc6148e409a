// A YAML key that is not a plain scalar (`? [a]: 1`, `? {a: b}: 1`) in any
// section an airframe or config file has: fuzz_allocator_settings found that
// `allocator:` let yaml-cpp's TypedBadConversion escape (exit 1, not the
// input error of exit 2); `flight.setpoint_relaxation:` and `ground_contact:`
// had the same line. Every YAML reader of the flight side must give an
// InputError naming the file (docs/reliability.md).
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "core/airframe.hpp"
#include "flight/allocation/allocator_settings.hpp"
#include "flight/pose_controller.hpp"
#include "flight/operator/remote_config.hpp"
#include "flight/setpoint_relaxation.hpp"
#include "fuzz_regressions.hpp"
#include "hardware/hardware_config.hpp"
#include "io/errors.hpp"
#include "plant/ground_contact.hpp"
#include "plant/mocap_model.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
namespace {

using Parser = std::function<void(const std::string&)>;

// Each parser on a document with a complex key inside `prefix` (a section
// opener ending in a mapping at two spaces' indent, or "" for the top level).
void expect_rejected(const char* what, const Parser& parse, const std::string& prefix) {
  for (const std::string key : {"? [a, b]\n", "? {a: b}\n"}) {
    const std::string indent = prefix.empty() ? "" : "  ";
    const std::string text = prefix + indent + key + indent + ": 1\n";
    SCOPED_TRACE(std::string(what) + ":\n" + text);
    try {
      parse(text);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "f.yaml");
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what();
    }
  }
}

TEST(YamlComplexKeyMalformedInput, EverySectionRejectsANonScalarKeyAsInputError) {
  expect_rejected("allocator", [](const std::string& t) { parse_allocator_settings(t, "f.yaml"); }, "allocator:\n");
  expect_rejected("setpoint_relaxation",
                  [](const std::string& t) { parse_setpoint_relaxation_config(t, "f.yaml"); },
                  "flight:\n setpoint_relaxation:\n ");
  expect_rejected("ground_contact", [](const std::string& t) { plant::parse_ground_contact(t, "f.yaml"); },
                  "ground_contact:\n");
  expect_rejected("pose_controller", [](const std::string& t) { parse_pose_controller_gains(t, "f.yaml"); },
                  "pose_controller:\n");
  expect_rejected("airframe top level", [](const std::string& t) { parse_airframe(t, "f.yaml"); }, "");
  expect_rejected("remote config", [](const std::string& t) { parse_remote_config(t, "f.yaml"); }, "");
  expect_rejected("mocap file", [](const std::string& t) { plant::parse_mocap_yaml(t, "f.yaml"); }, "");
  expect_rejected("hardware file", [](const std::string& t) { hw::parse_hardware_config(t, "f.yaml"); }, "");
}

TEST(YamlComplexKeyMalformedInput, TheAllocatorFindingNamesTheSection) {
  try {
    parse_allocator_settings("allocator:\n  ? [uw]\n  : 1\n", "f.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "allocator");
  }
  // A plain key of the same value still reads.
  EXPECT_EQ(parse_allocator_settings("allocator:\n  ? uw\n  : 2\n", "f.yaml").uw, 2.0);
}

TEST(YamlComplexKeyMalformedInput, KeptFuzzInputsAreRejectedCleanly) {
  const int n = test::expect_findings_fixed(
      "allocator_settings", [](const std::string& t) { parse_allocator_settings(t, "finding.yaml"); });
  EXPECT_GE(n, 1);
}

// `flight:` has one section; a misspelt one used to mean the defaults silently.
TEST(YamlComplexKeyMalformedInput, MisspeltFlightSectionIsAnError) {
  try {
    parse_setpoint_relaxation_config("flight:\n  setpoint_relaxaton: {thrust_reserve: 0.3}\n", "f.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "flight.setpoint_relaxaton");
  }
  EXPECT_DOUBLE_EQ(
      parse_setpoint_relaxation_config("flight:\n  setpoint_relaxation: {thrust_reserve: 0.3}\n", "f.yaml").thrust_reserve,
      0.3);
}

}  // namespace
}  // namespace momav
