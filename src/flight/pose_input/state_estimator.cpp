// Pose -> state estimation (flight/pose_input/state_estimator.hpp).
#include "flight/pose_input/state_estimator.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "flight/pose_controller.hpp"
#include "io/errors.hpp"

namespace momav::flight {

EstimatorKind parse_estimator_kind(const std::string& s, const std::string& option) {
  if (s == "polyfit") return EstimatorKind::PolynomialFit;
  if (s == "difference") return EstimatorKind::Difference;
  throw InputError("", option, "expected polyfit or difference, got '" + s + "'");
}

const char* to_string(EstimatorKind k) { return k == EstimatorKind::PolynomialFit ? "polyfit" : "difference"; }

namespace {
Eigen::Quaterniond exp_rotation(const Eigen::Vector3d& r) {
  const double a = r.norm();
  if (a < 1e-15) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, r / a));
}
}  // namespace

StateEstimator::StateEstimator(const StateEstimatorOptions& o) : o_(o) {
  o_.window = std::clamp(o_.window, 2, kMaxWindow);
  o_.order = std::clamp(o_.order, 1, 2);
  reset();
}

void StateEstimator::reset() {
  n_ = 0;
  head_ = 0;
  est_ = StateEstimate{};
}

void StateEstimator::add(const PoseSample& s, double receive_time_s) {
  double t = s.time_s != 0 ? s.time_s : receive_time_s;
  // A time that does not advance (or a clock reset) restarts the window.
  if (n_ > 0 && !(t > last_t_)) {
    if (t == last_t_) return;  // the same frame again: not a new measurement
    n_ = 0;
  }
  const double dt = t - last_t_;
  last_t_ = t;
  if (o_.kind == EstimatorKind::Difference) {
    if (n_ > 0 && dt > 0) {
      const double alpha = 1.0 - std::exp(-2.0 * M_PI * o_.derivative_cutoff_hz * dt);
      est_.velocity_m_s += alpha * ((s.position_m - est_.position_m) / dt - est_.velocity_m_s);
      est_.angular_velocity_rad_s +=
          alpha * (rotation_vector(s.orientation * est_.orientation.conjugate()) / dt - est_.angular_velocity_rad_s);
    }
    est_.position_m = s.position_m;
    est_.orientation = s.orientation;
    n_ = 1;
    return;
  }
  head_ = (head_ + 1) % kMaxWindow;
  t_[head_] = t;
  p_[head_] = s.position_m;
  q_[head_] = s.orientation;
  n_ = std::min(n_ + 1, o_.window);
  fit();
}

void StateEstimator::fit() {
  const Eigen::Vector3d& pn = p_[head_];
  const Eigen::Quaterniond qn = q_[head_];
  const Eigen::Quaterniond qn_inv = qn.conjugate();
  const double tn = t_[head_];
  // Samples within the window and max_age_s.
  int m = 0;
  for (int k = 0; k < n_; ++k) {
    const int i = (head_ - k + kMaxWindow) % kMaxWindow;
    if (tn - t_[i] > o_.max_age_s) break;
    ++m;
  }
  n_ = m;  // older ones are never used again
  const int order = std::min(o_.order, m - 1);
  if (order < 1) {
    est_.position_m = pn;
    est_.orientation = qn;
    est_.velocity_m_s.setZero();
    est_.angular_velocity_rad_s.setZero();
    return;
  }
  // Normal equations of the least-squares polynomial fit, in tau scaled by
  // the window span (well conditioned).
  const int i_old = (head_ - (m - 1) + kMaxWindow) % kMaxWindow;
  const double scale = std::max(tn - t_[i_old], 1e-6);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 3, 3> bp = Eigen::Matrix3d::Zero(), br = Eigen::Matrix3d::Zero();  // rows: coefficient
  for (int k = 0; k < m; ++k) {
    const int i = (head_ - k + kMaxWindow) % kMaxWindow;
    const double x = (t_[i] - tn) / scale;
    const Eigen::Vector3d phi(1.0, x, x * x);
    A.noalias() += phi * phi.transpose();
    const Eigen::Vector3d dp = p_[i] - pn;
    const Eigen::Vector3d r = rotation_vector(q_[i] * qn_inv);
    bp.noalias() += phi * dp.transpose();
    br.noalias() += phi * r.transpose();
  }
  Eigen::Matrix3d cp, cr;
  if (order == 1) {
    const Eigen::Matrix2d A2 = A.topLeftCorner<2, 2>();
    const Eigen::Matrix2d inv = A2.inverse();
    cp.setZero();
    cr.setZero();
    cp.topRows<2>() = inv * bp.topRows<2>();
    cr.topRows<2>() = inv * br.topRows<2>();
  } else {
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
    cp = ldlt.solve(bp);
    cr = ldlt.solve(br);
  }
  if (!cp.allFinite() || !cr.allFinite()) {
    est_.position_m = pn;
    est_.orientation = qn;
    return;
  }
  const double L = o_.latency_compensation_s / scale;
  const Eigen::Vector3d pos = cp.row(0).transpose() + L * cp.row(1).transpose() + L * L * cp.row(2).transpose();
  const Eigen::Vector3d rot = cr.row(0).transpose() + L * cr.row(1).transpose() + L * L * cr.row(2).transpose();
  const double Ld = 2.0 * L;  // derivative of the fit at tau = L, per unit x
  est_.position_m = pn + pos;
  est_.orientation = (exp_rotation(rot) * qn).normalized();
  est_.velocity_m_s = (cp.row(1).transpose() + Ld * cp.row(2).transpose()) / scale;
  est_.angular_velocity_rad_s = (cr.row(1).transpose() + Ld * cr.row(2).transpose()) / scale;
}

}  // namespace momav::flight
