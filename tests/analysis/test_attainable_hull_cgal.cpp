// CGAL's exact convex hull of the thrust-box corners against the exact facet
// enumeration of attainable_set.cpp: two independent constructions of the
// same zonotope must give the same facets and the same control margins.
#include <gtest/gtest.h>

#include "analysis/attainable_hull_cgal.hpp"
#include "analysis/attainable_set.hpp"
#include "core/airframe.hpp"
#include "core/orientation_grid.hpp"
#include <nlohmann/json.hpp>

#include "sanitizer_sizes.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::analysis;
using Vec6 = Eigen::Matrix<double, 6, 1>;

TEST(AttainableHullCgal, UnitCubeHasTwelveFacets) {
  // The 6-cube [-1,1]^6: 64 vertices, 12 facets x_i = +-1.
  std::vector<Vec6> pts;
  for (unsigned m = 0; m < 64; ++m) {
    Vec6 p;
    for (int i = 0; i < 6; ++i) p(i) = (m >> i) & 1u ? 1.0 : -1.0;
    pts.push_back(p);
  }
  const HullFacets h = cgal_hull_6d(pts);
  ASSERT_EQ(h.b.size(), 12u);
  for (std::size_t k = 0; k < h.b.size(); ++k) {
    EXPECT_NEAR(h.b[k], 1.0, 1e-12);
    EXPECT_NEAR(h.normal[k].cwiseAbs().maxCoeff(), 1.0, 1e-12);
  }
  EXPECT_NEAR(hull_force_margin(h, Vec6::Zero()), 1.0, 1e-12);
}

TEST(AttainableHullCgal, SameFacetsAndMarginsAsTheExactEnumeration) {
  // Under the sanitizers (sanitizer_sizes.hpp) only oct_fix: cub_fix's hull of 256 corners is ~90% of
  // this test's time (11 CPU-s of a Release build), 20-60x that under ASan + UBSan.
  const std::vector<const char*> names = test::sized<std::vector<const char*>>({"oct_fix", "cub_fix"}, {"oct_fix"});
  for (const char* name : names) {
    const Airframe af = load_airframe(test::geometry(name));
    const WrenchMap map(af, WrenchMap::Options{false});
    HoverLimits lim;
    lim.max_thrust = ArmVector::Constant(af.arm_count(), 0.6);
    const HullFacets h = cgal_zonotope_hull(map, lim);
    const AttainableSet set = compute_attainable_set(map, lim);
    ASSERT_TRUE(set.exact);
    // The enumeration may keep a few redundant supporting planes (5 generators
    // that are dependent up to rounding: cub_fix gives 30 planes, of which
    // CGAL's exact hull finds 24 facets); redundant supporting planes cannot
    // lower a margin, so the margins must agree exactly.
    EXPECT_GE(set.b.size(), h.b.size()) << name;
    if (std::string(name) == "oct_fix") {
      EXPECT_EQ(h.b.size(), 12u);  // a parallelotope: 6 generators, 12 facets
      EXPECT_EQ(set.b.size(), 12u);
    }
    // Every CGAL facet is one of the enumerated facets.
    for (std::size_t k = 0; k < h.b.size(); ++k) {
      bool found = false;
      for (std::size_t j = 0; j < set.b.size() && !found; ++j)
        found = (set.normal[j] - h.normal[k]).norm() < 1e-7 && std::abs(set.b[j] - h.b[k]) < 1e-7;
      EXPECT_TRUE(found) << name << " facet " << k;
    }
    const MarginEvaluator ev(set, 1.0);
    for (const auto& o : make_grid("sphere:20").points) {
      const Vec6 p = (Vec6() << 0.5 * o.up_body, 0, 0, 0).finished();
      const ControlMargins m = ev.evaluate(p, false);
      const double cg = hull_force_margin(h, p);
      if (m.inside) {
        EXPECT_NEAR(cg, m.force, 1e-7) << name;
      } else {
        EXPECT_LT(cg, 1e-9) << name;
      }
    }
  }
}

TEST(AttainableHullCgal, FeasibilityWithTheCgalHullGivesTheSameMargins) {
  // Under the sanitizers oct_fix (64 corners instead of 256) on a coarser grid.
  const std::string af = test::sized<std::string>("cub_fix", "oct_fix");
  const std::string common = " --mass 1 --max-thrust 6 --grid " + test::sized<std::string>("sphere:40", "sphere:10") +
                             " --json --no-csv";
  const auto a = test::run_momav("-q feasibility " + af + common);
  const auto b = test::run_momav("-q feasibility " + af + " --hull cgal" + common);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_NEAR(ja["min_force_margin_N"].get<double>(), jb["min_force_margin_N"].get<double>(), 1e-7);
  EXPECT_NEAR(ja["min_torque_margin_Nm"].get<double>(), jb["min_torque_margin_Nm"].get<double>(), 1e-7);
  // Rotating arms have disks, not a box: a clear bad-input error.
  const auto r = test::run_momav("-q feasibility oct_rot --hull cgal" + common);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--hull cgal"), std::string::npos) << r.err;
}
