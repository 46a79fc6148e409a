// The pseudoinverse allocator (flight/allocation/pinv_allocator.hpp).
#include "flight/allocation/pinv_allocator.hpp"

#include <algorithm>
#include <cmath>

namespace momav::flight {
using namespace momav::core;

PinvAllocator::PinvAllocator(const Airframe& airframe, const AllocatorSettings& settings)
    : model_(airframe, settings) {
  reset();
}

void PinvAllocator::reset() {
  out_ = AllocatorOutput{};
  out_.throttle = ArmVector::Zero(model_.arms());
  out_.arm_angle_rad = ArmVector::Zero(model_.arms());
  stats_ = AllocatorStats{};
  have_prev_ = false;
}

void PinvAllocator::reset(const ArmVector& arm_angle_rad) {
  reset();
  if (arm_angle_rad.size() == model_.arms()) {
    out_.arm_angle_rad = arm_angle_rad;
    have_prev_ = true;
  }
}

const AllocatorOutput& PinvAllocator::allocate(const AllocatorInput& in) {
  const Wrench t = body_wrench(in);
  ArmVector u, a;
  const ArmVector prev = out_.arm_angle_rad;
  model_.pseudoinverse(t, have_prev_ ? &prev : nullptr, u, a);
  ++stats_.solves;
  bool finite = u.allFinite() && a.allFinite();
  if (!finite) {
    ++stats_.nonfinite;
    u.setZero();
    a = prev;
  }
  for (int i = 0; i < u.size(); ++i) u(i) = std::clamp(u(i), 0.0, 1.0);
  out_.throttle = u;
  out_.arm_angle_rad = a;
  // A NaN/inf request (bad input upstream) gives zero throttles and reports
  // a fault for this tick (the pseudoinverse has nothing to latch).
  out_.status = finite ? AllocatorStatus::Converged : AllocatorStatus::Fault;
  out_.fault = !finite;
  out_.iterations = 0;
  out_.hit_max_iter = false;
  out_.objective = 0;
  out_.consecutive_failures = 0;
  out_.residual = (model_.wrench(u, a) - t).norm();
  have_prev_ = finite;
  return out_;
}

}  // namespace momav::flight
