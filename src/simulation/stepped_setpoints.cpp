#include "simulation/stepped_setpoints.hpp"

namespace momav::simulation {
using namespace momav::core;
using namespace momav::flight;

bool SteppedSetpoints::add_step(const Injection& f) {
  if (f.kind != InjectionKind::SetpointStep || n_ == kMaxSteps) return false;
  steps_[std::size_t(n_++)] = f;
  return true;
}

Setpoint SteppedSetpoints::at(double t) const {
  Setpoint s = inner_.at(t);
  if (armed_at_s_ < 0) return s;
  const double sim_t = armed_at_s_ + t;
  for (int k = 0; k < n_; ++k)
    if (sim_t + 1e-12 >= steps_[std::size_t(k)].at_s) s.position_m += steps_[std::size_t(k)].offset_m;
  return s;
}

}  // namespace momav::simulation
