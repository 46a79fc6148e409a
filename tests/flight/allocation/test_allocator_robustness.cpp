// While a valid allocation exists, the allocator never cuts the
// motors. 10^6 solves along random noisy wrench sequences around hover, at
// orientations all over the sphere: zero faults, every throttle in [0, 1],
// every output that was not brought back inside meets its wrench within
// tol_G (checked with the wrench map itself, not the allocator's residual).
// And the wrench limiter: closed-form scale checked against bisection, the
// torque kept first.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <random>

#include "core/orientation_grid.hpp"
#include "core/rotation.hpp"
#include "flight/allocation/sqp_allocator.hpp"
#include "flight/allocation/wrench_limiter.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
namespace {

Eigen::Quaterniond orientation_of(const Orientation& o) {
  return quaternion_zyx(deg2rad(o.roll_deg), deg2rad(o.pitch_deg), deg2rad(o.yaw_deg));
}

const double kForceNoise = std::getenv("MOMAV_FORCE_NOISE") ? std::atof(std::getenv("MOMAV_FORCE_NOISE")) : 1.0;
const double kTorqueNoise = kForceNoise * 0.05;
const int kOrientations = std::getenv("MOMAV_ORIENTATIONS") ? std::atoi(std::getenv("MOMAV_ORIENTATIONS")) : 500;

TEST(AllocatorRobustness, MillionNoisySolvesAroundHoverNeverFault) {
  const Airframe af = load_airframe(test::geometry("momav"));
  const AllocatorSettings settings = load_allocator_settings(test::geometry("momav"));
  const double mg = *af.mass_kg * af.gravity_m_s2;
  const WrenchMap drag(af, {true});
  const OrientationGrid grid = sphere_grid(kOrientations);
  const int ticks = 2000;  // per orientation: 500 x 2000 = 10^6 solves
  std::mt19937 rng(10);
  std::normal_distribution<double> n01(0.0, 1.0);
  long solves = 0, faults = 0, out_of_range = 0, invalid = 0, fallbacks = 0, limited = 0, nonfinite = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t g = 0; g < grid.points.size(); ++g) {
    SqpAllocator sqp(af, settings);
    const Eigen::Quaterniond q0 = orientation_of(grid.points[g]);
    // Noise as the pose PID makes it from 1 mm / 0.3 deg mocap noise through
    // the polynomial-fit estimator (docs/flight.md): force ~ N(0, 1 N) per
    // axis and torque ~ N(0, 0.05 Nm) per tick, plus a slow random walk (the
    // PID's integrals and trajectory), plus an orientation jitter of 0.3 deg.
    Eigen::Vector3d walk_F = Eigen::Vector3d::Zero(), walk_M = Eigen::Vector3d::Zero();
    for (int k = 0; k < ticks; ++k) {
      walk_F = (0.999 * walk_F + 0.2 * Eigen::Vector3d(n01(rng), n01(rng), n01(rng))).cwiseMax(-8).cwiseMin(8);
      walk_M = (0.999 * walk_M + 0.01 * Eigen::Vector3d(n01(rng), n01(rng), n01(rng))).cwiseMax(-0.6).cwiseMin(0.6);
      AllocatorInput in;
      const Eigen::Vector3d jitter = deg2rad(0.3) * Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
      in.orientation = (Eigen::Quaterniond(Eigen::AngleAxisd(jitter.norm(), jitter.normalized())) * q0).normalized();
      in.force_world_N = Eigen::Vector3d(0, 0, mg) + walk_F + kForceNoise * Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
      in.torque_world_Nm = walk_M + kTorqueNoise * Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
      in.dt_s = 0.004;
      const AllocatorOutput& o = sqp.allocate(in);
      ++solves;
      if (o.fault) ++faults;
      if (!o.throttle.allFinite() || !o.arm_angle_rad.allFinite()) ++nonfinite;
      if (o.throttle.minCoeff() < 0.0 || o.throttle.maxCoeff() > 1.0) ++out_of_range;
      if (o.status == AllocatorStatus::Fallback) ++fallbacks;
      if (o.wrench_limited) {
        ++limited;
      } else if ((drag.actuator_wrench(o.throttle, o.arm_angle_rad) - body_wrench(in)).norm() > settings.tol_G * 1.01) {
        ++invalid;
      }
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%ld solves in %.1f s: %ld faults, %ld fallbacks (pseudoinverse, valid), %ld limited, %ld invalid\n",
              solves, wall, faults, fallbacks, limited, invalid);
  if (kOrientations == 500) EXPECT_GE(solves, 1000000);
  EXPECT_EQ(faults, 0);
  EXPECT_EQ(out_of_range, 0);
  EXPECT_EQ(nonfinite, 0);
  EXPECT_EQ(invalid, 0);
}

TEST(WrenchLimiter, ClosedFormScaleMatchesBisectionAndKeepsTheTorqueFirst) {
  const Airframe af = load_airframe(test::geometry("momav"));
  const AllocationModel model(af, load_allocator_settings(test::geometry("momav")));
  const double mg = *af.mass_kg * af.gravity_m_s2;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> f(-150, 150), m(-20, 20), small(-0.3, 0.3);
  auto max_u = [&](const Wrench& w) {
    ArmVector u, a;
    model.pseudoinverse(w, nullptr, u, a);
    return u.maxCoeff();
  };
  int force_scaled = 0, torque_scaled = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector3d up = Eigen::Vector3d(f(rng), f(rng), f(rng)).normalized();
    const Eigen::Vector3d Fref = mg * up;
    Wrench t;
    t << Fref + Eigen::Vector3d(f(rng), f(rng), f(rng)), trial % 2 ? Eigen::Vector3d(small(rng), small(rng), small(rng))
                                                                      : Eigen::Vector3d(m(rng), m(rng), m(rng));
    const LimitedWrench lw = limit_wrench(model, t, Fref);
    EXPECT_LE(max_u(lw.wrench), 1.0 + 1e-9);
    if (lw.limit == WrenchLimit::ForceScaled) {
      ++force_scaled;
      EXPECT_LT((lw.wrench.tail<3>() - t.tail<3>()).norm(), 1e-12);  // torque kept exactly
      // Bisection on the same line: the largest inside scale.
      Wrench wm;
      wm << Fref, t.tail<3>();
      double lo = 0, hi = 1;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (max_u(wm + mid * (t - wm)) <= 1.0 ? lo : hi) = mid;
      }
      EXPECT_NEAR(lw.scale, lo, 1e-6);
    } else if (lw.limit == WrenchLimit::TorqueScaled) {
      ++torque_scaled;
      EXPECT_LT((lw.wrench.head<3>() - Fref).norm(), 1e-12);  // force at hover, torque scaled
      EXPECT_NEAR(max_u(lw.wrench), 1.0, 1e-6);
    } else if (lw.limit == WrenchLimit::Inside) {
      EXPECT_EQ(lw.wrench, t);
    }
  }
  EXPECT_GT(force_scaled, 20);
  EXPECT_GT(torque_scaled, 0);
}

}  // namespace
}  // namespace momav
