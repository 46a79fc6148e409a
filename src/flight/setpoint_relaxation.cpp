// Orientation set-point relaxation and failure landing after a detected
// actuator failure (flight/setpoint_relaxation.hpp).
#include "flight/setpoint_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "core/hover_dual_newton.hpp"
#include "core/rotation.hpp"
#include "io/errors.hpp"

namespace momav::flight {
using namespace momav::core;
namespace {

// Intact per-arm limits in units of the weight: the file's max_thrust_N, at
// most the thrust constant (throttle 1), times the usable fraction.
HoverLimits flight_limits(const Airframe& af, double fraction) {
  HoverLimits lim;
  const double weight = af.mass_kg.value_or(0.0) * af.gravity_m_s2;
  bool any = false;
  ArmVector m(af.arm_count());
  for (int i = 0; i < af.arm_count(); ++i) {
    double f = af.arms[std::size_t(i)].max_thrust_N;
    if (af.motor.has_thrust()) f = std::min(f, af.motor.thrust_constant_N);
    m(i) = std::isfinite(f) && weight > 0 ? fraction * f / weight : std::numeric_limits<double>::infinity();
    any = any || std::isfinite(m(i));
  }
  if (any) lim.max_thrust = m;
  return lim;
}

DegradedAirframe prepared(const Airframe& intact) {
  DegradedAirframe d;
  d.airframe = intact;
  d.airframe.arms.reserve(std::size_t(kMaxArms));
  d.original_arm.reserve(std::size_t(kMaxArms));
  apply_failures(intact, ActuatorFailures{}, d);
  return d;
}

}  // namespace

const char* to_string(RelaxationMode m) {
  switch (m) {
    case RelaxationMode::Off: return "off";
    case RelaxationMode::Scanning: return "scanning";
    case RelaxationMode::Relaxing: return "relaxing";
    case RelaxationMode::Landing: return "landing";
  }
  return "?";
}

// ---- HoverFeasibility ----

HoverFeasibility::HoverFeasibility(const Airframe& intact, double fraction)
    : intact_(intact),
      intact_limits_(flight_limits(intact, fraction)),
      d_(prepared(intact)),
      limits_(degraded_limits(d_, intact_limits_)),
      map_(d_.airframe, WrenchMap::Options{true}),
      problem_(map_, limits_) {}

void HoverFeasibility::set_failures(const ActuatorFailures& f) {
  apply_failures(intact_, f, d_);
  limits_ = degraded_limits(d_, intact_limits_);
  map_ = WrenchMap(d_.airframe, WrenchMap::Options{true});
  if (d_.fully_actuated()) problem_ = HoverProblem(map_, limits_);
}

bool HoverFeasibility::feasible(const Eigen::Vector3d& up) const {
  ++checks_;
  if (!d_.fully_actuated() || d_.airframe.arms.empty()) return false;
  Wrench t;
  t << up, Eigen::Vector3d::Zero();
  const DofVector w = problem_.least_norm(t);
  if (problem_.within_limits(w)) return true;
  DualNewtonOptions o;
  o.messages = false;
  return solve_hover_dual_newton(map_, limits_, t, o).status == HoverStatus::Optimal;
}

// ---- SetpointRelaxation ----

SetpointRelaxation::SetpointRelaxation(const Airframe& intact, const SetpointRelaxationConfig& c)
    : c_(c), feas_(intact, 1.0 - c.thrust_reserve) {
  // Fibonacci sphere of gravity directions (as orientation_grid's sphere:N).
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < kSphere; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / kSphere;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    sphere_[std::size_t(k)] = Eigen::Vector3d(r * std::cos(golden * k), r * std::sin(golden * k), z);
  }
}

