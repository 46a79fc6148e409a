// momav.efficiency and momav.EfficiencyResult: X1/X2 maps over orientations
// (analysis/efficiency.hpp), as `momav efficiency` (src/cli/cmd_efficiency.cpp).
#include <cmath>
#include <limits>
#include <memory>

#include "analysis/efficiency.hpp"
#include "analysis/efficiency_report.hpp"
#include "binding_support.hpp"
#include "core/airframe.hpp"

namespace momav::py_bind {
using namespace momav::core;
using namespace momav::analysis;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct EfficiencyResult {
  std::string name, file, grid;
  int rows = 0, cols = 0;  // roll-pitch grid shape (0 for a sphere grid)
  py::array_t<double> roll_deg, pitch_deg, yaw_deg, up, X1, X2, thrust;
  py::array status, used_ipopt;
  std::size_t ipopt_solves = 0;
  nlohmann::json summary;
};

EfficiencyResult efficiency(const Airframe& af, const std::string& grid_spec, bool unidirectional,
                            std::optional<double> max_thrust_N, std::optional<double> mass_kg,
                            const std::string& objective, const std::string& solver, bool file_limits, bool drag,
                            int threads, bool progress) {
  // The same checks and options as `momav efficiency` (cmd_efficiency.cpp), named as the parameters here.
  const GridArrays ga = grid_arrays(grid_spec);
  const OrientationGrid& grid = *ga.grid;
  EfficiencyOptions opt;
  opt.solver = parse_solver(solver, true);
  opt.objective = parse_objective(objective);
  opt.unidirectional = unidirectional;
  if (max_thrust_N) opt.max_thrust_N = require_positive(*max_thrust_N, "max_thrust_N");
  if (mass_kg) opt.mass_kg = require_positive(*mass_kg, "mass_kg");
  opt.drag_torque = drag;
  opt.file_limits = file_limits;
  opt.threads = threads;
  opt.progress = progress;
  if ((opt.max_thrust_N > 0 || opt.file_limits) && !(opt.mass_kg > 0)) {
    if (!af.mass_kg)
      throw InputError(af.source_file, "mass_kg", "missing (needed with max_thrust_N or file_limits unless mass_kg is given)");
    opt.mass_kg = *af.mass_kg;
  }
  if (opt.drag_torque && !(af.motor.has_thrust() && af.motor.has_torque()))
    throw InputError(af.source_file, "motor.torque_constant_Nm", "missing (needed with drag=True)");

  const EfficiencyMap map = run_interruptible([&] { return compute_efficiency(af, grid, opt); });

  EfficiencyResult res;
  set_grid_fields(res, af, ga);
  const py::ssize_t k = py::ssize_t(map.points.size()), n = af.arm_count();
  res.X1 = new_array({k});
  res.X2 = new_array({k});
  res.thrust = new_array({k, n});
  res.used_ipopt = py::array(py::dtype("bool"), py::array::ShapeContainer{k});
  double *x1 = res.X1.mutable_data(), *x2 = res.X2.mutable_data(), *t = res.thrust.mutable_data();
  bool* ip = static_cast<bool*>(res.used_ipopt.mutable_data());
  std::vector<const char*> status(static_cast<std::size_t>(k));
  for (py::ssize_t i = 0; i < k; ++i) {
    const EfficiencyPoint& p = map.points[i];
    status[i] = to_string(p.status);
    ip[i] = p.used_ipopt;
    const bool ok = p.status == HoverStatus::Optimal;
    x1[i] = ok ? p.X1 : kNaN;
    x2[i] = ok ? p.X2 : kNaN;
    for (py::ssize_t j = 0; j < n; ++j) t[i * n + j] = ok && j < p.thrust.size() ? p.thrust(j) : kNaN;
  }
  res.status = string_array(status);
  res.ipopt_solves = map.ipopt_solves;
  res.summary = summary_json(summarize(map), grid, opt);
  res.summary["file"] = af.source_file;
  return res;
}

}  // namespace

