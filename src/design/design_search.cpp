// Design search: seeded global sample + NLopt Subplex multistart (see design_search.hpp).
#include "design/design_search.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "core/rotation.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "io/progress.hpp"

namespace momav::design {
using namespace momav::core;
using namespace momav::analysis;
namespace {

// Uniform [0, 1) numbers of sample i (its own generator: independent of the split).
struct SampleRng {
  std::uint64_t s;
  SampleRng(std::uint64_t seed, std::uint64_t i) : s(seed * 0x9E3779B97F4A7C15ull + i * 0xD1B54A32D192ED03ull + 1) {}
  double next() {  // splitmix64
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return double(z >> 11) * 0x1.0p-53;
  }
};

// CPU seconds of this process (all its threads).
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

std::string default_family(ArmKind t) { return t == ArmKind::Rotating ? "rotating-free" : "fixed-free"; }

}  // namespace

double max_min_angle_deg(int n) {
  if (n <= 2) return 180.0;
  if (n == 3) return 120.0;
  const double w = double(n) * kPi / (6.0 * (n - 2));
  const double c = 1.0 / std::tan(w);
  return rad2deg(std::acos(std::clamp((c * c - 1.0) / 2.0, -1.0, 1.0)));
}

Airframe design_airframe(const FamilySpec& spec, const std::vector<double>& values, const DesignOptions& opt) {
  Airframe af = family_airframe_unchecked(spec, values);
  if (opt.constraints.com_at_origin) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& a : af.arms) mean += a.position_m;
    mean /= af.arm_count();
    for (auto& a : af.arms) a.position_m -= mean;
  }
  return af;
}

CandidateValue evaluate_candidate(const FamilySpec& spec, const std::vector<double>& values, const DesignOptions& opt,
                                  WorstCaseResult* worst, bool verify, const WorstCaseSplit* split) {
  CandidateValue c;
  const Airframe raw = family_airframe_unchecked(spec, values);
  const double L = std::max(1e-12, values[spec.index("arm_length_m")]);
  // Constraints on the uncentred arms (distances and the directions' angles).
  double min_angle = kPi, min_dist = std::numeric_limits<double>::infinity();
  for (int i = 0; i < raw.arm_count(); ++i)
    for (int j = i + 1; j < raw.arm_count(); ++j) {
      const Eigen::Vector3d a = raw.arms[i].position_m, b = raw.arms[j].position_m;
      min_angle = std::min(min_angle, std::atan2(a.cross(b).norm(), a.dot(b)));
      min_dist = std::min(min_dist, (a - b).norm());
    }
  if (opt.constraints.min_arm_angle_deg > 0)
    c.violation += std::max(0.0, deg2rad(opt.constraints.min_arm_angle_deg) - min_angle);
  if (opt.constraints.prop_radius_m > 0)
    c.violation += std::max(0.0, 2 * opt.constraints.prop_radius_m - min_dist) / L;
  const Airframe af = design_airframe(spec, values, opt);
  try {
    validate_airframe(af);
    c.valid = true;
  } catch (const InputError&) {
    c.valid = false;
  }
  if (!c.valid && opt.unidirectional) c.cannot_hover = 1;  // below every airframe that hovers somewhere
  if (c.valid) {
    FastWorstCaseOptions o;
    o.metric = opt.metric;
    o.objective = opt.objective;
    o.unidirectional = opt.unidirectional;
    o.split = split;
    if (verify) {
      o.seeds = 8 * (o.objective == HoverObjective::MinMax && o.metric == WorstMetric::X2 ? 1600 : 800);
      o.polish_starts = 16;
    }
    const WorstCaseResult r = fast_worst_case(af, o);
    c.value = std::isfinite(r.min) ? r.min : 0.0;
    if (opt.unidirectional) c.cannot_hover = r.evaluations > 0 ? double(r.failures) / double(r.evaluations) : 0.0;
    if (worst) *worst = r;
  }
  return c;
}

