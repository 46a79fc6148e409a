// Feasibility maps and control margins. Margins are checked against an
// independent method: ray shooting from the hover point, each ray length
// found by bisection on the allocation's feasibility (a different computation
// from the attainable-set facets).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "analysis/attainable_set.hpp"
#include "analysis/feasibility.hpp"
#include "core/hover_dual_newton.hpp"
#include "core/rotation.hpp"
#include "core/orientation_grid.hpp"
#include "sanitizer_sizes.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::analysis;
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

// Largest s with p + s (d, 0) (force) or p + s (0, d) (torque) allocatable.
double ray(const WrenchMap& map, const HoverLimits& lim, const Vec6& p, const Eigen::Vector3d& d, bool force) {
  Vec6 dir = Vec6::Zero();
  (force ? dir.head<3>() : dir.tail<3>()) = d.normalized();
  double lo = 0, hi = 10;
  for (int k = 0; k < 50; ++k) {
    const double s = 0.5 * (lo + hi);
    const HoverResult r = solve_hover_dual_newton(map, lim, p + s * dir);
    (r.ok() ? lo : hi) = s;
  }
  return lo;
}

double ray_min(const WrenchMap& map, const HoverLimits& lim, const Vec6& p, bool force, int n) {
  double m = INFINITY;
  for (const auto& o : make_grid("sphere:" + std::to_string(n)).points) m = std::min(m, ray(map, lim, p, o.up_body, force));
  return m;
}

TEST(AttainableSet, ZonotopeMarginsEqualRayShootingForFixedArms) {
  for (const char* name : {"cub_fix", "odar_fix", "hex_fix"}) {
    const Airframe af = load_airframe(test::geometry(name));
    const WrenchMap map(af, {});
    HoverLimits lim;
    lim.unidirectional = std::string(name) == "cub_fix";
    lim.max_thrust = ArmVector::Constant(af.arm_count(), 0.6);
    const AttainableSet set = compute_attainable_set(map, lim);
    ASSERT_TRUE(set.exact);
    const MarginEvaluator ev(set, 1.0);
    int checked = 0;
    // Under the sanitizers (sanitizer_sizes.hpp) fewer hover points, each with the same 2 x 400 rays.
    for (const auto& o : make_grid(test::sized<std::string>("sphere:12", "sphere:3")).points) {
      const Vec6 p = (Vec6() << o.up_body, 0, 0, 0).finished();
      if (!solve_hover_dual_newton(map, lim, p).ok()) continue;
      const ControlMargins m = ev.evaluate(p);
      ASSERT_TRUE(m.inside);
      // Exact polytope: inner = outer, and no ray is shorter than the margin.
      EXPECT_NEAR(m.force, m.force_outer, 1e-9);
      const double rf = ray_min(map, lim, p, true, 400), rt = ray_min(map, lim, p, false, 400);
      EXPECT_GE(rf, m.force - 1e-7) << name;
      EXPECT_GE(rt, m.torque - 1e-7) << name;
      // Sampled rays approach the worst direction from above.
      EXPECT_LE(rf, m.force + 0.1 * (m.force + 0.05)) << name;
      EXPECT_LE(rt, m.torque + 0.1 * (m.torque + 0.05)) << name;
      ++checked;
    }
    EXPECT_GT(checked, 0) << name;
  }
}

TEST(AttainableSet, RotatingArmsInnerMarginIsConservativeWithinTheStatedBound) {
  const Airframe af = load_airframe(test::geometry("hex_rot"));
  const WrenchMap map(af, {});
  HoverLimits lim;
  lim.max_thrust = ArmVector::Constant(6, 0.4);
  const AttainableSet set = compute_attainable_set(map, lim);
  EXPECT_FALSE(set.exact);
  EXPECT_NEAR(set.shrink, std::cos(kPi / 16), 1e-12);
  const MarginEvaluator ev(set, 1.0);
  int checked = 0;
  // Under the sanitizers fewer hover points, each with the same 300 rays.
  for (const auto& o : make_grid(test::sized<std::string>("sphere:6", "sphere:2")).points) {
    const Vec6 p = (Vec6() << o.up_body, 0, 0, 0).finished();
    if (!solve_hover_dual_newton(map, lim, p).ok()) continue;
    ++checked;
    const ControlMargins m = ev.evaluate(p);
    const double rf = ray_min(map, lim, p, true, 300);
    EXPECT_LE(m.force, rf + 1e-7);  // inner polytope: conservative
    EXPECT_LE(m.force, m.force_outer + 1e-12);
    // A priori bound: true >= margin >= k true - (1 - k)|p|; rf >= true.
    EXPECT_GE(m.force, set.shrink * rf - (1 - set.shrink) * 1.0 - 0.02);
  }
  EXPECT_GT(checked, 0);
}

