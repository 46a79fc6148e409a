// Parameter sweeps over a family (see parameter_sweep.hpp).
#include "design/parameter_sweep.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <set>

#include "io/errors.hpp"
#include "io/progress.hpp"

namespace momav::design {
using namespace momav::core;
using namespace momav::analysis;

std::vector<double> ParameterRange::values() const {
  std::vector<double> v;
  const double n = std::floor((hi - lo) / step * (1 + 1e-12) + 1e-9);
  for (long k = 0; k <= long(n); ++k) v.push_back(lo + double(k) * step);
  return v;
}

ParameterRange parse_parameter_range(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("", "ParameterRange", fmt::format("'{}': expected NAME=LO:HI:STEP or NAME=VALUE", text));
  ParameterRange r;
  r.name = text.substr(0, eq);
  std::vector<double> nums;
  std::size_t start = eq + 1;
  for (;;) {
    const auto colon = text.find(':', start);
    const std::string part = text.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (part.empty() || used != part.size() || !std::isfinite(x))
      throw InputError("", "ParameterRange", fmt::format("'{}': '{}' is not a number", text, part));
    nums.push_back(x);
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (nums.size() == 1) {
    r.lo = r.hi = nums[0];
  } else if (nums.size() == 3) {
    r.lo = nums[0], r.hi = nums[1], r.step = nums[2];
    r.is_range = true;
    if (r.lo > r.hi) throw InputError("", "ParameterRange", fmt::format("'{}': LO > HI", text));
    if (!(r.step > 0)) throw InputError("", "ParameterRange", fmt::format("'{}': STEP must be > 0", text));
    if ((r.hi - r.lo) / r.step > 1e5) throw InputError("", "ParameterRange", fmt::format("'{}': more than 100000 values", text));
  } else {
    throw InputError("", "ParameterRange", fmt::format("'{}': expected NAME=LO:HI:STEP or NAME=VALUE", text));
  }
  return r;
}

CaseExtremes case_extremes(const Airframe& af, HoverObjective objective, bool unidirectional) {
  CaseExtremes c;
  c.valid = true;
  FastWorstCaseOptions o;
  o.objective = objective;
  o.unidirectional = unidirectional;
  o.metric = WorstMetric::X2;
  c.X2_min = fast_worst_case(af, o);
  o.metric = WorstMetric::X1;
  c.X1_min = fast_worst_case(af, o);
  o.maximize = true;
  c.X1_max = fast_worst_case(af, o).min;
  o.metric = WorstMetric::X2;
  c.X2_max = fast_worst_case(af, o).min;
  return c;
}

SweepResult run_sweep(const FamilySpec& spec, const std::vector<ParameterRange>& params, const SweepOptions& opt,
                      const Ranks& ranks) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepResult r;
  r.spec = spec;
  std::map<std::string, double> fixed;
  std::set<std::string> seen;
  std::vector<int> index;
  for (const auto& p : params) {
    if (!seen.insert(p.name).second) throw InputError("", "ParameterRange", fmt::format("'{}' given twice", p.name));
    if (spec.index(p.name) < 0) family_values(spec, {{p.name, p.lo}});  // throws: unknown name
    if (!p.is_range) {
      fixed[p.name] = p.lo;
    } else {
      r.swept.push_back(p.name);
      r.axes.push_back(p.values());
      index.push_back(spec.index(p.name));
    }
  }
  const std::vector<double> base = family_values(spec, fixed);
  std::size_t total = 1;
  for (const auto& a : r.axes) total *= a.size();
  if (total > 1000000) throw InputError("", "ParameterRange", fmt::format("{} points: at most 1e6", total));
  r.rows.resize(total);
  std::vector<std::vector<double>> points(total, base);
  for (std::size_t k = 0; k < total; ++k) {
    std::size_t rem = k;
    std::vector<double> v(r.axes.size());
    for (int a = int(r.axes.size()) - 1; a >= 0; --a) {
      v[a] = r.axes[a][rem % r.axes[a].size()];
      rem /= r.axes[a].size();
      points[k][index[a]] = v[a];
    }
    r.rows[k].values = v;
  }
  // Per row: valid, X1min, roll, pitch, X2min, roll, pitch, X1max, X2max, up(3) x 2.
  constexpr int W = 15;
  std::vector<double> out(total * W, 0.0);
  std::vector<int> mine;
  for (std::size_t k = std::size_t(ranks.rank()); k < total; k += std::size_t(ranks.size())) mine.push_back(int(k));
  r.ranks = ranks.size();
  r.threads = opt.threads > 0 ? opt.threads : ranks.default_threads();
  io::Progress progress("sweep", mine.size(), opt.progress && ranks.root());
  parallel_for(int(mine.size()), r.threads, [&](int j) {
    const int k = mine[j];
    double* o = &out[std::size_t(k) * W];
    Airframe af = family_airframe_unchecked(spec, points[k]);
    bool ok = points[k][spec.index("arm_length_m")] > 0;
    if (ok) {
      try {
        validate_airframe(af);
      } catch (const InputError&) {
        ok = false;
      }
    }
    if (ok) {
      const CaseExtremes c = case_extremes(af, opt.objective, opt.unidirectional);
      const double v[W] = {1, c.X1_min.min, c.X1_min.roll_deg, c.X1_min.pitch_deg, c.X2_min.min, c.X2_min.roll_deg,
                           c.X2_min.pitch_deg, c.X1_max, c.X2_max, c.X1_min.up_body.x(), c.X1_min.up_body.y(),
                           c.X1_min.up_body.z(), c.X2_min.up_body.x(), c.X2_min.up_body.y(), c.X2_min.up_body.z()};
      std::copy(v, v + W, o);
    }
    progress.advance();
  });
  progress.finish();
  ranks.sum(out);
  for (std::size_t k = 0; k < total; ++k) {
    const double* o = &out[k * W];
    CaseExtremes& c = r.rows[k].result;
    c.valid = o[0] > 0.5;
    c.X1_min.min = o[1], c.X1_min.roll_deg = o[2], c.X1_min.pitch_deg = o[3];
    c.X2_min.min = o[4], c.X2_min.roll_deg = o[5], c.X2_min.pitch_deg = o[6];
    c.X1_max = o[7], c.X2_max = o[8];
    c.X1_min.up_body = Eigen::Vector3d(o[9], o[10], o[11]);
    c.X2_min.up_body = Eigen::Vector3d(o[12], o[13], o[14]);
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string sweep_csv(const SweepResult& r) {
  std::string s;
  for (const auto& n : r.swept) s += n + ",";
  s += "status,X1_min,X1_min_roll_deg,X1_min_pitch_deg,X2_min,X2_min_roll_deg,X2_min_pitch_deg,X1_max,X2_max\n";
  for (const auto& row : r.rows) {
    for (double v : row.values) s += fmt::format("{:.10g},", v);
    const CaseExtremes& c = row.result;
    if (!c.valid) {
      s += "not_fully_actuated,,,,,,,,\n";
      continue;
    }
    s += fmt::format("ok,{:.9f},{:.4f},{:.4f},{:.9f},{:.4f},{:.4f},{:.9f},{:.9f}\n", c.X1_min.min, c.X1_min.roll_deg,
                     c.X1_min.pitch_deg, c.X2_min.min, c.X2_min.roll_deg, c.X2_min.pitch_deg, c.X1_max, c.X2_max);
  }
  return s;
}

}  // namespace momav::design
