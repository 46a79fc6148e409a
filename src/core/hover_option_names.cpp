#include "core/hover_option_names.hpp"

#include "io/errors.hpp"

namespace momav::core {

HoverObjective parse_hover_objective(const std::string& name, const std::string& option) {
  for (const HoverObjective o : {HoverObjective::LeastSquares, HoverObjective::MinMax})
    if (name == hover_objective_name(o)) return o;
  throw InputError("", option, "expected least-squares or minmax, got '" + name + "'");
}

const char* hover_objective_name(HoverObjective o) {
  return o == HoverObjective::MinMax ? "minmax" : "least-squares";
}

HoverSolver parse_hover_solver(const std::string& name, const std::string& option, bool closed_form_allowed) {
  for (const HoverSolver s : {HoverSolver::Auto, HoverSolver::Ipopt, HoverSolver::ClosedForm})
    if (name == to_string(s) && (s != HoverSolver::ClosedForm || closed_form_allowed)) return s;
  throw InputError("", option,
                   std::string(closed_form_allowed ? "expected auto, closed-form or ipopt" : "expected auto or ipopt") +
                       ", got '" + name + "'");
}

const char* to_string(HoverSolver s) {
  switch (s) {
    case HoverSolver::Auto: return "auto";
    case HoverSolver::ClosedForm: return "closed-form";
    case HoverSolver::Ipopt: return "ipopt";
  }
  return "?";
}

MinMaxFastMethod parse_minmax_method(const std::string& name, const std::string& option) {
  for (const MinMaxFastMethod m : {MinMaxFastMethod::Socp, MinMaxFastMethod::Bisection})
    if (name == to_string(m)) return m;
  throw InputError("", option, "expected socp or bisection, got '" + name + "'");
}

const char* to_string(MinMaxFastMethod m) { return m == MinMaxFastMethod::Bisection ? "bisection" : "socp"; }

}  // namespace momav::core
