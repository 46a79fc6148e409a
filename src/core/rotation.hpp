#pragma once
// Rotations, stated once for the whole project (docs/conventions.md):
// body-to-world rotation R = Rz(yaw) * Ry(pitch) * Rx(roll) (intrinsic ZYX,
// "yaw-pitch-roll"); a body vector v_b is v_w = R v_b in the world frame.
// World frame: z up, gravity along -z. Angles in radians inside the code,
// degrees on the command line and in CSV/JSON fields named *_deg.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace momav::core {

constexpr double kPi = 3.14159265358979323846;
inline double deg2rad(double d) { return d * kPi / 180.0; }
inline double rad2deg(double r) { return r * 180.0 / kPi; }

inline Eigen::Matrix3d rotation_zyx(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

inline Eigen::Quaterniond quaternion_zyx(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

// The world "up" direction (0,0,1) expressed in the body frame, R^T e_z.
// Hover needs the motors' total force along it. Gravity in the body frame is
// its negative. Independent of yaw:
//   up_b = (-sin(pitch), cos(pitch) sin(roll), cos(pitch) cos(roll)).
inline Eigen::Vector3d up_in_body(double roll, double pitch) {
  return {-std::sin(pitch), std::cos(pitch) * std::sin(roll), std::cos(pitch) * std::cos(roll)};
}

// Inverse of up_in_body for yaw = 0: roll in (-pi, pi], pitch in [-pi/2, pi/2].
inline void roll_pitch_from_up(const Eigen::Vector3d& up_b, double& roll, double& pitch) {
  const Eigen::Vector3d u = up_b.normalized();
  pitch = std::asin(std::clamp(-u.x(), -1.0, 1.0));
  roll = std::atan2(u.y(), u.z());
}

// ZYX Euler angles (roll, pitch, yaw) of a rotation matrix.
inline Eigen::Vector3d euler_zyx(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  return {roll, pitch, yaw};
}

}  // namespace momav::core