void SetpointRelaxation::on_failures(const ActuatorFailures& f, double now, FlightLog& log) {
  if (!c_.enabled || mode_ == RelaxationMode::Landing) return;
  feas_.set_failures(f);
  scanned_ = n_feasible_ = 0;
  ok_.fill(false);
  check_.active = false;
  // correction_ is kept until the scan is done: as commanded, or as relaxed so far.
  mode_ = RelaxationMode::Scanning;
  char line[FlightLog::kEventChars];
  std::snprintf(line, sizeof line, "failure reaction: %d actuators left, %s; checking where hover is still feasible",
                feas_.degraded().airframe.arm_count(),
                feas_.fully_actuated() ? "still fully actuated" : "NOT fully actuated");
  log.event(now, line);
}

Eigen::Quaterniond SetpointRelaxation::turn_towards(const Eigen::Quaterniond& from, const Eigen::Quaterniond& to,
                                                    double dt) const {
  const double angle = from.angularDistance(to);
  const double step = c_.max_rate_rad_s * dt;
  if (angle <= step || angle < 1e-12) return to;
  return from.slerp(step / angle, to).normalized();
}

void SetpointRelaxation::begin_check(Check& k, const Eigen::Quaterniond& q_cmd) const {
  k = Check{};
  k.active = true;
  k.q_cmd = q_cmd;
  // Body-frame gravity direction of the command (up_b = R^T z).
  k.up = q_cmd.conjugate() * Eigen::Vector3d::UnitZ();
}

bool SetpointRelaxation::advance_check(Check& k, int& budget, Eigen::Quaterniond& target) const {
  if (!k.active) return false;
  if (!k.bisecting) {
    if (budget <= 0) return false;
    --budget;
    if (feas_.feasible(k.up)) {
      k.active = false;
      target = k.q_cmd;
      return true;
    }
    // Nearest feasible sphere direction.
    int best = -1;
    double best_dot = -2;
    for (int i = 0; i < kSphere; ++i)
      if (ok_[std::size_t(i)] && sphere_[std::size_t(i)].dot(k.up) > best_dot)
        best_dot = sphere_[std::size_t(i)].dot(k.up), best = i;
    if (best < 0) {
      k.active = false;
      target = k.q_cmd;
      return true;
    }
    const Eigen::Vector3d& ref = sphere_[std::size_t(best)];
    // Body rotation D with D^T up = ref: the tilt q_cmd * D(s), s in [0, 1]
    // turns the gravity direction along the great circle from up to ref.
    Eigen::Vector3d axis = ref.cross(k.up);
    k.angle = std::atan2(axis.norm(), ref.dot(k.up));
    if (axis.norm() < 1e-12) axis = k.up.unitOrthogonal();
    k.axis = axis.normalized();
    k.lo = 0, k.hi = 1;  // lo infeasible, hi feasible
    k.bisecting = true;
  }
  for (; k.steps < c_.bisection_steps && budget > 0; ++k.steps, --budget) {
    const double mid = 0.5 * (k.lo + k.hi);
    const Eigen::Vector3d up_mid = Eigen::AngleAxisd(mid * k.angle, k.axis).toRotationMatrix().transpose() * k.up;
    if (feas_.feasible(up_mid)) k.hi = mid;
    else k.lo = mid;
  }
  if (k.steps < c_.bisection_steps) return false;
  k.active = false;
  target = (k.q_cmd * Eigen::Quaterniond(Eigen::AngleAxisd(k.hi * k.angle, k.axis))).normalized();
  return true;
}

Eigen::Quaterniond SetpointRelaxation::relax_target(const Eigen::Quaterniond& q_cmd) const {
  Check k;
  begin_check(k, q_cmd);
  int budget = 1 << 20;
  Eigen::Quaterniond target = q_cmd;
  advance_check(k, budget, target);
  return target;
}

