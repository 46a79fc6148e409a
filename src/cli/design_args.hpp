#pragma once
// Options shared by `momav family`, `momav sweep` and `momav design`
// (docs/design.md): metric, objective, family options, the --param list.
#include <fmt/format.h>

#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "analysis/worst_case.hpp"
#include "core/airframe_file.hpp"
#include "core/hover_option_names.hpp"
#include "core/hover_problem.hpp"
#include "design/airframe_family.hpp"
#include "design/flight_defaults.hpp"
#include "io/data_paths.hpp"
#include "design/parameter_sweep.hpp"
#include "io/errors.hpp"

namespace momav::cli {

// The airframe file `momav family --out` / `momav design --out` write: the
// arms plus what flight needs (design/flight_defaults.hpp, scaled from the
// reference airframe `reference`), each default used said on stderr.
inline std::string flyable_airframe_yaml(core::Airframe af, const std::string& comment, const std::string& reference,
                                         const char* command) {
  const design::FlightDefaults d =
      design::complete_for_flight(af, io::resolve_data_file(reference, "geometries", ".yaml"));
  for (const std::string& note : d.notes) std::fprintf(stderr, "momav %s: default %s\n", command, note.c_str());
  return airframe_yaml(af, comment) + d.sections_yaml;
}

inline analysis::WorstMetric parse_worst_metric(const std::string& m) { return analysis::parse_worst_metric(m, "--metric"); }
inline const char* metric_name(analysis::WorstMetric m) { return analysis::to_string(m); }

inline core::HoverObjective parse_objective(const std::string& o) { return core::parse_hover_objective(o, "--objective"); }

inline design::Symmetry parse_symmetry(const std::string& s) {
  if (s == "none") return design::Symmetry::None;
  if (s == "central") return design::Symmetry::Central;
  throw InputError("", "--symmetry", "expected none or central, got '" + s + "'");
}

// The family of `momav family` / `momav sweep` and their --param list: the
// family with --symmetry and --independent-axes, then every --param parsed
// (NAME=VALUE or NAME=LO:HI:STEP) and checked: a known name of the family,
// given once (exit 2 naming --param otherwise).
struct FamilyParams {
  design::FamilySpec spec;
  std::vector<design::ParameterRange> params;  // in the order given
};
inline FamilyParams parse_family_params(const std::string& family, int arms, const std::string& symmetry,
                                        bool independent_axes, const std::vector<std::string>& params) {
  design::FamilyOptions fo;
  fo.symmetry = parse_symmetry(symmetry);
  fo.independent_axes = independent_axes;
  FamilyParams r{design::family_spec(family, arms, fo), {}};
  std::set<std::string> seen;
  for (const auto& text : params) {
    design::ParameterRange p = design::parse_parameter_range(text);
    if (!seen.insert(p.name).second) throw InputError("", "--param", fmt::format("'{}' given twice", p.name));
    if (r.spec.index(p.name) < 0) design::family_values(r.spec, {{p.name, p.lo}});  // throws: unknown name
    r.params.push_back(std::move(p));
  }
  return r;
}

}  // namespace momav::cli
