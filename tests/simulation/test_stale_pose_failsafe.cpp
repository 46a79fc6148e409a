// The stale-pose failsafe in the air (flight/stale_pose_descent.hpp): a pose
// source that stops, or keeps sending frames whose time does not advance,
// ends in the open-loop descent and a soft touchdown (failsafe_landed), not
// in a cut at height; a pose back during the descent lands under control.
// Judged on the plant's ground contact (the true touchdown speed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <tuple>

#include "flight/vehicle_stack.hpp"
#include "simulation/safety_bench.hpp"
#include "simulation/sim_flight.hpp"
#include "test_support.hpp"

using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;

namespace momav {
namespace {

SetpointTrajectoryOptions hold_at_1m(double rest_s) {
  SetpointTrajectoryOptions o;
  o.rest_s = rest_s;
  o.origin_m = Eigen::Vector3d(0, 0, 1);
  return o;
}

SimFlightOptions from_the_ground(bool fitted_motors) {
  SimFlightOptions o;
  o.airframe = test::geometry("momav");
  o.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
  if (fitted_motors) o.plant.motor_file = test::repo_dir() + "/configs/motors/tmotor_f100_8331.yaml";
  o.start_on_ground = true;
  o.max_duration_s = 40;
  return o;
}

bool logged(const FlightLog& log, const char* text) {
  for (int k = 0; k < log.events(); ++k)
    if (std::strstr(log.event_text(k), text)) return true;
  return false;
}

void expect_throttles_in_range(const FlightLog& log) {
  for (const FlightLogRow& r : log.rows())
    for (float u : r.throttle) {
      ASSERT_GE(u, 0.0f);
      ASSERT_LE(u, 1.0f);
    }
}

TEST(StalePoseFailsafe, APoseThatStopsInTheAirIsAnOpenLoopDescentAndASoftTouchdown) {
  for (bool fitted : {false, true}) {
    TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::Hold, hold_at_1m(20))};
    SimFlight f(from_the_ground(fitted), sp);
    double t_stop = -1, z_at_stop = 0;
    f.run([&](double t) {
      // Stop the pose 4 s into the hold at 1 m (take-off and settle take ~4 s).
      if (t_stop < 0 && f.loop().first_armed_time_s() >= 0 && t > f.loop().first_armed_time_s() + 8) {
        t_stop = t;
        z_at_stop = f.plant().state().position_m.z();
        f.pose_source().frozen = true;
      }
    });
    const std::string what = fitted ? "fitted motors" : "linear motors";
    ASSERT_GT(t_stop, 0) << what;
    EXPECT_NEAR(z_at_stop, 1.0, 0.02) << what;
    const FlightOutcome o = f.outcome();
    EXPECT_EQ(o.outcome, "failsafe_landed") << what;
    ASSERT_TRUE(o.failsafe.has_value()) << what;
    EXPECT_EQ(*o.failsafe, "stale_pose") << what;
    EXPECT_EQ(f.loop().fault(), Fault::None) << what;  // not a cut
    ASSERT_TRUE(o.impact_speed_m_s.has_value()) << what;
    // Open-loop at 0.3 m/s on the trim: soft (the outcome's 0.5 m/s), measured by the contact model.
    EXPECT_LT(*o.impact_speed_m_s, 0.5) << what;
    EXPECT_TRUE(logged(f.log(), "FAILSAFE stale_pose")) << what;
    EXPECT_TRUE(logged(f.log(), "stale-pose descent over")) << what;
    // Motors off on the ground: the last armed row is within a few cm of the ground (true state now).
    EXPECT_LT(f.plant().state().position_m.z(), 0.05) << what;
    EXPECT_LT(f.plant().state().velocity_m_s.norm(), 0.1) << what;
    // Disarmed within the bounded time: 1 m at 0.3 m/s + braking + 1 s hold, well under max_descent_s.
    double t_disarm = -1;
    for (const FlightLogRow& r : f.log().rows())
      if (r.t_s > t_stop && r.state != std::uint8_t(ArmState::Armed)) {
        t_disarm = r.t_s;
        break;
      }
    EXPECT_GT(t_disarm - t_stop, 1.0 / 0.3) << what;
    EXPECT_LT(t_disarm - t_stop, 10.0 + 0.2) << what;
    expect_throttles_in_range(f.log());
  }
}