namespace {

// Checks the options against the family before any work; InputError otherwise.
void validate_design_options(const DesignOptions& opt, const FamilySpec& spec, const std::string& family) {
  if (spec.arm_type != opt.arm_type)
    throw InputError("", "DesignOptions.family",
                     fmt::format("{} has {} arms, not {}", family, spec.arm_type == ArmKind::Rotating ? "rotating" : "fixed",
                                 opt.arm_type == ArmKind::Rotating ? "rotating" : "fixed"));
  if (opt.evaluations < 10 || opt.evaluations > 100000000)
    throw InputError("", "DesignOptions.evaluations", "must be from 10 to 1e8");
  if (!(opt.arm_length_m > 0) || !std::isfinite(opt.arm_length_m))
    throw InputError("", "DesignOptions.arm_length_m", "must be a positive number");
  const double bound = max_min_angle_deg(opt.arms);
  const auto& cons = opt.constraints;
  if (!(cons.min_arm_angle_deg >= 0 && cons.min_arm_angle_deg < 180))
    throw InputError("", "DesignOptions.constraints.min_arm_angle_deg", "must be from 0 to 180 degrees");
  if (cons.min_arm_angle_deg > bound + 1e-9)
    throw InputError("", "DesignOptions.constraints.min_arm_angle_deg",
                     fmt::format("no design with {} arms can meet {} deg: {} directions are at most {:.4f} deg apart "
                                 "(Fejes Toth's bound)",
                                 opt.arms, cons.min_arm_angle_deg, opt.arms, bound));
  if (!(cons.prop_radius_m >= 0) || !std::isfinite(cons.prop_radius_m))
    throw InputError("", "DesignOptions.constraints.prop_radius_m", "must be >= 0");
  if (cons.prop_radius_m > 0) {
    const double need = cons.prop_radius_m >= opt.arm_length_m ? 180.0 : rad2deg(2 * std::asin(cons.prop_radius_m / opt.arm_length_m));
    if (need > bound + 1e-9)
      throw InputError("", "DesignOptions.constraints.prop_radius_m",
                       fmt::format("no design with {} arms of {} m can clear propellers of radius {} m: that needs "
                                   "{:.4f} deg between arms, at most {:.4f} deg is possible (Fejes Toth's bound)",
                                   opt.arms, opt.arm_length_m, cons.prop_radius_m, need, bound));
  }
  if (!opt.start.empty() && opt.start.size() != spec.parameters.size())
    throw InputError("", "DesignOptions.start", fmt::format("{} values for {} parameters", opt.start.size(), spec.parameters.size()));
}

// Timing counters (docs/design.md, Speed): wall time of each phase as rank 0
// sees it, and this rank's own work (CPU and wall, without the waits for the
// other ranks), which shows how evenly the work was split.
class PhaseClock {
 public:
  explicit PhaseClock(const Ranks& ranks) : ranks_(ranks) { restart(); }
  // The end of this rank's share of a phase (before it waits for the others).
  void end_of_work() {
    cpu_s_ += cpu_seconds() - cpu_start_;
    work_s_ += wall_since(phase_start_) - (ranks_.wait_s() - wait_start_);  // without the waits of cooperative candidates
  }
  // The end of a phase: its wall time into phase_s.
  void next_phase(double& phase_s) {
    phase_s = wall_since(phase_start_);
    restart();
  }
  double cpu_s() const { return cpu_s_; }
  double work_s() const { return work_s_; }

 private:
  static double wall_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }
  void restart() {
    phase_start_ = std::chrono::steady_clock::now();
    cpu_start_ = cpu_seconds();
    wait_start_ = ranks_.wait_s();
  }
  const Ranks& ranks_;
  std::chrono::steady_clock::time_point phase_start_;
  double cpu_start_ = 0, wait_start_ = 0, cpu_s_ = 0, work_s_ = 0;
};

// One design search, in the steps of design_search.hpp: the budget, 1. the
// global sample, 2. the local Subplex starts, 3. the history, the
// verification of the finalists and the winner.
class DesignRun {
 public:
  DesignRun(const DesignOptions& opt, const Ranks& ranks, const FamilySpec& spec)
      : opt_(opt), ranks_(ranks), spec_(spec), R_(ranks.size()), me_(ranks.rank()) {
    res_.spec = spec;
    res_.ranks = ranks.size();
    res_.threads = opt.threads > 0 ? opt.threads : ranks.default_threads();
    choose_parameters();
    plan_budget();
  }

