// The set-point shaper against closed forms: a rest-to-rest step is the
// time-optimal bang-bang profile (triangular below v_max, trapezoidal
// above), every tick keeps the limits, a target is never overshot, and a
// source that keeps the limits (the paper's trajectories) passes unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "core/airframe_file.hpp"
#include "core/rotation.hpp"
#include "flight/setpoint_relaxation.hpp"
#include "flight/stale_pose_descent.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"
#include "flight/setpoint_shaper.hpp"
#include "flight/setpoint_source.hpp"

using namespace momav::core;
using namespace momav::flight;

namespace momav {
namespace {

constexpr double kDt = 1.0 / 250;

Setpoint at_rest(const Eigen::Vector3d& p, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  Setpoint s;
  s.position_m = p;
  s.orientation = q;
  return s;
}

// Flies a rest-to-rest position step of `d` along z; returns the time to come within 1 mm and checks the
// limits on every tick.
double position_step_time(double d, double& peak_v, double& overshoot) {
  SetpointShaperConfig c;
  SetpointShaper s(c);
  s.reset(Eigen::Vector3d(0, 0, 1), Eigen::Quaterniond::Identity());
  const Setpoint target = at_rest(Eigen::Vector3d(0, 0, 1 + d));
  double t = 0, reached = -1, v_prev = 0;
  peak_v = 0;
  overshoot = 0;
  for (int k = 0; k < 250 * 30; ++k) {
    const Setpoint o = s.step(target, kDt);
    t += kDt;
    EXPECT_LE(std::abs(o.velocity_m_s.z()), c.max_velocity_m_s + 1e-12);
    EXPECT_LE(std::abs(o.acceleration_m_s2.z()), c.max_acceleration_m_s2 + 1e-12);
    EXPECT_NEAR(o.velocity_m_s.z() - v_prev, o.acceleration_m_s2.z() * kDt, 1e-12);
    v_prev = o.velocity_m_s.z();
    peak_v = std::max(peak_v, std::abs(o.velocity_m_s.z()));
    overshoot = std::max(overshoot, std::copysign(1.0, d) * (o.position_m.z() - (1 + d)));
    EXPECT_DOUBLE_EQ(o.position_m.x(), 0.0);
    if (reached < 0 && std::abs(o.position_m.z() - (1 + d)) < 1e-3) reached = t;
  }
  EXPECT_TRUE(s.following());
  return reached;
}

TEST(SetpointShaper, BrakingVelocityIsLinearNearTheTargetAndTheSquareRootLawBeyond) {
  const double a = 0.5, k = 20, d = a / (k * k);
  EXPECT_DOUBLE_EQ(braking_velocity(0.5 * d, a, k), k * 0.5 * d);
  EXPECT_DOUBLE_EQ(braking_velocity(-0.5 * d, a, k), -k * 0.5 * d);
  // Continuous at the seam, and beyond it the velocity that stops in (e - d / 2) at a.
  EXPECT_NEAR(braking_velocity(d * (1 + 1e-9), a, k), k * d, 1e-8);
  const double e = 0.3;
  const double v = braking_velocity(e, a, k);
  EXPECT_NEAR(v * v / (2 * a), e - 0.5 * d, 1e-12);
}

TEST(SetpointShaper, AStepDownIsTheTimeOptimalTriangularProfile) {
  for (double d : {-0.05, -0.25, -0.3, 0.3, -0.8}) {
    double vpk = 0, over = 0;
    const double t = position_step_time(d, vpk, over);
    // Rest to rest within a_max and below v_max: 2 sqrt(|d| / a), peak velocity sqrt(a |d|).
    const double a = 0.5;
    const double t_opt = 2 * std::sqrt(std::abs(d) / a), v_opt = std::sqrt(a * std::abs(d));
    // No faster than the bound allows (within 1 mm: the last sqrt(2 mm / a) of the braking are left).
    EXPECT_GE(t, t_opt - std::sqrt(2e-3 / a) - 0.01) << d;
    EXPECT_LE(t, t_opt + 0.35) << d;  // and close to it
    EXPECT_NEAR(vpk, v_opt, 0.05 * v_opt + 0.01) << d;
    EXPECT_LE(over, 1e-6) << d;  // never past the target
  }
}

TEST(SetpointShaper, ALongStepCruisesAtTheVelocityLimit) {
  double vpk = 0, over = 0;
  const double d = 5.0;
  const double t = position_step_time(d, vpk, over);
  // Trapezoid: d / v + v / a = 5 + 2 s.
  EXPECT_NEAR(vpk, 1.0, 1e-9);
  EXPECT_GE(t, 7.0 - std::sqrt(2e-3 / 0.5) - 0.01);
  EXPECT_LE(t, 7.0 + 0.35);
  EXPECT_LE(over, 1e-6);
}

TEST(SetpointShaper, AnOrientationStepKeepsTheRateLimits) {
  SetpointShaperConfig c;
  SetpointShaper s(c);
  const Eigen::Vector3d p(0, 0, 1);
  s.reset(p, Eigen::Quaterniond::Identity());
  const double angle = kPi / 2;
  const Setpoint target = at_rest(p, quaternion_zyx(angle, 0, 0));
  double t = 0, reached = -1, wpk = 0;
  Eigen::Quaterniond q_prev = Eigen::Quaterniond::Identity();
  for (int k = 0; k < 250 * 10; ++k) {
    const Setpoint o = s.step(target, kDt);
    t += kDt;
    EXPECT_LE(o.angular_velocity_rad_s.norm(), c.max_angular_velocity_rad_s + 1e-12);
    EXPECT_LE(o.angular_acceleration_rad_s2.norm(), c.max_angular_acceleration_rad_s2 + 1e-12);
    // The orientation moves by what the angular velocity says (about x only).
    EXPECT_LE(o.orientation.angularDistance(q_prev), c.max_angular_velocity_rad_s * kDt + 1e-12);
    EXPECT_NEAR(o.angular_velocity_rad_s.y(), 0.0, 1e-9);
    EXPECT_NEAR(o.angular_velocity_rad_s.z(), 0.0, 1e-9);
    q_prev = o.orientation;
    wpk = std::max(wpk, o.angular_velocity_rad_s.norm());
    if (reached < 0 && o.orientation.angularDistance(target.orientation) < 1e-3) reached = t;
  }
  const double a = c.max_angular_acceleration_rad_s2;
  EXPECT_NEAR(wpk, std::sqrt(a * angle), 0.05);
  EXPECT_GE(reached, 2 * std::sqrt(angle / a) - std::sqrt(2e-3 / a) - 0.01);
  EXPECT_LE(reached, 2 * std::sqrt(angle / a) + 0.35);
}

TEST(SetpointShaper, TheTrajectoriesThatKeepTheLimitsPassUnchanged) {
  for (TrajectoryKind kind :
       {TrajectoryKind::OrientationSweep, TrajectoryKind::PositionSweep, TrajectoryKind::RollRevolutions}) {
    SetpointTrajectoryOptions o;
    o.rest_s = 1.0;
    o.origin_m = Eigen::Vector3d(0, 0, 1);
    const SetpointTrajectory traj(kind, o);
    SetpointShaper s;
    const Setpoint s0 = traj.at(0);
    s.reset(s0.position_m, s0.orientation);
    long differ = 0;
    for (double t = 0; t < traj.duration_s(); t += kDt) {
      const Setpoint in = traj.at(t), out = s.step(in, kDt);
      if ((out.position_m - in.position_m).norm() > 1e-12 || out.orientation.angularDistance(in.orientation) > 1e-9 ||
          (out.acceleration_m_s2 - in.acceleration_m_s2).norm() > 1e-12 ||
          (out.angular_velocity_rad_s - in.angular_velocity_rad_s).norm() > 1e-12)
        ++differ;
    }
    EXPECT_EQ(differ, 0) << to_string(kind);
    EXPECT_EQ(s.shaped_ticks(), 0) << to_string(kind);
  }
}

TEST(SetpointShaper, AFileWithStepsAndCornersIsFlownWithinTheLimitsAndNeverPastItsRange) {
  // A 0.3 m step down in 1 ms, a fast ramp (3 m/s) and a stop: what a user writes.
  const SetpointFile f = SetpointFile::from_text(
      "t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg\n0,0,0,1,0,0,0\n2,0,0,1,0,0,0\n2.001,0,0,0.7,0,0,0\n"
      "6,0,0,0.7,0,0,0\n6.1,0.3,0,0.7,0,0,90\n12,0.3,0,0.7,0,0,90\n",
      "steps.csv");
  SetpointShaperConfig c;
  SetpointShaper s(c);
  s.reset(Eigen::Vector3d(0, 0, 1), Eigen::Quaterniond::Identity());
  Setpoint prev = f.at(0);
  for (double t = 0; t < f.duration_s(); t += kDt) {
    const Setpoint o = s.step(f.at(t), kDt);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(std::abs(o.velocity_m_s[i]), c.max_velocity_m_s + 1e-12);
      EXPECT_LE(std::abs(o.acceleration_m_s2[i]), c.max_acceleration_m_s2 + 1e-12);
      EXPECT_LE(std::abs(o.position_m[i] - prev.position_m[i]), c.max_velocity_m_s * kDt + 1e-12);
    }
    EXPECT_GE(o.position_m.z(), 0.7 - 1e-6);
    EXPECT_LE(o.position_m.z(), 1.0 + 1e-6);
    EXPECT_GE(o.position_m.x(), -1e-6);
    EXPECT_LE(o.position_m.x(), 0.3 + 1e-6);
    EXPECT_LE(o.angular_velocity_rad_s.norm(), c.max_angular_velocity_rad_s + 1e-12);
    prev = o;
  }
  EXPECT_NEAR(prev.position_m.z(), 0.7, 1e-5);
  EXPECT_NEAR(prev.position_m.x(), 0.3, 1e-5);
  EXPECT_GT(s.shaped_ticks(), 0);
}

}  // namespace
}  // namespace momav

