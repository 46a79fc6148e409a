// momav.feasibility and momav.FeasibilityResult: hover within the motor
// limits at every orientation, and control margins (analysis/feasibility.hpp),
// as `momav feasibility` (src/cli/cmd_feasibility.cpp).
#include <cmath>
#include <limits>
#include <memory>

#include "analysis/feasibility.hpp"
#include "analysis/feasibility_report.hpp"
#include "binding_support.hpp"
#include "core/airframe.hpp"

namespace momav::py_bind {
using namespace momav::core;
using namespace momav::analysis;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct FeasibilityResult {
  std::string name, file, grid;
  int rows = 0, cols = 0;
  py::array_t<double> roll_deg, pitch_deg, yaw_deg, up, X1, X2, thrust_N, force_margin_N, torque_margin_Nm;
  py::array status;
  py::list messages;
  bool all_feasible = false;
  nlohmann::json summary;
};

FeasibilityResult feasibility(const Airframe& af, double max_thrust_N, std::optional<double> mass_kg,
                              bool unidirectional, const std::string& grid_spec, const std::string& objective,
                              const std::string& solver, bool margins, int polygon_sides, const std::string& hull,
                              int threads, bool progress) {
  const GridArrays ga = grid_arrays(grid_spec);
  const OrientationGrid& grid = *ga.grid;
  FeasibilityOptions opt;
  opt.solver = parse_solver(solver, false);
  opt.objective = parse_objective(objective);
  opt.unidirectional = unidirectional;
  opt.margins = margins;
  opt.polygon_sides = polygon_sides;
  if (hull == "cgal") opt.cgal_hull = true;
  else if (hull != "enumerate") throw InputError("", "hull", "expected 'enumerate' or 'cgal', got '" + hull + "'");
  opt.threads = threads;
  opt.progress = progress;
  if (mass_kg) opt.mass_kg = require_positive(*mass_kg, "mass_kg");
  else if (af.mass_kg) opt.mass_kg = *af.mass_kg;
  else throw InputError(af.source_file, "mass_kg", "missing (give mass_kg)");
  opt.max_thrust_N = require_positive(max_thrust_N, "max_thrust_N");
  validate_feasibility_options(af, opt);

  const FeasibilityMap map = run_interruptible([&] { return compute_feasibility(af, grid, opt); });
  const FeasibilitySummary s = summarize(map);

  FeasibilityResult res;
  set_grid_fields(res, af, ga);
  const py::ssize_t k = py::ssize_t(map.points.size()), n = af.arm_count();
  res.X1 = new_array({k});
  res.X2 = new_array({k});
  res.force_margin_N = new_array({k});
  res.torque_margin_Nm = new_array({k});
  res.thrust_N = new_array({k, n});
  double *x1 = res.X1.mutable_data(), *x2 = res.X2.mutable_data(), *fm = res.force_margin_N.mutable_data(),
         *tm = res.torque_margin_Nm.mutable_data(), *t = res.thrust_N.mutable_data();
  std::vector<const char*> status(static_cast<std::size_t>(k));
  for (py::ssize_t i = 0; i < k; ++i) {
    const FeasibilityPoint& p = map.points[i];
    status[i] = to_string(p.status);
    const bool ok = p.status == HoverStatus::Optimal;
    x1[i] = ok ? p.X1 : kNaN;
    x2[i] = ok ? p.X2 : kNaN;
    fm[i] = ok && margins ? p.force_margin_N : kNaN;
    tm[i] = ok && margins ? p.torque_margin_Nm : kNaN;
    for (py::ssize_t j = 0; j < n; ++j) t[i * n + j] = ok && j < p.thrust_N.size() ? p.thrust_N(j) : kNaN;
    res.messages.append(p.message);
  }
  res.status = string_array(status);
  res.all_feasible = s.all_feasible();
  res.summary = feasibility_summary_json(af, grid, opt, map, s);
  return res;
}

}  // namespace

