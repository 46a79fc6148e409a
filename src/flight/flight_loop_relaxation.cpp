// The flight loop's reaction to a failure that leaves the commanded
// orientation infeasible (FlightLoop with a SetpointRelaxation,
// flight/setpoint_relaxation.hpp): kept apart from flight_loop.cpp.
#include "flight/flight_loop.hpp"
#include "flight/setpoint_relaxation.hpp"

namespace momav::flight {

bool FlightLoop::relaxation_landing() const { return relax_ && relax_->landing(); }

Setpoint FlightLoop::relaxed_setpoint(const Setpoint& sp, double now, double dt) {
  const RelaxationStep st = relax_->step(sp, now, dt, pose_sample_.position_m, pid_.velocity_estimate(), log_);
  if (st.disarm && arming_.armed()) {
    arming_.request_disarm();
    done_ = true;
    log_.event(now, st.why);
  }
  return st.setpoint;
}

}  // namespace momav::flight