  DesignResult run() {
    io::Progress progress("design", std::size_t(M_ + S_ * per_start_), opt_.progress && ranks_.root());
    progress_ = &progress;
    draw_global_sample();
    PhaseClock clock(ranks_);
    clock_ = &clock;
    score_global_sample();
    clock.next_phase(res_.sample_s);
    choose_starts();
    run_local_starts();
    progress.finish();
    clock.next_phase(res_.local_s);
    collect_history();
    verify_finalists();
    clock.next_phase(res_.verify_s);
    choose_winner();
    gather_work();
    check_winner();
    return std::move(res_);
  }

 private:
  // Searched parameters: all but the arm length.
  void choose_parameters() {
    for (int i = 0; i < int(spec_.parameters.size()); ++i)
      if (spec_.parameters[i].name != "arm_length_m") dims_.push_back(i);
    d_ = int(dims_.size());
    base_ = spec_.defaults();
    base_[spec_.index("arm_length_m")] = opt_.arm_length_m;
  }

  // The family values of a point of the searched parameters.
  std::vector<double> full(const double* x) const {
    std::vector<double> v = base_;
    for (int k = 0; k < d_; ++k) v[dims_[k]] = x[k];
    return v;
  }

  // Samples, local starts and their budget; whether candidates are spread over the team.
  void plan_budget() {
    const long total = opt_.evaluations;
    S_ = opt_.starts > 0 ? opt_.starts : int(std::clamp<long>(total / 400, 2, 32));
    M_ = int(std::max<long>(1, std::min<long>(total - 2L * S_, std::max<long>(total * 3 / 10, 1))));
    per_start_ = std::max<long>(2, (total - M_) / S_);
    res_.samples = M_;
    res_.starts = S_;
    // Workers of all ranks (summed: every rank must take the same decisions below).
    std::vector<double> workers{double(res_.threads)};
    ranks_.sum(workers);
    W_ = int(workers[0] + 0.5);
    FastWorstCaseOptions probe;
    probe.metric = opt_.metric;
    probe.objective = opt_.objective;
    probe.unidirectional = opt_.unidirectional && opt_.arm_type == ArmKind::Fixed;
    splittable_ = fast_worst_case_splits(probe);
    // One candidate's pieces, handed out dynamically over ranks and threads
    // (about 16 chunks per worker), summed.
    team_ = [this](int n, int width, const std::function<void(int, double*)>& f, std::vector<double>& out) {
      ranks_.dynamic_for(n, res_.threads, std::max(1, n / (16 * W_)),
                         [&](int i) { f(i, &out[std::size_t(i) * std::size_t(width)]); });
      ranks_.sum(out);
    };
    res_.dynamic_ranks = R_ > 1 && ranks_.has_shared_counter();
    res_.cooperative_local = cooperative(S_);
    res_.cooperative_verify = cooperative(S_ + std::min(M_, 4));
  }

  // Fewer than 4 items per worker: spread each candidate instead (design_search.hpp).
  bool cooperative(int items) const { return splittable_ && W_ > 1 && items < 4 * W_; }

  // Items 0..n-1 of a phase into `result`: one after the other with each
  // spread over the team (every rank then computes the same result), or
  // handed out whole over ranks and threads and summed.
  void run_phase(int n, bool together, const std::function<void(int, const WorstCaseSplit*)>& item,
                 std::vector<double>& result) {
    if (together) {
      for (int i = 0; i < n; ++i) item(i, &team_);
      clock_->end_of_work();
    } else {
      ranks_.dynamic_for(n, res_.threads, 1, [&](int i) { item(i, nullptr); });
      clock_->end_of_work();
      ranks_.sum(result);
    }
  }