TEST(Feasibility, MapCountsAndFailuresNeverFeasible) {
  FeasibilityMap map;
  map.grid = make_grid("paper:90");
  map.points.resize(map.grid.points.size());
  for (std::size_t k = 0; k < map.points.size(); ++k) {
    map.points[k].status = k % 3 == 0 ? HoverStatus::Optimal : k % 3 == 1 ? HoverStatus::Infeasible
                                                                          : HoverStatus::SolverFailed;
    map.points[k].force_margin_N = 1.0 + double(k);
  }
  const FeasibilitySummary s = summarize(map);
  EXPECT_EQ(s.feasible + s.infeasible + s.failed, s.orientations);
  EXPECT_EQ(s.failed, map.points.size() / 3);
  EXPECT_FALSE(s.all_feasible());
  EXPECT_DOUBLE_EQ(s.min_force_margin_N, 1.0);
}

TEST(Feasibility, HexRotSizedByTheClosedFormWorstCase) {
  // hex_rot: worst least-squares X2 = 0.5, i.e. the largest motor carries
  // 1/3 of the weight. Limit just above: feasible everywhere (least squares
  // suffices); just above 1/4 of the weight (min-max thrusts on this grid are
  // 1/4 at many orientations and 0.2597 or 0.2887 at others, so no
  // orientation sits on the boundary): infeasible somewhere.
  const Airframe af = load_airframe(test::geometry("hex_rot"));
  FeasibilityOptions o;
  o.mass_kg = 1;
  o.progress = false;
  o.margins = false;
  const double w = af.gravity_m_s2;
  o.max_thrust_N = w / 3 * 1.001;
  const OrientationGrid grid = make_grid("paper:10");
  EXPECT_TRUE(summarize(compute_feasibility(af, grid, o)).all_feasible());
  o.max_thrust_N = w / 4 * 1.01;
  const FeasibilitySummary s = summarize(compute_feasibility(af, grid, o));
  EXPECT_GT(s.infeasible, 0u);
  EXPECT_EQ(s.failed, 0u);
  // Ipopt decides the same orientations (under the sanitizers on a 60-degree grid).
  const OrientationGrid fine = make_grid(test::sized<std::string>("paper:30", "paper:60"));
  o.solver = HoverSolver::Ipopt;
  const FeasibilitySummary si = summarize(compute_feasibility(af, fine, o));
  o.solver = HoverSolver::Auto;
  const FeasibilitySummary sa = summarize(compute_feasibility(af, fine, o));
  EXPECT_EQ(si.feasible, sa.feasible);
  EXPECT_EQ(si.infeasible + si.failed, sa.infeasible);
}

TEST(FeasibilityCli, ExitStatusJsonAndBadInput) {
  const std::string dir = test::temp_dir("feas_cli");
  auto r = test::run_momav("-q feasibility hex_rot --mass 1 --max-thrust 4 --grid paper:15 --json --out " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"feasible_fraction", "min_force_margin_N", "min_torque_margin_Nm", "infeasible"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_DOUBLE_EQ(j["feasible_fraction"].get<double>(), 1.0);
  EXPECT_TRUE(j["infeasible"].empty());
  EXPECT_GT(j["min_force_margin_N"].get<double>(), 0.0);
  EXPECT_TRUE(std::filesystem::exists(j["csv"].get<std::string>()));

  r = test::run_momav("-q feasibility oct_fix --mass 1 --max-thrust 5 --unidirectional --grid paper:30 --json --no-csv");
  ASSERT_EQ(r.status, 3) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_LT(j["feasible_fraction"].get<double>(), 1.0);
  ASSERT_FALSE(j["infeasible"].empty());
  EXPECT_TRUE(j["infeasible"][0].contains("roll_deg") && j["infeasible"][0].contains("pitch_deg"));

  const std::string bad_dir = dir + "/bad";
  for (const std::string args : {"hex_rot --mass -1 --max-thrust 4", "hex_rot --mass 0 --max-thrust 4",
                                 "hex_rot --mass 1 --max-thrust 0", "hex_rot --mass 1 --max-thrust nan",
                                 "hex_rot --mass 10 --max-thrust 1", "no_such_file --mass 1 --max-thrust 4",
                                 "hex_rot --mass 1 --max-thrust 4 --objective best"}) {
    r = test::run_momav("-q feasibility " + args + " --grid paper:30 --out " + bad_dir);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(bad_dir) && !std::filesystem::is_empty(bad_dir)) << args;
  }
}

}  // namespace
}  // namespace momav
