// The paper's SQP allocator and its guarded variant
// (flight/allocation/sqp_allocator.hpp).
#include "flight/allocation/sqp_allocator.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "flight/allocation/wrench_limiter.hpp"

namespace momav::flight {
using namespace momav::core;

using Vec6 = Eigen::Matrix<double, 6, 1>;

SqpAllocator::SqpAllocator(const Airframe& airframe, const AllocatorSettings& settings) : model_(airframe, settings) {
  if (airframe.mass_kg) hover_force_N_ = *airframe.mass_kg * airframe.gravity_m_s2;
  const int n = model_.arms();
  H_.resize(2 * n + 6, 2 * n + 6);
  K_.resize(2 * n + 6);
  step_.resize(2 * n + 6);
  lu_ = Eigen::PartialPivLU<Kkt>(2 * n + 6);
  reset();
}

void SqpAllocator::reset() {
  const int n = model_.arms();
  out_ = AllocatorOutput{};
  out_.throttle = ArmVector::Zero(n);
  out_.arm_angle_rad = ArmVector::Zero(n);
  stats_ = AllocatorStats{};
  u_ = ArmVector::Zero(n);
  a_ = ArmVector::Zero(n);
  a_prev_ = ArmVector::Zero(n);
  lambda_.setZero();
  have_prev_ = false;
  have_history_ = false;
  fault_ = false;
  consecutive_failures_ = 0;
  rho_ = 0;
}

void SqpAllocator::reset(const ArmVector& arm_angle_rad) {
  reset();
  if (arm_angle_rad.size() == model_.arms() && arm_angle_rad.allFinite()) {
    a_prev_ = arm_angle_rad;
    have_history_ = true;
  }
}

void SqpAllocator::warm_start(const ArmVector& throttle, const ArmVector& arm_angle_rad, double dt_s) {
  u_ = throttle;
  a_ = arm_angle_rad;
  a_prev_ = arm_angle_rad;
  out_.throttle = throttle;
  out_.arm_angle_rad = arm_angle_rad;
  have_prev_ = true;
  have_history_ = true;
  fault_ = false;
  consecutive_failures_ = 0;
  estimate_multipliers(dt_s);
}

// Least-squares multipliers for the stationarity condition
// J^T l = -grad O, J = [G_u G_a]: a consistent lambda for a new start point.
void SqpAllocator::estimate_multipliers(double dt) {
  model_.objective_derivatives(u_, a_, a_prev_, dt, od_);
  model_.constraint_jacobian(u_, a_, Gu_, Ga_);
  const Eigen::Matrix<double, 6, 6> JJt = Gu_ * Gu_.transpose() + Ga_ * Ga_.transpose();
  const Vec6 Jg = Gu_ * od_.Ou + Ga_ * od_.Oa;
  lambda_ = -JJt.ldlt().solve(Jg);
  if (!lambda_.allFinite()) lambda_.setZero();
}

void SqpAllocator::initialize_from_pinv(const Wrench& t) {
  model_.pseudoinverse(t, have_history_ ? &a_prev_ : nullptr, u_, a_);
  if (!have_history_) {
    a_prev_ = a_;
    have_history_ = true;
  }
}

bool SqpAllocator::restore_feasibility(const Wrench& t) {
  model_.constraint_jacobian(u_, a_, Gu_, Ga_);
  const Wrench G = model_.constraint(u_, a_, t);
  const Eigen::Matrix<double, 6, 6> M = Gu_ * Gu_.transpose();
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(M);
  if (ldlt.info() != Eigen::Success) return false;
  const ArmVector du = -(Gu_.transpose() * ldlt.solve(G));
  if (!du.allFinite()) return false;
  u_ += du;
  return u_.minCoeff() >= 0.0 && u_.maxCoeff() <= 1.0 && model_.constraint(u_, a_, t).norm() < model_.settings().tol_G;
}

double SqpAllocator::merit(const ArmVector& u, const ArmVector& a, const Wrench& t, double dt, double rho) const {
  return model_.objective(u, a, a_prev_, dt) + rho * model_.constraint(u, a, t).lpNorm<1>();
}

// Alg. 1 as written: the full KKT matrix H (Eq. H) and K (Eq. K), solved by
// PartialPivLU as on the drone.
bool SqpAllocator::direction_paper(const Wrench& t, double dt, ArmVector& du, ArmVector& da, Vec6& dl) {
  const int n = model_.arms();
  model_.objective_derivatives(u_, a_, a_prev_, dt, od_);
  model_.constraint_jacobian(u_, a_, Gu_, Ga_, &Gua_, &Gaa_);
  const Wrench G = model_.constraint(u_, a_, t);
  H_.setZero();
  for (int i = 0; i < n; ++i) {
    const double hua = Gua_.col(i).dot(lambda_);
    H_(i, i) = od_.Ouu(i);
    H_(i, n + i) = hua;
    H_(n + i, i) = hua;
    H_(n + i, n + i) = od_.Oaa(i) + Gaa_.col(i).dot(lambda_);
  }
  H_.block(2 * n, 0, 6, n) = Gu_;
  H_.block(2 * n, n, 6, n) = Ga_;
  H_.block(0, 2 * n, n, 6) = Gu_.transpose();
  H_.block(n, 2 * n, n, 6) = Ga_.transpose();
  K_.head(n) = od_.Ou + Gu_.transpose() * lambda_;
  K_.segment(n, n) = od_.Oa + Ga_.transpose() * lambda_;
  K_.tail(6) = G;
  lu_.compute(H_);
  step_ = -lu_.solve(K_);
  du = step_.head(n);
  da = step_.segment(n, n);
  dl = step_.tail(6);
  return step_.allFinite();
}

// The guarded direction: the same KKT system with each arm's 2 x 2 Hessian
// block (u_i, a_i) made positive definite (it is indefinite when the
// constraint curvature G_aa : lambda outweighs the arm-velocity weight, e.g.
// at an idle arm), solved through the 6 x 6 Schur complement. The fixed
// point (K = 0) is unchanged; the direction is then a descent direction of
// the l1 merit function.
bool SqpAllocator::direction_guarded(const Wrench& t, double dt, ArmVector& du, ArmVector& da, Vec6& dl) {
  const int n = model_.arms();
  model_.objective_derivatives(u_, a_, a_prev_, dt, od_);
  model_.constraint_jacobian(u_, a_, Gu_, Ga_, &Gua_, &Gaa_);
  const Wrench G = model_.constraint(u_, a_, t);
  const AllocatorSettings& s = model_.settings();
  // Curvature floor on the arm-angle direction: the arm-velocity weight's own
  // curvature (plus a tiny multiple of the throttle weight for aw = 0). Only
  // blocks below it are modified, so where the per-tick problem is convex
  // enough the step is the exact Newton step.
  const double floor_aa = 2 * s.aw / (dt * dt) + 1e-8 * s.uw;
  // Per arm: W_i^-1 (symmetric 2 x 2), gradient g_i of the Lagrangian.
  ArmVector w11(n), w12(n), w22(n), gu(n), ga(n);
  Eigen::Matrix<double, 6, 6> S = Eigen::Matrix<double, 6, 6>::Zero();
  Vec6 r = G;  // S dl = G - J W^-1 g
  for (int i = 0; i < n; ++i) {
    const double huu = od_.Ouu(i);  // >= 2 uw > 0
    const double hua = Gua_.col(i).dot(lambda_);
    double haa = od_.Oaa(i) + Gaa_.col(i).dot(lambda_);
    const double schur = haa - hua * hua / huu;
    if (schur < floor_aa) haa += floor_aa - schur;
    const double det = huu * haa - hua * hua;
    w11(i) = haa / det;
    w12(i) = -hua / det;
    w22(i) = huu / det;
    gu(i) = od_.Ou(i) + Gu_.col(i).dot(lambda_);
    ga(i) = od_.Oa(i) + Ga_.col(i).dot(lambda_);
    const Wrench cu = Gu_.col(i), ca = Ga_.col(i);
    S.noalias() += w11(i) * cu * cu.transpose() + w12(i) * (cu * ca.transpose() + ca * cu.transpose()) +
                   w22(i) * ca * ca.transpose();
    r -= cu * (w11(i) * gu(i) + w12(i) * ga(i)) + ca * (w12(i) * gu(i) + w22(i) * ga(i));
  }
  Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(S);
  if (llt.info() != Eigen::Success) return false;
  dl = llt.solve(r);
  du.resize(n);
  da.resize(n);
  for (int i = 0; i < n; ++i) {
    const double hu = gu(i) + Gu_.col(i).dot(dl);
    const double ha = ga(i) + Ga_.col(i).dot(dl);
    du(i) = -(w11(i) * hu + w12(i) * ha);
    da(i) = -(w12(i) * hu + w22(i) * ha);
  }
  return du.allFinite() && da.allFinite() && dl.allFinite();
}

// One solve in named steps: a latched fault answers zero throttle; the
// set-point wrench is limited to what the motors can produce; Newton
// iterations from the warm start; the guarded variant's recovery of a solve
// that did not converge cleanly; otherwise the pseudoinverse fallback and the
// max_fail count; then the output (throttles clamped to [0, 1]).
const AllocatorOutput& SqpAllocator::allocate(const AllocatorInput& in) {
  ++stats_.solves;
  if (fault_) return latched_fault_output();  // latched until reset()
  Wrench t = body_wrench(in);
  const double dt = in.dt_s;
  const bool input_ok = t.allFinite() && std::isfinite(dt) && dt > 0;
  out_.wrench_limited = false;
  const bool unproducible = input_ok && limit_setpoint_wrench(in, t);
  int iterations = 0;
  bool ok = false;
  if (input_ok) {
    ok = solve(t, dt, iterations);
  } else {
    ++stats_.nonfinite;
    out_.hit_max_iter = false;
  }
  if (unproducible) ok = false;
  out_.iterations = iterations;
  if (ok) {
    consecutive_failures_ = 0;
    out_.status = AllocatorStatus::Converged;
  } else {
    fall_back(t, dt, input_ok, unproducible);
  }
  return publish(t, dt, input_ok);
}

const AllocatorOutput& SqpAllocator::latched_fault_output() {
  out_.throttle.setZero();
  out_.status = AllocatorStatus::Fault;
  out_.fault = true;
  out_.iterations = 0;
  return out_;
}

// A set-point the motors cannot produce is brought back inside
// (flight/allocation/wrench_limiter.hpp: the torque is kept first). Only when
// even the reference (gravity compensation) is out of reach does the solve
// count as a failure: returns true then.
bool SqpAllocator::limit_setpoint_wrench(const AllocatorInput& in, Wrench& t) {
  const Eigen::Vector3d Fref = in.orientation.conjugate() * Eigen::Vector3d(0, 0, hover_force_N_);
  const LimitedWrench lw = limit_wrench(model_, t, Fref);
  if (lw.limit == WrenchLimit::Inside) return false;
  t = lw.wrench;
  out_.wrench_limited = true;
  ++stats_.limited;
  return lw.limit == WrenchLimit::Unproducible;
}

// Warm start (or the pseudoinverse start), Newton iterations, and the
// verdict on the final iterate. Returns whether (u_, a_, lambda_) is a valid
// allocation of `t`.
bool SqpAllocator::solve(const Wrench& t, double dt, int& iter) {
  if (!have_prev_) {
    initialize_from_pinv(t);
    estimate_multipliers(dt);
  } else {
    a_prev_ = out_.arm_angle_rad;  // the arm velocity is measured from the
                                   // previous output
    u_ = out_.throttle;
    a_ = out_.arm_angle_rad;
  }
  u_start_ = u_;
  a_start_ = a_;
  bool converged = false;
  // The best valid iterate (wrench within tol_G, throttles in [0, 1]).
  double best_O = std::numeric_limits<double>::infinity();
  bool ok = iterate(t, dt, iter, converged, best_O);
  const bool paper = model_.settings().variant == SqpVariant::Paper;
  const bool finite = u_.allFinite() && a_.allFinite() && lambda_.allFinite();
  out_.hit_max_iter = ok && !converged;
  if (out_.hit_max_iter) ++stats_.max_iter_hits;
  const bool in_range = finite && u_.minCoeff() >= 0.0 && u_.maxCoeff() <= 1.0;
  if (!paper && !(ok && converged && in_range)) {
    ok = recover(t, dt, finite, best_O);
  } else if (ok && !in_range) {
    ok = false;
  } else if (out_.hit_max_iter) {
    ok = false;  // the paper's variant: a fallback
  }
  if (!finite && !ok) ++stats_.nonfinite;
  return ok;
}

// Newton steps (Alg. 1), the step scaled to da_max / du_max and, in the
// guarded variant, backtracked on the l1 merit. Returns false on a singular
// direction or a non-finite iterate.
bool SqpAllocator::iterate(const Wrench& t, double dt, int& iter, bool& converged, double& best_O) {
  const AllocatorSettings& s = model_.settings();
  const bool paper = s.variant == SqpVariant::Paper;
  double O_prev = model_.objective(u_, a_, a_prev_, dt);
  ArmVector du, da;
  Vec6 dl;
  while (iter < s.max_iter) {
    ++iter;
    const bool dir_ok = paper ? direction_paper(t, dt, du, da, dl) : direction_guarded(t, dt, du, da, dl);
    if (!dir_ok) return false;
    const double max_da = da.cwiseAbs().maxCoeff(), max_du = du.cwiseAbs().maxCoeff();
    double alpha = 1.0;
    if (max_da > 0) alpha = std::min(alpha, s.da_max_rad / max_da);
    if (max_du > 0) alpha = std::min(alpha, s.du_max / max_du);
    if (!paper) alpha = backtrack(t, dt, du, da, dl, alpha);
    u_ += alpha * du;
    a_ += alpha * da;
    lambda_ += alpha * dl;
    const double O = model_.objective(u_, a_, a_prev_, dt);
    const double Gn = model_.constraint(u_, a_, t).norm();
    if (!std::isfinite(O) || !std::isfinite(Gn)) return false;
    if (!paper && Gn < s.tol_G && O < best_O && u_.minCoeff() >= 0.0 && u_.maxCoeff() <= 1.0) {
      best_O = O;
      u_best_ = u_;
      a_best_ = a_;
      lambda_best_ = lambda_;
    }
    const double rel = O > 0 ? std::abs(O - O_prev) / O : std::abs(O - O_prev);
    if (rel < s.tol_O && Gn < s.tol_G) {
      converged = true;
      return true;
    }
    O_prev = O;
  }
  return true;
}

// l1 merit O + rho ||G||_1, rho above the new multipliers' size; backtrack
// (Armijo) from the step limit `alpha`.
double SqpAllocator::backtrack(const Wrench& t, double dt, const ArmVector& du, const ArmVector& da, const Vec6& dl,
                               double alpha) {
  const Vec6 l_new = lambda_ + dl;
  rho_ = std::max(rho_, 1.5 * l_new.cwiseAbs().maxCoeff() + 1e-6);
  const Wrench G0 = model_.constraint(u_, a_, t);
  const double phi0 = model_.objective(u_, a_, a_prev_, dt) + rho_ * G0.lpNorm<1>();
  const double dphi = od_.Ou.dot(du) + od_.Oa.dot(da) - rho_ * G0.lpNorm<1>();
  if (dphi < 0) {
    for (int k = 0; k < 10; ++k) {
      const ArmVector ut = u_ + alpha * du, at = a_ + alpha * da;
      if (merit(ut, at, t, dt, rho_) <= phi0 + 1e-4 * alpha * dphi) break;
      alpha *= 0.5;
    }
  }
  return alpha;
}

// Guarded: out of iterations (or a converged iterate with a throttle outside
// [0, 1], or a singular direction) is not a failure while a valid allocation
// is at hand. Candidates: the best valid iterate, the last iterate and the
// start (the previous output) each made to meet the wrench exactly by the
// least-norm throttle correction at its arm angles (G is linear in u); the
// valid one with the lowest objective is returned, and the next tick
// continues from it. The paper's variant falls back to the pseudoinverse
// instead, which restarts the optimization from scratch (and can turn an arm
// by ~180 degrees).
bool SqpAllocator::recover(const Wrench& t, double dt, bool finite, double best_O) {
  double pick_O = best_O;
  const bool have_best = std::isfinite(best_O);
  if (finite && restore_feasibility(t)) {
    const double O = model_.objective(u_, a_, a_prev_, dt);
    if (O < pick_O) {
      pick_O = O;
      u_best_ = u_;
      a_best_ = a_;
      lambda_best_ = lambda_;
    }
  }
  u_ = u_start_;
  a_ = a_start_;
  if (restore_feasibility(t)) {
    const double O = model_.objective(u_, a_, a_prev_, dt);
    if (O < pick_O) {
      pick_O = O;
      u_best_ = u_;
      a_best_ = a_;
      estimate_multipliers(dt);
      lambda_best_ = lambda_;
    }
  }
  const bool ok = have_best || std::isfinite(pick_O);
  if (ok) {
    u_ = u_best_;
    a_ = a_best_;
    lambda_ = lambda_best_;
    ++stats_.early_exits;
  }
  return ok;
}

// A failed solve: the pseudoinverse answer, unwrapped against the previous
// output (exact for the limited wrench, so a valid allocation unless the
// wrench is unproducible); non-finite input, an unproducible wrench or a
// throttle above 1 count towards max_fail, which latches the fault.
void SqpAllocator::fall_back(const Wrench& t, double dt, bool input_ok, bool unproducible) {
  ++stats_.fallbacks;
  out_.status = AllocatorStatus::Fallback;
  bool counts = !input_ok || unproducible;  // towards max_fail
  if (input_ok) {
    const ArmVector ref = have_prev_ ? out_.arm_angle_rad : a_prev_;
    model_.pseudoinverse(t, have_history_ || have_prev_ ? &ref : nullptr, u_, a_);
    if (!u_.allFinite() || !a_.allFinite()) {
      u_.setZero();
      a_ = ref;
      counts = true;
    } else if (u_.maxCoeff() > 1.0 + 1e-9) {
      counts = true;
    }
    estimate_multipliers(dt);
  } else {
    u_.setZero();
    if (have_prev_) a_ = out_.arm_angle_rad;
    lambda_.setZero();
  }
  if (counts) {
    ++consecutive_failures_;
  } else {
    consecutive_failures_ = 0;
  }
  if (consecutive_failures_ >= model_.settings().max_fail) {
    fault_ = true;
    ++stats_.faults;
    u_.setZero();
    out_.status = AllocatorStatus::Fault;
  }
}

// The output: throttles clamped to [0, 1] (zero if not finite), arm angles,
// residual and objective of what is sent.
const AllocatorOutput& SqpAllocator::publish(const Wrench& t, double dt, bool input_ok) {
  for (int i = 0; i < model_.arms(); ++i) out_.throttle(i) = std::clamp(u_(i), 0.0, 1.0);
  if (!out_.throttle.allFinite()) out_.throttle.setZero();
  out_.arm_angle_rad = a_;
  out_.fault = fault_;
  out_.consecutive_failures = consecutive_failures_;
  out_.residual = input_ok ? (model_.wrench(out_.throttle, a_) - t).norm() : 0.0;
  out_.objective = input_ok ? model_.objective(out_.throttle, a_, a_prev_, dt) : 0.0;
  have_prev_ = a_.allFinite();
  return out_;
}

// Failed actuators: the model drops them; the warm start is made consistent
// (failed throttle 0, jammed arm at its angle) so the next solve carries on
// from the previous output with its multipliers.
void SqpAllocator::set_failures(const ActuatorFailures& f) {
  model_.set_failures(f);
  for (int i = 0; i < model_.arms(); ++i) {
    if (model_.motor_failed(i)) u_(i) = out_.throttle(i) = 0;
    if (model_.arm_jammed(i)) a_(i) = out_.arm_angle_rad(i) = a_prev_(i) = model_.jam_angle(i);
  }
}

}  // namespace momav::flight
