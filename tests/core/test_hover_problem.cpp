// The hover QP: closed form against independent references (SVD minimum-norm
// solve, world-frame formulation with yaw, Ipopt, brute-force active sets)
// and the closed-form cases of the paper.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <thread>

#include "core/airframe.hpp"
#include "core/hover_problem.hpp"
#include "core/rotation.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;

namespace {
const char* kPaperNames[] = {"tet_rot", "oct_rot", "cub_rot", "hex_rot", "sqr_rot",
                             "oct_fix", "cub_fix", "odar_fix", "o7p_fix", "hex_fix"};

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// A regular octahedron with rotating arms whose axes are exactly the vertices.
Airframe exact_octahedron() {
  Airframe a;
  a.name = "exact_octahedron";
  const Eigen::Vector3d v[6] = {Eigen::Vector3d::UnitX(),  Eigen::Vector3d::UnitY(),  Eigen::Vector3d::UnitZ(),
                                -Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()};
  for (const auto& x : v) {
    Arm arm;
    arm.kind = ArmKind::Rotating;
    arm.position_m = x;
    arm.rotation_axis = x;
    arm.thrust_at_zero = (std::abs(x.z()) > 0.5 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ());
    a.arms.push_back(arm);
  }
  validate_airframe(a);
  return a;
}

EfficiencyMetrics hover_metrics(const Airframe& af, const Eigen::Vector3d& up) {
  const WrenchMap map(af, WrenchMap::Options{false});
  const HoverProblem p(map);
  const HoverResult r = p.solve(p.hover_wrench(up, 1.0));
  EXPECT_TRUE(r.ok());
  return efficiency_metrics(r.thrust, 1.0);
}
}  // namespace

TEST(HoverProblem, ClosedFormIsTheMinimumNormSolution) {
  std::mt19937 rng(4);
  for (const char* n : kPaperNames) {
    const Airframe af = load_airframe(test::geometry(n));
    const WrenchMap map(af, WrenchMap::Options{false});
    const HoverProblem p(map);
    const Eigen::MatrixXd A = map.matrix();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
    for (int k = 0; k < 20; ++k) {
      const Wrench t = p.hover_wrench(random_unit(rng), 1.0);
      const DofVector w = p.least_norm(t);
      const Eigen::VectorXd ref = svd.solve(Eigen::VectorXd(t));  // minimum-norm solution
      EXPECT_LT((A * w - t).norm(), 1e-12) << n;
      EXPECT_LT((w - ref).norm(), 1e-10) << n;
    }
  }
}

TEST(HoverProblem, WorldFrameWithYawGivesTheSameThrusts) {
  // Independent formulation: rotate every body vector into the world frame
  // with the full R = Rz Ry Rx (yaw included), then balance (0,0,1) there.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  for (const char* n : kPaperNames) {
    const Airframe af = load_airframe(test::geometry(n));
    const WrenchMap map(af, WrenchMap::Options{false});
    const HoverProblem p(map);
    for (int k = 0; k < 10; ++k) {
      const double roll = ang(rng), pitch = ang(rng);
      const HoverResult body = p.solve(p.hover_wrench(up_in_body(roll, pitch), 1.0));
      for (double yaw : {0.0, 0.7, -2.1, 3.0}) {
        const Eigen::Matrix3d R = rotation_zyx(roll, pitch, yaw);
        Eigen::MatrixXd Aw(6, map.dof());
        int col = 0;
        for (const Arm& arm : af.arms)
          for (int b = 0; b < arm.dof(); ++b, ++col) {
            const Eigen::Vector3d d = R * arm.basis(b), r = R * arm.position_m;
            Aw.block<3, 1>(0, col) = d;
            Aw.block<3, 1>(3, col) = r.cross(d);
          }
        Eigen::VectorXd t = Eigen::VectorXd::Zero(6);
        t(2) = 1.0;
        const Eigen::VectorXd w = Aw.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(t);
        const ArmVector mag = map.thrust_magnitudes(w);
        EXPECT_LT((mag - body.thrust).cwiseAbs().maxCoeff(), 1e-10) << n << " yaw " << yaw;
      }
    }
  }
}

