// Parametric families against the paper's hand-written files (hex_fix,
// hex_rot, oct_rot, sqr_rot), the file format round trip, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "analysis/worst_case_fast.hpp"
#include "core/airframe.hpp"
#include "core/airframe_file.hpp"
#include "design/airframe_family.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

namespace momav::design {
using namespace momav::core;
using namespace momav::analysis;
namespace {

Airframe point(const std::string& family, int arms, const std::map<std::string, double>& p = {},
               FamilyOptions o = {}) {
  const FamilySpec s = family_spec(family, arms, o);
  return build_family_airframe(s, family_values(s, p));
}

// Same arm directions (positions up to scale) and thrust geometry.
void expect_same_arms(const Airframe& a, const Airframe& b, double tol) {
  ASSERT_EQ(a.arm_count(), b.arm_count());
  for (int i = 0; i < a.arm_count(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_LT((a.arms[i].position_m.normalized() - b.arms[i].position_m.normalized()).norm(), tol);
    ASSERT_EQ(a.arms[i].kind, b.arms[i].kind);
    if (a.arms[i].kind == ArmKind::Fixed)
      EXPECT_LT((a.arms[i].thrust_direction - b.arms[i].thrust_direction).norm(), tol);
    else  // the same rotation axis up to sign
      EXPECT_GT(std::abs(a.arms[i].rotation_axis.dot(b.arms[i].rotation_axis)), 1 - tol);
  }
}

TEST(AirframeFamily, TiltedPolygonSixThirtyIsHexFix) {
  expect_same_arms(point("tilted-polygon", 6, {{"tilt_deg", 30}}), load_airframe(test::geometry("hex_fix")), 1e-9);
}

TEST(AirframeFamily, RotatingPolygonIsHexRotAndRingIsOctRot) {
  expect_same_arms(point("rotating-polygon", 6), load_airframe(test::geometry("hex_rot")), 1e-9);
  // oct_rot's file has four-digit vectors.
  expect_same_arms(point("rotating-ring", 6), load_airframe(test::geometry("oct_rot")), 5e-4);
  // The default ring is the exact octahedron: worst least-squares X2 = 2/3, X1 = sqrt(2/3).
  const Airframe oct = point("rotating-ring", 6);
  EXPECT_NEAR(fast_worst_case(oct, {}).min, 2.0 / 3.0, 1e-12);
  FastWorstCaseOptions x1;
  x1.metric = WorstMetric::X1;
  EXPECT_NEAR(fast_worst_case(oct, x1).min, std::sqrt(2.0 / 3.0), 1e-9);
}

TEST(AirframeFamily, FreeFamiliesDefaultsAndCentralSymmetry) {
  // rotating-free defaults to the octahedron ring.
  expect_same_arms(point("rotating-free", 6), point("rotating-ring", 6), 1e-12);
  FamilyOptions c;
  c.symmetry = Symmetry::Central;
  const FamilySpec s = family_spec("rotating-free", 8, c);
  EXPECT_EQ(s.index("az3_deg") >= 0, true);
  EXPECT_EQ(s.index("az4_deg"), -1);  // only the first half has parameters
  const Airframe af = build_family_airframe(s, family_values(s, {{"az1_deg", 70}, {"el2_deg", 10}}));
  for (int k = 0; k < 4; ++k) {
    EXPECT_LT((af.arms[k].position_m + af.arms[k + 4].position_m).norm(), 1e-12);
    EXPECT_LT((af.arms[k].rotation_axis + af.arms[k + 4].rotation_axis).norm(), 1e-12);
  }
  // Independent axes: the axis is its own parameter.
  FamilyOptions ia;
  ia.independent_axes = true;
  const Airframe t = point("rotating-free", 6, {{"axis_az0_deg", 0}, {"axis_el0_deg", 90}}, ia);
  EXPECT_LT((t.arms[0].rotation_axis - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  EXPECT_GT(t.arms[0].position_m.z(), 0.5);
}

TEST(AirframeFamily, YamlRoundTrip) {
  for (const std::string& f : family_names()) {
    SCOPED_TRACE(f);
    const Airframe a = point(f, 7, {{"arm_length_m", 0.3}});
    const Airframe b = parse_airframe(airframe_yaml(a, "test\nsecond line"), f + ".yaml");
    ASSERT_EQ(a.arm_count(), b.arm_count());
    for (int i = 0; i < a.arm_count(); ++i) {
      EXPECT_LT((a.arms[i].position_m - b.arms[i].position_m).norm(), 1e-11);
      EXPECT_NEAR(a.arms[i].position_m.norm(), 0.3, 1e-12);
      EXPECT_LT((a.arms[i].basis(0) - b.arms[i].basis(0)).norm(), 1e-11);
      if (a.arms[i].dof() == 2) {
        EXPECT_LT((a.arms[i].basis(1) - b.arms[i].basis(1)).norm(), 1e-11);
      }
    }
  }
}

TEST(AirframeFamily, FreeFamilyPointOfAFileRebuildsIt) {
  // momav design --start FILE: the free family's point of a file is that file.
  for (auto [name, family, arms] : {std::tuple{"cub_fix", "fixed-free", 8}, std::tuple{"oct_rot", "rotating-free", 6},
                                    std::tuple{"six_minmax_rot", "rotating-free", 6}}) {
    SCOPED_TRACE(name);
    const Airframe file = load_airframe(test::geometry(name));
    const FamilySpec s = family_spec(family, arms);
    const std::vector<double> v = family_values_of(s, file, "--start");
    EXPECT_NEAR(v[s.index("arm_length_m")], file.arms[0].position_m.norm(), 1e-12);
    const Airframe back = build_family_airframe(s, v);
    expect_same_arms(back, file, 1e-9);
    for (int i = 0; i < arms; ++i) EXPECT_NEAR(back.arms[i].position_m.norm(), file.arms[i].position_m.norm(), 1e-9);
  }
  // Not a point of the family: other arm count, other arm type, a symmetry option.
  const Airframe hex_rot = load_airframe(test::geometry("hex_rot"));
  EXPECT_THROW(family_values_of(family_spec("fixed-free", 6), hex_rot, "--start"), InputError);
  EXPECT_THROW(family_values_of(family_spec("rotating-free", 8), hex_rot, "--start"), InputError);
  EXPECT_THROW(family_values_of(family_spec("rotating-ring", 6), hex_rot, "--start"), InputError);
}

TEST(AirframeFamily, BadInput) {
  EXPECT_THROW(family_spec("triangle", 6), InputError);
  EXPECT_THROW(family_spec("rotating-ring", 3), InputError);
  EXPECT_THROW(family_spec("rotating-ring", 13), InputError);
  FamilyOptions c;
  c.symmetry = Symmetry::Central;
  EXPECT_THROW(family_spec("rotating-free", 7, c), InputError);
  EXPECT_THROW(family_spec("rotating-ring", 6, c), InputError);
  const FamilySpec s = family_spec("tilted-polygon", 6);
  EXPECT_THROW(family_values(s, {{"tilt", 30}}), InputError);
  // No tilt: every thrust vertical, not fully actuated.
  EXPECT_THROW(build_family_airframe(s, family_values(s, {{"tilt_deg", 0}})), InputError);
}

// The search starts its first local search from the family default, clamped
// into the search box: every default must lie inside its range (the free
// families' polygon azimuths 360 k / N once ran to 360 (N-1)/N, outside
// [-180, 180]). The default airframe is still the regular polygon: arm k at
// azimuth 2 pi k / N in the horizontal projection.
TEST(AirframeFamily, EveryDefaultLiesInsideItsSearchRangeAndIsThePolygon) {
  for (const std::string& family : family_names())
    for (int arms = 4; arms <= kMaxArms; ++arms)
      for (int variant = 0; variant < 3; ++variant) {
        const bool free = family == "rotating-free" || family == "fixed-free";
        const bool rotating = family.rfind("rotating", 0) == 0;
        FamilyOptions o;
        if (variant == 1) {
          if (!rotating) continue;
          o.independent_axes = true;
        }
        if (variant == 2) {
          if (!free || arms % 2) continue;
          o.symmetry = Symmetry::Central;
        }
        SCOPED_TRACE(family + " " + std::to_string(arms) + " arms, variant " + std::to_string(variant));
        const FamilySpec s = family_spec(family, arms, o);
        for (const FamilyParameter& p : s.parameters) {
          EXPECT_GE(p.default_value, p.lo) << p.name;
          EXPECT_LE(p.default_value, p.hi) << p.name;
        }
        if (!free) continue;
        const Airframe af = family_airframe_unchecked(s, s.defaults());
        for (int k = 0; k < arms; ++k) {
          const double a = 2 * M_PI * k / arms;
          const Eigen::Vector3d d = af.arms[k].position_m;
          const double h = std::hypot(d.x(), d.y());
          ASSERT_GT(h, 0.1);
          EXPECT_NEAR(d.x() / h, std::cos(a), 1e-12) << k;
          EXPECT_NEAR(d.y() / h, std::sin(a), 1e-12) << k;
        }
      }
}

}  // namespace
}  // namespace momav::design
