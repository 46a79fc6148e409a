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
// Before these stages the FORCE CONE (when given): the force is projected
// (Euclidean, closed form) onto the set
//   C = { F : F . up >= f_min,  |F - (F . up) up| <= tan(theta) (F . up) },
// up the world's up direction (in the body frame: up_b = R^T e_z), theta the
// cone's half-angle and f_min the least upward force; the torque is kept.
// Why a cone: a rotating arm turns its thrust within the plane normal to its
// axis. Asked for a force direction d, an arm thrusts roughly along d's
// projection onto that plane; going from hover (d = up) to a d tilted by
// theta, that projection keeps pointing to the same side as up's
// (proj(d) . proj(up) = sin g sin(g - theta) >= 0 for the worst d, g the
// angle between up and the arm's axis line) exactly while theta <= g: past
// it the arm would have to swing through its axis (the dead zone: thrust
// sideways, a half turn of the arm). So theta = min_i g_i - margin, with g_i
// taken at the airframe's level hover (up = body z): force_cone_half_angle().
// A downward (or sideways) force, which would turn every arm round, never
// reaches the allocator.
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
  bool cone_projected = false;  // the force was outside the force cone
};

struct ForceCone {
  double half_angle_rad = 0;  // theta
  double min_lift_N = 0;      // f_min
};
// theta for an airframe: the smallest angle between the body z axis and a
// rotating arm's axis line, less margin_rad (at least 5 degrees; an airframe
// without rotating arms: 90 degrees less the margin).
double force_cone_half_angle(const core::Airframe& airframe, double margin_rad);
// The Euclidean projection of `force` onto C (above); `up` a unit vector.
Eigen::Vector3d project_into_force_cone(const Eigen::Vector3d& force, const Eigen::Vector3d& up, const ForceCone& cone);

// Largest k in [0, 1] with max_i |x0_i + k (x1_i - x0_i)| <= u_max, x0
// assumed inside (interleaved (c, s) pairs).
double largest_inside_scale(const core::DofVector& x0, const core::DofVector& x1, int arms, double u_max);

// `cone`: the force cone around reference_force_body's direction (nullptr: none).
LimitedWrench limit_wrench(const AllocationModel& model, const core::Wrench& target, const Eigen::Vector3d& reference_force_body,
                           double u_max = 1.0, const ForceCone* cone = nullptr);

}  // namespace momav::flight
