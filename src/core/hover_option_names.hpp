#pragma once
// The names users type for the hover-allocation objective, solver and
// min-max method (enums of core/hover_problem.hpp; the CLI's --objective /
// --solver / --minmax-solver, the Python module's objective= / solver=, the
// JSON reports): one parser and one name for every front end. A bad name
// throws InputError naming `option` and the accepted values.
#include <string>

#include "core/hover_problem.hpp"

namespace momav::core {

HoverObjective parse_hover_objective(const std::string& name, const std::string& option);
const char* hover_objective_name(HoverObjective o);  // "least-squares" | "minmax"
inline const char* to_string(HoverObjective o) { return hover_objective_name(o); }
// "auto" | "ipopt", and "closed-form" where the caller allows it.
HoverSolver parse_hover_solver(const std::string& name, const std::string& option, bool closed_form_allowed);
const char* to_string(HoverSolver s);  // "auto" | "closed-form" | "ipopt"
// "socp" | "bisection"
MinMaxFastMethod parse_minmax_method(const std::string& name, const std::string& option);
const char* to_string(MinMaxFastMethod m);

}  // namespace momav::core
