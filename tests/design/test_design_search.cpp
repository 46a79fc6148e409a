// The design search: determinism over threads, the result re-checked by an
// independent dense sphere of hover solves, constraints and their bounds,
// symmetry; the sweep's reproduction of hex_fix against the NLopt search of
// the hand-written file.
#include <gtest/gtest.h>

#include <iomanip>

#include <cmath>

#include "analysis/efficiency.hpp"
#include "analysis/worst_case.hpp"
#include "analysis/worst_case_fast.hpp"
#include "core/hover_problem.hpp"
#include "core/orientation_grid.hpp"
#include "core/rotation.hpp"
#include "design/design_search.hpp"
#include "design/parameter_sweep.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

namespace momav::design {
using namespace momav::core;
using namespace momav::analysis;
namespace {

double dense_min_X2(const Airframe& af, HoverObjective obj, int n) {
  const WrenchMap map(af, WrenchMap::Options{false});
  const HoverProblem p(map, {}, obj);
  double best = 1e9;
  for (const auto& o : sphere_grid(n).points) best = std::min(best, metric_at(p, WorstMetric::X2, o.up_body));
  return best;
}

DesignOptions small(int threads) {
  DesignOptions o;
  o.arms = 5;
  o.evaluations = 300;
  o.starts = 3;
  o.seed = 7;
  o.threads = threads;
  o.progress = false;
  return o;
}

TEST(DesignSearch, SameResultOnOneAndTwoThreads) {
  const DesignResult a = run_design(small(1), Ranks::world());
  const DesignResult b = run_design(small(2), Ranks::world());
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.history, b.history);
  EXPECT_EQ(a.best.value, b.best.value);
  EXPECT_EQ(a.evaluations, long(a.history.size()));
  EXPECT_LE(a.evaluations, 300);
  // Never worse than the starting point (the family defaults).
  EXPECT_GE(a.best.value, a.start_value.value);
}

// Min-max with 2 starts: on one thread the starts run as they are, on two
// each candidate is spread over both threads (cooperative, design_search.hpp).
// The two ways of splitting must give the same search.
TEST(DesignSearch, MinmaxCooperativeCandidatesSameResultAsOneThread) {
  DesignOptions o = small(1);
  o.arms = 6;
  o.objective = HoverObjective::MinMax;
  o.evaluations = 40;
  o.starts = 0;  // 2 starts: fewer than 4 per worker on 2 threads
  o.seed = 4;
  const DesignResult a = run_design(o, Ranks::world());
  o.threads = 2;
  const DesignResult b = run_design(o, Ranks::world());
  EXPECT_EQ(a.starts, 2);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.history, b.history);
  EXPECT_EQ(a.best.value, b.best.value);
  EXPECT_EQ(a.worst.up_body, b.worst.up_body);
  EXPECT_EQ(a.worst.evaluations, b.worst.evaluations);
  EXPECT_GE(a.best.value, a.start_value.value);
}

TEST(DesignSearch, StartedFromCubFixKeepsAtLeastItsValue) {
  // Push-only, 8 fixed arms: from the family default (the tilted octagon,
  // which cannot hover everywhere) the search does not reach cub_fix
  // (docs/design.md); started from cub_fix it must return at least its value.
  const Airframe cub = load_airframe(test::geometry("cub_fix"));
  DesignOptions o = small(1);
  o.arms = 8;
  o.arm_type = ArmKind::Fixed;
  o.unidirectional = true;
  o.evaluations = 30;
  const FamilySpec spec = family_spec("fixed-free", 8);
  o.start = family_values_of(spec, cub, "--start");
  o.arm_length_m = o.start[spec.index("arm_length_m")];
  const DesignResult r = run_design(o, Ranks::world());
  FastWorstCaseOptions f;
  f.unidirectional = true;
  const double cub_value = fast_worst_case(cub, f).min;
  EXPECT_GT(cub_value, 0.2);  // cub_fix hovers push-only everywhere (dense sphere 0.2041, docs/design.md)
  EXPECT_NEAR(r.start_value.value, cub_value, 1e-9);
  EXPECT_GE(r.best.value, cub_value - 1e-9);
}

