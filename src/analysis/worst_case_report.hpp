#pragma once
// One worst case as `momav worst-case` and the Python module's worst_case
// find and report it (one place for both, as efficiency_report.hpp and
// feasibility_report.hpp): the method (fast: the closed forms and the min-max
// dual of worst_case_fast.hpp; search: the seed grid, DIRECT-L and Nelder-Mead
// of worst_case.hpp; solver ipopt always searches) and the JSON document.
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/worst_case.hpp"
#include "core/airframe.hpp"

namespace momav::analysis {

enum class WorstCaseMethod { Fast, Search };
const char* to_string(WorstCaseMethod m);  // "fast" | "search"
WorstCaseMethod parse_worst_case_method(const std::string& name, const std::string& option);

struct WorstCaseRun {
  WorstCaseResult result;
  std::string seed_grid;  // as used: "fast:<method>" on the fast path, else opt.seed_grid
};

// InputError naming the option field ("WorstCaseOptions.direct_evaluations")
// when the options are out of range.
void validate_worst_case_options(const WorstCaseOptions& opt);

// The worst case of `af` by `method` (fast only with solver auto; otherwise the search).
WorstCaseRun run_worst_case(const core::Airframe& af, const WorstCaseOptions& opt, WorstCaseMethod method);

// name, file, metric, objective, min, roll_deg, pitch_deg, gravity_body,
// evaluations, seed_grid, grid_min, failures.
nlohmann::json worst_case_json(const core::Airframe& af, const WorstCaseOptions& opt, const WorstCaseRun& run);

}  // namespace momav::analysis