namespace momav {
namespace {

TEST(SetpointShaper, TheFloorHoldsALowerTargetAndBrakesADescentPlannedForALowerGround) {
  SetpointShaperConfig c;
  const double a = 0.9 * c.max_acceleration_m_s2, k = c.gain_1_s;
  // A source that descends at 0.5 m/s from 1 m towards a ground 0.6 m lower than the real one; the floor
  // is at -0.15 m (0.15 m under the arming height 0).
  SetpointShaper s(c);
  s.reset(Eigen::Vector3d(0, 0, 1), Eigen::Quaterniond::Identity());
  s.set_floor(-0.15);
  double min_z = 1e9, v_at_ground = 0;
  bool passed_ground = false;
  for (int n = 0; n < 250 * 10; ++n) {
    const double t = n * kDt;
    Setpoint src = at_rest(Eigen::Vector3d(0, 0, std::max(-0.6, 1.0 - 0.5 * t)));
    if (1.0 - 0.5 * t > -0.6) src.velocity_m_s.z() = -0.5;
    const Setpoint o = s.step(src, kDt);
    min_z = std::min(min_z, o.position_m.z());
    // Never faster down than the square-root law towards the floor allows (one tick of slack).
    EXPECT_GE(o.velocity_m_s.z(), -braking_velocity(o.position_m.z() + 0.15, a, k) - c.max_acceleration_m_s2 * kDt - 1e-9)
        << t;
    EXPECT_LE(std::abs(o.acceleration_m_s2.z()), c.max_acceleration_m_s2 + 1e-12);
    if (!passed_ground && o.position_m.z() <= 0.0) {
      passed_ground = true;
      v_at_ground = -o.velocity_m_s.z();
    }
  }
  EXPECT_GE(min_z, -0.15 - 1e-9);   // never below the floor
  EXPECT_NEAR(min_z, -0.15, 1e-3);  // and it gets there
  EXPECT_TRUE(passed_ground);
  // At the ground 0.15 m above the floor: at most sqrt(2 a (0.15 - d/2)), d = a / k^2.
  EXPECT_LE(v_at_ground, std::sqrt(2 * a * (0.15 - 0.5 * a / (k * k))) + c.max_acceleration_m_s2 * kDt + 1e-9);
  EXPECT_GT(v_at_ground, 0.2);  // braked, not stopped early

  // A landing at 0.3 m/s that the floor allows until just under the ground is followed unchanged there.
  SetpointShaper l(c);
  l.reset(Eigen::Vector3d(0, 0, 0.5), Eigen::Quaterniond::Identity());
  l.set_floor(-0.15);
  Setpoint src = at_rest(Eigen::Vector3d(0, 0, 0.5));
  // A source within the limits: speeding up at 0.5 m/s^2 (a hair less) to 0.3 m/s, then steady.
  long followed = 0;
  for (int n = 1; n <= 250 * 3; ++n) {
    const double v0 = src.velocity_m_s.z();
    const double v1 = std::max(-0.3, v0 - 0.999 * c.max_acceleration_m_s2 * kDt);
    src.position_m.z() += 0.5 * (v0 + v1) * kDt;
    src.velocity_m_s.z() = v1;
    src.acceleration_m_s2.z() = (v1 - v0) / kDt;
    const Setpoint o = l.step(src, kDt);
    // 0.3 m/s stops on the floor from 0.3^2 / (2 a) = 0.1 m above it: followed down to z = -0.05.
    if (src.position_m.z() > -0.04) {
      EXPECT_NEAR(o.position_m.z(), src.position_m.z(), 1e-12) << n;
      ++followed;
    }
    EXPECT_GE(o.position_m.z(), -0.15 - 1e-9);
  }
  EXPECT_GT(followed, 250);
}

TEST(FlightSections, ShaperAndStalePoseNumbersComeFromTheAirframeFileAndBadOnesNameTheField) {
  std::ifstream in(test::geometry("momav"));
  std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"    max_velocity_m_s: 1.0", "    max_velocity_m_s: 0.7"},
                                 {"    descent_rate_m_s: 0.2", "    descent_rate_m_s: 0.15\n    enabled: false"},
                                 {"    max_acceleration_m_s2: 0.5\n    max_angular", "    max_angular"}}) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  const AirframeFile f = parse_airframe_file(text, "t.yaml");
  EXPECT_DOUBLE_EQ(setpoint_shaper_config(f).max_velocity_m_s, 0.7);
  EXPECT_DOUBLE_EQ(setpoint_shaper_config(f).max_acceleration_m_s2, 0.5);  // the stated default
  EXPECT_DOUBLE_EQ(stale_pose_config(f).descent_rate_m_s, 0.15);
  EXPECT_FALSE(stale_pose_config(f).enabled);
  EXPECT_NO_THROW(setpoint_relaxation_config(f));  // the flight: section's key check knows both
  auto message = [](const std::string& yaml) {
    try {
      const YAML::Node n = YAML::Load(yaml);
      parse_setpoint_shaper_section(n["s"], "a.yaml");
      parse_stale_pose_section(n["p"], "a.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("s: {max_velocity_m_s: -1}").find("flight.setpoint_shaper.max_velocity_m_s"), std::string::npos);
  EXPECT_NE(message("s: {max_speed: 1}").find("flight.setpoint_shaper.max_speed"), std::string::npos);
  EXPECT_NE(message("p: {descent_rate_m_s: .nan}").find("flight.stale_pose.descent_rate_m_s"), std::string::npos);
  EXPECT_NE(message("p: {enabled: maybe}").find("flight.stale_pose.enabled"), std::string::npos);
  EXPECT_EQ(message("s: {gain_1_s: 10}\np: {ground_hold_s: 1}"), "no error");
}

}  // namespace
}  // namespace momav
