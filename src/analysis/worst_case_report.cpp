#include "analysis/worst_case_report.hpp"

#include "analysis/worst_case_fast.hpp"
#include "core/hover_option_names.hpp"
#include "io/errors.hpp"

namespace momav::analysis {
using namespace momav::core;

const char* to_string(WorstCaseMethod m) { return m == WorstCaseMethod::Search ? "search" : "fast"; }

WorstCaseMethod parse_worst_case_method(const std::string& name, const std::string& option) {
  for (const WorstCaseMethod m : {WorstCaseMethod::Fast, WorstCaseMethod::Search})
    if (name == to_string(m)) return m;
  throw InputError("", option, "expected fast or search, got '" + name + "'");
}

void validate_worst_case_options(const WorstCaseOptions& opt) {
  if (opt.direct_evaluations < 10 || opt.direct_evaluations > 10000000)
    throw InputError("", "WorstCaseOptions.direct_evaluations", "must be from 10 to 1e7");
}

WorstCaseRun run_worst_case(const Airframe& af, const WorstCaseOptions& opt, WorstCaseMethod method) {
  validate_worst_case_options(opt);
  const bool fast = method == WorstCaseMethod::Fast && opt.solver == HoverSolver::Auto;
  FastWorstCaseOptions fo;
  fo.metric = opt.metric;
  fo.objective = opt.objective;
  fo.minmax_method = opt.minmax_method;
  WorstCaseRun run;
  run.seed_grid = fast ? std::string("fast:") + fast_worst_case_method(fo) : opt.seed_grid;
  run.result = fast ? fast_worst_case(af, fo) : find_worst_case(af, opt);
  return run;
}

nlohmann::json worst_case_json(const Airframe& af, const WorstCaseOptions& opt, const WorstCaseRun& run) {
  const WorstCaseResult& r = run.result;
  const Eigen::Vector3d g = -r.up_body;
  return {{"name", af.name},
          {"file", af.source_file},
          {"metric", to_string(opt.metric)},
          {"objective", hover_objective_name(opt.objective)},
          {"min", r.min},
          {"roll_deg", r.roll_deg},
          {"pitch_deg", r.pitch_deg},
          {"gravity_body", {g.x(), g.y(), g.z()}},
          {"evaluations", r.evaluations},
          {"seed_grid", run.seed_grid},
          {"grid_min", r.grid_min},
          {"failures", r.failures}};
}

}  // namespace momav::analysis
