// Parametric airframe families (see airframe_family.hpp).
#include "design/airframe_family.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/rotation.hpp"
#include "io/errors.hpp"

namespace momav::design {
using namespace momav::core;
namespace {

using Vec3 = Eigen::Vector3d;
const double kOctElevation = rad2deg(std::atan(1.0 / std::sqrt(2.0)));  // 35.26 deg: oct_rot

Vec3 direction(double az_deg, double el_deg) {
  const double a = deg2rad(az_deg), e = deg2rad(el_deg);
  return {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
}

// Local vertical of an arm direction d: world z made orthogonal to d (x near the poles).
Vec3 local_up(const Vec3& d) {
  Vec3 z = Vec3::UnitZ() - d.z() * d;
  if (z.norm() < 1e-9) z = Vec3::UnitX() - d.x() * d;
  return z.normalized();
}

void add(FamilySpec& s, const std::string& name, double lo, double hi, double def, const std::string& help) {
  s.parameters.push_back({name, lo, hi, def, help});
}

// Per-arm parameter k of a free family (value by name).
struct Values {
  const FamilySpec& spec;
  const std::vector<double>& v;
  double operator()(const std::string& name) const {
    const int i = spec.index(name);
    return i >= 0 ? v[i] : 0.0;
  }
};

Arm rotating_arm(const Vec3& d, const Vec3& axis, double length) {
  Arm a;
  a.kind = ArmKind::Rotating;
  a.position_m = length * d;
  a.rotation_axis = axis.normalized();
  a.thrust_at_zero = local_up(a.rotation_axis);
  return a;
}

Arm fixed_arm(const Vec3& d, const Vec3& thrust, double length) {
  Arm a;
  a.kind = ArmKind::Fixed;
  a.position_m = length * d;
  a.thrust_direction = thrust.normalized();
  return a;
}

// Axis of a polygon/ring arm turned by (yaw, pitch) with sign s.
Vec3 turned_axis(const Vec3& d, double yaw_deg, double pitch_deg, double s) {
  const Vec3 up = local_up(d), t = up.cross(d);
  const double y = deg2rad(s * yaw_deg), p = deg2rad(s * pitch_deg);
  return std::cos(p) * (std::cos(y) * d + std::sin(y) * t) + std::sin(p) * up;
}

}  // namespace

int FamilySpec::index(const std::string& name) const {
  for (std::size_t i = 0; i < parameters.size(); ++i)
    if (parameters[i].name == name) return int(i);
  return -1;
}

std::vector<double> FamilySpec::defaults() const {
  std::vector<double> d;
  for (const auto& p : parameters) d.push_back(p.default_value);
  return d;
}

std::vector<std::string> family_names() {
  return {"tilted-polygon", "rotating-polygon", "rotating-ring", "rotating-free", "fixed-free"};
}

FamilySpec family_spec(const std::string& family, int arms, const FamilyOptions& options, const std::string& option) {
  bool known = false;
  for (const auto& f : family_names()) known = known || f == family;
  if (!known)
    throw InputError("", option,
                     fmt::format("unknown family '{}' (known: {})", family, fmt::join(family_names(), ", ")));
  if (arms < 4 || arms > kMaxArms)
    throw InputError("", "FamilySpec.arms", fmt::format("{} arms: must be from 4 to {}", arms, kMaxArms));
  const bool free = family == "rotating-free" || family == "fixed-free";
  if (options.symmetry == Symmetry::Central) {
    if (!free) throw InputError("", "FamilyOptions.symmetry", "central symmetry is for the free families (rotating-free, fixed-free)");
    if (arms % 2) throw InputError("", "FamilyOptions.symmetry", fmt::format("central symmetry needs an even arm count, not {}", arms));
  }
  FamilySpec s;
  s.family = family;
  s.arms = arms;
  s.options = options;
  s.arm_type = family == "tilted-polygon" || family == "fixed-free" ? ArmKind::Fixed : ArmKind::Rotating;
  if (options.independent_axes && s.arm_type == ArmKind::Fixed)
    throw InputError("", "FamilyOptions.independent_axes", "only for rotating-arm families");
  if (family == "tilted-polygon") {
    add(s, "tilt_deg", -90, 90, 30, "thrust tilt about the arm, +/- alternately");
    add(s, "dihedral_deg", -90, 90, 0, "arms raised out of the plane");
  } else if (family == "rotating-polygon") {
    add(s, "dihedral_deg", -90, 90, 0, "arms raised out of the plane");
  } else if (family == "rotating-ring") {
    add(s, "elevation_up_deg", -90, 90, kOctElevation, "elevation of the even arms (above the plane)");
    add(s, "elevation_down_deg", -90, 90, kOctElevation, "depression of the odd arms (below the plane)");
  }
  if (!free && options.independent_axes) {
    add(s, "axis_yaw_deg", -90, 90, 0, "axis turned from the arm about its local vertical, +/- alternately");
    add(s, "axis_pitch_deg", -90, 90, 0, "axis turned from the arm about its local tangent, +/- alternately");
  }
  if (free) {
    const int n = options.symmetry == Symmetry::Central ? arms / 2 : arms;
    const bool rot = s.arm_type == ArmKind::Rotating;
    for (int k = 0; k < n; ++k) {
      // The polygon's azimuths, wrapped into the search range [-180, 180]
      // (240 deg is -120 deg: the same arm, but a default outside the range
      // would start the local search from the clamped point instead).
      const double az = std::remainder(360.0 * k / arms, 360.0);
      const double el = rot ? (k % 2 ? -kOctElevation : kOctElevation) : 0.0;
      add(s, fmt::format("az{}_deg", k), -180, 180, az, fmt::format("azimuth of arm {}", k));
      add(s, fmt::format("el{}_deg", k), -90, 90, el, fmt::format("elevation of arm {}", k));
      if (rot && options.independent_axes) {
        add(s, fmt::format("axis_az{}_deg", k), -180, 180, az, fmt::format("azimuth of arm {}'s rotation axis", k));
        add(s, fmt::format("axis_el{}_deg", k), -90, 90, el, fmt::format("elevation of arm {}'s rotation axis", k));
      }
      if (!rot) {
        // Default thrust: the tilted polygon's (hex_fix for 6 arms).
        const Vec3 d = direction(az, el), up = local_up(d);
        const double tau = deg2rad(k % 2 ? -30.0 : 30.0);
        const Vec3 t = std::cos(tau) * up + std::sin(tau) * d.cross(up);
        add(s, fmt::format("thrust_az{}_deg", k), -180, 180, rad2deg(std::atan2(t.y(), t.x())),
            fmt::format("azimuth of arm {}'s thrust direction", k));
        add(s, fmt::format("thrust_el{}_deg", k), -90, 90, rad2deg(std::asin(std::clamp(t.z(), -1.0, 1.0))),
            fmt::format("elevation of arm {}'s thrust direction", k));
      }
    }
  }
  s.parameters.push_back({"arm_length_m", 1e-3, 1e3, 1.0, "distance of every motor from the centre"});
  return s;
}

std::vector<double> family_values(const FamilySpec& spec, const std::map<std::string, double>& given) {
  std::vector<double> v = spec.defaults();
  for (const auto& [name, value] : given) {
    const int i = spec.index(name);
    if (i < 0) {
      std::vector<std::string> names;
      for (const auto& p : spec.parameters) names.push_back(p.name);
      throw InputError("", "FamilySpec.parameters",
                       fmt::format("unknown parameter '{}' of family {} with {} arms (known: {})", name, spec.family,
                                   spec.arms, fmt::join(names, ", ")));
    }
    if (!std::isfinite(value)) throw InputError("", "FamilySpec.parameters", fmt::format("{}: not a finite number", name));
    v[i] = value;
  }
  return v;
}

Airframe family_airframe_unchecked(const FamilySpec& spec, const std::vector<double>& values) {
  const Values p{spec, values};
  const int N = spec.arms;
  const double L = p("arm_length_m");
  Airframe af;
  af.name = fmt::format("{}_{}", spec.family, N);
  af.title = af.name;
  af.description = fmt::format("{} with {} arms", spec.family, N);
  const std::string& f = spec.family;
  for (int k = 0; k < N; ++k) {
    const double sgn = k % 2 ? -1.0 : 1.0;
    const double az = 360.0 * k / N;
    if (f == "tilted-polygon") {
      const Vec3 d = direction(az, p("dihedral_deg")), up = local_up(d);
      const double tau = deg2rad(sgn * p("tilt_deg"));
      af.arms.push_back(fixed_arm(d, std::cos(tau) * up + std::sin(tau) * d.cross(up), L));
    } else if (f == "rotating-polygon" || f == "rotating-ring") {
      const double el = f == "rotating-polygon" ? p("dihedral_deg")
                                                : (k % 2 ? -p("elevation_down_deg") : p("elevation_up_deg"));
      const Vec3 d = direction(az, el);
      const Vec3 axis = spec.options.independent_axes ? turned_axis(d, p("axis_yaw_deg"), p("axis_pitch_deg"), sgn) : d;
      af.arms.push_back(rotating_arm(d, axis, L));
    } else {
      const bool central = spec.options.symmetry == Symmetry::Central;
      const int half = N / 2;
      const int j = central && k >= half ? k - half : k;
      const double s = central && k >= half ? -1.0 : 1.0;
      const Vec3 d = s * direction(p(fmt::format("az{}_deg", j)), p(fmt::format("el{}_deg", j)));
      if (f == "rotating-free") {
        const Vec3 axis = spec.options.independent_axes
                              ? Vec3(s * direction(p(fmt::format("axis_az{}_deg", j)), p(fmt::format("axis_el{}_deg", j))))
                              : d;
        af.arms.push_back(rotating_arm(d, axis, L));
      } else {
        const Vec3 t = s * direction(p(fmt::format("thrust_az{}_deg", j)), p(fmt::format("thrust_el{}_deg", j)));
        af.arms.push_back(fixed_arm(d, t, L));
      }
    }
  }
  return af;
}

std::vector<double> family_values_of(const FamilySpec& spec, const Airframe& af, const std::string& option) {
  const std::string& f = spec.family;
  if (f != "rotating-free" && f != "fixed-free")
    throw InputError("", option, fmt::format("a start airframe needs a free family (rotating-free, fixed-free), not {}", f));
  if (spec.options.symmetry != Symmetry::None) throw InputError("", option, "a start airframe cannot be combined with --symmetry");
  if (af.arm_count() != spec.arms)
    throw InputError("", option, fmt::format("{} has {} arms, the search {}", af.name, af.arm_count(), spec.arms));
  const ArmKind kind = spec.arm_type;
  double L = 0;
  for (const Arm& a : af.arms) {
    if (a.kind != kind)
      throw InputError("", option, fmt::format("{} has {} arms; the search has {} arms", af.name,
                                               a.kind == ArmKind::Rotating ? "rotating" : "fixed",
                                               kind == ArmKind::Rotating ? "rotating" : "fixed"));
    L += a.position_m.norm() / af.arm_count();
  }
  std::vector<double> v = spec.defaults();
  v[spec.index("arm_length_m")] = L;
  auto set_direction = [&](const std::string& az, const std::string& el, const Vec3& d) {
    const Vec3 u = d.normalized();
    v[spec.index(az)] = rad2deg(std::atan2(u.y(), u.x()));
    v[spec.index(el)] = rad2deg(std::asin(std::clamp(u.z(), -1.0, 1.0)));
  };
  for (int k = 0; k < spec.arms; ++k) {
    const Arm& a = af.arms[k];
    if (std::abs(a.position_m.norm() - L) > 1e-6 * L)
      throw InputError("", option, fmt::format("{}: arm {} is {:.6g} m from the centre, the mean is {:.6g} m (the family "
                                               "has one arm length)", af.name, k, a.position_m.norm(), L));
    set_direction(fmt::format("az{}_deg", k), fmt::format("el{}_deg", k), a.position_m);
    if (kind == ArmKind::Fixed) {
      set_direction(fmt::format("thrust_az{}_deg", k), fmt::format("thrust_el{}_deg", k), a.thrust_direction);
    } else if (spec.options.independent_axes) {
      set_direction(fmt::format("axis_az{}_deg", k), fmt::format("axis_el{}_deg", k), a.rotation_axis);
    } else if (a.rotation_axis.normalized().cross(a.position_m.normalized()).norm() > 1e-6) {
      throw InputError("", option, fmt::format("{}: arm {}'s rotation axis is not along the arm (use --independent-axes)",
                                               af.name, k));
    }
  }
  return v;
}

Airframe build_family_airframe(const FamilySpec& spec, const std::vector<double>& values, const std::string& name) {
  const int li = spec.index("arm_length_m");
  if (!(values[li] > 0)) throw InputError("", "FamilySpec.parameters", "arm_length_m: must be > 0");
  Airframe af = family_airframe_unchecked(spec, values);
  if (!name.empty()) af.name = af.title = name;
  try {
    validate_airframe(af);
  } catch (const InputError& e) {
    throw InputError("", "FamilySpec.parameters", fmt::format("this point of {} is not a valid airframe: {}", spec.family, e.what()));
  }
  return af;
}

}  // namespace momav::design
