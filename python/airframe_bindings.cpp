// momav.load_airframe, momav.Airframe, momav.Arm: the airframe model
// (core/airframe.hpp) and its effectiveness (core/wrench_map.hpp).
#include <cmath>
#include <limits>
#include <memory>

#include "binding_support.hpp"
#include "core/airframe.hpp"
#include "core/hover_problem.hpp"
#include "core/wrench_map.hpp"
#include "io/data_paths.hpp"

namespace momav::py_bind {
using namespace momav::core;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

py::array_t<double> vector_array(const Eigen::Vector3d& v) {
  py::array_t<double> a = new_array({3});
  for (int k = 0; k < 3; ++k) a.mutable_data()[k] = v(k);
  return a;
}

// n x 3 array of one vector per arm (NaN rows where `pick` gives nothing).
template <class Pick>
py::array_t<double> per_arm(const Airframe& af, Pick pick) {
  py::array_t<double> a = new_array({af.arm_count(), 3});
  auto r = a.mutable_unchecked<2>();
  for (int i = 0; i < af.arm_count(); ++i) {
    const Eigen::Vector3d v = pick(af.arms[i]);
    for (int k = 0; k < 3; ++k) r(i, k) = v(k);
  }
  return a;
}

py::object optional_number(double v) { return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none()); }

// Copies a 6 x cols Eigen matrix into a new numpy array.
template <class M>
py::array_t<double> matrix_array(const M& A) {
  py::array_t<double> a = new_array({A.rows(), A.cols()});
  auto r = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < A.rows(); ++i)
    for (Eigen::Index j = 0; j < A.cols(); ++j) r(i, j) = A(i, j);
  return a;
}

// 6 x n: body wrench per newton of thrust of each motor. Fixed arms: their
// thrust direction. Rotating arms: the direction of the arm's force in the
// least-squares hover allocation for `up` (angle 0 where that force is zero).
py::array_t<double> effectiveness(const Airframe& af, const py::object& up, bool drag) {
  if (drag && !(af.motor.has_thrust() && af.motor.has_torque()))
    throw InputError(af.source_file, "motor.torque_constant_Nm", "missing (needed with drag=True)");
  const Eigen::Vector3d up_b = up.is_none() ? Eigen::Vector3d::UnitZ() : vec3(up, "up", true);
  const WrenchMap map(af, WrenchMap::Options{drag});
  const EffectivenessMatrix& A = map.matrix();
  Eigen::Matrix<double, 6, Eigen::Dynamic> E(6, af.arm_count());
  DofVector w;
  if (!af.all_fixed()) {
    const HoverProblem problem(map);
    w = problem.least_norm(problem.hover_wrench(up_b, 1.0));
  }
  for (int i = 0; i < af.arm_count(); ++i) {
    const int o = map.offset(i);
    if (af.arms[i].kind == ArmKind::Fixed) {
      E.col(i) = A.col(o);
      continue;
    }
    const double c = w(o), s = w(o + 1), norm = std::hypot(c, s);
    E.col(i) = norm > 1e-12 ? Eigen::Matrix<double, 6, 1>(A.col(o) * (c / norm) + A.col(o + 1) * (s / norm))
                            : Eigen::Matrix<double, 6, 1>(A.col(o));
  }
  return matrix_array(E);
}

}  // namespace

