// Worst orientation search against closed forms (exact octahedron, hexagon),
// the paper grid, and an independent dense sampling of the sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "analysis/efficiency.hpp"
#include "analysis/worst_case.hpp"
#include "core/rotation.hpp"
#include "sanitizer_sizes.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::analysis;
namespace {

// Regular octahedron with rotating arms exactly at the vertices (+-e_x, +-e_y,
// +-e_z turned by a generic rotation so nothing lines up with a grid).
Airframe exact_octahedron() {
  Airframe af;
  af.name = "exact_oct";
  const Eigen::Matrix3d R = rotation_zyx(deg2rad(17), deg2rad(-23), deg2rad(41));
  for (int k = 0; k < 6; ++k) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d(k / 2) = k % 2 ? -1.0 : 1.0;
    d = R * d;
    Arm a;
    a.kind = ArmKind::Rotating;
    a.position_m = 0.2 * d;
    a.rotation_axis = d;
    const Eigen::Vector3d helper = std::abs(d.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    a.thrust_at_zero = d.cross(helper).normalized();
    af.arms.push_back(a);
  }
  validate_airframe(af);
  return af;
}

WorstCaseResult worst(const Airframe& af, WorstMetric m, const std::string& seed = "paper:10") {
  WorstCaseOptions o;
  o.metric = m;
  o.seed_grid = seed;
  return find_worst_case(af, o);
}

TEST(WorstCase, ExactOctahedronClosedForms) {
  const Airframe af = exact_octahedron();
  const WorstCaseResult x2 = worst(af, WorstMetric::X2);
  const WorstCaseResult x1 = worst(af, WorstMetric::X1);
  EXPECT_NEAR(x2.min, 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(x1.min, std::sqrt(2.0 / 3.0), 1e-6);
  // X2 is minimal with two opposite vertices vertical, X1 with two opposite faces.
  double best_vertex = 0, best_face = 0;
  const Eigen::Matrix3d R = rotation_zyx(deg2rad(17), deg2rad(-23), deg2rad(41));
  for (int k = 0; k < 3; ++k) best_vertex = std::max(best_vertex, std::abs(x2.up_body.dot(R.col(k))));
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) {
      const Eigen::Vector3d face = (R * Eigen::Vector3d(sx, sy, 1)).normalized();
      best_face = std::max(best_face, std::abs(x1.up_body.dot(face)));
    }
  // X2 is flat to within 1e-6 over a few degrees around the vertex: only the
  // neighbourhood is asserted.
  EXPECT_GT(best_vertex, std::cos(deg2rad(5)));
  EXPECT_GT(best_face, 1 - 1e-6);
  EXPECT_GT(x2.evaluations, 1000);
}

TEST(WorstCase, HexagonClosedForms) {
  const Airframe af = load_airframe(test::geometry("hex_rot"));
  EXPECT_NEAR(worst(af, WorstMetric::X1).min, 0.75, 1e-6);
  EXPECT_NEAR(worst(af, WorstMetric::X2).min, 0.5, 1e-6);
}

TEST(WorstCase, NeverAbovePaperGridAndNoLowerPointOnADenseSphere) {
  const OrientationGrid paper = make_grid("paper");
  const OrientationGrid dense = make_grid("sphere:20000");
  EfficiencyOptions eo;
  eo.progress = false;
  for (const char* name : {"tet_rot", "oct_rot", "cub_rot", "hex_rot", "sqr_rot", "oct_fix", "cub_fix", "odar_fix",
                           "o7p_fix", "hex_fix"}) {
    const Airframe af = load_airframe(test::geometry(name));
    const EfficiencySummary grid = summarize(compute_efficiency(af, paper, eo));
    const WorstCaseResult x1 = worst(af, WorstMetric::X1, "paper");
    const WorstCaseResult x2 = worst(af, WorstMetric::X2, "paper");
    EXPECT_LE(x1.min, grid.X1.min + 1e-12) << name;
    EXPECT_LE(x2.min, grid.X2.min + 1e-12) << name;
    // Independent check: a dense uniform sample of gravity directions finds nothing lower.
    const EfficiencySummary d = summarize(compute_efficiency(af, dense, eo));
    EXPECT_LE(x1.min, d.X1.min + 1e-9) << name;
    EXPECT_LE(x2.min, d.X2.min + 1e-9) << name;
    // And the reported point really has that value.
    const WrenchMap map(af, {});
    const HoverProblem prob(map);
    EXPECT_NEAR(metric_at(prob, WorstMetric::X2, x2.up_body), x2.min, 1e-12) << name;
    double roll = deg2rad(x2.roll_deg), pitch = deg2rad(x2.pitch_deg);
    EXPECT_LE((up_in_body(roll, pitch) - x2.up_body).norm(), 1e-9) << name;
  }
}

TEST(WorstCase, OctRotRoundedVectorsLieSlightlyBelowTheExactValues) {
  const Airframe af = load_airframe(test::geometry("oct_rot"));
  const double x2 = worst(af, WorstMetric::X2).min, x1 = worst(af, WorstMetric::X1).min;
  EXPECT_LT(x2, 2.0 / 3.0);
  EXPECT_GT(x2, 2.0 / 3.0 - 1e-3);
  EXPECT_LT(x1, std::sqrt(2.0 / 3.0));
  EXPECT_GT(x1, std::sqrt(2.0 / 3.0) - 1e-3);
}

TEST(WorstCase, MinMaxObjectiveNeverLowersTheWorstX2) {
  // Under the sanitizers (sanitizer_sizes.hpp) hex_rot only.
  for (const char* name : test::sized<std::vector<const char*>>({"hex_rot", "oct_rot"}, {"hex_rot"})) {
    const Airframe af = load_airframe(test::geometry(name));
    WorstCaseOptions o;
    o.seed_grid = "paper:10";
    o.direct_evaluations = 600;
    o.polish_starts = 3;
    o.objective = HoverObjective::MinMax;
    const WorstCaseResult mm = find_worst_case(af, o);
    EXPECT_GE(mm.min, worst(af, WorstMetric::X2).min - 1e-9) << name;
  }
}

TEST(WorstCaseCli, JsonContract) {
  const auto r = test::run_momav("-q worst-case hex_rot --metric X2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"metric", "min", "roll_deg", "pitch_deg", "gravity_body", "evaluations"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["metric"], "X2");
  EXPECT_NEAR(j["min"].get<double>(), 0.5, 1e-6);
  const auto g = j["gravity_body"];
  EXPECT_NEAR(std::hypot(g[0].get<double>(), g[1].get<double>(), g[2].get<double>()), 1.0, 1e-9);
  EXPECT_EQ(test::run_momav("-q worst-case hex_rot --metric X3").status, 2);
  EXPECT_EQ(test::run_momav("-q worst-case no_such_geometry --metric X1").status, 2);
}

}  // namespace
}  // namespace momav
