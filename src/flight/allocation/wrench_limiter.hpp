#pragma once
// Brings a wrench set-point the motors cannot produce back inside what they
// can, instead of letting the allocator fail.
//
// "Producible" here: the least-norm allocation (the pseudoinverse on the
// (c_i, s_i) space, flight/allocation/allocation_model.hpp) has every throttle
// u_i = |(c_i, s_i)| <= u_max. That allocation is exact for any wrench, so a
// producible wrench always has a valid allocation (u in [0, 1], residual 0),
// whatever the SQP does. Because (c, s) is linear in the wrench and u_i is
// the norm of a 2-vector, the largest scale along a straight line of
// wrenches has a closed form per arm (a quadratic), no search.
//
// What is kept first: the TORQUE. With F_ref the reference force (gravity
// compensation m g up_b in the body frame, or 0 without a mass):
//  1. keep the requested torque and scale the force's departure from F_ref:
//     F = F_ref + k (F - F_ref), the largest k in [0, 1] that is producible;
//  2. if even (F_ref, M) is not producible: F = F_ref and the torque is
//     scaled, M = k M;
//  3. if F_ref alone is not producible (the airframe cannot hover at this
//     orientation), the whole wrench is scaled towards zero and the result is
//     reported as unproducible (the allocator counts it towards max_fail).
// Why torque first: the torque holds the orientation, and the force is
// applied through that orientation; a fully actuated airframe that loses its
// attitude also loses the direction of its force, while a force shortfall
// is a position error the PID recovers from (this mirrors the usual
// attitude-first desaturation of multirotors).
#include "flight/allocation/allocation_model.hpp"

namespace momav::flight {

enum class WrenchLimit { Inside, ForceScaled, TorqueScaled, Unproducible };
const char* to_string(WrenchLimit l);

struct LimitedWrench {
  core::Wrench wrench;            // body frame, producible unless Unproducible
  WrenchLimit limit = WrenchLimit::Inside;
  double scale = 1.0;       // k of the stage that applied
};

// Largest k in [0, 1] with max_i |x0_i + k (x1_i - x0_i)| <= u_max, x0
// assumed inside (interleaved (c, s) pairs).
double largest_inside_scale(const core::DofVector& x0, const core::DofVector& x1, int arms, double u_max);

LimitedWrench limit_wrench(const AllocationModel& model, const core::Wrench& target, const Eigen::Vector3d& reference_force_body,
                           double u_max = 1.0);

}  // namespace momav::flight
