// momav.worst_case: the exact worst orientation for X1 or X2
// (analysis/worst_case.hpp), as `momav worst-case --json` (cmd_worst_case.cpp).
#include "analysis/worst_case.hpp"
#include "analysis/worst_case_report.hpp"
#include "binding_support.hpp"
#include "core/airframe.hpp"

namespace momav::py_bind {
using namespace momav::core;
using namespace momav::analysis;

void bind_worst_case(py::module_& m) {
  m.def(
      "worst_case",
      [](const Airframe& af, const std::string& metric, const std::string& objective, const std::string& solver,
         const std::string& seed_grid, int direct_evaluations, const std::string& method) {
        WorstCaseOptions opt;
        opt.metric = parse_worst_metric(metric, "metric");
        opt.objective = parse_objective(objective);
        opt.solver = parse_solver(solver, false);
        opt.seed_grid = seed_grid;
        opt.direct_evaluations = direct_evaluations;
        validate_worst_case_options(opt);
        const WorstCaseMethod how = parse_worst_case_method(method, "method");
        const WorstCaseRun run = run_interruptible([&] { return run_worst_case(af, opt, how); });
        // The fields of `momav worst-case --json`.
        const nlohmann::json j = worst_case_json(af, opt, run);
        return to_python(j);
      },
      py::arg("airframe"), py::arg("metric") = "X2", py::arg("objective") = "least-squares", py::kw_only(),
      py::arg("solver") = "auto", py::arg("seed_grid") = "paper", py::arg("direct_evaluations") = 4000,
      py::arg("method") = "fast",
      R"(The exact worst orientation for X1 or X2 (global minimum over all gravity directions) -> dict.

The same method and fields as `momav worst-case --json`: method "fast" (default)
uses the closed forms and the min-max dual (analysis/worst_case_fast.hpp);
method "search" a seed grid (never worse than it), NLopt DIRECT-L over the
sphere and a Nelder-Mead polish.

metric: "X1" or "X2". objective: "least-squares" (paper) or "minmax".
solver: "auto" or "ipopt" (min-max objective). seed_grid: grid evaluated first.
direct_evaluations: DIRECT-L budget (10..1e7).

Returns {"name", "file", "metric", "objective", "min", "roll_deg", "pitch_deg"
(yaw 0), "gravity_body" (gravity direction in the body frame, [x, y, z]),
"evaluations", "seed_grid", "grid_min", "failures"}.
Releases the GIL while it runs; Ctrl-C raises KeyboardInterrupt.)");
}

}  // namespace momav::py_bind
