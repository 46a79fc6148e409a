#pragma once
// The pseudoinverse allocator (../shared/reference/momav-airframe.md): each
// arm's thrust is mu (c_i z_i + s_i y_i), y_i = x_i x z_i; the 6 x 2N map from
// (c, s) to the body wrench (drag torque included) is solved by least norm,
// then u_i = hypot(c_i, s_i), a_i = atan2(s_i, c_i) unwrapped to stay within
// pi of the previous angle. The SQP allocator's initializer and fallback, and
// the paper's comparison allocator (it flips an arm by up to 180 degrees in
// one tick when that arm's (c, s) passes through zero).
#include "flight/allocation/allocation_model.hpp"
#include "flight/allocation/allocator.hpp"

namespace momav::flight {

class PinvAllocator final : public Allocator {
 public:
  PinvAllocator(const core::Airframe& airframe, const AllocatorSettings& settings = {});
  const AllocatorOutput& allocate(const AllocatorInput& in) override;
  void reset() override;
  void reset(const core::ArmVector& arm_angle_rad) override;
  const AllocatorOutput& last() const override { return out_; }
  const AllocatorStats& stats() const override { return stats_; }
  void set_failures(const core::ActuatorFailures& failures) override { model_.set_failures(failures); }
  const core::ActuatorFailures& failures() const override { return model_.failures(); }
  const char* name() const override { return "pinv"; }
  const AllocationModel& model() const { return model_; }

 private:
  AllocationModel model_;
  AllocatorOutput out_;
  AllocatorStats stats_;
  bool have_prev_ = false;
};

}  // namespace momav::flight
