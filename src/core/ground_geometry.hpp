#pragma once
// Where the airframe can touch the ground, body frame, metres: the landing legs' tips, the motors
// (each arm's position_m) with their propellers (a disc of propeller_radius_m about the motor,
// normal to the arm's thrust direction), and points of the hull. From the airframe file's
// `ground_contact:` section (docs/airframe-format.md):
//   ground_contact:
//     legs_m: [[x, y, z], ...]    # 3 to 16 leg tips
//     propeller_radius_m: 0.105   # optional (0: the motors only)
//     hull_m: [[x, y, z], ...]    # optional, up to 16 points of the body
// (its contact model keys, stiffness_N_m, damping_N_s_m, friction: plant/ground_contact.hpp).
// The legs carry the drone; anything else touching the ground with the motors running is a crash.
// The centre of mass is the body origin (as the rigid body, plant/rigid_body.hpp, and the wrench
// map assume).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/airframe.hpp"

namespace YAML {
class Node;
}

namespace momav::core {

struct AirframeFile;

struct GroundGeometry {
  std::vector<Eigen::Vector3d> legs_m;
  double propeller_radius_m = 0;
  std::vector<Eigen::Vector3d> hull_m;
};

// The geometry keys of the section node (other keys are left to the caller's key check);
// InputError naming the file and field. nullopt when the node is undefined.
std::optional<GroundGeometry> parse_ground_geometry(const YAML::Node& section, const std::string& file);
std::optional<GroundGeometry> ground_geometry(const AirframeFile& file);

// How far the lowest leg tip is below the body origin (m): the body origin rests this high.
double leg_rest_depth_m(const GroundGeometry& g);
// Static stability on the legs for the world's up direction in the body frame (unit): the
// vertical through the centre of mass meets the plane of the lowest leg tips inside the legs'
// support polygon (the convex hull of their tips seen along body z). False when up_b points into
// the lower half (the legs above the body).
bool stands_on_legs(const GroundGeometry& g, const Eigen::Vector3d& up_b);
// The smallest tilt (rad) from level at which stands_on_legs fails: atan(d / h) over the support
// polygon's nearest edge, d its distance from the body z axis, h the rest depth. MOMAV's three
// legs at radius 0.1543 m, 0.22 m deep: atan(0.0772 / 0.22) = 19.3 deg. 0 when the body z axis
// misses the polygon.
double tip_over_angle_rad(const GroundGeometry& g);
// The farthest any contact point can be from the body origin (m): leg tips, hull points, and
// each motor's distance plus the propeller radius.
double frame_reach_m(const GroundGeometry& g, const Airframe& af);

}  // namespace momav::core
