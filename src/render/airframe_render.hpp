#pragma once
// Headless 3D renders of an airframe with OSMesa (software OpenGL: no
// display, no GPU). Body sphere, arms as cylinders from the centre to each
// motor, propeller discs normal to each thrust direction and colored by spin
// direction, thrust arrows; two-light shading, anti-aliased by supersampling.
// World frame z up; the body is turned by the orientation R = Rz Ry Rx.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/airframe.hpp"
#include "render/image.hpp"

namespace momav::render {

struct RenderOptions {
  int width = 600, height = 600;
  int supersample = 3;  // render at N x the size and average N x N blocks
  double azimuth_deg = 30, elevation_deg = 22;  // camera direction from the centre (world frame)
  bool transparent = false;                     // transparent instead of white background
  Eigen::Vector3d orientation_deg = Eigen::Vector3d::Zero();  // roll, pitch, yaw of the body
  // Rotating arms' angles a_i (radians), one per rotating arm in file order.
  // Empty: the hover allocation (least-norm, paper Eq. 1) at `orientation_deg`.
  std::vector<double> arm_angles_rad;
  bool body_axes = false;  // arrows along the body x, y, z axes from the centre (kBodyAxisColors)
};

// What is drawn for one arm, in the world frame, lengths scaled so that the
// farthest motor is 1 from the centre.
struct ArmPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d disc_normal = Eigen::Vector3d::UnitZ();  // thrust direction n_i (unit)
  double thrust = 1.0;    // arrow length share: |f_i| / max |f_i| (1 with given arm angles)
  double arm_angle = 0;   // rotating arms: a_i (rad)
  bool rotating = false;
  bool reversed = false;  // fixed arm whose allocated thrust is negative (arrow points along -n)
  int spin = 0;
};

struct SceneLayout {
  std::vector<ArmPose> arms;
  Eigen::Matrix3d body_to_world = Eigen::Matrix3d::Identity();
  bool body_axes = false;
  double disc_radius = 0.4;
  double scale_m = 1;  // metres per drawn unit
};

// Arm poses for the options (allocation or given angles). Throws InputError
// when --arm-angles has the wrong count.
SceneLayout layout_scene(const core::Airframe& af, const RenderOptions& opt);
// Rotating arms' hover angles a_i (rad) and |f_i| at body orientation (roll, pitch):
// least-norm hover allocation, angle atan2 of the coordinates along x_i cross z_i and z_i.
void hover_arm_angles(const core::Airframe& af, double roll_rad, double pitch_rad, std::vector<double>& angles,
                      std::vector<double>& thrust);

RgbaImage render_airframe(const core::Airframe& af, const RenderOptions& opt);

// Draws the key into the bottom-left corner of a render: the spin colors the
// airframe uses (s = +1, s = -1, not given), the thrust arrow, and the body
// axes when drawn. Returns the key's box (x, y, w, h) in pixels.
struct KeyBox {
  int x = 0, y = 0, w = 0, h = 0;
};
KeyBox draw_render_key(RgbaImage& img, const core::Airframe& af, bool body_axes);

// Colors of the propeller discs by spin sign s_i.
inline constexpr Rgb kSpinPositiveColor{0.95, 0.55, 0.10};  // s = +1: orange
inline constexpr Rgb kSpinNegativeColor{0.15, 0.45, 0.90};  // s = -1: blue
inline constexpr Rgb kSpinUnknownColor{0.70, 0.70, 0.70};   // not given: gray
// Body axes x, y, z: red, green, dark blue (darker than the s = -1 discs).
inline constexpr Rgb kBodyAxisColors[3] = {{0.85, 0.10, 0.10}, {0.10, 0.62, 0.15}, {0.10, 0.12, 0.55}};

}  // namespace momav::render