TEST(DesignSearch, PushOnlyScoreCountsWhereItCannotHover) {
  // Six push-only arms: the allocation is unique and odd in u (w(-u) = -w(u)),
  // so at most one of u and -u can hover: at least half the sphere cannot
  // (docs/design.md). The score is minus that share, below every airframe
  // that hovers everywhere (cub_fix: value 0.2041, share 0).
  DesignOptions o = small(1);
  o.arm_type = ArmKind::Fixed;
  o.unidirectional = true;
  o.arms = 6;
  const FamilySpec six = family_spec("fixed-free", 6);
  const CandidateValue oct = evaluate_candidate(six, family_values_of(six, load_airframe(test::geometry("oct_fix")), "t"), o);
  EXPECT_EQ(oct.value, 0.0);
  EXPECT_GE(oct.cannot_hover, 0.45);
  EXPECT_LE(oct.cannot_hover, 1.0);
  EXPECT_EQ(oct.score(), -oct.cannot_hover);
  o.arms = 8;
  const FamilySpec eight = family_spec("fixed-free", 8);
  const CandidateValue cub = evaluate_candidate(eight, family_values_of(eight, load_airframe(test::geometry("cub_fix")), "t"), o);
  EXPECT_GT(cub.value, 0.2);
  EXPECT_EQ(cub.cannot_hover, 0.0);
  EXPECT_EQ(cub.score(), cub.value);
}

TEST(DesignSearch, ResultRecheckedOnADenseSphere) {
  DesignOptions o = small(2);
  o.arms = 6;
  o.evaluations = 400;
  const DesignResult r = run_design(o, Ranks::world());
  const double dense = dense_min_X2(r.airframe, HoverObjective::LeastSquares, 20000);
  EXPECT_LE(r.best.value, dense + 1e-9);  // the worst case lies below every sample
  EXPECT_GT(r.best.value, dense - 2e-3);
  // It started at the octahedron (2/3); the fast worst case is good to a few
  // 1e-9 (the octahedron built from azimuths -120, -60 gives 2/3 - 3.5e-9).
  EXPECT_GE(r.best.value, 2.0 / 3.0 - 1e-8) << std::setprecision(17) << r.best.value;
}

TEST(DesignSearch, ConstraintsAndTheirBounds) {
  // Fejes Toth's bound is exact for 4, 6 and 12 points.
  EXPECT_NEAR(max_min_angle_deg(4), rad2deg(std::acos(-1.0 / 3.0)), 1e-9);
  EXPECT_NEAR(max_min_angle_deg(6), 90.0, 1e-9);
  EXPECT_NEAR(max_min_angle_deg(12), rad2deg(std::atan(2.0)), 1e-9);
  DesignOptions o = small(2);
  o.arms = 6;
  o.constraints.min_arm_angle_deg = 95;
  EXPECT_THROW(run_design(o, Ranks::world()), InputError);
  o.constraints.min_arm_angle_deg = 0;
  o.constraints.prop_radius_m = 0.75;  // needs 97.2 deg between arms of 1 m
  EXPECT_THROW(run_design(o, Ranks::world()), InputError);
  o.constraints.prop_radius_m = 0.6;   // needs 73.7 deg
  o.constraints.min_arm_angle_deg = 80;
  o.constraints.com_at_origin = true;
  const DesignResult r = run_design(o, Ranks::world());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& a : r.airframe.arms) mean += a.position_m;
  EXPECT_LT(mean.norm(), 1e-12);
  const Airframe raw = family_airframe_unchecked(r.spec, r.values);
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) {
      const auto &p = raw.arms[i].position_m, &q = raw.arms[j].position_m;
      EXPECT_GE(rad2deg(std::atan2(p.cross(q).norm(), p.dot(q))), 80 - 1e-9);
      EXPECT_GE((r.airframe.arms[i].position_m - r.airframe.arms[j].position_m).norm(), 1.2 - 1e-9);
    }
}

