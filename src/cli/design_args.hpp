#pragma once
// Options shared by `momav family`, `momav sweep` and `momav design`
// (docs/design.md): metric, objective, family options.
#include <string>

#include "analysis/worst_case.hpp"
#include "core/hover_problem.hpp"
#include "design/airframe_family.hpp"
#include "io/errors.hpp"

namespace momav::cli {

inline WorstMetric parse_worst_metric(const std::string& m) {
  if (m == "X1" || m == "x1") return WorstMetric::X1;
  if (m == "X2" || m == "x2") return WorstMetric::X2;
  throw InputError("", "--metric", "expected X1 or X2, got '" + m + "'");
}
inline const char* metric_name(WorstMetric m) { return m == WorstMetric::X1 ? "X1" : "X2"; }

inline HoverObjective parse_objective(const std::string& o) {
  if (o == "least-squares") return HoverObjective::LeastSquares;
  if (o == "minmax") return HoverObjective::MinMax;
  throw InputError("", "--objective", "expected least-squares or minmax, got '" + o + "'");
}

inline design::Symmetry parse_symmetry(const std::string& s) {
  if (s == "none") return design::Symmetry::None;
  if (s == "central") return design::Symmetry::Central;
  throw InputError("", "--symmetry", "expected none or central, got '" + s + "'");
}

}  // namespace momav::cli