TEST(StalePoseFailsafe, APoseBackDuringTheDescentLandsUnderControlAndStaysAFailsafe) {
  TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::Hold, hold_at_1m(20))};
  SimFlight f(from_the_ground(true), sp);
  double t_stop = -1;
  f.run([&](double t) {
    if (t_stop < 0 && f.loop().first_armed_time_s() >= 0 && t > f.loop().first_armed_time_s() + 8) {
      t_stop = t;
      f.pose_source().frozen = true;
    }
    if (t_stop > 0 && t > t_stop + 1.0) f.pose_source().frozen = false;  // back after 1 s
  });
  const FlightOutcome o = f.outcome();
  EXPECT_EQ(o.outcome, "failsafe_landed");
  EXPECT_TRUE(logged(f.log(), "pose back during the stale-pose descent"));
  EXPECT_TRUE(logged(f.log(), "touchdown: disarmed"));
  ASSERT_TRUE(o.impact_speed_m_s.has_value());
  EXPECT_LT(*o.impact_speed_m_s, 0.5);
  // Not resumed: the drone never climbs back to the hold height after the loss.
  double z_max_after = 0;
  for (const FlightLogRow& r : f.log().rows())
    if (r.t_s > t_stop + 1.1) z_max_after = std::max(z_max_after, double(r.position_m[2]));
  EXPECT_LT(z_max_after, 1.0);
  expect_throttles_in_range(f.log());
}

TEST(StalePoseFailsafe, StalePoseOnTheGroundStillCuts) {
  TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::Hold, hold_at_1m(20))};
  SimFlight f(from_the_ground(false), sp);
  f.run([&](double t) {
    if (f.loop().first_armed_time_s() >= 0 && t > f.loop().first_armed_time_s() + 0.05) f.pose_source().frozen = true;
  });
  EXPECT_EQ(f.loop().fault(), Fault::StalePose);
  EXPECT_EQ(f.loop().failsafe(), nullptr);
  const FlightOutcome o = f.outcome();
  EXPECT_NE(o.outcome, "crashed");  // stopped on the ground
}

// A source whose frames keep arriving with a time that does not advance: the gate rejects them
// (not_advancing), so the pose is stale and the same failsafe runs.
class FreezingPose final : public PoseSource {
 public:
  explicit FreezingPose(const plant::MomavPlant& p) : p_(p) {}
  bool poll(PoseSample& out) override {
    if (!frozen_) {
      last_.position_m = p_.state().position_m;
      last_.orientation = p_.state().orientation;
      last_.time_s = p_.time_s() + 1.0;  // the source's clock
      last_.sequence = ++seq_;
    }
    out = last_;  // frozen: the same frame again and again
    return true;
  }
  const char* name() const override { return "freezing"; }
  bool frozen_ = false;

 private:
  const plant::MomavPlant& p_;
  PoseSample last_;
  std::uint64_t seq_ = 0;
};

