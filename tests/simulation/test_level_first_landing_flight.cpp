// Landings that begin tilted or upside down (flight/level_first_landing.hpp), flown as `momav fly
// --sim` flies: from the ground, fitted motors, OptiTrack-like motion capture. References: the
// rate limit (a half turn at 0.5 rad/s takes at least pi / 0.5 = 6.28 s, during which the height is
// held), the level tolerance of momav.yaml (10 deg), the outcome thresholds (touchdown below
// 0.5 m/s), and the plant's own contact model as the truth (no part but a leg touches the ground).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/rotation.hpp"
#include "flight/setpoint_source.hpp"
#include "io/interrupt.hpp"
#include "sim_flight_support.hpp"
#include "simulation/fault_injection.hpp"

using namespace momav::core;
using namespace momav::flight;
using namespace momav::simulation;

namespace momav {
namespace {

constexpr double kToleranceDeg = 10.0;  // geometries/momav.yaml flight.setpoint_relaxation.level_tolerance_deg

double tilt_deg(const Eigen::Quaterniond& q) {
  return std::acos(std::clamp((q.normalized() * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0)) * 180.0 / M_PI;
}
double row_tilt_deg(const FlightLogRow& r) {
  return tilt_deg(Eigen::Quaterniond(r.orientation_wxyz[0], r.orientation_wxyz[1], r.orientation_wxyz[2],
                                     r.orientation_wxyz[3]));
}

// Level at (0, 0, 1) m for 1 s, a half roll turn over 6 s (0.52 rad/s), then upside down.
class TurnUpsideDown final : public SetpointSource {
 public:
  Setpoint at(double t) const override {
    Setpoint s;
    s.position_m = Eigen::Vector3d(0, 0, 1);
    const double u = std::clamp((t - 1.0) / 6.0, 0.0, 1.0);
    const double roll = M_PI * (u * u * (3 - 2 * u));  // smooth start and stop
    s.orientation = quaternion_zyx(roll, 0, 0);
    s.rpy_deg = Eigen::Vector3d(roll * 180.0 / M_PI, 0, 0);
    return s;
  }
  double duration_s() const override { return 60.0; }
};

struct Landing {
  FlightOutcome outcome;
  GroundTruth truth;
  double request_t = -1, descend_t = -1;   // the landing's request and its "descending" event
  double tilt_at_request_deg = 0;
  double max_tilt_low_deg = 0;             // measured tilt while the body origin was below 0.1 m (landing)
  double min_z_tilted = 1e9, z_at_request = 0;  // lowest z while tilted over 2 x the tolerance (landing)
  float throttle_min = 1, throttle_max = 0;
  int frame_contacts = 0;
  bool level_first_logged = false;
};

Landing examine(SimFlight& f, double request_t) {
  Landing L;
  L.outcome = f.outcome();
  L.truth = f.ground_truth();
  L.request_t = request_t;
  L.frame_contacts = f.plant().ground()->frame_contacts();
  for (int k = 0; k < f.log().events(); ++k) {
    const char* e = f.log().event_text(k);
    if (std::strstr(e, "level first, then down")) L.level_first_logged = true;
    if (std::strstr(e, "landing: level (tilt") && L.descend_t < 0) L.descend_t = std::atof(e + 2);  // "t=%.3f s: ..."
  }
  bool seen = false;
  for (const FlightLogRow& r : f.log().rows()) {
    for (int i = 0; i < f.airframe().arm_count(); ++i) {
      L.throttle_min = std::min(L.throttle_min, r.throttle[std::size_t(i)]);
      L.throttle_max = std::max(L.throttle_max, r.throttle[std::size_t(i)]);
    }
    if (r.t_s < request_t || r.state != std::uint8_t(ArmState::Armed)) continue;
    if (!seen) {
      seen = true;
      L.z_at_request = r.position_m[2];
      L.tilt_at_request_deg = row_tilt_deg(r);
    }
    const double tilt = row_tilt_deg(r);
    if (r.position_m[2] < 0.1) L.max_tilt_low_deg = std::max(L.max_tilt_low_deg, tilt);
    if (tilt > 2 * kToleranceDeg) L.min_z_tilted = std::min(L.min_z_tilted, double(r.position_m[2]));
  }
  return L;
}

void expect_level_and_intact(const Landing& L, const char* what) {
  EXPECT_TRUE(L.level_first_logged) << what;
  EXPECT_FALSE(L.truth.crashed) << what << ": " << L.truth.frame_contact;
  EXPECT_FALSE(L.truth.lost_control) << what;
  EXPECT_FALSE(L.truth.frame_contact_while_armed) << what;
  EXPECT_EQ(L.frame_contacts, 0) << what;  // nothing but the legs ever touched
  ASSERT_TRUE(L.outcome.impact_speed_m_s.has_value()) << what;
  EXPECT_LT(*L.outcome.impact_speed_m_s, 0.5) << what;
  EXPECT_LE(L.max_tilt_low_deg, kToleranceDeg + 1.0) << what;  // down on the legs, level
  EXPECT_GT(L.min_z_tilted, L.z_at_request - 0.05) << what;    // tilted, the height was held
  EXPECT_GE(L.throttle_min, 0.0f) << what;
  EXPECT_LE(L.throttle_max, 1.0f) << what;
  EXPECT_TRUE(L.outcome.down_off_legs.empty()) << what;
}

Landing land_upside_down(const std::string& airframe) {
  TurnUpsideDown sp;
  SimFlightOptions o = test::as_momav_fly_sim(airframe);
  SimFlight f(o, sp);
  double request_t = -1;
  f.run([&](double t) {
    if (request_t < 0 && f.loop().first_armed_time_s() >= 0 && tilt_deg(f.plant().state().orientation) > 178.0 &&
        t > f.loop().first_armed_time_s() + 10.0) {
      request_t = t;
      f.loop().request_landing("test: land upside down");
    }
  });
  EXPECT_GT(request_t, 0);
  return examine(f, request_t);
}

TEST(LevelFirstLanding, LandingRequestedUpsideDownTurnsLevelAtHeightThenLands) {
  const Landing L = land_upside_down(test::geometry("momav"));
  EXPECT_EQ(L.outcome.outcome, "landed");
  EXPECT_GT(L.tilt_at_request_deg, 175.0);
  EXPECT_NEAR(L.z_at_request, 1.0, 0.05);
  expect_level_and_intact(L, "upside down at 1 m");
  // A half turn at the rate limit 0.5 rad/s takes pi / 0.5 = 6.28 s before the descent may begin.
  ASSERT_GT(L.descend_t, 0);
  EXPECT_GE(L.descend_t - L.request_t, M_PI / 0.5 - 0.05);
  EXPECT_LT(L.descend_t - L.request_t, M_PI / 0.5 + 3.0);
  // The same with level_first off (turning while descending, as before): the drone reaches the
  // ground still tilted, tips over on to its propellers: crashed, by the plant and by the flight.
  std::ifstream in(test::geometry("momav"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto at = text.find("level_first: true");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 17, "level_first: false");
  const std::string off = test::temp_dir("level_first_off") + "/momav.yaml";
  std::ofstream(off) << text;
  const Landing B = land_upside_down(off);
  EXPECT_TRUE(B.truth.crashed);
  EXPECT_TRUE(B.truth.frame_contact_while_armed) << B.truth.frame_contact;
  EXPECT_EQ(B.outcome.outcome, "crashed");
}

// A paper trajectory as `momav fly --sim` flies it (2 s rests, centred at 1 m); the landing that
// matters begins at request_t.
Landing fly_paper(TrajectoryKind kind, const SimFlightOptions& o, double request_t) {
  SetpointTrajectoryOptions so;
  so.rest_s = 2.0;
  so.origin_m = Eigen::Vector3d(0, 0, 1);
  TrajectorySetpoints sp{SetpointTrajectory(kind, so)};
  SimFlight f(o, sp);
  f.run();
  io::set_interrupted(false);  // a signal injection's flag, for the next test
  return examine(f, request_t);
}

TEST(LevelFirstLanding, SignalDuringTheRollRevolutionsLandsLevel) {
  SimFlightOptions o = test::as_momav_fly_sim();
  o.injections.push_back(parse_injection("signal:INT@31.204", 6));
  const Landing L = fly_paper(TrajectoryKind::RollRevolutions, o, 31.2);
  EXPECT_EQ(L.outcome.outcome, "aborted");  // a signal ended the flight; the drone is down intact
  EXPECT_GT(L.tilt_at_request_deg, 2 * kToleranceDeg);  // the landing began well tilted
  expect_level_and_intact(L, "signal:INT@31.204 during roll-revolutions");
}

TEST(LevelFirstLanding, TimeLimitMidOrientationSweepLandsLevel) {
  SimFlightOptions o = test::as_momav_fly_sim();
  o.max_duration_s = 25.0;
  const Landing L = fly_paper(TrajectoryKind::OrientationSweep, o, 25.0);
  EXPECT_EQ(L.outcome.outcome, "landed");
  EXPECT_GT(L.tilt_at_request_deg, 2 * kToleranceDeg);
  expect_level_and_intact(L, "--duration 25 during orientation-sweep");
}

}  // namespace
}  // namespace momav
