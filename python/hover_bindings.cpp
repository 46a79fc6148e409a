// momav.hover: one hover allocation (paper Eq. 1, core/hover_problem.hpp)
// with the limits `momav efficiency` would use (analysis/efficiency.hpp), and
// momav.hover_many: the same for N up directions at once (N x 3 in, arrays
// out, one loop in C++ with the GIL released). "No answer" is NaN in both.
#include <cmath>
#include <limits>
#include <memory>

#include "analysis/efficiency.hpp"
#include "binding_support.hpp"
#include "core/airframe.hpp"
#include "core/hover_problem.hpp"
#include "core/rotation.hpp"
#include "core/wrench_map.hpp"

namespace momav::py_bind {
using namespace momav::core;
using namespace momav::analysis;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The options of hover() / hover_many(), checked as momav.efficiency checks them.
struct HoverSetup {
  EfficiencyOptions opt;
  std::unique_ptr<WrenchMap> map;
  std::unique_ptr<HoverProblem> problem;
  double weight_N = kNaN;

  HoverSetup(const Airframe& af, bool unidirectional, std::optional<double> max_thrust_N,
             std::optional<double> mass_kg, const std::string& objective, const std::string& solver, bool file_limits,
             bool drag) {
    opt.solver = parse_solver(solver, true);
    opt.objective = parse_objective(objective);
    opt.unidirectional = unidirectional;
    if (max_thrust_N) opt.max_thrust_N = require_positive(*max_thrust_N, "max_thrust_N");
    if (mass_kg)
      opt.mass_kg = require_positive(*mass_kg, "mass_kg");
    else if (af.mass_kg)
      opt.mass_kg = *af.mass_kg;
    if ((opt.max_thrust_N > 0 || file_limits) && !(opt.mass_kg > 0))
      throw InputError(af.source_file, "mass_kg",
                       "missing (needed with max_thrust_N or file_limits unless mass_kg is given)");
    opt.file_limits = file_limits;
    opt.drag_torque = drag;
    if (drag && !(af.motor.has_thrust() && af.motor.has_torque()))
      throw InputError(af.source_file, "motor.torque_constant_Nm", "missing (needed with drag=True)");
    map = std::make_unique<WrenchMap>(af, WrenchMap::Options{drag});
    problem = std::make_unique<HoverProblem>(*map, efficiency_limits(af, opt), opt.objective);
    if (opt.mass_kg > 0) weight_N = opt.mass_kg * af.gravity_m_s2;
  }
  HoverResult solve(const Eigen::Vector3d& up) const { return problem->solve(problem->hover_wrench(up, 1.0), opt.solver); }
};

// Rotating arm i's angle (deg) in the result, NaN for a fixed arm or no answer.
double arm_angle_deg(const Airframe& af, const WrenchMap& map, const HoverResult& r, int i) {
  if (!r.ok() || af.arms[i].kind != ArmKind::Rotating) return kNaN;
  const int o = map.offset(i);
  return rad2deg(std::atan2(r.w(o + 1), r.w(o)));
}

// N x 3 finite, non-zero rows, normalized; InputError naming up_vectors and the row.
std::vector<Eigen::Vector3d> up_rows(const py::handle& obj) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  } catch (const py::error_already_set&) {
  }
  if (!a) throw InputError("", "up_vectors", "expected an N x 3 array of numbers");
  if (a.ndim() == 1 && a.shape(0) == 0) return {};
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw InputError("", "up_vectors", "expected an N x 3 array (one up direction per row)");
  std::vector<Eigen::Vector3d> out(std::size_t(a.shape(0)));
  const double* d = a.data();
  for (std::size_t k = 0; k < out.size(); ++k) {
    Eigen::Vector3d v(d[3 * k], d[3 * k + 1], d[3 * k + 2]);
    if (!v.allFinite()) throw InputError("", "up_vectors", "row " + std::to_string(k) + " is not finite");
    if (v.norm() == 0.0) throw InputError("", "up_vectors", "row " + std::to_string(k) + " is the zero vector");
    out[k] = v.normalized();
  }
  return out;
}

}  // namespace

