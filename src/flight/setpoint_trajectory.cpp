// The paper's test-flight set-points (flight/setpoint_trajectory.hpp).
#include "flight/setpoint_trajectory.hpp"

#include <algorithm>
#include <cmath>

#include "core/rotation.hpp"
#include "io/errors.hpp"

namespace momav::flight {
using namespace momav::core;
namespace {

// The sweep pattern: +axis0, +axis1, +axis2, -axis0, -axis1, -axis2, each
// out and back (12 moves). Orientation axes: yaw (z), pitch (y), roll (x).
struct Leg {
  int axis;     // 0..2 into the sweep's axis list
  double sign;  // +1 / -1
};
constexpr Leg kLegs[6] = {{0, +1}, {1, +1}, {2, +1}, {0, -1}, {1, -1}, {2, -1}};

// Cosine-smoothed progress over a move of length T: s in [0, 1], ds/dt, d2s/dt2.
void smooth(double t, double T, double& s, double& ds, double& dds) {
  const double x = std::clamp(t / T, 0.0, 1.0);
  const bool inside = t > 0 && t < T;
  s = 0.5 * (1.0 - std::cos(kPi * x));
  ds = inside ? 0.5 * kPi / T * std::sin(kPi * x) : 0.0;
  dds = inside ? 0.5 * kPi * kPi / (T * T) * std::cos(kPi * x) : 0.0;
}

// Sweep value: which axis is moving and the signed displacement (fraction of
// the amplitude) and its rate at time t within the 12-move pattern.
void sweep(double t, double move_s, int& axis, double& value, double& rate, double& accel) {
  const int n_moves = 12;
  axis = 0;
  value = 0;
  rate = 0;
  accel = 0;
  if (t <= 0 || t >= n_moves * move_s) return;
  const int m = std::min(int(t / move_s), n_moves - 1);
  const double tm = t - m * move_s;
  const Leg& leg = kLegs[m / 2];
  double s, ds, dds;
  smooth(tm, move_s, s, ds, dds);
  axis = leg.axis;
  if (m % 2 == 0) {  // out: 0 -> sign
    value = leg.sign * s;
    rate = leg.sign * ds;
    accel = leg.sign * dds;
  } else {  // back: sign -> 0
    value = leg.sign * (1.0 - s);
    rate = -leg.sign * ds;
    accel = -leg.sign * dds;
  }
}

}  // namespace

SetpointTrajectory::SetpointTrajectory(TrajectoryKind kind, SetpointTrajectoryOptions options)
    : kind_(kind), opt_(options) {
  if (!(opt_.move_s > 0)) throw InputError("", "move_s", "must be > 0");
  if (!(opt_.revolution_s > 0)) throw InputError("", "revolution_s", "must be > 0");
  if (opt_.revolutions < 0) throw InputError("", "revolutions", "must be >= 0");
  if (!(opt_.rest_s >= 0)) throw InputError("", "rest_s", "must be >= 0");
}

double SetpointTrajectory::duration_s() const {
  switch (kind_) {
    case TrajectoryKind::OrientationSweep:
    case TrajectoryKind::PositionSweep: return 12 * opt_.move_s + 2 * opt_.rest_s;
    case TrajectoryKind::RollRevolutions:
      return (opt_.revolutions > 0 ? (opt_.revolutions + 1) * opt_.revolution_s : 0.0) + 2 * opt_.rest_s;
    case TrajectoryKind::Hold: return 2 * opt_.rest_s;
  }
  return 0;
}

Setpoint SetpointTrajectory::at(double t_s) const {
  Setpoint sp;
  sp.position_m = opt_.origin_m;
  const double t = t_s - opt_.rest_s;
  switch (kind_) {
    case TrajectoryKind::OrientationSweep: {
      int axis;
      double v, r, acc;
      sweep(t, opt_.move_s, axis, v, r, acc);
      // axis 0 = yaw about z, 1 = pitch about y, 2 = roll about x
      const int e = 2 - axis;  // index into (x, y, z) and (roll, pitch, yaw)
      const double amp = deg2rad(opt_.angle_deg);
      const Eigen::Vector3d u = Eigen::Vector3d::Unit(e);
      sp.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(amp * v, u));
      sp.rpy_deg(e) = opt_.angle_deg * v;
      sp.angular_velocity_rad_s = u * amp * r;
      sp.angular_acceleration_rad_s2 = u * amp * acc;
      break;
    }
    case TrajectoryKind::PositionSweep: {
      int axis;
      double v, r, acc;
      sweep(t, opt_.move_s, axis, v, r, acc);
      sp.position_m(axis) += opt_.distance_m * v;  // x, y, z in this order
      sp.velocity_m_s(axis) = opt_.distance_m * r;
      sp.acceleration_m_s2(axis) = opt_.distance_m * acc;
      break;
    }
    case TrajectoryKind::RollRevolutions: {
      // Constant-rate roll would jump in speed at the ends: the roll rate
      // ramps up with the cosine profile over one revolution time T (covering
      // half a revolution), runs at 2 pi / T, and ramps down the same way, so
      // n revolutions take (n + 1) T.
      const double T = opt_.revolution_s;
      const int n = opt_.revolutions;
      const double total = (n + 1) * T;
      const double w = 2 * kPi / T;
      auto ramp_angle = [&](double tau) { return w * (0.5 * tau - T / (2 * kPi) * std::sin(kPi * tau / T)); };
      auto ramp_rate = [&](double tau) { return w * 0.5 * (1 - std::cos(kPi * tau / T)); };
      auto ramp_accel = [&](double tau) { return w * 0.5 * kPi / T * std::sin(kPi * tau / T); };
      double angle = 0, rate = 0, accel = 0;
      if (n == 0 || t <= 0) {
        angle = 0;
      } else if (t >= total) {
        angle = 2 * kPi * n;
      } else if (t < T) {
        angle = ramp_angle(t);
        rate = ramp_rate(t);
        accel = ramp_accel(t);
      } else if (t <= n * T) {
        angle = kPi + w * (t - T);
        rate = w;
      } else {
        const double tr = total - t;
        angle = 2 * kPi * n - ramp_angle(tr);
        rate = ramp_rate(tr);
        accel = -ramp_accel(tr);
      }
      sp.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
      sp.rpy_deg(0) = rad2deg(angle);
      sp.angular_velocity_rad_s = Eigen::Vector3d::UnitX() * rate;
      sp.angular_acceleration_rad_s2 = Eigen::Vector3d::UnitX() * accel;
      break;
    }
    case TrajectoryKind::Hold: break;
  }
  return sp;
}

TrajectoryKind parse_trajectory_kind(const std::string& name, const std::string& option) {
  if (name == "orientation-sweep") return TrajectoryKind::OrientationSweep;
  if (name == "position-sweep") return TrajectoryKind::PositionSweep;
  if (name == "roll-revolutions") return TrajectoryKind::RollRevolutions;
  if (name == "hold") return TrajectoryKind::Hold;
  throw InputError("", option,
                   "expected orientation-sweep, position-sweep, roll-revolutions or hold, got '" + name + "'");
}

const char* to_string(TrajectoryKind k) {
  switch (k) {
    case TrajectoryKind::OrientationSweep: return "orientation-sweep";
    case TrajectoryKind::PositionSweep: return "position-sweep";
    case TrajectoryKind::RollRevolutions: return "roll-revolutions";
    case TrajectoryKind::Hold: return "hold";
  }
  return "?";
}

}  // namespace momav::flight
