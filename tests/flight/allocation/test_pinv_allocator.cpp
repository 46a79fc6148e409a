// The pseudoinverse allocator (flight/allocation/pinv_allocator.hpp): exact wrench,
// least norm, angle unwrapping, the flip at an arm singularity, bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "core/hover_problem.hpp"
#include "core/rotation.hpp"
#include "flight/allocation/pinv_allocator.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
namespace {

class PinvAllocatorTest : public ::testing::Test {
 protected:
  Airframe af = load_airframe(test::geometry("momav"));
  AllocatorInput hover(double roll_deg, double pitch_deg, double yaw_deg) const {
    AllocatorInput in;
    in.orientation = quaternion_zyx(deg2rad(roll_deg), deg2rad(pitch_deg), deg2rad(yaw_deg));
    in.force_world_N = Eigen::Vector3d(0, 0, *af.mass_kg * af.gravity_m_s2);
    return in;
  }
};

TEST_F(PinvAllocatorTest, LevelHoverSharesTheWeightEquallyBySymmetry) {
  PinvAllocator p(af);
  const AllocatorOutput& o = p.allocate(hover(0, 0, 0));
  EXPECT_LT(o.residual, 1e-9);
  // The six arms are symmetric about the vertical (z_i all at 54.7 deg from
  // the arm axis): level hover gives every motor the same thrust, and their
  // vertical components carry the weight.
  for (int i = 1; i < 6; ++i) EXPECT_NEAR(o.throttle(i), o.throttle(0), 1e-3);
  double fz = 0;
  for (int i = 0; i < 6; ++i) fz += af.motor.thrust_constant_N * o.throttle(i) * af.arms[i].thrust_at_angle(o.arm_angle_rad(i)).z();
  EXPECT_NEAR(fz, *af.mass_kg * af.gravity_m_s2, 1e-6);
  EXPECT_EQ(o.iterations, 0);
  EXPECT_EQ(std::string(p.name()), "pinv");
}

TEST_F(PinvAllocatorTest, WorldWrenchIsRotatedIntoTheBodyFrame) {
  PinvAllocator p(af);
  AllocatorInput in = hover(30, -20, 75);
  in.torque_world_Nm = Eigen::Vector3d(0.1, -0.2, 0.05);
  const AllocatorOutput& o = p.allocate(in);
  const WrenchMap drag(af, {true});
  const Wrench w = drag.actuator_wrench(o.throttle, o.arm_angle_rad);
  const Eigen::Matrix3d R = in.orientation.toRotationMatrix();
  EXPECT_LT((R * w.head<3>() - in.force_world_N).norm(), 1e-9);
  EXPECT_LT((R * w.tail<3>() - in.torque_world_Nm).norm(), 1e-9);
}

TEST_F(PinvAllocatorTest, AnglesStayWithinHalfATurnOfThePreviousOnes) {
  PinvAllocator p(af);
  ArmVector start = ArmVector::Constant(6, 6 * kPi);
  p.reset(start);
  const AllocatorOutput& o = p.allocate(hover(0, 0, 0));
  for (int i = 0; i < 6; ++i) EXPECT_LE(std::abs(o.arm_angle_rad(i) - start(i)), kPi);
  // slow roll through a full turn: angles change continuously except at flips
  ArmVector prev = o.arm_angle_rad;
  for (int k = 1; k <= 360; ++k) {
    const AllocatorOutput& q = p.allocate(hover(k, 0, 0));
    for (int i = 0; i < 6; ++i) EXPECT_LE(std::abs(q.arm_angle_rad(i) - prev(i)), kPi + 1e-12);
    prev = q.arm_angle_rad;
  }
}

// An arm axis vertical at hover: arm 0's axis x_0 = (0.8165, 0, 0.5774) is
// vertical after pitching by -(90 - 35.26) degrees. Its least-norm (c, s)
// passes near zero there and its angle turns by about 180 degrees between
// neighbouring orientations.
TEST_F(PinvAllocatorTest, FlipsAnArmNearlyHalfATurnWhereItsAxisPassesTheVertical) {
  const Eigen::Vector3d x0 = af.arms[0].rotation_axis;
  const double pitch_vertical = -rad2deg(std::atan2(x0.x(), x0.z()));  // up_b = (-sin p, 0, cos p) = x0
  PinvAllocator p(af);
  double worst = 0;
  ArmVector prev = p.allocate(hover(0, pitch_vertical - 3, 0)).arm_angle_rad;
  for (double d = -3; d <= 3; d += 0.01) {
    const ArmVector a = p.allocate(hover(0, pitch_vertical + d, 0)).arm_angle_rad;
    worst = std::max(worst, std::abs(a(0) - prev(0)));
    prev = a;
  }
  EXPECT_GT(worst, 0.8 * kPi);
}

TEST_F(PinvAllocatorTest, NonFiniteRequestGivesZeroThrottleAndAFault) {
  PinvAllocator p(af);
  p.allocate(hover(0, 0, 0));
  AllocatorInput bad = hover(0, 0, 0);
  bad.torque_world_Nm.z() = std::numeric_limits<double>::infinity();
  const AllocatorOutput& o = p.allocate(bad);
  EXPECT_TRUE(o.fault);
  EXPECT_EQ(o.throttle.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_TRUE(o.arm_angle_rad.allFinite());
  EXPECT_FALSE(p.allocate(hover(0, 0, 0)).fault);
}

}  // namespace
}  // namespace momav
