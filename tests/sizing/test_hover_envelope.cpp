#include <gtest/gtest.h>

#include <cmath>

#include "core/airframe.hpp"
#include "sizing/hover_envelope.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::sizing;

// Paper: octahedron with rotating arms X2 in [0.67, 0.82]; the minimum when a
// vertex points up (4 of 6 motors carry the weight: X2 = 4/6).
TEST(HoverEnvelope, OctahedronX2RangeFromThePaper) {
  const Airframe af = load_airframe(test::geometry("oct_rot"));
  EnvelopeOptions opt;
  opt.progress = false;
  const HoverEnvelope env = hover_envelope(af, opt);
  EXPECT_NEAR(env.x2.min, 2.0 / 3.0, 0.003);
  EXPECT_NEAR(env.x2.max, 0.816, 0.005);
  EXPECT_NE(env.x2.source.find("grid:paper+sphere:2000"), std::string::npos) << env.x2.source;
  EXPECT_EQ(env.orientations, 181u * 181u + 2000u);
  EXPECT_EQ(env.infeasible, 0u);
  ASSERT_EQ(env.thrust_per_weight.size(), env.orientations);
  // Each distribution's largest thrust is 1 / (N X2) >= 1 / (N X2max).
  for (const auto& d : env.thrust_per_weight) {
    double mx = 0;
    for (double t : d) mx = std::max(mx, t);
    EXPECT_GE(mx, 1.0 / (6 * env.x2.max) - 1e-9);
    EXPECT_LE(mx, 1.0 / (6 * env.x2.min) + 1e-9);
  }
}

TEST(HoverEnvelope, GridOnlyWhenAsked) {
  const Airframe af = load_airframe(test::geometry("oct_rot"));
  EnvelopeOptions opt;
  opt.progress = false;
  opt.exact_worst_case = false;
  opt.paper_grid = false;
  opt.sphere_points = 500;
  EXPECT_EQ(x2_range(af, opt).source, "grid:sphere:500");
}

TEST(HoverEnvelope, SphereOnlyAgreesWithTheGrid) {
  const Airframe af = load_airframe(test::geometry("momav"));
  EnvelopeOptions opt;
  opt.progress = false;
  opt.paper_grid = false;
  opt.sphere_points = 3000;
  const X2Range r = x2_range(af, opt);
  EXPECT_NE(r.source.find("grid:sphere:3000"), std::string::npos) << r.source;
  EXPECT_NEAR(r.min, 2.0 / 3.0, 0.01);
  EXPECT_NEAR(r.max, 0.816, 0.01);
}