  // 1. Global sample: point 0 the start (or the family defaults), the others
  // uniform in the box, each from its own generator.
  void draw_global_sample() {
    X_.assign(M_, std::vector<double>(d_));
    for (int i = 0; i < M_; ++i)
      for (int k = 0; k < d_; ++k) {
        const FamilyParameter& p = spec_.parameters[dims_[k]];
        X_[i][k] = opt_.start.empty() ? p.default_value : std::clamp(opt_.start[dims_[k]], p.lo, p.hi);
      }
    for (int i = 1; i < M_; ++i) {
      SampleRng g(opt_.seed, std::uint64_t(i));
      for (int k = 0; k < d_; ++k) {
        const FamilyParameter& p = spec_.parameters[dims_[k]];
        X_[i][k] = p.lo + (p.hi - p.lo) * g.next();
      }
    }
  }

  // Scores, then point 0's (the family defaults') value, violation, validity.
  void score_global_sample() {
    std::vector<double> score(M_ + 3, 0.0);
    ranks_.dynamic_for(M_, res_.threads, 1, [&](int i) {
      const CandidateValue c = evaluate_candidate(spec_, full(X_[i].data()), opt_);
      score[i] = c.score();
      if (i == 0) score[M_] = c.value, score[M_ + 1] = c.violation, score[M_ + 2] = c.valid ? 1 : 0;
      progress_->advance();
    });
    clock_->end_of_work();
    ranks_.sum(score);
    res_.start_value.value = score[M_];
    res_.start_value.violation = score[M_ + 1];
    res_.start_value.valid = score[M_ + 2] > 0.5;
    score.resize(M_);
    sample_score_ = std::move(score);
  }