void bind_efficiency(py::module_& m) {
  py::class_<EfficiencyResult, std::shared_ptr<EfficiencyResult>>(m, "EfficiencyResult", R"(An efficiency map: one row per grid orientation (returned by momav.efficiency).

Arrays (k orientations, n motors; the orientation arrays are read-only and shared by the results
of one grid), in the grid's order (roll outer, pitch inner
for the paper grid; the same rows as the CLI's CSV):
  roll_deg, pitch_deg, yaw_deg  (k,)    the orientation, R = Rz(yaw) Ry(pitch) Rx(roll)
  up                            (k, 3)  the world's up direction in the body frame (gravity is -up)
  status                        (k,)    'optimal', 'infeasible' or 'solver_failed'
  X1, X2                        (k,)    paper Eqs. 2-3; NaN where not optimal
  thrust                        (k, n)  |f_i| per motor in units of the weight (m g = 1); NaN where not optimal
  used_ipopt                    (k,)    bool: the point needed the Ipopt fallback
For a roll-pitch grid, X1.reshape(rows, cols) is the map with roll along the rows.
summary() is the dict `momav efficiency --json` prints for this airframe.)")
      .def_readonly("name", &EfficiencyResult::name, "airframe name")
      .def_readonly("file", &EfficiencyResult::file, "airframe file")
      .def_readonly("grid", &EfficiencyResult::grid, "grid spec, e.g. 'paper' or 'sphere:2000'")
      .def_readonly("rows", &EfficiencyResult::rows, "roll values of a roll-pitch grid (0 for a sphere grid)")
      .def_readonly("cols", &EfficiencyResult::cols, "pitch values of a roll-pitch grid (0 for a sphere grid)")
      .def_readonly("roll_deg", &EfficiencyResult::roll_deg, "(k,) roll, degrees")
      .def_readonly("pitch_deg", &EfficiencyResult::pitch_deg, "(k,) pitch, degrees")
      .def_readonly("yaw_deg", &EfficiencyResult::yaw_deg, "(k,) yaw, degrees (0: yaw does not change hover)")
      .def_readonly("up", &EfficiencyResult::up, "(k, 3) world up in the body frame")
      .def_readonly("status", &EfficiencyResult::status, "(k,) 'optimal' | 'infeasible' | 'solver_failed'")
      .def_readonly("X1", &EfficiencyResult::X1, "(k,) X1 = weight / sum |f_i| (NaN where not optimal)")
      .def_readonly("X2", &EfficiencyResult::X2, "(k,) X2 = weight / (n max |f_i|) (NaN where not optimal)")
      .def_readonly("thrust", &EfficiencyResult::thrust, "(k, n) |f_i| / (m g) (NaN where not optimal)")
      .def_readonly("used_ipopt", &EfficiencyResult::used_ipopt, "(k,) bool: solved by the Ipopt fallback")
      .def_readonly("ipopt_solves", &EfficiencyResult::ipopt_solves, "number of Ipopt solves")
      .def("__len__", [](const EfficiencyResult& r) { return r.roll_deg.size(); }, "number of orientations k")
      .def("summary", [](const EfficiencyResult& r) { return to_python(r.summary); },
           R"(The summary as `momav efficiency --json` prints it (one element of its array, without "csv"):
name, file, grid, orientations, feasible, infeasible, failed, unidirectional,
objective, max_thrust_N, X1 and X2 ({min, max, argmin, argmax}, None when no
orientation is feasible; argmin/argmax = {roll_deg, pitch_deg, gravity_body}).)")
      .def("__repr__", [](const EfficiencyResult& r) {
        return "<momav.EfficiencyResult '" + r.name + "' grid " + r.grid + ", " + std::to_string(r.roll_deg.size()) +
               " orientations>";
      });

  m.def("efficiency", &efficiency, py::arg("airframe"), py::arg("grid") = "paper", py::arg("unidirectional") = false,
        py::arg("max_thrust_N") = py::none(), py::arg("mass_kg") = py::none(), py::arg("objective") = "least-squares",
        py::kw_only(), py::arg("solver") = "auto", py::arg("file_limits") = false, py::arg("drag") = false,
        py::arg("threads") = 0, py::arg("progress") = false,
        R"(X1/X2 flight efficiency over orientations (paper Eqs. 1-3) -> momav.EfficiencyResult.

The same computation as `momav efficiency` (same numbers as its CSV and --json).

airframe: a momav.Airframe (momav.load_airframe).
grid: "paper" (roll, pitch -180..180 in 2 degree steps, 181 x 181), "paper:STEP_DEG",
    or "sphere:N" (N near-uniform gravity directions).
unidirectional: fixed-tilt propellers push only (thrust >= 0).
max_thrust_N: per-motor thrust limit, N (needs mass_kg, or the file's mass_kg).
mass_kg: mass for max_thrust_N / file_limits (default: the file's).
objective: "least-squares" (the paper: min sum |f_i|^2) or "minmax" (min max |f_i|).
solver: "auto" (closed form, exact dual Newton where bounds are active, Ipopt
    fallback), "closed-form" (limits ignored) or "ipopt".
file_limits: per-arm limits from the file (arms[i].max_thrust_N / motor.max_thrust_N).
drag: include propeller drag torque (needs the file's motor constants).
threads: worker threads (0 = all cores). progress: progress on stderr.

Releases the GIL while it runs; Ctrl-C raises KeyboardInterrupt.
Raises momav.InputError for bad arguments ("grid", "objective", "max_thrust_N", ...)
or a missing file field ("mass_kg").)");
}

}  // namespace momav::py_bind
