// The min-max cone program (core/hover_minmax_socp.hpp) against two
// independent solvers: the bisection on exact dual-Newton feasibility
// decisions (solve_hover_minmax_bisection) and Ipopt's epigraph form; plus a
// closed form, infeasible limits and airframes no longer fully actuated.
// Tolerances: the cone path certifies its cap to kMinMaxSocpGap = 1e-8
// relative; the bisection is good to ~2e-7 near the degenerate optimum
// (test_hover_minmax_bounds.cpp), so the two must agree to 1e-6 relative;
// Ipopt (its own tolerance 1e-8 on the squared cap) to 1e-5.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/actuator_failures.hpp"
#include "core/hover_dual_newton.hpp"
#include "core/hover_minmax.hpp"
#include "core/hover_minmax_socp.hpp"
#include "core/orientation_grid.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
namespace {

Wrench hover(const Eigen::Vector3d& up) { return (Wrench() << up, Eigen::Vector3d::Zero()).finished(); }

std::vector<Eigen::Vector3d> random_ups(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < n; ++k) out.push_back(Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
  return out;
}

// The cone path agrees with the bisection where it certifies its answer; where
// it does not (counted in `uncertified`) the fast path's fallback does.
void expect_agrees(const WrenchMap& map, const HoverLimits& lim, const Wrench& t, const std::string& what,
                   int& compared, int& uncertified) {
  HoverResult socp = solve_hover_minmax_socp(map, lim, t);
  const HoverResult bis = solve_hover_minmax_bisection(map, lim, t);
  if (socp.status == HoverStatus::SolverFailed) {
    ++uncertified;
    socp = solve_hover_minmax_fast(map, lim, t);
    ASSERT_NE(socp.status, HoverStatus::SolverFailed) << what;
  }
  ASSERT_EQ(socp.status, bis.status) << what;
  if (!socp.ok()) return;
  ASSERT_TRUE(socp.w.allFinite()) << what;
  EXPECT_LE((map.matrix() * socp.w - t).norm(), 1e-9 * std::max(1.0, t.norm())) << what;
  EXPECT_TRUE(HoverProblem(map, lim).within_limits(socp.w, 1e-9)) << what;
  const double a = socp.thrust.maxCoeff(), b = bis.thrust.maxCoeff();
  EXPECT_NEAR(a, b, 1e-6 * b) << what;
  // Both are the least-norm allocation among the min-max optima at a cap just
  // above the optimum (5e-8 here, ~1e-10 to 2e-7 for the bisection's last
  // feasible decision); it moves like the square root of that distance
  // (sqrt(2e-7) ~ 4.5e-4): the same X1 within 1e-3.
  EXPECT_NEAR(socp.thrust.sum(), bis.thrust.sum(), 1e-3 * bis.thrust.sum()) << what;
  ++compared;
}

TEST(HoverMinMaxSocp, MatchesBisectionAndIpoptOnMomavFailuresAndJams) {
  const Airframe af = load_airframe(test::geometry("momav"));
  std::vector<ActuatorFailures> cases{ActuatorFailures{}};
  for (const auto& f : motor_failure_sets(6, 1)) cases.push_back(f);
  for (const auto& f : motor_failure_sets(6, 2)) cases.push_back(f);
  for (const auto& [arm, angle] : {std::pair{2, 0.7}, std::pair{5, 3.9}}) {
    ActuatorFailures jam;
    jam.jam_arm(arm, angle);
    cases.push_back(jam);
  }
  const auto ups = random_ups(16, 14);
  int compared = 0, uncertified = 0, ipopt_compared = 0, infeasible = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const DegradedAirframe d = apply_failures(af, cases[c]);
    const WrenchMap map(d.airframe, {});
    HoverLimits intact;
    intact.max_thrust = ArmVector::Constant(6, 0.4);  // binding for some failures
    for (const bool limited : {false, true}) {
      const HoverLimits lim = degraded_limits(d, limited ? intact : HoverLimits{});
      for (std::size_t k = 0; k < ups.size(); ++k) {
        const Wrench t = hover(ups[k]);
        const std::string what = "case " + std::to_string(c) + " up " + std::to_string(k) +
                                 (limited ? " limited" : "");
        if (!d.fully_actuated()) continue;  // see NotFullyActuated below
        expect_agrees(map, lim, t, what, compared, uncertified);
        const HoverResult socp = solve_hover_minmax_fast(map, lim, t);
        if (!socp.ok()) ++infeasible;
        if (k % 8 == 0) {
          const HoverResult ip = solve_hover_minmax_ipopt(map, lim, t);
          if (ip.status != HoverStatus::SolverFailed) {
            EXPECT_EQ(socp.status, ip.status) << what;
            if (ip.ok() && socp.ok()) {
              EXPECT_NEAR(socp.thrust.maxCoeff(), ip.thrust.maxCoeff(), 1e-5) << what;
              ++ipopt_compared;
            }
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 500);
  EXPECT_LE(uncertified, compared / 25);  // fallbacks are rare (measured 14 of ~600)
  EXPECT_GT(ipopt_compared, 40);
  EXPECT_GT(infeasible, 0);  // the 0.5 limit does bind somewhere
}

TEST(HoverMinMaxSocp, UnidirectionalFixedTiltAirframes) {
  int compared = 0, uncertified = 0, ipopt_compared = 0;
  for (const char* name : {"cub_fix", "hex_fix", "oct_fix", "odar_fix", "o7p_fix"}) {
    const Airframe af = load_airframe(test::geometry(name));
    const WrenchMap map(af, {});
    for (const bool uni : {false, true}) {
      HoverLimits lim;
      lim.unidirectional = uni;
      const auto ups = random_ups(30, 7);
      for (std::size_t k = 0; k < ups.size(); ++k) {
        const Wrench t = hover(ups[k]);
        const std::string what = std::string(name) + (uni ? " push-only" : "") + " up " + std::to_string(k);
        expect_agrees(map, lim, t, what, compared, uncertified);
        if (k % 5 == 0) {
          const HoverResult ip = solve_hover_minmax_ipopt(map, lim, t);
          const HoverResult socp = solve_hover_minmax_fast(map, lim, t);
          if (ip.ok() && socp.ok()) {
            EXPECT_NEAR(socp.thrust.maxCoeff(), ip.thrust.maxCoeff(), 1e-5) << what;
            ++ipopt_compared;
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 180);  // the push-only ones cannot hover everywhere
  EXPECT_LE(uncertified, compared / 50);
  EXPECT_GT(ipopt_compared, 40);
}

TEST(HoverMinMaxSocp, ClosedFormOfMomavUpright) {
  // MOMAV's arms lie along r_i = 0.189 m * a_i (a_i the rotation axes), and arm i
  // can point its thrust anywhere in the plane normal to a_i. Upright, weight W
  // along z: each unit of thrust lifts at most p_i = sqrt(1 - (a_i.z)^2), so
  // W <= sum_i p_i |f_i| <= cap sum_i p_i, i.e. cap >= W / sum_i p_i. The
  // allocation f_i = cap * (z - (a_i.z) a_i) / p_i attains it: its horizontal
  // parts sum to -(sum_i (a_i.z) a_i)_h = 0 and its torques to
  // sum_i r_i x f_i ~ (sum_i a_i) x z = 0 (the alternating octahedral arms).
  // Hence cap = W / sum_i p_i, every motor at the cap.
  const Airframe af = load_airframe(test::geometry("momav"));
  const WrenchMap map(af, {});
  for (const double W : {1.0, 24.5}) {
    for (const double sz : {1.0, -1.0}) {
      const Eigen::Vector3d up(0, 0, sz);
      double sum_p = 0;
      for (const Arm& a : af.arms) sum_p += std::sqrt(1 - std::pow(a.rotation_axis.normalized().dot(up), 2));
      const HoverResult r = solve_hover_minmax_socp(map, {}, W * hover(up));
      ASSERT_TRUE(r.ok());
      // The cap within the certified gap; each motor within the least-norm
      // stage's square-root sensitivity (5e-8 above the optimum).
      EXPECT_NEAR(r.thrust.maxCoeff(), W / sum_p, kMinMaxSocpGap * W / sum_p);
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(r.thrust(i), W / sum_p, 1e-3 * W / sum_p) << i;
    }
  }
}

TEST(HoverMinMaxSocp, CapAboveTheMotorLimitIsInfeasibleAsBefore) {
  // hex_rot: 6 x 0.16 < 1 cannot hold the weight at all.
  const Airframe hex = load_airframe(test::geometry("hex_rot"));
  const WrenchMap hmap(hex, {});
  HoverLimits lim;
  lim.max_thrust = ArmVector::Constant(6, 0.16);
  EXPECT_EQ(solve_hover_minmax_socp(hmap, lim, hover(Eigen::Vector3d::UnitZ())).status, HoverStatus::Infeasible);
  EXPECT_EQ(solve_hover_minmax_fast(hmap, lim, hover(Eigen::Vector3d::UnitZ())).status, HoverStatus::Infeasible);
  // MOMAV with a limit just below / above the unlimited optimum of an orientation:
  // infeasible exactly when the least-squares path with the limits says so.
  const Airframe af = load_airframe(test::geometry("momav"));
  const WrenchMap map(af, {});
  int infeasible = 0, feasible = 0;
  for (const auto& up : random_ups(20, 3)) {
    const Wrench t = hover(up);
    const HoverResult free = solve_hover_minmax_socp(map, {}, t);
    ASSERT_TRUE(free.ok());
    const double cap = free.thrust.maxCoeff();
    for (const double f : {0.999, 1.001}) {
      HoverLimits l;
      l.max_thrust = ArmVector::Constant(6, f * cap);
      const HoverResult r = solve_hover_minmax_fast(map, l, t);
      EXPECT_EQ(r.status, solve_hover_dual_newton(map, l, t).status) << f;
      EXPECT_EQ(r.status, f < 1 ? HoverStatus::Infeasible : HoverStatus::Optimal) << f;
      if (r.ok()) {
        EXPECT_NEAR(r.thrust.maxCoeff(), cap, 2 * kMinMaxSocpGap * cap);
        ++feasible;
      } else {
        ++infeasible;
      }
    }
  }
  EXPECT_EQ(infeasible, 20);
  EXPECT_EQ(feasible, 20);
}

TEST(HoverMinMaxSocp, UnevenLimitsThatBind) {
  // One arm limited below the unlimited optimum: the others must take over.
  const Airframe af = load_airframe(test::geometry("momav"));
  const WrenchMap map(af, {});
  int compared = 0, uncertified = 0;
  for (const auto& up : random_ups(20, 5)) {
    const Wrench t = hover(up);
    const HoverResult free = solve_hover_minmax_socp(map, {}, t);
    ASSERT_TRUE(free.ok());
    HoverLimits l;
    l.max_thrust = ArmVector::Constant(6, 10.0);
    int arm = 0;
    free.thrust.maxCoeff(&arm);
    l.max_thrust(arm) = 0.7 * free.thrust(arm);
    expect_agrees(map, l, t, "uneven", compared, uncertified);
    const HoverResult r = solve_hover_minmax_socp(map, l, t);
    if (r.ok()) {
      EXPECT_GE(r.thrust.maxCoeff(), free.thrust.maxCoeff() * (1 - 1e-9));
      EXPECT_LE(r.thrust(arm), l.max_thrust(arm) * (1 + 1e-9));
    }
  }
  EXPECT_EQ(compared, 20);
}

TEST(HoverMinMaxSocp, NotFullyActuatedNeverReturnsGarbage) {
  // hex_fix has exactly 6 actuator degrees of freedom: any motor out leaves rank 5.
  const Airframe af = load_airframe(test::geometry("hex_fix"));
  ActuatorFailures f;
  f.fail_motor(1);
  const DegradedAirframe d = apply_failures(af, f);
  ASSERT_FALSE(d.fully_actuated());
  const WrenchMap map(d.airframe, {});
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  for (int k = 0; k < 20; ++k) {
    // A wrench inside the range of A (reachable): an optimum exists.
    DofVector w0(map.dof());
    for (int j = 0; j < map.dof(); ++j) w0(j) = g(rng);
    const Wrench t = map.matrix() * w0;
    const HoverResult r = solve_hover_minmax_fast(map, {}, t);
    ASSERT_TRUE(r.ok()) << k;
    ASSERT_TRUE(r.w.allFinite());
    EXPECT_LE((map.matrix() * r.w - t).norm(), 1e-9 * std::max(1.0, t.norm()));
    // With 5 coordinates left the allocation is unique: it is w0.
    EXPECT_NEAR(r.thrust.maxCoeff(), w0.cwiseAbs().maxCoeff(), 1e-7 * w0.cwiseAbs().maxCoeff());
    // A hover wrench generally is not reachable: never Optimal with a wrong wrench.
    const HoverResult h = solve_hover_minmax_fast(map, {}, hover(random_ups(1, unsigned(k))[0]));
    if (h.ok()) {
      EXPECT_LE((map.matrix() * h.w - hover(random_ups(1, unsigned(k))[0])).norm(), 1e-9);
    }
    const HoverResult hs = solve_hover_minmax_socp(map, {}, hover(random_ups(1, unsigned(k))[0]));
    EXPECT_FALSE(hs.ok() && !hs.w.allFinite());
  }
}

}  // namespace
}  // namespace momav
