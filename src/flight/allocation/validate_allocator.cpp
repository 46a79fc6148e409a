// Validation of the flight allocator against the analysis optimum
// (flight/allocation/validate_allocator.hpp).
#include "flight/allocation/validate_allocator.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/hover_problem.hpp"
#include "core/rotation.hpp"
#include "flight/allocation/sqp_allocator.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "io/progress.hpp"

namespace momav::flight {
using namespace momav::core;
namespace {

// Grid visiting order: a roll-pitch grid row by row with every other row
// reversed, so consecutive orientations are neighbours.
std::vector<int> visiting_order(const OrientationGrid& grid) {
  std::vector<int> order(grid.points.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = int(k);
  if (grid.kind == OrientationGrid::Kind::RollPitch && grid.rows > 0 && grid.cols > 0 &&
      std::size_t(grid.rows) * grid.cols == grid.points.size()) {
    for (int r = 1; r < grid.rows; r += 2) std::reverse(order.begin() + r * grid.cols, order.begin() + (r + 1) * grid.cols);
  }
  return order;
}

}  // namespace

ValidateRun validate_allocator(const Airframe& af, const AllocatorSettings& settings, const OrientationGrid& grid,
                               const ValidateOptions& opt, const std::string& label) {
  if (!af.mass_kg) throw InputError(af.source_file, "mass_kg", "missing (needed for the hover wrench)");
  if (!(opt.dt_s > 0)) throw InputError("", "ValidateOptions.dt_s", "must be > 0");
  const double weight = *af.mass_kg * af.gravity_m_s2;
  const double mu = af.motor.thrust_constant_N;
  SqpAllocator sqp(af, settings);
  const AllocationModel& model = sqp.model();
  const WrenchMap drag(af, {true});
  const HoverProblem hover(drag);
  const int n = af.arm_count();

  ValidateRun run;
  run.label = label;
  run.settings = settings;
  run.orientations = int(grid.points.size());
  run.points.resize(grid.points.size());
  io::Progress progress("validate " + label, grid.points.size(), opt.progress);
  double sum1 = 0, sum2 = 0;
  for (int idx : visiting_order(grid)) {
    io::throw_if_interrupted();
    const Orientation& o = grid.points[idx];
    ValidatePoint& p = run.points[idx];
    p.orientation = o;
    AllocatorInput in;
    in.orientation = quaternion_zyx(deg2rad(o.roll_deg), deg2rad(o.pitch_deg), deg2rad(o.yaw_deg));
    in.force_world_N = Eigen::Vector3d(0, 0, weight);
    in.dt_s = opt.dt_s;
    if (opt.start == ValidateStart::Pinv) sqp.reset();
    const ArmVector a_start = sqp.last().arm_angle_rad;
    const bool had_start = sqp.stats().solves > 0;
    const long fb0 = sqp.stats().fallbacks;
    // Repeated solves until the output stops moving.
    auto settle = [&](int max_ticks) {
      ArmVector prev_u, prev_a;
      for (int k = 0; k < max_ticks; ++k) {
        const AllocatorOutput& out = sqp.allocate(in);
        ++p.ticks;
        if (out.fault) return false;
        if (k > 0) {
          const double change = std::max((out.throttle - prev_u).cwiseAbs().maxCoeff(),
                                         (out.arm_angle_rad - prev_a).cwiseAbs().maxCoeff());
          if (change < opt.settle_tol) return true;
        }
        prev_u = out.throttle;
        prev_a = out.arm_angle_rad;
      }
      return false;
    };
    p.ticks = 0;
    p.settled = settle(opt.max_ticks);
    if (p.settled && opt.perturbation_rad > 0) {
      // A steady state of the repeated solves can be an unstable equilibrium
      // (an idle arm pointing against its optimum: a maximum in its angle,
      // held by the arm-velocity term). Nudge every arm and settle again, as
      // sensor noise would in flight.
      ArmVector a = sqp.last().arm_angle_rad;
      for (int i = 0; i < n; ++i) a(i) += (i % 2 ? -1.0 : 1.0) * opt.perturbation_rad;
      sqp.warm_start(sqp.last().throttle, a, opt.dt_s);
      p.settled = settle(opt.max_ticks);
    }
    const AllocatorOutput& out = sqp.last();
    p.fallback = sqp.stats().fallbacks > fb0;
    if (out.fault) sqp.reset();  // the next orientation starts afresh

    // The analysis optimum.
    const Wrench t = body_wrench(in);
    const DofVector w = hover.least_norm(t);
    const ArmVector f_opt = drag.thrust_magnitudes(w);
    const EfficiencyMetrics m_opt = efficiency_metrics(f_opt, weight);
    ArmVector f(n), u_opt(n);
    for (int i = 0; i < n; ++i) {
      f(i) = mu * out.throttle(i);
      u_opt(i) = f_opt(i) / mu;
      const Eigen::Vector3d fv = mu * out.throttle(i) * af.arms[i].thrust_at_angle(out.arm_angle_rad(i));
      const double e = (fv - drag.arm_force(w, i)).norm();
      if (e > p.max_force_error_N) {
        p.max_force_error_N = e;
        p.worst_arm = i;
      }
      // an arm a full revolution (or more) away from the optimum's angle nearest its start
      if (had_start && f_opt(i) > opt.force_tol_N) {
        const Eigen::Vector3d b0 = af.arms[i].basis(0), b1 = af.arms[i].basis(1);
        const Eigen::Vector3d fo = drag.arm_force(w, i);
        const double a_opt = std::atan2(fo.dot(b1), fo.dot(b0));
        if (std::abs(out.arm_angle_rad(i) - unwrap_near(a_opt, a_start(i))) > kPi) p.wound = true;
      }
    }
    const EfficiencyMetrics m = efficiency_metrics(f, weight);
    p.X1_opt = m_opt.X1;
    p.X2_opt = m_opt.X2;
    p.X1 = m.X1;
    p.X2 = m.X2;
    // steady-state objectives (no arm motion): O = sum p_u
    p.objective = model.objective(out.throttle, out.arm_angle_rad, out.arm_angle_rad, opt.dt_s);
    ArmVector zero = ArmVector::Zero(n);
    p.objective_opt = model.objective(u_opt, zero, zero, opt.dt_s);
    std::string why;
    if (out.fault) why += "fault;";
    if (!p.settled) why += "not settled;";
    if (p.wound) why += "arm wound a full revolution;";
    if (p.max_force_error_N > opt.force_tol_N) why += fmt::format("force error {:.3g} N at arm {};", p.max_force_error_N, p.worst_arm);
    if (p.objective > p.objective_opt * (1 + opt.objective_tol)) why += "worse objective;";
    if (!why.empty()) why.pop_back();
    p.reason = why;
    p.mismatch = !why.empty();

    run.mismatches += p.mismatch;
    run.not_settled += !p.settled;
    run.fallbacks += p.fallback;
    run.wound += p.wound;
    const double d1 = std::abs(p.X1 - p.X1_opt), d2 = std::abs(p.X2 - p.X2_opt);
    sum1 += d1;
    sum2 += d2;
    if (run.at_dX1 < 0 || d1 > run.max_abs_dX1) {
      run.max_abs_dX1 = d1;
      run.at_dX1 = idx;
    }
    if (run.at_dX2 < 0 || d2 > run.max_abs_dX2) {
      run.max_abs_dX2 = d2;
      run.at_dX2 = idx;
    }
    if (run.at_force < 0 || p.max_force_error_N > run.max_force_error_N) {
      run.max_force_error_N = p.max_force_error_N;
      run.at_force = idx;
    }
    progress.advance();
  }
  progress.finish();
  if (run.orientations > 0) {
    run.mean_abs_dX1 = sum1 / run.orientations;
    run.mean_abs_dX2 = sum2 / run.orientations;
  }
  return run;
}

void write_validate_csv(const ValidateRun& run, const std::string& path) {
  io::AtomicFile f(path);
  std::ostream& os = f.stream();
  os << "roll_deg,pitch_deg,yaw_deg,X1_opt,X2_opt,X1,X2,dX1,dX2,max_force_error_N,worst_arm,objective,objective_opt,"
        "ticks,settled,fallback,wound,mismatch,reason\n";
  for (const ValidatePoint& p : run.points) {
    os << fmt::format("{:.6g},{:.6g},{:.6g},{:.9g},{:.9g},{:.9g},{:.9g},{:.3e},{:.3e},{:.4e},{},{:.9g},{:.9g},{},{},{},{},{},\"{}\"\n",
                      p.orientation.roll_deg, p.orientation.pitch_deg, p.orientation.yaw_deg, p.X1_opt, p.X2_opt,
                      p.X1, p.X2, p.X1 - p.X1_opt, p.X2 - p.X2_opt, p.max_force_error_N, p.worst_arm, p.objective,
                      p.objective_opt, p.ticks, int(p.settled), int(p.fallback), int(p.wound), int(p.mismatch),
                      p.reason);
  }
  f.commit();
}

}  // namespace momav::flight
