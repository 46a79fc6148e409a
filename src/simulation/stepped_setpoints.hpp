#pragma once
// The reference jumping (`--inject setpoint-step:DX,DY,DZ@T_S`): the flown
// set-points plus every step whose simulated time has come, from then on.
// The flight loop asks for set-points in its own time since arming; the
// simulation tells this source when that was (set_armed_at), so a step lands
// at its simulated time. Velocities and accelerations are the inner source's
// (a step has none: it is the jump a shaper must take out). No allocation.
#include <array>

#include "flight/setpoint_source.hpp"
#include "simulation/fault_injection.hpp"

namespace momav::simulation {

class SteppedSetpoints final : public flight::SetpointSource {
 public:
  static constexpr int kMaxSteps = 16;
  explicit SteppedSetpoints(const flight::SetpointSource& inner) : inner_(inner) {}
  // A setpoint-step injection; false for another kind or when kMaxSteps are given.
  bool add_step(const Injection& f);
  // Simulated time of arming (negative: not armed yet).
  void set_armed_at(double t_s) { armed_at_s_ = t_s; }
  flight::Setpoint at(double t_s) const override;
  double duration_s() const override { return inner_.duration_s(); }

 private:
  const flight::SetpointSource& inner_;
  std::array<Injection, kMaxSteps> steps_{};
  int n_ = 0;
  double armed_at_s_ = -1;
};

}  // namespace momav::simulation
