#pragma once
// `momav design`: the arm geometry that maximizes the worst case, over all
// orientations, of X1 or X2 (least-squares or min-max allocation), within a
// family (airframe_family.hpp; default rotating-free / fixed-free), under
// optional constraints. The worst case of each candidate is
// analysis/worst_case_fast.hpp (the same as `momav worst-case`).
//
// Method (a multistart in the manner of NLopt's MLSL, written out so that it
// can be split over threads and MPI ranks; NLopt's own MLSL runs in one process):
//  1. global phase: a seeded sample of the parameter box (point 0 = the
//     family's defaults, e.g. the octahedron for 6 rotating arms, or
//     DesignOptions::start; every point
//     from its own generator seeded by (seed, index));
//  2. local phase: NLopt Subplex (LN_SBPLX, derivative-free, deterministic)
//     from the best distinct samples, each with an equal share of the budget;
//  3. verification (split over threads and ranks like the phases before):
//     the best point of every start and the 4 best samples are
//     evaluated again with 8 times the worst-case seeds (a design search
//     finds and exploits any narrow dip of the metric the seeds miss), and
//     the best verified one wins (ties: the first in index order).
// Every candidate's value depends only on its parameters, work is split by
// index and gathered in index order: the result and the history are the same
// for any number of threads or ranks.
// Work split: samples over ranks (by index) and threads (dynamic). Local
// starts and finalists likewise when there are at least 4 per worker (ranks x
// threads); with fewer (e.g. 2 starts of unequal cost on 2 ranks, the idle
// one waiting for the other) and a worst case made of independent pieces
// (min-max dual, seeded search: fast_worst_case_splits), the workers instead
// run the starts one after the other together, every candidate's seeds and
// polish starts spread over all of them and summed back (a cooperative
// candidate; every rank runs the same Subplex steps on the same values).
// Constraints: a penalty of 10 x violation inside the search; the result must
// meet them exactly (else InputError naming the option).
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/worst_case_fast.hpp"
#include "design/airframe_family.hpp"
#include "design/mpi_ranks.hpp"

namespace momav::design {

struct DesignConstraints {
  double min_arm_angle_deg = 0;  // between any two arm directions (seen from the centre)
  // Propeller clearance: no two propeller discs of this radius may touch. A
  // rotating arm's disc sweeps a ball of the radius about the motor; fixed
  // arms are checked with the same ball (conservative). 0 = none.
  double prop_radius_m = 0;
  // Centre of mass at the origin: the arm positions are shifted by their
  // mean (equal arm masses), so the body origin is the centre of mass.
  bool com_at_origin = false;
};

struct DesignOptions {
  int arms = 6;
  core::ArmKind arm_type = core::ArmKind::Rotating;
  std::string family;  // "" = rotating-free / fixed-free
  FamilyOptions family_options;
  analysis::WorstMetric metric = analysis::WorstMetric::X2;
  core::HoverObjective objective = core::HoverObjective::LeastSquares;
  bool unidirectional = false;
  DesignConstraints constraints;
  double arm_length_m = 1.0;
  long evaluations = 2000;  // candidates, both phases
  std::uint64_t seed = 1;
  int starts = 0;           // local starts; 0 = evaluations / 400 within 2..32
  // Point 0 of the sample (spec order, arm_length_m ignored: arm_length_m
  // above); empty = the family defaults (family_values_of: from a file).
  std::vector<double> start;
  int threads = 0;          // per rank; 0 = Ranks::default_threads()
  bool progress = true;
};

// One candidate: the worst-case value, the constraint violation, validity.
struct CandidateValue {
  double value = 0;      // worst case of the metric (0 when not fully actuated)
  double violation = 0;  // 0 when every constraint holds
  bool valid = false;
  // With --unidirectional, the share of the worst-case seeds where the
  // airframe cannot hover (1 when not fully actuated; 0 otherwise): with
  // value 0 the score is minus this share, so the search still
  // climbs towards airframes that hover everywhere (most push-only points
  // hover nowhere near everywhere: a flat 0 would leave Subplex blind).
  double cannot_hover = 0;
  double score() const { return (value > 0 ? value : -cannot_hover) - 10.0 * violation; }
};
// Airframe of a point with the constraints' transformation applied (centring).
core::Airframe design_airframe(const FamilySpec& spec, const std::vector<double>& values, const DesignOptions& opt);
// verify: the worst case with 8 times the seeds and 16 polish starts (phase 3).
// split: how its worst-case search is spread (FastWorstCaseOptions::split;
// the value does not depend on it).
CandidateValue evaluate_candidate(const FamilySpec& spec, const std::vector<double>& values, const DesignOptions& opt,
                                  analysis::WorstCaseResult* worst = nullptr, bool verify = false,
                                  const analysis::WorstCaseSplit* split = nullptr);

// The largest smallest angle N directions can have (Fejes Toth's bound; exact
// for N = 4, 6, 12), degrees.
double max_min_angle_deg(int arms);

struct DesignResult {
  FamilySpec spec;
  std::vector<double> values;  // best point, spec order
  core::Airframe airframe;           // its airframe (valid; centred with com_at_origin)
  CandidateValue best;
  analysis::WorstCaseResult worst;       // worst orientation of the best
  CandidateValue start_value;  // the family defaults (point 0)
  double search_score = 0;     // best score seen in phases 1-2 (before verification)
  int verified = 0;            // candidates verified in phase 3
  long evaluations = 0;
  int samples = 0, starts = 0;
  std::vector<double> history;  // score of every evaluation, canonical order
  std::vector<int> history_phase;  // 0 sample, 1.. local start k+1
  int ranks = 1, threads = 1;
  double wall_s = 0;
  // Timing counters: wall time of the phases (sample, local starts,
  // verification) on rank 0, and per rank the CPU and wall time of its own
  // work (without waiting for the others): max / mean of rank_work_s is the
  // load imbalance.
  double sample_s = 0, local_s = 0, verify_s = 0;
  std::vector<double> rank_cpu_s, rank_work_s;
  // How the work was split: local starts and verification as cooperative
  // candidates; items handed out dynamically over ranks (the MPI work counter).
  bool cooperative_local = false, cooperative_verify = false, dynamic_ranks = false;
};

// Throws InputError on bad options (arm counts, budgets, a family of the other
// arm type) and on constraints no design can meet.
DesignResult run_design(const DesignOptions& opt, const Ranks& ranks);

}  // namespace momav::design
