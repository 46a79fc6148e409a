#pragma once
// `momav sweep`: a grid over named parameters of a family (airframe_family.hpp);
// for every point the exact worst case (analysis/worst_case_fast.hpp) and the
// best orientation of X1 and X2. Points are spread over threads and MPI ranks
// (mpi_ranks.hpp); the rows do not depend on either.
#include <map>
#include <string>
#include <vector>

#include "analysis/worst_case_fast.hpp"
#include "design/airframe_family.hpp"
#include "design/mpi_ranks.hpp"

namespace momav::design {

// "NAME=LO:HI:STEP" (or "NAME=VALUE"); throws InputError("--param") on LO > HI,
// STEP <= 0, non-numbers or more than 100000 values.
struct ParameterRange {
  std::string name;
  double lo = 0, hi = 0, step = 1;
  bool is_range = false;  // LO:HI:STEP (a swept column), else a fixed value
  std::vector<double> values() const;
};
ParameterRange parse_parameter_range(const std::string& text);

// One airframe's worst (min) and best (max) X1 and X2 over all orientations.
struct CaseExtremes {
  bool valid = false;   // false: the point is not a fully actuated airframe
  analysis::WorstCaseResult X1_min, X2_min;
  double X1_max = 0, X2_max = 0;
};
CaseExtremes case_extremes(const core::Airframe& af, core::HoverObjective objective, bool unidirectional);

struct SweepOptions {
  core::HoverObjective objective = core::HoverObjective::LeastSquares;
  bool unidirectional = false;
  int threads = 0;  // 0 = Ranks::default_threads()
  bool progress = true;
};

struct SweepRow {
  std::vector<double> values;  // the swept parameters, in the order given
  CaseExtremes result;
};

struct SweepResult {
  FamilySpec spec;
  std::vector<std::string> swept;  // parameter names, in the order given
  std::vector<std::vector<double>> axes;  // values of each swept parameter
  std::vector<SweepRow> rows;      // first parameter outermost
  int ranks = 1, threads = 1;
  double wall_s = 0;
};

// Fixed values (NAME=VALUE) and ranges; throws InputError on an unknown or repeated name.
SweepResult run_sweep(const FamilySpec& spec, const std::vector<ParameterRange>& params, const SweepOptions& opt,
                      const Ranks& ranks);

// CSV: the swept parameters, status, X1_min(+roll/pitch), X2_min(+roll/pitch), X1_max, X2_max.
std::string sweep_csv(const SweepResult& r);

}  // namespace momav::design