void bind_feasibility(py::module_& m) {
  py::class_<FeasibilityResult, std::shared_ptr<FeasibilityResult>>(m, "FeasibilityResult", R"(A feasibility map: one row per grid orientation (returned by momav.feasibility).

Arrays (k orientations, n motors), in the grid's order (the CLI's CSV rows):
  roll_deg, pitch_deg, yaw_deg (k,), up (k, 3)   the orientation, as in EfficiencyResult
  status (k,)                  'optimal' (can hover within the limits), 'infeasible', 'solver_failed'
  X1, X2 (k,)                  of the bounded allocation; NaN where not optimal
  thrust_N (k, n)              per-motor thrust, N; NaN where not optimal
  force_margin_N (k,)          extra force available in the worst direction at hover (N)
  torque_margin_Nm (k,)        extra torque available at the hover force (Nm); NaN where not optimal or margins=False
messages: the solver's message per orientation ("" when optimal).
all_feasible: every orientation can hover. summary(): the dict `momav feasibility --json` prints.)")
      .def_readonly("name", &FeasibilityResult::name, "airframe name")
      .def_readonly("file", &FeasibilityResult::file, "airframe file")
      .def_readonly("grid", &FeasibilityResult::grid, "grid spec")
      .def_readonly("rows", &FeasibilityResult::rows, "roll values of a roll-pitch grid (0 for a sphere grid)")
      .def_readonly("cols", &FeasibilityResult::cols, "pitch values of a roll-pitch grid (0 for a sphere grid)")
      .def_readonly("roll_deg", &FeasibilityResult::roll_deg, "(k,) roll, degrees")
      .def_readonly("pitch_deg", &FeasibilityResult::pitch_deg, "(k,) pitch, degrees")
      .def_readonly("yaw_deg", &FeasibilityResult::yaw_deg, "(k,) yaw, degrees")
      .def_readonly("up", &FeasibilityResult::up, "(k, 3) world up in the body frame")
      .def_readonly("status", &FeasibilityResult::status, "(k,) 'optimal' | 'infeasible' | 'solver_failed'")
      .def_readonly("X1", &FeasibilityResult::X1, "(k,) X1 (NaN where not optimal)")
      .def_readonly("X2", &FeasibilityResult::X2, "(k,) X2 (NaN where not optimal)")
      .def_readonly("thrust_N", &FeasibilityResult::thrust_N, "(k, n) per-motor thrust, N (NaN where not optimal)")
      .def_readonly("force_margin_N", &FeasibilityResult::force_margin_N, "(k,) force margin, N")
      .def_readonly("torque_margin_Nm", &FeasibilityResult::torque_margin_Nm, "(k,) torque margin, Nm")
      .def_readonly("messages", &FeasibilityResult::messages, "solver message per orientation")
      .def_readonly("all_feasible", &FeasibilityResult::all_feasible, "True when every orientation can hover")
      .def("__len__", [](const FeasibilityResult& r) { return r.roll_deg.size(); }, "number of orientations k")
      .def("summary", [](const FeasibilityResult& r) { return to_python(r.summary); },
           "The summary as `momav feasibility --json` prints it (without \"csv\").")
      .def("__repr__", [](const FeasibilityResult& r) {
        return "<momav.FeasibilityResult '" + r.name + "' grid " + r.grid + (r.all_feasible ? ", all feasible>" : ", not all feasible>");
      });

  m.def("feasibility", &feasibility, py::arg("airframe"), py::arg("max_thrust_N"), py::arg("mass_kg") = py::none(),
        py::arg("unidirectional") = false, py::arg("grid") = "paper", py::arg("objective") = "least-squares",
        py::kw_only(), py::arg("solver") = "auto", py::arg("margins") = true, py::arg("polygon_sides") = 16,
        py::arg("hull") = "enumerate", py::arg("threads") = 0, py::arg("progress") = false,
        R"(Can the airframe hover at every orientation within its motor limits, and with what margin? -> momav.FeasibilityResult.

The same computation as `momav feasibility` (same numbers as its CSV and --json).

max_thrust_N: per-motor thrust limit, N (required). mass_kg: default the file's.
unidirectional: fixed-tilt propellers push only. grid: as in momav.efficiency.
objective: "least-squares" or "minmax" (the allocation reported).
solver: "auto" or "ipopt". margins: compute the control margins (attainable set).
polygon_sides: vertices sampled on each rotating arm's thrust disk (even, 4..64).
hull: "enumerate" (exact zonotope facets) or "cgal" (fixed-tilt arms).
threads: worker threads (0 = all cores). progress: progress on stderr.

Releases the GIL while it runs; Ctrl-C raises KeyboardInterrupt.
Raises momav.InputError for bad arguments or a total thrust below the weight.)");
}

}  // namespace momav::py_bind