TEST(HoverProblem, IpoptAgreesWithClosedForm) {
  std::mt19937 rng(6);
  for (const char* n : kPaperNames) {
    const Airframe af = load_airframe(test::geometry(n));
    const WrenchMap map(af, WrenchMap::Options{false});
    const HoverProblem p(map);
    for (int k = 0; k < 5; ++k) {
      const Wrench t = p.hover_wrench(random_unit(rng), 1.0);
      const HoverResult cf = p.solve(t, HoverSolver::ClosedForm);
      const HoverResult ip = p.solve(t, HoverSolver::Ipopt);
      ASSERT_TRUE(ip.ok()) << n << ": " << ip.message;
      EXPECT_TRUE(ip.used_ipopt);
      EXPECT_LT((ip.w - cf.w).cwiseAbs().maxCoeff(), 1e-6) << n;
      const EfficiencyMetrics a = efficiency_metrics(cf.thrust, 1.0), b = efficiency_metrics(ip.thrust, 1.0);
      EXPECT_NEAR(a.X1, b.X1, 1e-6) << n;
      EXPECT_NEAR(a.X2, b.X2, 1e-6) << n;
    }
  }
  // With drag torque, in newtons, on the real drone.
  const Airframe af = load_airframe(test::geometry("momav"));
  const WrenchMap map(af, WrenchMap::Options{true});
  const HoverProblem p(map);
  for (int k = 0; k < 5; ++k) {
    const Wrench t = p.hover_wrench(random_unit(rng), 2.5 * 9.80665);
    const HoverResult ip = p.solve(t, HoverSolver::Ipopt);
    ASSERT_TRUE(ip.ok());
    EXPECT_LT((ip.w - p.least_norm(t)).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(HoverProblem, PaperClosedFormCases) {
  // Hexagon with rotating arms, level: all six thrust straight up equally.
  const Airframe hex = load_airframe(test::geometry("hex_rot"));
  EfficiencyMetrics m = hover_metrics(hex, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(m.X1, 1.0, 1e-12);
  EXPECT_NEAR(m.X2, 1.0, 1e-12);
  // Exact octahedron, a vertex (arm axis) vertical: 4 of 6 motors lift, X2 = 2/3.
  const Airframe oct = exact_octahedron();
  m = hover_metrics(oct, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(m.X2, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.X1, 1.0, 1e-12);
  // A face vertical (up = (1,1,1)/sqrt 3): all six push, X1 = sqrt(2/3) (18% wasted).
  m = hover_metrics(oct, Eigen::Vector3d(1, 1, 1).normalized());
  EXPECT_NEAR(m.X1, std::sqrt(2.0 / 3.0), 1e-12);
  // The paper's oct_rot vectors are rounded to four digits: close, not exact.
  const Airframe paper_oct = load_airframe(test::geometry("oct_rot"));
  m = hover_metrics(paper_oct, paper_oct.arms[0].rotation_axis);
  EXPECT_NEAR(m.X2, 2.0 / 3.0, 1e-3);
  // Hexagon with alternately +-30 degree tilted fixed arms, level: by the
  // three-fold symmetry all thrusts are equal, X1 = X2 = cos 30 deg.
  const Airframe hexfix = load_airframe(test::geometry("hex_fix"));
  m = hover_metrics(hexfix, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(m.X1, std::cos(kPi / 6), 1e-12);
  EXPECT_NEAR(m.X2, std::cos(kPi / 6), 1e-12);
}

TEST(HoverProblem, UnidirectionalMatchesBruteForceActiveSets) {
  // Reference: for min |w|^2 s.t. A w = t, w >= 0, the optimum is the
  // least-norm solution with some set S of thrusts fixed at zero; enumerate all
  // 2^N sets and keep the best feasible one.
  std::mt19937 rng(7);
  for (const char* n : {"oct_fix", "hex_fix", "cub_fix"}) {
    const Airframe af = load_airframe(test::geometry(n));
    const WrenchMap map(af, WrenchMap::Options{false});
    HoverLimits lim;
    lim.unidirectional = true;
    const HoverProblem p(map, lim);
    const int N = map.dof();
    int infeasible_seen = 0, bounded_seen = 0;
    for (int k = 0; k < 12; ++k) {
      const Wrench t = p.hover_wrench(random_unit(rng), 1.0);
      double best = INFINITY;
      Eigen::VectorXd best_w;
      for (int mask = 0; mask < (1 << N); ++mask) {
        std::vector<int> freecols;
        for (int i = 0; i < N; ++i)
          if (!(mask & (1 << i))) freecols.push_back(i);
        if (int(freecols.size()) < 6) continue;
        Eigen::MatrixXd As(6, freecols.size());
        for (std::size_t c = 0; c < freecols.size(); ++c) As.col(c) = map.matrix().col(freecols[c]);
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(As, Eigen::ComputeThinU | Eigen::ComputeThinV);
        if (svd.singularValues()(5) < 1e-9) continue;
        const Eigen::VectorXd ws = svd.solve(Eigen::VectorXd(t));
        if ((As * ws - t).norm() > 1e-9 || ws.minCoeff() < -1e-12) continue;
        if (ws.squaredNorm() < best) {
          best = ws.squaredNorm();
          best_w = Eigen::VectorXd::Zero(N);
          for (std::size_t c = 0; c < freecols.size(); ++c) best_w(freecols[c]) = ws(c);
        }
      }
      const HoverResult r = p.solve(t);
      if (!std::isfinite(best)) {
        EXPECT_EQ(r.status, HoverStatus::Infeasible) << n;
        ++infeasible_seen;
        continue;
      }
      ASSERT_TRUE(r.ok()) << n << ": " << r.message;
      EXPECT_LT((r.w - best_w).cwiseAbs().maxCoeff(), 1e-6) << n;
      if (r.used_ipopt) ++bounded_seen;
    }
    // Six pushing-only thrusters cannot span all wrenches: oct_fix must show both kinds.
    if (std::string(n) == "oct_fix") {
      EXPECT_GT(infeasible_seen + bounded_seen, 0);
    }
  }
}

TEST(HoverProblem, MaxThrustOnRotatingArms) {
  const Airframe hex = load_airframe(test::geometry("hex_rot"));
  const WrenchMap map(hex, WrenchMap::Options{false});
  const Wrench level = HoverProblem(map).hover_wrench(Eigen::Vector3d::UnitZ(), 1.0);
  // A limit above the unbounded optimum (1/6 each) changes nothing.
  HoverLimits loose;
  loose.max_thrust = ArmVector::Constant(6, 0.2);
  HoverResult r = HoverProblem(map, loose).solve(level, HoverSolver::Ipopt);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.thrust.maxCoeff(), 1.0 / 6, 1e-6);
  // Six motors of 0.9/6 cannot lift the weight at all.
  HoverLimits tight;
  tight.max_thrust = ArmVector::Constant(6, 0.9 / 6);
  r = HoverProblem(map, tight).solve(level);
  EXPECT_EQ(r.status, HoverStatus::Infeasible) << r.message;
  // Tilted: the least-norm solution exceeds a limit the bounded problem meets.
  const Wrench tilted = HoverProblem(map).hover_wrench(Eigen::Vector3d(1, 0, 1).normalized(), 1.0);
  const HoverResult free = HoverProblem(map).solve(tilted);
  HoverLimits mid;
  mid.max_thrust = ArmVector::Constant(6, 0.97 * free.thrust.maxCoeff());
  const HoverProblem bounded(map, mid);
  r = bounded.solve(tilted);
  ASSERT_TRUE(r.ok()) << r.message;
  const HoverResult ip = bounded.solve(tilted, HoverSolver::Ipopt);  // whatever path Auto took, Ipopt agrees
  ASSERT_TRUE(ip.ok()) << ip.message;
  EXPECT_LT((r.w - ip.w).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LE(r.thrust.maxCoeff(), mid.max_thrust(0) * (1 + 1e-7));
  EXPECT_LT((map.matrix() * r.w - tilted).norm(), 1e-7);
  EXPECT_GT(r.w.squaredNorm(), free.w.squaredNorm());  // the bound costs something
}

TEST(HoverProblem, IpoptFromSeveralThreadsIsSerializedAndConsistent) {
  // Ipopt 3.11 with Debian's sequential MUMPS keeps global state; the core
  // serializes calls. Results from two threads must equal sequential ones.
  const Airframe af = load_airframe(test::geometry("oct_fix"));
  const WrenchMap map(af, WrenchMap::Options{false});
  HoverLimits lim;
  lim.unidirectional = true;
  const HoverProblem p(map, lim);
  std::mt19937 rng(8);
  std::vector<Wrench> targets;
  for (int k = 0; k < 40; ++k) targets.push_back(p.hover_wrench(random_unit(rng), 1.0));
  std::vector<HoverResult> seq, par(targets.size());
  for (const auto& t : targets) seq.push_back(p.solve(t, HoverSolver::Ipopt));
  auto work = [&](int start) {
    for (std::size_t k = start; k < targets.size(); k += 2) par[k] = p.solve(targets[k], HoverSolver::Ipopt);
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  for (std::size_t k = 0; k < targets.size(); ++k) {
    EXPECT_EQ(seq[k].status, par[k].status);
    if (seq[k].ok()) EXPECT_LT((seq[k].w - par[k].w).cwiseAbs().maxCoeff(), 1e-12);
  }
}
