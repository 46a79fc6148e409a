// The allocation problem's objective, constraint and derivatives
// (flight/allocation/allocation_model.hpp) against the paper's appendix formulas written
// out with cross products, and against central finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/airframe.hpp"
#include "core/hover_problem.hpp"
#include "core/rotation.hpp"
#include "flight/allocation/allocation_model.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
namespace {

struct AllocationModelTest : ::testing::Test {
  Airframe af = load_airframe(test::geometry("momav"));
  AllocatorSettings settings;
  std::mt19937 rng{12345};
  ArmVector random(double lo, double hi) {
    std::uniform_real_distribution<double> d(lo, hi);
    ArmVector v(af.arm_count());
    for (int i = 0; i < v.size(); ++i) v(i) = d(rng);
    return v;
  }
};

// Paper Eq. G and its appendix, directly from r_i, x_i, z_i, s_i, mu, tau.
struct PaperArm {
  Eigen::Vector3d r, x, z;
  double s, mu, tau;
  Eigen::Vector3d n(double a) const {
    // quaternion (cos(a/2), x sin(a/2)) applied to z
    return Eigen::Quaterniond(Eigen::AngleAxisd(a, x)) * z;
  }
  Wrench dG_du(double a) const {
    const Eigen::Vector3d nn = n(a);
    Wrench w;
    w << mu * nn, mu * r.cross(nn) + tau * s * nn;
    return w;
  }
  Wrench dG_da(double u, double a) const {
    const Eigen::Vector3d dn = x.cross(n(a));
    Wrench w;
    w << mu * u * dn, mu * u * r.cross(dn) + tau * u * s * dn;
    return w;
  }
  Wrench d2G_duda(double a) const {
    const Eigen::Vector3d dn = x.cross(n(a));
    Wrench w;
    w << mu * dn, mu * r.cross(dn) + tau * s * dn;
    return w;
  }
  Wrench d2G_da2(double u, double a) const {
    const Eigen::Vector3d ddn = x.cross(x.cross(n(a)));
    Wrench w;
    w << mu * u * ddn, mu * u * r.cross(ddn) + tau * u * s * ddn;
    return w;
  }
};

PaperArm paper_arm(const Airframe& af, int i) {
  const Arm& arm = af.arms[i];
  return {arm.position_m, arm.rotation_axis, arm.thrust_at_zero, double(arm.spin), af.motor.thrust_constant_N,
          af.motor.torque_constant_Nm};
}

TEST_F(AllocationModelTest, JacobianAndSecondDerivativesMatchPaperAppendix) {
  const AllocationModel m(af, settings);
  for (int trial = 0; trial < 5; ++trial) {
    const ArmVector u = random(0.0, 1.0), a = random(-10, 10);
    ArmJacobian Gu, Ga, Gua, Gaa;
    m.constraint_jacobian(u, a, Gu, Ga, &Gua, &Gaa);
    Wrench total = Wrench::Zero();
    for (int i = 0; i < af.arm_count(); ++i) {
      const PaperArm p = paper_arm(af, i);
      EXPECT_LT((Gu.col(i) - p.dG_du(a(i))).norm(), 1e-9);
      EXPECT_LT((Ga.col(i) - p.dG_da(u(i), a(i))).norm(), 1e-9);
      EXPECT_LT((Gua.col(i) - p.d2G_duda(a(i))).norm(), 1e-9);
      EXPECT_LT((Gaa.col(i) - p.d2G_da2(u(i), a(i))).norm(), 1e-9);
      total += u(i) * p.dG_du(a(i));  // G is linear in u: wrench = sum u_i dG/du_i
    }
    EXPECT_LT((m.wrench(u, a) - total).norm(), 1e-9);
  }
}

TEST_F(AllocationModelTest, WrenchMatchesCoreActuatorWrench) {
  const AllocationModel m(af, settings);
  const WrenchMap drag(af, {true});
  const ArmVector u = random(0, 1), a = random(-3, 3);
  EXPECT_LT((m.wrench(u, a) - drag.actuator_wrench(u, a)).norm(), 1e-9);
}

TEST_F(AllocationModelTest, ConstraintDerivativesMatchFiniteDifferences) {
  const AllocationModel m(af, settings);
  const ArmVector u = random(0.1, 0.9), a = random(-4, 4);
  const Wrench t = Wrench::Zero();
  ArmJacobian Gu, Ga, Gua, Gaa;
  m.constraint_jacobian(u, a, Gu, Ga, &Gua, &Gaa);
  const double h = 1e-6;
  for (int i = 0; i < af.arm_count(); ++i) {
    ArmVector up = u, um = u, ap = a, am = a;
    up(i) += h;
    um(i) -= h;
    ap(i) += h;
    am(i) -= h;
    const Wrench fd_u = (m.constraint(up, a, t) - m.constraint(um, a, t)) / (2 * h);
    const Wrench fd_a = (m.constraint(u, ap, t) - m.constraint(u, am, t)) / (2 * h);
    EXPECT_LT((fd_u - Gu.col(i)).norm(), 1e-6);
    EXPECT_LT((fd_a - Ga.col(i)).norm(), 1e-6);
    // second derivatives: finite differences of the analytic Jacobian
    ArmJacobian Gu2, Ga2p, Ga2m, dummy;
    m.constraint_jacobian(up, a, Gu2, Ga2p);
    m.constraint_jacobian(um, a, Gu2, Ga2m);
    EXPECT_LT(((Ga2p.col(i) - Ga2m.col(i)) / (2 * h) - Gua.col(i)).norm(), 1e-6);
    m.constraint_jacobian(u, ap, dummy, Ga2p);
    m.constraint_jacobian(u, am, dummy, Ga2m);
    EXPECT_LT(((Ga2p.col(i) - Ga2m.col(i)) / (2 * h) - Gaa.col(i)).norm(), 1e-6);
  }
}

TEST_F(AllocationModelTest, ObjectiveDerivativesMatchFiniteDifferencesInEveryPenaltyRegion) {
  const AllocationModel m(af, settings);
  const double dt = 0.004;
  const int n = af.arm_count();
  // throttles below, inside and above the band; arm speeds inside and beyond
  // the bound in both directions (aph * dt = 0.01256 rad per tick).
  ArmVector u(n), a(n), ap(n);
  u << 0.02, 0.3, 0.97, 0.5, -0.1, 1.1;
  ap << 0, 1, 2, 3, 4, 5;
  a = ap;
  a(0) += 0.005;
  a(1) -= 0.005;
  a(2) += 0.03;
  a(3) -= 0.03;
  a(4) += 0.0;
  a(5) += 0.1;
  ObjectiveDerivatives d;
  m.objective_derivatives(u, a, ap, dt, d);
  EXPECT_NEAR(d.O, m.objective(u, a, ap, dt), 1e-12);
  const double h = 1e-7;
  for (int i = 0; i < n; ++i) {
    ArmVector up = u, um = u, aP = a, aM = a;
    up(i) += h;
    um(i) -= h;
    aP(i) += h;
    aM(i) -= h;
    const double fu = (m.objective(up, a, ap, dt) - m.objective(um, a, ap, dt)) / (2 * h);
    const double fa = (m.objective(u, aP, ap, dt) - m.objective(u, aM, ap, dt)) / (2 * h);
    EXPECT_NEAR(fu, d.Ou(i), 1e-5 * std::max(1.0, std::abs(d.Ou(i))));
    EXPECT_NEAR(fa, d.Oa(i), 1e-5 * std::max(1.0, std::abs(d.Oa(i))));
    ObjectiveDerivatives dp, dm;
    m.objective_derivatives(up, a, ap, dt, dp);
    m.objective_derivatives(um, a, ap, dt, dm);
    EXPECT_NEAR((dp.Ou(i) - dm.Ou(i)) / (2 * h), d.Ouu(i), 1e-4 * std::max(1.0, d.Ouu(i)));
    m.objective_derivatives(u, aP, ap, dt, dp);
    m.objective_derivatives(u, aM, ap, dt, dm);
    EXPECT_NEAR((dp.Oa(i) - dm.Oa(i)) / (2 * h), d.Oaa(i), 1e-4 * std::max(1.0, d.Oaa(i)));
  }
  // Closed forms of the penalties (momav-airframe.md settings table).
  const AllocatorSettings& s = settings;
  EXPECT_NEAR(d.Ouu(1), 2 * s.uw, 1e-12);               // inside the band
  EXPECT_NEAR(d.Ouu(0), 2 * s.uw + 2 * s.upw, 1e-9);    // below
  EXPECT_NEAR(d.Ouu(2), 2 * s.uw + 2 * s.upw, 1e-9);    // above
  EXPECT_NEAR(d.Oaa(0), 2 * s.aw / (dt * dt), 1e-9);    // 1.25 rad/s: inside the speed bound
  EXPECT_NEAR(d.Oaa(2), 2 * (s.aw + s.apw) / (dt * dt), 1e-6);  // 7.5 rad/s: beyond
}

TEST_F(AllocationModelTest, LowerBandPenaltyCanBeSwitchedOff) {
  AllocatorSettings s = settings;
  s.lower_band_penalty = false;
  const AllocationModel m(af, s);
  double p, dp, ddp;
  m.throttle_penalty(0.01, p, dp, ddp);
  EXPECT_NEAR(p, s.uw * 1e-4, 1e-15);
  m.throttle_penalty(0.99, p, dp, ddp);  // the upper edge still applies
  EXPECT_NEAR(p, s.uw * 0.99 * 0.99 + s.upw * 0.04 * 0.04, 1e-12);
}

TEST_F(AllocationModelTest, PseudoinverseIsTheLeastNormHoverAllocation) {
  const AllocationModel m(af, settings);
  const WrenchMap drag(af, {true});
  const HoverProblem hover(drag);
  const double weight = *af.mass_kg * af.gravity_m_s2;
  for (double roll : {0.0, 37.0, 90.0, 151.0}) {
    const Wrench t = hover.hover_wrench(up_in_body(deg2rad(roll), deg2rad(-23.0)), weight);
    ArmVector u, a;
    m.pseudoinverse(t, nullptr, u, a);
    EXPECT_LT((m.wrench(u, a) - t).norm(), 1e-9);
    const ArmVector thrust = drag.thrust_magnitudes(hover.least_norm(t));
    for (int i = 0; i < af.arm_count(); ++i) EXPECT_NEAR(m.mu() * u(i), thrust(i), 1e-9);
  }
}

TEST_F(AllocationModelTest, PseudoinverseAnglesUnwrapAgainstTheReference) {
  const AllocationModel m(af, settings);
  const Wrench t = (Wrench() << 0, 0, 24.5, 0, 0, 0).finished();
  ArmVector u, a0, a;
  m.pseudoinverse(t, nullptr, u, a0);
  const ArmVector ref = a0 + ArmVector::Constant(af.arm_count(), 4 * kPi + 3.0);
  m.pseudoinverse(t, &ref, u, a);
  for (int i = 0; i < af.arm_count(); ++i) {
    EXPECT_LE(std::abs(a(i) - ref(i)), kPi + 1e-12);
    EXPECT_NEAR(std::remainder(a(i) - a0(i), 2 * kPi), 0.0, 1e-12);
  }
  EXPECT_NEAR(unwrap_near(0.1, 20 * kPi), 20 * kPi + 0.1, 1e-12);
  EXPECT_NEAR(unwrap_near(3.0, -3.0), 3.0 - 2 * kPi, 1e-12);
}

TEST_F(AllocationModelTest, RejectsAirframesTheAllocatorCannotFly) {
  EXPECT_THROW(AllocationModel(load_airframe(test::geometry("hex_fix")), settings), InputError);
  Airframe no_tau = af;
  no_tau.motor.torque_constant_Nm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(AllocationModel(no_tau, settings), InputError);
  Airframe no_spin = af;
  no_spin.arms[2].spin = 0;
  EXPECT_THROW(AllocationModel(no_spin, settings), InputError);
  AllocatorSettings bad = settings;
  bad.upl = 0.96;  // above uph
  EXPECT_THROW(AllocationModel(af, bad), InputError);
}

}  // namespace
}  // namespace momav
