// The pose gate in front of the estimator: a frame is used only when finite,
// inside the flight volume, newer than the last one used and reachable from it
// at the drone's top speed plus the noise margin. Numbers from the options
// (5 m/s, 40 rad/s, 0.02 m, 0.035 rad), frames at 240 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "flight/pose_input/pose_gate.hpp"

using namespace momav;
using namespace momav::flight;

namespace {
constexpr double kFrame = 1.0 / 240.0;

PoseSample frame(long k, const Eigen::Vector3d& p, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  PoseSample s;
  s.position_m = p;
  s.orientation = q;
  s.sequence = std::uint64_t(k + 1);
  s.time_s = 10.0 + k * kFrame;
  return s;
}
}  // namespace

TEST(PoseGate, AcceptsAFlyingDroneAndRejectsWhatItCannotBe) {
  PoseGate g;
  const Eigen::Vector3d v(1.0, -0.5, 0.3);  // within 5 m/s
  long k = 0;
  for (; k < 240; ++k) EXPECT_EQ(g.check(frame(k, Eigen::Vector3d(0, 0, 1) + v * (k * kFrame)), 0), PoseRejection::None);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(g.check(frame(k, Eigen::Vector3d(nan, 0, 1)), 0), PoseRejection::NonFinite);
  PoseSample bad_q = frame(k, Eigen::Vector3d(0, 0, 1));
  bad_q.orientation.coeffs() << nan, 0, 0, 1;
  EXPECT_EQ(g.check(bad_q, 0), PoseRejection::NonFinite);
  bad_q.orientation.coeffs() << 0, 0, 0, 0;
  EXPECT_EQ(g.check(bad_q, 0), PoseRejection::NonFinite);
  EXPECT_EQ(g.check(frame(k, Eigen::Vector3d(1e30, 0, 1)), 0), PoseRejection::OutsideVolume);
  EXPECT_EQ(g.check(frame(k, Eigen::Vector3d(0, 0, 3e38)), 0), PoseRejection::OutsideVolume);
  // The same frame time again (a frozen stream): not a new measurement.
  const Eigen::Vector3d last = Eigen::Vector3d(0, 0, 1) + v * ((k - 1) * kFrame);
  PoseSample again = frame(k - 1, last);
  EXPECT_EQ(g.check(again, 0), PoseRejection::NotAdvancing);
  EXPECT_EQ(g.counts().non_finite, 3);
  EXPECT_EQ(g.counts().outside_volume, 2);
  EXPECT_EQ(g.counts().not_advancing, 1);
}

TEST(PoseGate, AJumpIsRejectedUntilItBecomesReachable) {
  PoseGate g;
  const PoseGateOptions o;
  long k = 0;
  for (; k < 10; ++k) ASSERT_EQ(g.check(frame(k, Eigen::Vector3d(0, 0, 1)), 0), PoseRejection::None);
  for (const double jump : {0.1, 0.3, 1.5}) {
    PoseGate h;
    for (long j = 0; j < 10; ++j) ASSERT_EQ(h.check(frame(j, Eigen::Vector3d(0, 0, 1)), 0), PoseRejection::None);
    // A persistent offset: accepted at the first frame the allowance v_max dt + margin covers it.
    int first_ok = -1;
    for (long j = 10; j < 2000 && first_ok < 0; ++j)
      if (h.check(frame(j, Eigen::Vector3d(0, 0, 1 + jump)), 0) == PoseRejection::None) first_ok = int(j - 9);
    const int expect = int(std::ceil((jump - o.jump_margin_m) / (o.max_speed_m_s * kFrame) - 1e-9));
    EXPECT_EQ(first_ok, expect) << jump;
    EXPECT_EQ(h.counts().jump, expect - 1) << jump;
  }
  // One frame off by 0.1 m, then the true pose again: only that frame is lost.
  EXPECT_EQ(g.check(frame(k++, Eigen::Vector3d(0, 0, 1.1)), 0), PoseRejection::Jump);
  EXPECT_EQ(g.check(frame(k++, Eigen::Vector3d(0, 0, 1)), 0), PoseRejection::None);
  // A turn faster than 12 rad/s: a quarter turn in one frame.
  const Eigen::Quaterniond flip(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  EXPECT_EQ(g.check(frame(k++, Eigen::Vector3d(0, 0, 1), flip), 0), PoseRejection::Jump);
  EXPECT_EQ(g.counts().jump, 2);
}

// A tumble is a pose to fly on, not a glitch: a drone turning at 25 rad/s (a second motor failure's
// transient reached 18.7 rad/s in simulation) passes every frame; a one-frame orientation glitch of
// 15 deg, beyond 40 rad/s x 1/240 s + 2 deg = 11.5 deg, does not.
TEST(PoseGate, ATumbleIsAcceptedAndAnOrientationGlitchIsNot) {
  PoseGate g;
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -0.5).normalized();
  const double rate = 25.0;
  auto q_at = [&](double t) { return Eigen::Quaterniond(Eigen::AngleAxisd(rate * t, axis)); };
  long k = 0;
  for (; k < 240; ++k) EXPECT_EQ(g.check(frame(k, Eigen::Vector3d(0, 0, 1), q_at(k * kFrame)), 0), PoseRejection::None) << k;
  const Eigen::Quaterniond glitch = q_at(k * kFrame) * Eigen::Quaterniond(Eigen::AngleAxisd(15 * M_PI / 180, Eigen::Vector3d::UnitX()));
  EXPECT_EQ(g.check(frame(k, Eigen::Vector3d(0, 0, 1), glitch), 0), PoseRejection::Jump);
  ++k;
  EXPECT_EQ(g.check(frame(k, Eigen::Vector3d(0, 0, 1), q_at(k * kFrame)), 0), PoseRejection::None);
}
