// A second motor failure some seconds after a first, flown as `momav fly
// --sim` flies (from the ground, fitted motors, OptiTrack-like motion
// capture): while the failure reaction scans and relaxes, a wrench the four
// motors left cannot produce is answered best-effort instead of counting
// towards max_fail, so the motors are not cut; the drone goes on where the
// analysis says it can hover and the flight ends intact, except where the
// only feasible orientations are too tilted to land on the legs (crashed). The count of
// feasible orientations is checked against Ipopt on the degraded airframe.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/airframe_file.hpp"
#include "core/ground_geometry.hpp"
#include "core/hover_problem.hpp"
#include "flight/allocation/sqp_allocator.hpp"
#include "sim_flight_support.hpp"

using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;

namespace momav {
namespace {

struct Result {
  FlightOutcome outcome;
  Fault fault = Fault::None;
  long allocator_faults = 0;
  int detections = 0, feasible = -1;
  float throttle_min = 1, throttle_max = 0;
  double touchdown_tilt_deg = 0;  // measured tilt in the last armed row
};

Result fly(const std::string& airframe, int arm1, double t1, int arm2, double t2) {
  SetpointTrajectoryOptions so;
  so.rest_s = 2.0;
  so.origin_m = Eigen::Vector3d(0, 0, 1);
  TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::OrientationSweep, so)};
  SimFlightOptions o = test::as_momav_fly_sim(airframe);
  o.inject.push_back({FailureKind::MotorOut, arm1, t1, false});
  o.inject.push_back({FailureKind::MotorOut, arm2, t2, false});
  SimFlight f(o, sp);
  f.run();
  Result r;
  r.outcome = f.outcome();
  r.fault = f.loop().fault();
  r.allocator_faults = f.allocator().stats().faults;
  r.detections = f.loop().failure_detector().detected_count();
  r.feasible = f.setpoint_relaxation().feasible_directions();
  for (const FlightLogRow& row : f.log().rows()) {
    if (row.state == std::uint8_t(ArmState::Armed)) {
      const Eigen::Quaterniond q(row.orientation_wxyz[0], row.orientation_wxyz[1], row.orientation_wxyz[2],
                                 row.orientation_wxyz[3]);
      r.touchdown_tilt_deg = std::acos(std::clamp((q.normalized() * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0)) * 180.0 / M_PI;
    }
    for (int i = 0; i < f.airframe().arm_count(); ++i) {
      r.throttle_min = std::min(r.throttle_min, row.throttle[i]);
      r.throttle_max = std::max(r.throttle_max, row.throttle[i]);
    }
  }
  return r;
}

// Feasible directions of the relaxation's sphere by Ipopt (an independent solver) on the degraded map.
int ipopt_feasible(const std::string& airframe, std::initializer_list<int> out) {
  ActuatorFailures f;
  for (int a : out) f.fail_motor(a);
  return test::ipopt_feasible_directions(airframe, f);
}

TEST(SecondFailureFlight, TwoMotorsOutTenSecondsApartAreFlownToTheEndIntact) {
  // Stock MOMAV (13 N) and a copy rated 10 N, where after the second failure hover is feasible only at
  // some orientations: the set-point is relaxed there, and the flight goes on.
  struct Case {
    std::string airframe;
    int arm1, arm2;
  };
  const std::string rated10 = test::momav_rated(10.0, "second_failure");
  ASSERT_FALSE(rated10.empty());
  for (const Case& c : {Case{test::geometry("momav"), 0, 3}, Case{rated10, 0, 1}, Case{rated10, 0, 3}}) {
    const Result r = fly(c.airframe, c.arm1, 5.0, c.arm2, 15.0);
    const std::string what = c.airframe + " motors " + std::to_string(c.arm1) + "+" + std::to_string(c.arm2);
    EXPECT_EQ(r.fault, Fault::None) << what;
    EXPECT_EQ(r.allocator_faults, 0) << what;
    EXPECT_EQ(r.detections, 2) << what;
    const double tip_over_deg =
        tip_over_angle_rad(*ground_geometry(read_airframe_file(c.airframe))) * 180.0 / M_PI;
    if (c.arm2 == 1 && c.airframe == rated10) {
      // Motors 0 and 1 of a 10 N copy: hover is feasible only far from level (the nearest feasible
      // orientation is about 54 deg tilted), so the drone comes down on its legs that far tilted,
      // beyond the legs' tip-over angle (19.3 deg): it falls over when the motors stop. Crashed.
      EXPECT_EQ(r.outcome.outcome, "crashed") << what;
      EXPECT_EQ(r.outcome.down_off_legs, "tipped") << what;
      EXPECT_GT(r.touchdown_tilt_deg, tip_over_deg) << what;
    } else {
      EXPECT_NE(r.outcome.outcome, "crashed") << what;
      EXPECT_NE(r.outcome.outcome, "lost_control") << what;
      EXPECT_LT(r.touchdown_tilt_deg, tip_over_deg) << what;
    }
    ASSERT_TRUE(r.outcome.impact_speed_m_s.has_value()) << what;
    EXPECT_LT(*r.outcome.impact_speed_m_s, 0.5) << what;
    EXPECT_GE(r.throttle_min, 0.0f) << what;
    EXPECT_LE(r.throttle_max, 1.0f) << what;
    // Where the drone may hover after the second failure is what Ipopt finds (the scan's bisection-free
    // sphere: the same 128 directions).
    const int ipopt = ipopt_feasible(c.airframe, {c.arm1, c.arm2});
    EXPECT_NEAR(r.feasible, ipopt, 2) << what;
    EXPECT_GT(r.feasible, 0) << what;
    std::printf("%s: outcome %s, impact %.2f m/s, hover feasible at %d of 128 (Ipopt %d)\n", what.c_str(),
                r.outcome.outcome.c_str(), *r.outcome.impact_speed_m_s, r.feasible, ipopt);
  }
}

// The allocator on its own: two motors out and a hover the four left cannot produce at this
// orientation. Counted as failures it latches the fault after max_fail solves (throttle 0); while a
// failure's reaction runs (degraded) it answers the nearest producible wrench, never faults, and keeps
// the throttles within [0, 1].
TEST(SecondFailureFlight, DegradedAllocationIsBestEffortNotAFault) {
  const std::string rated = test::momav_rated(7.0, "degraded_alloc");
  const Airframe af = load_airframe(rated);
  AllocatorSettings s;
  const double mg = *af.mass_kg * af.gravity_m_s2;
  ActuatorFailures f;
  f.fail_motor(0);
  f.fail_motor(1);
  for (bool degraded : {false, true}) {
    Airframe strong = af;  // the allocator uses the thrust constant (13 N), the weight makes it unproducible:
    strong.mass_kg = 6.0;  // four motors cannot lift 6 kg
    SqpAllocator sqp(strong, s);
    sqp.set_failures(f);
    AllocatorInput in;
    in.force_world_N = Eigen::Vector3d(0, 0, 6.0 * af.gravity_m_s2);
    in.degraded = degraded;
    bool faulted = false;
    for (int k = 0; k < 3 * s.max_fail; ++k) {
      const AllocatorOutput& o = sqp.allocate(in);
      faulted = faulted || o.fault;
      EXPECT_GE(o.throttle.minCoeff(), 0.0);
      EXPECT_LE(o.throttle.maxCoeff(), 1.0);
      if (degraded) {
        EXPECT_FALSE(o.fault);
        EXPECT_TRUE(o.wrench_limited);
        EXPECT_EQ(o.throttle[0], 0.0);
        EXPECT_EQ(o.throttle[1], 0.0);
        // Best effort: at least the vertical force four motors can give at full throttle, more than m g
        // of the 2.5 kg drone, and never more than 4 x 13 N.
        const Wrench w = sqp.model().wrench(o.throttle, o.arm_angle_rad);
        EXPECT_GT(w.z(), mg);
        EXPECT_LE(w.head<3>().norm(), 4 * 13.0 + 1e-6);
      }
    }
    EXPECT_EQ(faulted, !degraded);
  }
}

}  // namespace
}  // namespace momav