void SetpointRelaxation::begin_landing(const Eigen::Vector3d& p, double now, FlightLog& log, const char* why,
                                       bool level_first) {
  // After a failure whose scan found feasible orientations, the landing's level is relaxed as the
  // commands were (the level one may not hover); otherwise it is flown as it is.
  relax_landing_ = level_first && mode_ == RelaxationMode::Relaxing;
  mode_ = RelaxationMode::Landing;
  land_xy_ = p;
  z_.reset(p.z(), 0.0);
  land_q_ = relax_landing_ ? (out_q_ * correction_out_.conjugate()).normalized() : out_q_;
  land_target_ = nearest_level(land_q_);
  LevelFirstConfig lf = c_.level_first;
  lf.enabled = lf.enabled && level_first;
  level_ = LevelFirstLanding(lf);
  level_started_ = false;  // begun in the next step(), with the measured orientation
  touchdown_since_ = -1;
  char line[FlightLog::kEventChars];
  if (lf.enabled)
    std::snprintf(line, sizeof line, "%s; landing (x, y, yaw held; level first, then down at %.2f m/s)", why,
                  c_.land_rate_m_s);
  else
    std::snprintf(line, sizeof line, "%s; landing at %.2f m/s (x, y, yaw held, turning level while descending)", why,
                  c_.land_rate_m_s);
  log.event(now, line);
  const bool failure = std::strncmp(why, "failure reaction", 16) == 0;
  if (failure)
    std::snprintf(touchdown_why_, sizeof touchdown_why_, "touchdown: disarmed (failure landing)");
  else
    std::snprintf(touchdown_why_, sizeof touchdown_why_, "touchdown: disarmed (landing: %s)", why);
}

void SetpointRelaxation::land(const Eigen::Vector3d& p, double now, FlightLog& log, const char* why) {
  if (mode_ != RelaxationMode::Landing) begin_landing(p, now, log, why, true);
}

Eigen::Quaterniond SetpointRelaxation::relaxed(const Eigen::Quaterniond& q_cmd, double now, double dt, long checks0) {
  // The flown orientation is the command tilted by a body-frame correction; the rate limit applies
  // to the correction only, so the command's own motion (and its angular-velocity feed-forward) is
  // followed as before.
  if (mode_ == RelaxationMode::Relaxing || relax_landing_) {
    // What the scan left of this tick's budget (none in the scan's last tick).
    int budget = scanned_ == kSphere && feas_.checks() == checks0 ? c_.checks_per_tick : 0;
    if (!check_.active && now >= next_check_ - 1e-9) {
      begin_check(check_, q_cmd);
      next_check_ = now + c_.check_period_s;
    }
    Eigen::Quaterniond target;
    if (advance_check(check_, budget, target)) correction_ = (check_.q_cmd.conjugate() * target).normalized();
  }
  correction_out_ = turn_towards(correction_out_, correction_, dt);
  return (q_cmd * correction_out_).normalized();
}