void bind_hover(py::module_& m) {
  m.def(
      "hover",
      [](const Airframe& af, const py::object& up_body, bool unidirectional, std::optional<double> max_thrust_N,
         std::optional<double> mass_kg, const std::string& objective, const std::string& solver, bool file_limits,
         bool drag) {
        const Eigen::Vector3d up = vec3(up_body, "up_body", true);
        const HoverSetup s(af, unidirectional, max_thrust_N, mass_kg, objective, solver, file_limits, drag);
        HoverResult r;
        {
          py::gil_scoped_release release;
          r = s.solve(up);
        }
        const int n = af.arm_count();
        const bool ok = r.ok();
        py::array_t<double> thrust = new_array({n}), thrust_N = new_array({n}), angle = new_array({n}),
                            forces = new_array({n, 3});
        auto f = forces.mutable_unchecked<2>();
        for (int i = 0; i < n; ++i) {
          thrust.mutable_data()[i] = ok ? r.thrust(i) : kNaN;
          thrust_N.mutable_data()[i] = ok ? r.thrust(i) * s.weight_N : kNaN;
          const Eigen::Vector3d fi = ok ? s.map->arm_force(r.w, i) : Eigen::Vector3d::Constant(kNaN);
          for (int c = 0; c < 3; ++c) f(i, c) = fi(c);
          angle.mutable_data()[i] = arm_angle_deg(af, *s.map, r, i);
        }
        py::array_t<double> w = new_array({py::ssize_t(ok ? r.w.size() : 0)});
        for (Eigen::Index k = 0; ok && k < r.w.size(); ++k) w.mutable_data()[k] = r.w(k);
        const EfficiencyMetrics em = ok ? efficiency_metrics(r.thrust, 1.0) : EfficiencyMetrics{};
        py::dict d;
        d["status"] = to_string(r.status);
        d["X1"] = ok ? em.X1 : kNaN;
        d["X2"] = ok ? em.X2 : kNaN;
        d["thrust"] = thrust;
        d["thrust_N"] = thrust_N;
        d["forces"] = forces;
        d["arm_angle_deg"] = angle;
        d["w"] = w;
        d["up_body"] = py::make_tuple(up.x(), up.y(), up.z());
        d["used_ipopt"] = r.used_ipopt;
        d["iterations"] = r.iterations;
        d["message"] = r.message;
        return d;
      },
      py::arg("airframe"), py::arg("up_body"), py::arg("unidirectional") = false, py::arg("max_thrust_N") = py::none(),
      py::arg("mass_kg") = py::none(), py::arg("objective") = "least-squares", py::kw_only(), py::arg("solver") = "auto",
      py::arg("file_limits") = false, py::arg("drag") = false,
      R"(One hover allocation (paper Eq. 1): motor forces summing to m g up_body with zero torque -> dict.

The problem momav.efficiency solves at each orientation, with the same limits.
up_body: the world's up direction in the body frame (3 numbers, normalized;
    gravity in the body frame is -up_body). For roll, pitch (yaw 0):
    (-sin pitch, cos pitch sin roll, cos pitch cos roll).
unidirectional, max_thrust_N, mass_kg (default: the file's), objective, solver,
file_limits, drag: as in momav.efficiency.

Returns {"status" ('optimal' | 'infeasible' | 'solver_failed'), "X1", "X2"
(NaN unless optimal), "thrust" (n: |f_i| / (m g)), "thrust_N" (n: newtons,
NaN without a mass), "forces" (n x 3: f_i / (m g), body frame),
"arm_angle_deg" (n: rotating arm angle a with f_i = |f_i| n(a); NaN for fixed
arms), "w" (force coordinates, see Airframe.force_effectiveness; empty unless
optimal), "up_body", "used_ipopt", "iterations", "message"}. Every number
without an answer (not optimal) is NaN.)");

  m.def(
      "hover_many",
      [](const Airframe& af, const py::object& up_vectors, bool unidirectional, std::optional<double> max_thrust_N,
         std::optional<double> mass_kg, const std::string& objective, const std::string& solver, bool file_limits,
         bool drag) {
        const std::vector<Eigen::Vector3d> ups = up_rows(up_vectors);
        const HoverSetup s(af, unidirectional, max_thrust_N, mass_kg, objective, solver, file_limits, drag);
        const py::ssize_t N = py::ssize_t(ups.size());
        const int n = af.arm_count();
        py::array_t<double> X1 = new_array({N}), X2 = new_array({N}), thrust = new_array({N, n}),
                            thrust_N = new_array({N, n}), angle = new_array({N, n});
        std::vector<HoverStatus> status(ups.size());
        double *x1 = X1.mutable_data(), *x2 = X2.mutable_data(), *t = thrust.mutable_data(),
               *tn = thrust_N.mutable_data(), *a = angle.mutable_data();
        {
          py::gil_scoped_release release;
          for (std::size_t k = 0; k < ups.size(); ++k) {
            const HoverResult r = s.solve(ups[k]);
            status[k] = r.status;
            const bool ok = r.ok();
            const EfficiencyMetrics em = ok ? efficiency_metrics(r.thrust, 1.0) : EfficiencyMetrics{};
            x1[k] = ok ? em.X1 : kNaN;
            x2[k] = ok ? em.X2 : kNaN;
            for (int i = 0; i < n; ++i) {
              t[k * n + i] = ok ? r.thrust(i) : kNaN;
              tn[k * n + i] = ok ? r.thrust(i) * s.weight_N : kNaN;
              a[k * n + i] = arm_angle_deg(af, *s.map, r, i);
            }
          }
        }
        std::vector<const char*> names(status.size());
        for (std::size_t k = 0; k < status.size(); ++k) names[k] = to_string(status[k]);
        py::dict d;
        d["status"] = string_array(names);
        d["X1"] = X1;
        d["X2"] = X2;
        d["thrust"] = thrust;
        d["thrust_N"] = thrust_N;
        d["arm_angle_deg"] = angle;
        return d;
      },
      py::arg("airframe"), py::arg("up_vectors"), py::arg("unidirectional") = false,
      py::arg("max_thrust_N") = py::none(), py::arg("mass_kg") = py::none(), py::arg("objective") = "least-squares",
      py::kw_only(), py::arg("solver") = "auto", py::arg("file_limits") = false, py::arg("drag") = false,
      R"(momav.hover for many up directions at once -> dict of arrays.

up_vectors: N x 3 array, one up direction (body frame) per row, each
    normalized; the other arguments as in momav.hover.

Returns {"status" (N strings), "X1", "X2" (N), "thrust", "thrust_N",
"arm_angle_deg" (N x n)}: row k is momav.hover(airframe, up_vectors[k], ...).
Every number without an answer (not optimal) is NaN.)");
}

}  // namespace momav::py_bind
