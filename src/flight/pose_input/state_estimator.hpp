#pragma once
// State estimation from motion-capture poses: position, orientation,
// velocity and angular velocity for the pose controller.
//
// PolynomialFit, the real setup's method (operator-interface.md:
// "a local polynomial fit (order 2) over a window of 24 samples (0.1 s)"):
// over the newest `window` poses, least-squares fit of p(tau) = c0 + c1 tau +
// c2 tau^2 (tau = frame time minus the newest frame's time) per axis, and the
// same for the orientation, as rotation vectors of q_k q_newest^-1 (world
// frame). Velocity = c1, angular velocity (world) = c1 of the rotation fit,
// pose = the fit at tau = latency_compensation_s (0: at the newest frame).
// Frame times are the source's own (Motive's timestamps), so the fit sees the
// true 1/240 s spacing whatever the loop rate or the arrival jitter; a
// dropped or occluded frame is simply absent (never a repeated sample).
// Samples older than max_age_s are not used.
//
// Difference (the library default; `momav fly` uses polyfit): the old estimator (the previous pose differenced, first-order
// low-pass at derivative_cutoff_hz, no smoothing of the pose).
// No allocation.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>

#include "flight/pose_input/pose_source.hpp"

namespace momav::flight {

enum class EstimatorKind { PolynomialFit, Difference };
// "polyfit" | "difference" (InputError naming `option` otherwise).
EstimatorKind parse_estimator_kind(const std::string& s, const std::string& option = "--estimator");
const char* to_string(EstimatorKind k);

struct StateEstimatorOptions {
  EstimatorKind kind = EstimatorKind::Difference;
  int window = 24;                       // samples (at most kMaxWindow)
  int order = 2;                         // 1 or 2
  double max_age_s = 0.25;               // samples older than this (frame time) are not used
  double latency_compensation_s = 0.0;   // extrapolate the fit this far ahead of the newest frame
  double derivative_cutoff_hz = 40.0;    // Difference only
};

struct StateEstimate {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();  // world frame
};

class StateEstimator {
 public:
  static constexpr int kMaxWindow = 64;
  explicit StateEstimator(const StateEstimatorOptions& o = {});
  void reset();
  const StateEstimatorOptions& options() const { return o_; }
  // A new measurement (call only for a new pose). receive_time_s: the
  // loop's clock when it arrived (used when the pose carries no frame time).
  void add(const PoseSample& s, double receive_time_s);
  const StateEstimate& estimate() const { return est_; }
  int samples() const { return n_; }

 private:
  void fit();
  StateEstimatorOptions o_;
  std::array<double, kMaxWindow> t_{};
  std::array<Eigen::Vector3d, kMaxWindow> p_{};
  std::array<Eigen::Quaterniond, kMaxWindow> q_{};
  int head_ = 0, n_ = 0;  // ring: head_ = index of the newest
  double last_t_ = 0;
  StateEstimate est_;
};

}  // namespace momav::flight