void SetpointRelaxation::landing_step(RelaxationStep& out, double now, double dt, const Eigen::Vector3d& pos,
                                      const Eigen::Vector3d& vel, const Eigen::Quaterniond& measured, long checks0,
                                      FlightLog& log) {
  // The orientation: towards level at max_rate_rad_s (relaxed after a failure), with its angular
  // velocity as feed-forward.
  const Eigen::Quaterniond before = land_q_;
  land_q_ = turn_towards(land_q_, land_target_, dt);
  const Eigen::AngleAxisd turn((land_q_ * before.conjugate()).normalized());
  const Eigen::Vector3d w = dt > 0 ? Eigen::Vector3d(turn.axis() * turn.angle() / dt) : Eigen::Vector3d::Zero();
  out_q_ = relax_landing_ ? relaxed(land_q_, now, dt, checks0) : land_q_;
  // The measured tilt from where the set-point ends (level, or relaxed from it): the shaper that
  // follows may still lag the set-point, so the drone itself must be there.
  const double tilt = tilt_between_rad(measured, relax_landing_ ? out_q_ : land_target_);
  if (!level_started_) {  // level already? Measured against level itself (the relaxed set-point still follows the command)
    level_.begin(z_.p, rest_z_, tilt_between_rad(measured, land_target_));
    level_started_ = true;
  }
  const bool setpoint_level = land_q_.angularDistance(land_target_) < 1e-9 &&
                              (!relax_landing_ || correction_out_.angularDistance(correction_) < 1e-9);
  const LevelFirstLanding::Phase phase = level_.phase();
  const bool down = level_.step(z_.p, setpoint_level, tilt);
  if (level_.phase() != phase) {
    char line[FlightLog::kEventChars];
    if (down)
      std::snprintf(line, sizeof line, "landing: level (tilt %.1f deg), descending from %.2f m", tilt * 180.0 / M_PI,
                    z_.p);
    else
      std::snprintf(line, sizeof line, "landing: tilt %.1f deg, holding %.2f m to level again", tilt * 180.0 / M_PI,
                    level_.hold_z_m());
    log.event(now, line);
  }
  z_.step(down ? z_.p - 10.0 : level_.hold_z_m(), c_.land_rate_m_s, c_.max_acceleration_m_s2, dt);
  out.setpoint.position_m = Eigen::Vector3d(land_xy_.x(), land_xy_.y(), z_.p);
  out.setpoint.velocity_m_s = Eigen::Vector3d(0, 0, z_.v);
  out.setpoint.acceleration_m_s2 = Eigen::Vector3d(0, 0, z_.a);
  out.setpoint.angular_velocity_rad_s = relax_landing_ ? Eigen::Vector3d::Zero() : w;
  out.setpoint.angular_acceleration_rad_s2.setZero();
  const bool still = std::abs(vel.z()) < c_.touchdown_speed_m_s;
  const bool gap = pos.z() - z_.p >= c_.touchdown_gap_m;
  if (down && still && gap) {
    if (touchdown_since_ < 0) touchdown_since_ = now;
    if (now - touchdown_since_ >= c_.touchdown_hold_s - 1e-9 && !touched_down_) {
      touched_down_ = true;
      out.disarm = true;
      out.why = touchdown_why_;
    }
  } else {
    touchdown_since_ = -1;
  }
}

RelaxationStep SetpointRelaxation::step(const Setpoint& cmd, double now, double dt, const Eigen::Vector3d& pos,
                                        const Eigen::Vector3d& vel, FlightLog& log, const Eigen::Quaterniond& measured) {
  RelaxationStep out;
  out.setpoint = cmd;
  const long checks0 = feas_.checks();
  if (mode_ == RelaxationMode::Off) {
    out_q_ = cmd.orientation;
    return out;
  }

  if (mode_ == RelaxationMode::Scanning) {
    if (!feas_.fully_actuated()) {
      begin_landing(cmd.position_m, now, log,
                    "failure reaction: the remaining actuators cannot control all six degrees of freedom", false);
    } else {
      const int end = std::min(kSphere, scanned_ + c_.checks_per_tick);
      for (; scanned_ < end; ++scanned_)
        if ((ok_[std::size_t(scanned_)] = feas_.feasible(sphere_[std::size_t(scanned_)]))) ++n_feasible_;
      if (scanned_ == kSphere) {
        char line[FlightLog::kEventChars];
        if (n_feasible_ == 0) {
          begin_landing(cmd.position_m, now, log,
                        "failure reaction: hover is feasible at no orientation (0 of 128 checked)", false);
        } else {
          mode_ = RelaxationMode::Relaxing;
          next_check_ = now;
          check_.active = false;
          std::snprintf(line, sizeof line,
                        "failure reaction: hover feasible at %d of %d orientations checked; orientation set-point "
                        "relaxed where it is not",
                        n_feasible_, kSphere);
          log.event(now, line);
        }
      }
    }
  }

  if (mode_ == RelaxationMode::Landing)
    landing_step(out, now, dt, pos, vel, measured, checks0, log);
  else
    out_q_ = relaxed(cmd.orientation, now, dt, checks0);

  out.setpoint.orientation = out_q_;
  const double relax = out_q_.angularDistance(cmd.orientation);
  if (relax > 1e-9) {
    ++relaxed_ticks_;
    out.setpoint.rpy_deg = euler_zyx(out_q_.toRotationMatrix()) * 180.0 / M_PI;
  }
  max_relax_ = std::max(max_relax_, relax);
  max_checks_per_step_ = std::max(max_checks_per_step_, int(feas_.checks() - checks0));
  return out;
}

}  // namespace momav::flight
