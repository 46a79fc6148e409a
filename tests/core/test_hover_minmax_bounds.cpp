// The min-max bisection with weak-duality bounds (core/hover_minmax.cpp)
// gives the same cap as a plain bisection on exact dual-Newton feasibility
// decisions (the method before the bounds, written out here as the slow
// reference) and as Ipopt's epigraph form, on degraded MOMAV airframes
// (motor failures, a jammed push-only arm) with and without thrust limits.
// Agreement with the plain bisection: 1e-6 relative. Near the optimum the
// capped problem degenerates (its feasible set shrinks to a point) and the
// dual Newton decisions of either bisection are good to ~2e-7 there
// (measured: both signs occur, so neither method is biased).
#include <gtest/gtest.h>

#include <cmath>

#include "core/actuator_failures.hpp"
#include "core/hover_dual_newton.hpp"
#include "core/hover_minmax.hpp"
#include "core/orientation_grid.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
namespace {

// Smallest common cap c with an allocation |w_i| <= min(c, limit_i), by
// plain bisection from [0, least-squares max] (1e-11 relative).
double slow_minmax_cap(const WrenchMap& map, const HoverLimits& lim, const Wrench& t) {
  HoverResult ub = solve_hover_dual_newton(map, lim, t);
  if (!ub.ok()) return std::numeric_limits<double>::quiet_NaN();
  double lo = 0, hi = ub.thrust.maxCoeff();
  DualNewtonOptions o;
  while (hi - lo > 1e-11 * hi) {
    o.cap = 0.5 * (lo + hi);
    const HoverResult r = solve_hover_dual_newton(map, lim, t, o);
    if (r.ok()) hi = o.cap;
    else lo = o.cap;
  }
  return hi;
}

TEST(HoverMinMaxBounds, SameCapAsPlainBisectionAndIpopt) {
  const Airframe af = load_airframe(test::geometry("momav"));
  std::vector<ActuatorFailures> cases{ActuatorFailures{}};
  for (const auto& f : motor_failure_sets(6, 1)) cases.push_back(f);
  for (const auto& f : motor_failure_sets(6, 2)) cases.push_back(f);
  ActuatorFailures jam;
  jam.jam_arm(2, 0.7);
  cases.push_back(jam);
  const OrientationGrid grid = make_grid("sphere:16");
  int compared = 0, ipopt_compared = 0;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const DegradedAirframe d = apply_failures(af, cases[c]);
    const WrenchMap map(d.airframe, {});
    HoverLimits intact;
    intact.max_thrust = ArmVector::Constant(6, 0.5);  // 12.26 N at 2.5 kg: binding for some doubles
    for (const bool limited : {false, true}) {
      HoverLimits lim = degraded_limits(d, limited ? intact : HoverLimits{});
      for (std::size_t k = 0; k < grid.points.size(); ++k) {
        Wrench t;
        t << grid.points[k].up_body, Eigen::Vector3d::Zero();
        const HoverResult fast = solve_hover_minmax_fast(map, lim, t);
        const double slow = slow_minmax_cap(map, lim, t);
        if (!std::isfinite(slow)) {
          EXPECT_FALSE(fast.ok()) << c << " " << k;
          continue;
        }
        ASSERT_TRUE(fast.ok()) << c << " " << k;
        EXPECT_LE((map.matrix() * fast.w - t).norm(), 1e-9);
        EXPECT_NEAR(fast.thrust.maxCoeff(), slow, 1e-6 * slow) << "case " << c << " point " << k << " limited " << limited;
        ++compared;
        if (k % 4 == 0) {
          const HoverResult ip = solve_hover_minmax_ipopt(map, lim, t);
          if (ip.ok()) {
            EXPECT_NEAR(fast.thrust.maxCoeff(), ip.thrust.maxCoeff(), 1e-5) << c << " " << k;
            ++ipopt_compared;
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 600);
  EXPECT_GT(ipopt_compared, 80);
}

}  // namespace
}  // namespace momav
