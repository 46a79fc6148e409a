// Set-point files found by fuzz_setpoint_csv: values whose conversion
// overflowed (roll_deg = 1e308 became an infinite angle and a NaN orientation
// set-point) and rows so close in time that the velocity is infinite are
// InputErrors naming the row; every accepted file gives finite set-points.
#include <gtest/gtest.h>

#include "flight/setpoint_source.hpp"
#include "fuzz_regressions.hpp"

using namespace momav;
using namespace momav::flight;

namespace {
std::string field_of(const std::string& text) {
  try {
    SetpointFile::from_text(text, "sp.csv");
  } catch (const InputError& e) {
    return e.field();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}
}  // namespace

TEST(SetpointCsvMalformedInput, HugeAnglesAndPositionsAreRejected) {
  EXPECT_EQ(field_of("0,0,0,1,0,0,0\n2,1,0,1,1e308,0,90\n"), "row 2");
  EXPECT_EQ(field_of("0,0,0,1,0,-2e6,0\n"), "row 1");
  EXPECT_EQ(field_of("0,1e300,0,1,0,0,0\n"), "row 1");
}

TEST(SetpointCsvMalformedInput, RowsCloserThanAMicrosecondAreRejected) {
  EXPECT_EQ(field_of("0,0,0,1,0,0,0\n1e-300,1,0,1,0,0,0\n"), "row 2");
}

TEST(SetpointCsvMalformedInput, LargeButSaneValuesGiveFiniteSetpoints) {
  const SetpointFile f =
      SetpointFile::from_text("0,-1e6,0,0,-1e6,0,0\n1e-6,1e6,0,0,1e6,90,720\n", "sp.csv");
  for (double t : {0.0, 0.5e-6, 1e-6}) {
    const Setpoint s = f.at(t);
    EXPECT_TRUE(s.position_m.allFinite() && s.velocity_m_s.allFinite() && s.angular_velocity_rad_s.allFinite());
    EXPECT_NEAR(s.orientation.norm(), 1.0, 1e-12);
  }
  EXPECT_NEAR(f.at(0.5e-6).velocity_m_s.x(), 2e6 / 1e-6, 1.0);
}

TEST(SetpointCsvMalformedInput, KeptFuzzInputsAreRejectedCleanly) {
  const int n = momav::test::expect_findings_fixed(
      "setpoint_csv", [](const std::string& t) { SetpointFile::from_text(t, "finding.csv"); });
  EXPECT_GE(n, 1);
}
