#pragma once
// Orientation grids for maps over orientations (docs/conventions.md).
//  * "paper": roll and pitch from -180 to 180 degrees in 2 degree steps
//    (181 x 181), yaw 0, R = Rz Ry Rx: the paper's grid.
//  * "paper:STEP": the same with another step in degrees (must divide 360).
//  * "sphere:N": N near-uniform directions of "up" in the body frame
//    (Fibonacci lattice), stored as the (roll, pitch) with yaw 0 that gives
//    them. Hover efficiency depends on the orientation only through the
//    gravity direction in the body frame (yaw turns the wrench about the
//    vertical, which the hover condition does not see), so the sphere of
//    gravity directions covers all of SO(3) with no distortion.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace momav::core {

struct Orientation {
  double roll_deg = 0, pitch_deg = 0, yaw_deg = 0;
  Eigen::Vector3d up_body;  // world up (0,0,1) in the body frame
};

struct OrientationGrid {
  std::string spec;  // as given, e.g. "paper" or "sphere:2000"
  enum class Kind { RollPitch, Sphere } kind = Kind::RollPitch;
  int rows = 0, cols = 0;  // roll-pitch grid: rows = roll values, cols = pitch values
  std::vector<Orientation> points;
};

// Parses a grid spec; throws InputError on a bad one.
OrientationGrid make_grid(const std::string& spec);
OrientationGrid roll_pitch_grid(double step_deg);
OrientationGrid sphere_grid(int n);

}  // namespace momav::core