void bind_airframe(py::module_& m) {
  py::class_<Arm>(m, "Arm", "One arm of an airframe (read-only): where its motor sits and how its thrust can point.")
      .def_property_readonly("kind", [](const Arm& a) { return a.kind == ArmKind::Rotating ? "rotating" : "fixed"; },
                             "'rotating' (turns about rotation_axis) or 'fixed' (fixed-tilt)")
      .def_property_readonly("position_m", [](const Arm& a) { return vector_array(a.position_m); },
                             "motor position r_i in the body frame, m (array of 3)")
      .def_property_readonly(
          "rotation_axis", [](const Arm& a) { return a.kind == ArmKind::Rotating ? py::object(vector_array(a.rotation_axis)) : py::object(py::none()); },
          "unit rotation axis x_i of a rotating arm (None for a fixed arm)")
      .def_property_readonly(
          "thrust_at_zero", [](const Arm& a) { return a.kind == ArmKind::Rotating ? py::object(vector_array(a.thrust_at_zero)) : py::object(py::none()); },
          "thrust direction z_i of a rotating arm at arm angle 0 (None for a fixed arm)")
      .def_property_readonly(
          "thrust_direction",
          [](const Arm& a) { return vector_array(a.kind == ArmKind::Rotating ? a.thrust_at_zero : a.thrust_direction); },
          "unit thrust direction: a fixed arm's, or a rotating arm's at angle 0")
      .def("thrust_at_angle", [](const Arm& a, double angle_rad) { return vector_array(a.thrust_at_angle(angle_rad)); },
           py::arg("angle_rad"), "Thrust direction n(a) = cos(a) z + sin(a) (x cross z) of a rotating arm at angle a (rad).")
      .def_property_readonly("spin", [](const Arm& a) { return a.spin; }, "propeller spin s_i: +1, -1, or 0 if not given")
      .def_property_readonly("max_thrust_N", [](const Arm& a) { return optional_number(a.max_thrust_N); },
                             "the file's per-motor thrust limit, N (None if not given)")
      .def("__repr__", [](const Arm& a) {
        return std::string("<momav.Arm ") + (a.kind == ArmKind::Rotating ? "rotating" : "fixed") + ">";
      });

  py::class_<Airframe, std::shared_ptr<Airframe>>(m, "Airframe", R"(An airframe loaded from a file (read-only); see momav.load_airframe.

Per-arm arrays have one row per arm, in file order, body frame:
positions (n x 3, m), rotation_axes / axes (n x 3, NaN rows for fixed arms),
thrust_directions / directions (n x 3: a fixed arm's thrust direction, a
rotating arm's at angle 0). effectiveness(up) is the 6 x n wrench per newton
of thrust.)")
      .def_property_readonly("name", [](const Airframe& a) { return a.name; }, "file stem, e.g. 'oct_rot'")
      .def_property_readonly("title", [](const Airframe& a) { return a.title; }, "the file's optional display name")
      .def_property_readonly("file", [](const Airframe& a) { return a.source_file; }, "path the airframe was loaded from")
      .def_property_readonly("description", [](const Airframe& a) { return a.description; }, "the file's description")
      .def_property_readonly("arms", [](const Airframe& a) { return a.arms; }, "list of momav.Arm, in file order")
      .def_property_readonly("arm_count", &Airframe::arm_count, "number of arms (motors) n")
      .def("__len__", &Airframe::arm_count, "number of arms")
      .def_property_readonly("dof", &Airframe::dof, "force coordinates: 2 per rotating arm, 1 per fixed arm")
      .def_property_readonly("all_rotating", &Airframe::all_rotating, "every arm rotates")
      .def_property_readonly("all_fixed", &Airframe::all_fixed, "every arm is fixed-tilt")
      .def_property_readonly("kinds", [](const Airframe& a) {
        py::list l;
        for (const Arm& arm : a.arms) l.append(arm.kind == ArmKind::Rotating ? "rotating" : "fixed");
        return l;
      }, "list of 'rotating' / 'fixed', one per arm")
      .def_property_readonly("positions", [](const Airframe& a) { return per_arm(a, [](const Arm& r) { return r.position_m; }); },
                             "n x 3 motor positions, m (body frame)")
      .def_property_readonly("rotation_axes", [](const Airframe& a) {
        return per_arm(a, [](const Arm& r) { return r.kind == ArmKind::Rotating ? r.rotation_axis : Eigen::Vector3d::Constant(kNaN); });
      }, "n x 3 unit rotation axes of rotating arms (NaN rows for fixed arms)")
      .def_property_readonly("axes", [](const Airframe& a) {
        return per_arm(a, [](const Arm& r) { return r.kind == ArmKind::Rotating ? r.rotation_axis : Eigen::Vector3d::Constant(kNaN); });
      }, "same as rotation_axes")
      .def_property_readonly("thrust_directions", [](const Airframe& a) {
        return per_arm(a, [](const Arm& r) { return r.kind == ArmKind::Rotating ? r.thrust_at_zero : r.thrust_direction; });
      }, "n x 3 unit thrust directions (fixed arms; rotating arms at angle 0)")
      .def_property_readonly("directions", [](const Airframe& a) {
        return per_arm(a, [](const Arm& r) { return r.kind == ArmKind::Rotating ? r.thrust_at_zero : r.thrust_direction; });
      }, "same as thrust_directions")
      .def_property_readonly("mass_kg", [](const Airframe& a) { return a.mass_kg ? py::object(py::float_(*a.mass_kg)) : py::object(py::none()); },
                             "the file's mass_kg (None if not given)")
      .def_property_readonly("mass", [](const Airframe& a) { return a.mass_kg ? py::object(py::float_(*a.mass_kg)) : py::object(py::none()); },
                             "same as mass_kg")
      .def_property_readonly("inertia_kg_m2", [](const Airframe& a) {
        return a.inertia_kg_m2 ? py::object(vector_array(*a.inertia_kg_m2)) : py::object(py::none());
      }, "diagonal inertia (Ixx, Iyy, Izz), kg m^2 (None if not given)")
      .def_property_readonly("gravity_m_s2", [](const Airframe& a) { return a.gravity_m_s2; }, "g, m/s^2")
      .def_property_readonly("thrust_constant_N", [](const Airframe& a) { return optional_number(a.motor.thrust_constant_N); },
                             "motor thrust at full throttle mu, N (None if not given)")
      .def_property_readonly("torque_constant_Nm", [](const Airframe& a) { return optional_number(a.motor.torque_constant_Nm); },
                             "motor drag torque at full throttle tau, Nm (None if not given)")
      .def("effectiveness", &effectiveness, py::arg("up") = py::none(), py::arg("drag") = false,
           R"(Effectiveness: the 6 x n body wrench (force N; torque about the body origin, Nm) per newton of each motor's thrust.

Column i is (n_i, r_i x n_i [+ drag torque]) for motor i's thrust direction n_i.
Fixed arms: their thrust direction (up does not matter). Rotating arms: the
direction of the arm's force in the least-squares hover allocation (paper
Eq. 1) for the world's up direction `up` seen from the body (default
(0, 0, 1): level hover); arm angle 0 where that force is zero.
So effectiveness(up) @ thrust == (m g up, 0) for the hover thrusts.

up: 3 numbers, normalized (gravity in the body frame is -up).
drag: include propeller drag torque (needs the file's motor constants and spins).)")
      .def("force_effectiveness", [](const Airframe& a, bool drag) {
        if (drag && !(a.motor.has_thrust() && a.motor.has_torque()))
          throw InputError(a.source_file, "motor.torque_constant_Nm", "missing (needed with drag=True)");
        return matrix_array(WrenchMap(a, WrenchMap::Options{drag}).matrix());
      }, py::arg("drag") = false,
           R"(The linear wrench map A (6 x dof): wrench = A w over force coordinates w.

Each arm's force is f_i = sum_k w_ik b_ik with orthonormal b_ik: a fixed
arm's thrust direction (1 column), a rotating arm's thrust_at_zero and
rotation_axis x thrust_at_zero (2 columns), in arm order.)")
      .def("__repr__", [](const Airframe& a) {
        return "<momav.Airframe '" + a.name + "': " + std::to_string(a.arm_count()) + " arms, " +
               (a.all_rotating() ? "rotating" : a.all_fixed() ? "fixed-tilt" : "mixed") + ">";
      });

  m.def(
      "load_airframe",
      [](const py::object& path_or_name) {
        const std::string arg = fspath(path_or_name);
        return load_airframe_document(io::resolve_data_file(arg, "geometries", ".yaml"));
      },
      py::arg("path_or_name"),
      R"(Load and validate an airframe file (docs/airframe-format.md) -> momav.Airframe.

path_or_name: a path (str or os.PathLike), or a name such as "oct_rot" looked
up as geometries/<name>.yaml in the current directory, then in the source
tree the module was built from (as the CLI does).

Raises momav.InputError naming the file and the field (e.g. "arms[2].position_m")
on a missing file, a YAML error, a bad or missing field, or an airframe that is
not fully actuated.)");
}

}  // namespace momav::py_bind
