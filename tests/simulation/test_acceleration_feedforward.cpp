// The pose controller's acceleration feed-forward (flight/pose_controller.hpp)
// and the set-point accelerations behind it. References: Euler's rigid-body
// equation written in the body frame (the controller works in the world
// frame), central differences of the set-points' own velocities, the
// navigator's limits, and flights with the feed-forward switched off.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/rotation.hpp"
#include "flight/operator/operator_navigator.hpp"
#include "flight/pose_controller.hpp"
#include "flight/setpoint_source.hpp"
#include "flight/setpoint_trajectory.hpp"
#include "simulation/sim_flight.hpp"
#include "flight/takeoff_landing.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;
namespace {

// At zero pose and velocity errors the wrench is the weight plus the
// feed-forward: m a, and the torque of Euler's equation (body frame:
// J alpha_b + w_b x J w_b, turned into the world frame).
TEST(AccelerationFeedforward, WrenchIsMassTimesAccelerationAndEulersTorque) {
  PoseControllerGains g;
  g.max_force_N = g.max_torque_Nm = 1e9;
  const double m = 2.5, grav = 9.80665;
  const Eigen::Vector3d J(0.0214, 0.0192, 0.0208);
  PoseController c(g, m, grav);
  c.set_inertia(J);
  const Eigen::Vector3d p(0.1, -0.2, 1.0);
  const Eigen::Quaterniond q = quaternion_zyx(0.4, -0.7, 1.1);
  PoseTarget t;
  t.position_m = p;
  t.orientation = q;
  t.velocity_m_s = Eigen::Vector3d(0.3, 0.1, -0.2);
  t.angular_velocity_rad_s = Eigen::Vector3d(0.8, -1.2, 0.5);
  t.acceleration_m_s2 = Eigen::Vector3d(0.4, -0.3, 0.9);
  t.angular_acceleration_rad_s2 = Eigen::Vector3d(-0.6, 0.2, 1.5);
  c.update(p, q, t.velocity_m_s, t.angular_velocity_rad_s, t, 0.004);
  EXPECT_LT((c.force_world() - (Eigen::Vector3d(0, 0, m * grav) + m * t.acceleration_m_s2)).norm(), 1e-12);
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d wb = R.transpose() * t.angular_velocity_rad_s;
  const Eigen::Vector3d ab = R.transpose() * t.angular_acceleration_rad_s2;
  const Eigen::Vector3d Mb = J.cwiseProduct(ab) + wb.cross(J.cwiseProduct(wb));
  EXPECT_LT((c.torque_world() - R * Mb).norm(), 1e-12);
  // The gyroscopic term is really there (not a principal-axis rotation).
  EXPECT_GT(wb.cross(J.cwiseProduct(wb)).norm(), 1e-4);

  // Off: the weight only.
  g.acceleration_feedforward = false;
  PoseController off(g, m, grav);
  off.set_inertia(J);
  off.update(p, q, t.velocity_m_s, t.angular_velocity_rad_s, t, 0.004);
  EXPECT_LT((off.force_world() - Eigen::Vector3d(0, 0, m * grav)).norm(), 1e-12);
  EXPECT_LT(off.torque_world().norm(), 1e-12);
  // No inertia given: no torque feed-forward, the force feed-forward stays.
  PoseControllerGains g2;
  PoseController noJ(g2, m, grav);
  noJ.update(p, q, t.velocity_m_s, t.angular_velocity_rad_s, t, 0.004);
  EXPECT_LT(noJ.torque_world().norm(), 1e-12);
  EXPECT_LT((noJ.force_world() - (Eigen::Vector3d(0, 0, m * grav) + m * t.acceleration_m_s2)).norm(), 1e-12);
}

TEST(AccelerationFeedforward, SwitchIsReadFromTheAirframeFile) {
  EXPECT_TRUE(parse_pose_controller_gains("pose_controller: {}\n", "a.yaml").acceleration_feedforward);
  EXPECT_FALSE(parse_pose_controller_gains("pose_controller: {acceleration_feedforward: false}\n", "a.yaml")
                   .acceleration_feedforward);
  try {
    parse_pose_controller_gains("pose_controller: {acceleration_feedforward: maybe}\n", "a.yaml");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pose_controller.acceleration_feedforward"), std::string::npos) << e.what();
  }
}

// Each set-point source's acceleration is the derivative of its own velocity
// (central differences away from the moves' ends).
void expect_accelerations_are_velocity_derivatives(const SetpointSource& s, const std::string& what) {
  const double h = 1e-5;
  int checked = 0;
  double largest = 0;
  for (double t = 0.013; t < s.duration_s(); t += 0.0517) {
    const Setpoint a = s.at(t), lo = s.at(t - h), hi = s.at(t + h);
    const Eigen::Vector3d dv = (hi.velocity_m_s - lo.velocity_m_s) / (2 * h);
    const Eigen::Vector3d dw = (hi.angular_velocity_rad_s - lo.angular_velocity_rad_s) / (2 * h);
    // Skip the instants where the profile's acceleration jumps (move ends).
    if ((s.at(t + 2 * h).acceleration_m_s2 - lo.acceleration_m_s2).norm() > 1e-2 ||
        (s.at(t + 2 * h).angular_acceleration_rad_s2 - lo.angular_acceleration_rad_s2).norm() > 1e-2)
      continue;
    EXPECT_LT((a.acceleration_m_s2 - dv).norm(), 1e-5) << what << " t=" << t;
    EXPECT_LT((a.angular_acceleration_rad_s2 - dw).norm(), 1e-5) << what << " t=" << t;
    largest = std::max({largest, a.acceleration_m_s2.norm(), a.angular_acceleration_rad_s2.norm()});
    ++checked;
  }
  EXPECT_GT(checked, 100) << what;
  EXPECT_GT(largest, 1e-2) << what << ": the accelerations are not all zero";
}

TEST(AccelerationFeedforward, TrajectoryAccelerationsAreTheDerivativesOfTheirVelocities) {
  SetpointTrajectoryOptions o;
  o.rest_s = 1.0;
  o.revolutions = 2;
  for (TrajectoryKind k :
       {TrajectoryKind::OrientationSweep, TrajectoryKind::PositionSweep, TrajectoryKind::RollRevolutions}) {
    TrajectorySetpoints s{SetpointTrajectory(k, o)};
    expect_accelerations_are_velocity_derivatives(s, to_string(k));
  }
  // Take-off and landing around a trajectory: climb, turn in, turn out, descend.
  o.origin_m = Eigen::Vector3d(0, 0, 1);
  TrajectorySetpoints inner{SetpointTrajectory(TrajectoryKind::OrientationSweep, o)};
  TakeoffLandingSetpoints tl(inner, Eigen::Vector3d(0, 0, 0.2));
  expect_accelerations_are_velocity_derivatives(tl, "take-off and landing");
}

RadioFrame stick_frame(double z, double yaw) {
  RadioFrame f;
  f.value.fill(0.5);
  f.value[0] = z;
  f.value[12] = yaw;
  f.value[9] = 1;
  return f;
}

// The navigator's accelerations: with the filter factor 1 exactly the
// change of its velocities per step; with the reference's 0.1 a moving
// average of them, never beyond the limits and with smaller jumps.
TEST(AccelerationFeedforward, NavigatorAccelerationsFollowItsVelocitiesThroughTheFilter) {
  for (double factor : {1.0, 0.1}) {
    RemoteConfig c;
    c.feedforward_filter = factor;
    RemoteInput in(c);
    StickNavigator nav(c);
    in.on_frame(0, stick_frame(0.0, 0.5));
    nav.reset(in);
    const double dt = 0.004;
    Setpoint prev = nav.setpoint();
    double raw_a = 0, raw_alpha = 0, max_jump = 0, max_a = 0, max_alpha = 0;
    Eigen::Vector3d filt_a = Eigen::Vector3d::Zero(), filt_alpha = Eigen::Vector3d::Zero();
    for (int k = 1; k <= 1500; ++k) {
      in.on_frame(k * dt, stick_frame(1.0, 1.0));  // climb and turn
      nav.update(dt, in);
      const Setpoint& s = nav.setpoint();
      const Eigen::Vector3d a = (s.velocity_m_s - prev.velocity_m_s) / dt;
      const Eigen::Vector3d alpha = (s.angular_velocity_rad_s - prev.angular_velocity_rad_s) / dt;
      filt_a += factor * (a - filt_a);
      filt_alpha += factor * (alpha - filt_alpha);
      EXPECT_LT((s.acceleration_m_s2 - filt_a).norm(), 1e-9) << k;
      EXPECT_LT((s.angular_acceleration_rad_s2 - filt_alpha).norm(), 1e-9) << k;
      max_jump = std::max(max_jump, (s.acceleration_m_s2 - prev.acceleration_m_s2).norm());
      max_a = std::max(max_a, s.acceleration_m_s2.norm());
      max_alpha = std::max(max_alpha, s.angular_acceleration_rad_s2.norm());
      raw_a = std::max(raw_a, a.norm());
      raw_alpha = std::max(raw_alpha, alpha.norm());
      prev = s;
    }
    EXPECT_GT(raw_a, 0.4);
    EXPECT_LE(max_a, c.max_acceleration_m_s2 + 1e-9) << factor;
    EXPECT_LE(max_alpha, c.max_angular_acceleration_rad_s2 + 1e-6) << factor;
    if (factor < 1) {
      EXPECT_LT(max_jump, 0.2 * c.max_acceleration_m_s2);
    } else {
      EXPECT_GT(max_jump, 0.5 * c.max_acceleration_m_s2);  // bang-bang: jumps by the full limit
    }
  }
}

std::string momav_without_feedforward(const std::string& tag) {
  std::ifstream in(test::geometry("momav"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string key = "acceleration_feedforward: true";
  const auto at = text.find(key);
  if (at == std::string::npos) return "";
  text.replace(at, key.size(), "acceleration_feedforward: false");
  const std::string path = test::temp_dir(tag) + "/momav_no_ff.yaml";
  std::ofstream(path) << text;
  return path;
}

// The paper's sweeps flown with and without the feed-forward (sim, SQP): with
// it the moving set-point is followed with clearly smaller errors.
TEST(AccelerationFeedforward, SweepsAreFollowedCloserWithIt) {
  const std::string off = momav_without_feedforward("ff_off");
  ASSERT_FALSE(off.empty());
  auto fly = [&](TrajectoryKind kind, const std::string& airframe) {
    SetpointTrajectoryOptions o;
    o.rest_s = 1.0;
    o.origin_m = Eigen::Vector3d(0, 0, 1);
    TrajectorySetpoints sp{SetpointTrajectory(kind, o)};
    SimFlightOptions opt;
    opt.airframe = airframe;
    opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
    SimFlight f(opt, sp);
    f.run();
    EXPECT_EQ(f.loop().fault(), Fault::None);
    // The moves only (the start's settling is the same either way).
    std::vector<double> pos, ori;
    for (const FlightLogRow& r : f.log().rows())
      if (r.t_s >= o.rest_s && r.t_s <= sp.duration_s() - o.rest_s) pos.push_back(r.position_error_mm), ori.push_back(r.orientation_error_deg);
    return std::make_pair(error_stats(pos), error_stats(ori));
  };
  const auto pos_on = fly(TrajectoryKind::PositionSweep, test::geometry("momav"));
  const auto pos_off = fly(TrajectoryKind::PositionSweep, off);
  const auto ori_on = fly(TrajectoryKind::OrientationSweep, test::geometry("momav"));
  const auto ori_off = fly(TrajectoryKind::OrientationSweep, off);
  std::printf("moves of the position sweep: position error mean %.3f mm / p90 %.3f mm with, %.3f / %.3f without; "
              "orientation sweep: orientation error mean %.3f deg / p90 %.3f deg with, %.3f / %.3f without\n",
              pos_on.first.mean, pos_on.first.p90, pos_off.first.mean, pos_off.first.p90, ori_on.second.mean,
              ori_on.second.p90, ori_off.second.mean, ori_off.second.p90);
  // (The largest position error, 3.9 mm, is the same with and without: it
  // does not come from the set-point's acceleration.)
  EXPECT_LT(pos_on.first.p90, 0.5 * pos_off.first.p90);
  EXPECT_LT(pos_on.first.mean, 0.5 * pos_off.first.mean);
  EXPECT_LT(ori_on.second.p90, 0.8 * ori_off.second.p90);
  EXPECT_LT(ori_on.second.mean, ori_off.second.mean);
}

}  // namespace
}  // namespace momav
