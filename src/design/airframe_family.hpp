#pragma once
// Parametric airframe families (docs/design.md): named parameters -> a valid
// airframe, for `momav family`, `momav sweep` and `momav design`.
//
//  * tilted-polygon   N fixed-tilt arms in a plane, thrust tilted about the arm by
//                     +tilt_deg / -tilt_deg alternately (N = 6, tilt 30 = hex_fix),
//                     optional dihedral_deg (arms raised out of the plane).
//  * rotating-polygon N rotating arms in a plane (hex_rot, sqr_rot), optional dihedral_deg.
//  * rotating-ring    N rotating arms at equal azimuth steps, elevations alternating
//                     +elevation_up_deg / -elevation_down_deg (N = 6, 35.26 / 35.26 = oct_rot).
//  * rotating-free    every arm direction free: az<k>_deg, el<k>_deg (k = 0..N-1).
//  * fixed-free       every arm direction and thrust direction free: az<k>_deg, el<k>_deg,
//                     thrust_az<k>_deg, thrust_el<k>_deg.
// Every family also has arm_length_m (default 1). Arm k sits at
// arm_length_m * (cos el cos az, cos el sin az, sin el); a rotating arm turns
// about its own direction unless independent_axes is set, which adds
// axis_az<k>_deg / axis_el<k>_deg to the free family and axis_yaw_deg /
// axis_pitch_deg (the axis turned from the arm about the arm's local vertical /
// tangent, alternating sign) to the polygon and ring families.
// Central symmetry (free families, even N): arm k + N/2 is arm k reflected
// through the centre (position, axis and thrust direction negated); only the
// first N/2 arms have parameters.
#include <map>
#include <string>
#include <vector>

#include "core/airframe.hpp"

namespace momav::design {

enum class Symmetry { None, Central };

struct FamilyOptions {
  bool independent_axes = false;
  Symmetry symmetry = Symmetry::None;
};

struct FamilyParameter {
  std::string name;
  double lo = 0, hi = 0;    // the range a design search explores
  double default_value = 0;
  std::string help;
};

struct FamilySpec {
  std::string family;
  int arms = 0;
  core::ArmKind arm_type = core::ArmKind::Rotating;
  FamilyOptions options;
  std::vector<FamilyParameter> parameters;
  // Index of a parameter, or -1.
  int index(const std::string& name) const;
  std::vector<double> defaults() const;
};

// Names of the built-in families.
std::vector<std::string> family_names();
// Throws InputError naming `option` on an unknown family, arms outside 4..12,
// or an option the family does not have.
FamilySpec family_spec(const std::string& family, int arms, const FamilyOptions& options = {},
                       const std::string& option = "FAMILY");
// Values in spec order from defaults and the given names; throws InputError
// ("--param") on an unknown name.
std::vector<double> family_values(const FamilySpec& spec, const std::map<std::string, double>& given);

// The airframe of one point. Throws InputError ("--param") when the point is
// not a valid airframe (not fully actuated, arm at the centre, ...).
core::Airframe build_family_airframe(const FamilySpec& spec, const std::vector<double>& values,
                               const std::string& name = "");
// Same without validation (fast path for searches: the caller checks rank).
core::Airframe family_airframe_unchecked(const FamilySpec& spec, const std::vector<double>& values);

// The point of a free family (rotating-free, fixed-free; no symmetry option)
// that is this airframe: arm directions (and fixed thrust directions, or
// rotation axes with independent axes) as azimuth/elevation, arm_length_m
// the common motor distance. Rotating arms' thrust_at_zero is not a family
// parameter (the family's arm turns through the same plane of forces).
// Throws InputError naming `option` when the airframe is no point of the
// family (other arm count or type, unequal arm lengths, an axis off the arm).
std::vector<double> family_values_of(const FamilySpec& spec, const core::Airframe& af, const std::string& option);

// An airframe file of an airframe: momav::core::airframe_yaml (core/airframe_file.hpp).

}  // namespace momav::design