  // 2. Local starts: the best distinct samples (5 % of the box apart), the
  // best again where there are not enough distinct ones.
  void choose_starts() {
    order_.resize(M_);
    for (int i = 0; i < M_; ++i) order_[i] = i;
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return sample_score_[a] > sample_score_[b]; });
    auto dist = [&](int a, int b) {
      double s = 0;
      for (int k = 0; k < d_; ++k) {
        const FamilyParameter& p = spec_.parameters[dims_[k]];
        const double t = (X_[a][k] - X_[b][k]) / (p.hi - p.lo);
        s += t * t;
      }
      return std::sqrt(s / d_);
    };
    for (int i : order_) {
      if (int(starts_.size()) >= S_) break;
      bool far = true;
      for (int q : starts_) far = far && dist(i, q) > 0.05;
      if (far) starts_.push_back(i);
    }
    for (int i : order_) {  // not enough distinct samples: repeat the best
      if (int(starts_.size()) >= S_) break;
      starts_.push_back(i);
    }
  }

  // Per start: [best score, count, x (d), trace (per_start)].
  std::size_t start_width() const { return std::size_t(2 + d_ + per_start_); }

  void run_local_starts() {
    local_.assign(std::size_t(S_) * start_width(), 0.0);
    run_phase(S_, res_.cooperative_local, [this](int s, const WorstCaseSplit* split) { run_start(s, split); }, local_);
  }

  // Runs local start s, its results into local_[s * start_width() ...].
  void run_start(int s, const WorstCaseSplit* split) {
    const int d = d_;
    const long per_start = per_start_;
    double* o = &local_[std::size_t(s) * start_width()];
    struct Ctx {
      const std::function<double(const double*)>* f;
    };
    long count = 0;
    double best = -std::numeric_limits<double>::infinity();
    std::vector<double> bx = X_[starts_[s]];
    std::function<double(const double*)> f = [&](const double* x) {
      if (io::interrupted()) throw nlopt::forced_stop();
      const double v = evaluate_candidate(spec_, full(x), opt_, nullptr, false, split).score();
      if (count < per_start) o[2 + d + count] = v;
      ++count;
      if (v > best) best = v, bx.assign(x, x + d);
      progress_->advance();
      return v;
    };
    Ctx ctx{&f};
    std::vector<double> lo(d), hi(d), range(d);
    for (int k = 0; k < d; ++k) {
      const FamilyParameter& p = spec_.parameters[dims_[k]];
      lo[k] = p.lo, hi[k] = p.hi, range[k] = p.hi - p.lo;
    }
    // Subplex until the start's budget is spent: a converged run restarts from
    // the start's best, first with a smaller step, then (no gain) from a
    // random kick of 5 % of the box (basin hopping, the start's own generator).
    SampleRng kick(opt_.seed ^ 0xA5A5A5A5ull, std::uint64_t(M_) + std::uint64_t(s));
    std::vector<double> x = X_[starts_[s]];
    double scale = 0.05, last_best = best;
    for (int round = 0; count < per_start && round < 1000; ++round) {
      nlopt::opt local(nlopt::LN_SBPLX, unsigned(d));
      std::vector<double> step(d);
      for (int k = 0; k < d; ++k) step[k] = std::max(1e-9, scale) * range[k];
      local.set_lower_bounds(lo);
      local.set_upper_bounds(hi);
      local.set_initial_step(step);
      local.set_max_objective(
          [](unsigned, const double* xx, double*, void* data) { return (*static_cast<Ctx*>(data)->f)(xx); }, &ctx);
      local.set_maxeval(int(per_start - count));
      local.set_xtol_rel(1e-10);
      double fx = 0;
      try {
        local.optimize(x, fx);
      } catch (const nlopt::forced_stop&) {
        break;
      } catch (const nlopt::roundoff_limited&) {
      } catch (const std::invalid_argument&) {
      }
      const bool gained = best > last_best + 1e-12;
      last_best = best;
      x = bx;
      if (gained || scale > 0.004) {
        scale = gained ? 0.02 : scale * 0.25;
      } else {  // converged: kick
        for (int k = 0; k < d; ++k) x[k] = std::clamp(x[k] + 0.05 * range[k] * (2 * kick.next() - 1), lo[k], hi[k]);
        scale = 0.05;
      }
    }
    io::throw_if_interrupted();
    o[0] = best;
    o[1] = double(std::min(count, per_start));
    for (int k = 0; k < d; ++k) o[2 + k] = bx[k];
  }

  // 3. The history in canonical order (samples, then each start's trace); the
  // finalists: the best of each start and the 4 best samples.
  void collect_history() {
    res_.search_score = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < M_; ++i) {
      res_.history.push_back(sample_score_[i]);
      res_.history_phase.push_back(0);
      res_.search_score = std::max(res_.search_score, sample_score_[i]);
    }
    for (int s = 0; s < S_; ++s) {
      const double* o = &local_[std::size_t(s) * start_width()];
      const long count = long(o[1]);
      for (long k = 0; k < count; ++k) {
        res_.history.push_back(o[2 + d_ + k]);
        res_.history_phase.push_back(s + 1);
      }
      res_.search_score = std::max(res_.search_score, o[0]);
      finalists_.emplace_back(o + 2, o + 2 + d_);
    }
    for (int k = 0; k < std::min(M_, 4); ++k) finalists_.push_back(X_[order_[k]]);
    res_.evaluations = long(res_.history.size());
  }

  // Per finalist: value, violation, valid, then the worst case (min, up_body,
  // roll, pitch, grid_min, evaluations, failures).
  static constexpr int kFinalistWidth = 12;

  // The finalists re-evaluated with the verification's denser seeding, split
  // over ranks like the rest.
  void verify_finalists() {
    const int nf = int(finalists_.size());
    constexpr int FW = kFinalistWidth;
    verified_.assign(std::size_t(nf) * FW, 0.0);
    auto verify = [&](int k, const WorstCaseSplit* split) {
      WorstCaseResult w;
      const CandidateValue c = evaluate_candidate(spec_, full(finalists_[k].data()), opt_, &w, true, split);
      double* o = &verified_[std::size_t(k) * FW];
      o[0] = c.value, o[1] = c.violation, o[2] = c.valid ? 1 : 0;
      o[3] = w.min, o[4] = w.up_body.x(), o[5] = w.up_body.y(), o[6] = w.up_body.z();
      o[7] = w.roll_deg, o[8] = w.pitch_deg, o[9] = w.grid_min, o[10] = double(w.evaluations), o[11] = double(w.failures);
    };
    run_phase(nf, res_.cooperative_verify, verify, verified_);
  }

  // The verified finalist with the best score (the first of equals).
  void choose_winner() {
    const int nf = int(finalists_.size());
    std::vector<CandidateValue> checked(nf);
    std::vector<WorstCaseResult> worst(nf);
    for (int k = 0; k < nf; ++k) {
      const double* o = &verified_[std::size_t(k) * kFinalistWidth];
      checked[k].value = o[0], checked[k].violation = o[1], checked[k].valid = o[2] > 0.5;
      worst[k].min = o[3], worst[k].up_body = Eigen::Vector3d(o[4], o[5], o[6]);
      worst[k].roll_deg = o[7], worst[k].pitch_deg = o[8], worst[k].grid_min = o[9];
      worst[k].evaluations = long(o[10]), worst[k].failures = long(o[11]);
      checked[k].cannot_hover = !opt_.unidirectional ? 0.0 : !checked[k].valid ? 1.0 : o[10] > 0 ? o[11] / o[10] : 0.0;
    }
    res_.verified = nf;
    int win = 0;
    for (int k = 1; k < nf; ++k)
      if (checked[k].score() > checked[win].score()) win = k;
    res_.values = full(finalists_[win].data());
    res_.best = checked[win];
    res_.worst = worst[win];
  }

  // Every rank's CPU and work seconds.
  void gather_work() {
    std::vector<double> work(std::size_t(2 * R_), 0.0);
    work[std::size_t(2 * me_)] = clock_->cpu_s(), work[std::size_t(2 * me_ + 1)] = clock_->work_s();
    ranks_.sum(work);
    for (int q = 0; q < R_; ++q) res_.rank_cpu_s.push_back(work[2 * q]), res_.rank_work_s.push_back(work[2 * q + 1]);
  }

  // The winner must meet the constraints and be fully actuated; then its airframe.
  void check_winner() {
    const auto& cons = opt_.constraints;
    if (res_.best.violation > 0) {
      const std::string option = cons.min_arm_angle_deg > 0 ? "DesignOptions.constraints.min_arm_angle_deg" : "DesignOptions.constraints.prop_radius_m";
      throw InputError("", option,
                       fmt::format("no design found that meets the constraints ({} candidates; best violation {:.3g})",
                                   res_.evaluations, res_.best.violation));
    }
    if (!res_.best.valid) throw InputError("", "DesignOptions.family", "no fully actuated design found");
    res_.airframe = design_airframe(spec_, res_.values, opt_);
    res_.airframe.name = res_.airframe.title =
        fmt::format("design_{}{}", opt_.arms, opt_.arm_type == ArmKind::Rotating ? "_rot" : "_fix");
  }

  const DesignOptions& opt_;
  const Ranks& ranks_;
  const FamilySpec& spec_;
  const int R_, me_;
  DesignResult res_;
  std::vector<int> dims_;      // indices of the searched parameters
  int d_ = 0;                  // their count
  std::vector<double> base_;   // family values of the parameters not searched
  int M_ = 0, S_ = 0, W_ = 0;  // samples, local starts, workers of all ranks
  long per_start_ = 0;         // evaluations per local start
  bool splittable_ = false;
  WorstCaseSplit team_;
  io::Progress* progress_ = nullptr;
  PhaseClock* clock_ = nullptr;
  std::vector<std::vector<double>> X_;  // the global sample
  std::vector<double> sample_score_;
  std::vector<int> order_;              // samples, best first
  std::vector<int> starts_;             // the samples the local starts begin at
  std::vector<double> local_;           // per start, start_width() values
  std::vector<std::vector<double>> finalists_;
  std::vector<double> verified_;        // per finalist, kFinalistWidth values
};

}  // namespace

DesignResult run_design(const DesignOptions& opt, const Ranks& ranks) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string family = opt.family.empty() ? default_family(opt.arm_type) : opt.family;
  const FamilySpec spec = family_spec(family, opt.arms, opt.family_options, "DesignOptions.family");
  validate_design_options(opt, spec, family);
  DesignResult res = DesignRun(opt, ranks, spec).run();
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace momav::design