// Library errors name the option field; the CLI maps it to its flag (test_design_cli).
TEST(DesignSearch, BadOptionsNameTheOptionField) {
  auto field_of = [](const DesignOptions& o) {
    try {
      run_design(o, Ranks::world());
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "") << e.what();
      return e.field();
    }
    return std::string("(no error)");
  };
  DesignOptions o = small(2);
  o.evaluations = 5;
  EXPECT_EQ(field_of(o), "DesignOptions.evaluations");
  o = small(2);
  o.arm_length_m = -1;
  EXPECT_EQ(field_of(o), "DesignOptions.arm_length_m");
  o = small(2);
  o.constraints.min_arm_angle_deg = 95;  // above Fejes Toth's 90 degrees for 6 arms
  EXPECT_EQ(field_of(o), "DesignOptions.constraints.min_arm_angle_deg");
  o = small(2);
  o.constraints.prop_radius_m = -0.1;
  EXPECT_EQ(field_of(o), "DesignOptions.constraints.prop_radius_m");
  o = small(2);
  o.start = {1.0, 2.0};
  EXPECT_EQ(field_of(o), "DesignOptions.start");
  o = small(2);
  o.family = "triangle";
  EXPECT_EQ(field_of(o), "DesignOptions.family");
}

TEST(DesignSearch, CentralSymmetryAndFixedArms) {
  DesignOptions o = small(2);
  o.arms = 8;
  o.arm_type = ArmKind::Fixed;
  o.family_options.symmetry = Symmetry::Central;
  const DesignResult r = run_design(o, Ranks::world());
  for (int k = 0; k < 4; ++k)
    EXPECT_LT((r.airframe.arms[k].position_m + r.airframe.arms[k + 4].position_m).norm(), 1e-12);
  EXPECT_GT(r.best.value, 0.0);
  o.family = "rotating-ring";  // a rotating family for fixed arms
  EXPECT_THROW(run_design(o, Ranks::world()), InputError);
}

TEST(Sweep, TiltedPolygonReproducesHexFix) {
  const FamilySpec s = family_spec("tilted-polygon", 6);
  const SweepResult r = run_sweep(s, {parse_parameter_range("tilt_deg=30:30:1")}, {}, Ranks::world());
  ASSERT_EQ(r.rows.size(), 1u);
  ASSERT_TRUE(r.rows[0].result.valid);
  const Airframe hex = load_airframe(test::geometry("hex_fix"));
  WorstCaseOptions w;  // the NLopt search over the hand-written file
  w.seed_grid = "paper:4";
  w.metric = WorstMetric::X2;
  EXPECT_NEAR(r.rows[0].result.X2_min.min, find_worst_case(hex, w).min, 1e-6);
  w.metric = WorstMetric::X1;
  EXPECT_NEAR(r.rows[0].result.X1_min.min, find_worst_case(hex, w).min, 1e-6);
  // Best values against the paper-grid map maxima (docs/efficiency.md: 1.000 and 0.866).
  const EfficiencySummary e = summarize(compute_efficiency(hex, make_grid("paper"), {}));
  EXPECT_GE(r.rows[0].result.X1_max, e.X1.max - 1e-9);
  EXPECT_NEAR(r.rows[0].result.X1_max, e.X1.max, 1e-3);
  EXPECT_GE(r.rows[0].result.X2_max, e.X2.max - 1e-9);
  EXPECT_NEAR(r.rows[0].result.X2_max, e.X2.max, 1e-3);
}

TEST(Sweep, TwoParametersAndInvalidPoints) {
  const FamilySpec s = family_spec("tilted-polygon", 6);
  const SweepResult r = run_sweep(
      s, {parse_parameter_range("tilt_deg=0:40:20"), parse_parameter_range("dihedral_deg=0:10:10")}, {}, Ranks::world());
  ASSERT_EQ(r.rows.size(), 6u);
  EXPECT_FALSE(r.rows[0].result.valid);  // tilt 0, no dihedral: every thrust vertical
  EXPECT_TRUE(r.rows[4].result.valid);
  EXPECT_EQ(r.rows[4].values, (std::vector<double>{40, 0}));
  EXPECT_THROW(parse_parameter_range("tilt_deg=40:0:10"), InputError);
  EXPECT_THROW(parse_parameter_range("tilt_deg=0:40:0"), InputError);
  EXPECT_THROW(parse_parameter_range("tilt_deg=0:40:-1"), InputError);
  EXPECT_THROW(parse_parameter_range("tilt_deg=a:40:1"), InputError);
  EXPECT_THROW(run_sweep(s, {parse_parameter_range("nope=0:1:1")}, {}, Ranks::world()), InputError);
  EXPECT_EQ(parse_parameter_range("x=0:1:0.25").values().size(), 5u);
}

}  // namespace
}  // namespace momav::design