TEST(StalePoseFailsafe, FramesWhoseTimeDoesNotAdvanceAreStaleToo) {
  const FlyableAirframe af = load_flyable_airframe(test::geometry("momav"));
  const hw::HardwareConfig hw = hw::load_hardware_config(test::repo_dir() + "/configs/hardware/momav.yaml");
  plant::PlantOptions po;
  po.ground = plant::ground_contact(af.file);
  po.initial.position_m = Eigen::Vector3d::Zero();
  po.physics_step_s = 0.001;
  plant::MomavPlant plant(af.airframe, hw, po);
  hw::MomavLink link(plant.bus(), hw);
  FreezingPose pose(plant);
  TrajectorySetpoints inner{SetpointTrajectory(TrajectoryKind::Hold, hold_at_1m(20))};
  TakeoffLandingSetpoints sp(inner, Eigen::Vector3d::Zero());
  FlightLog log;
  log.reserve(250 * 40);
  VehicleStackOptions vo;
  vo.loop.auto_arm = true;
  VehicleStack stack(af, hw, link, pose, sp, log, vo);
  FlightLoop& loop = stack.loop();
  ASSERT_TRUE(loop.start(plant.time_s()));
  const double dt = 1.0 / 250;
  double t_freeze = -1;
  while (plant.time_s() < 40) {
    const double t = plant.time_s();
    if (t_freeze < 0 && loop.first_armed_time_s() >= 0 && t > loop.first_armed_time_s() + 8) {
      t_freeze = t;
      pose.frozen_ = true;
    }
    if (!loop.tick(t)) break;
    plant.advance(dt);
  }
  loop.shutdown();
  ASSERT_GT(t_freeze, 0);
  EXPECT_GT(loop.pose_rejections().not_advancing, 10);
  ASSERT_NE(loop.failsafe(), nullptr);
  EXPECT_STREQ(loop.failsafe(), "stale_pose");
  EXPECT_EQ(loop.fault(), Fault::None);
  EXPECT_NE(loop.arming().state(), ArmState::Armed);
  // Down on its legs, slowly: every touchdown after the freeze (the contact model's truth) below 0.5 m/s.
  const plant::GroundContact* g = plant.ground();
  ASSERT_NE(g, nullptr);
  int touchdowns = 0;
  for (int k = 0; k < g->events(); ++k) {
    const plant::ContactEvent& e = g->event(k);
    if (e.t_s < t_freeze || !e.touchdown) continue;
    ++touchdowns;
    EXPECT_LT(-e.vertical_speed_m_s, 0.5) << e.t_s;
  }
  EXPECT_GE(touchdowns, 1);
  EXPECT_LT(plant.state().position_m.z(), 0.05);
  expect_throttles_in_range(log);
}

}  // namespace
}  // namespace momav

namespace momav {
namespace {

// A pose lost while the drone rotates (the paper's orientation sweep and roll revolutions, flown as
// momav fly --sim flies them: from the ground, fitted motors, OptiTrack-like motion capture; at the
// loss the drone turns at 0.7-0.9 rad/s): the rotation is braked and the attitude dead-reckoned, so
// the thrust stays up; the flight ends failsafe_landed on a soft touchdown by the plant's truth.
// Before the braking (main c24a4ee) both crashed (5.96 and 3.50 m/s).
TEST(StalePoseFailsafe, APoseLostDuringARotationIsBrakedAndLandsSoftly) {
  for (const auto& [trajectory, seed, fault] :
       {std::tuple<const char*, unsigned, const char*>{"orientation-sweep", 149u, "pose-loss:1.035@56.511"},
        std::tuple<const char*, unsigned, const char*>{"roll-revolutions", 83u, "pose-loss:1.132@72.2"}}) {
    simulation::SafetySettings s;
    simulation::SafetyFlightPlan p;
    p.trajectory = trajectory;
    p.seed = seed;
    p.faults.push_back(simulation::parse_injection(fault, 6, "--inject"));
    const simulation::SafetyFlightResult r = simulation::fly_safety(p, s);
    EXPECT_EQ(r.outcome, "failsafe_landed") << trajectory;
    EXPECT_FALSE(r.truth_crashed) << trajectory;
    EXPECT_FALSE(r.truth_lost_control) << trajectory;
    EXPECT_LT(r.impact_speed_m_s, 0.5) << trajectory;
    EXPECT_FALSE(r.throttle_out_of_range) << trajectory;
    EXPECT_FALSE(r.last_throttle_nonzero) << trajectory;
  }
}

}  // namespace
}  // namespace momav
