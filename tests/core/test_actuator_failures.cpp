// The failure model (core/actuator_failures.hpp): what a failed motor or a
// jammed arm does to the airframe and its wrench map.
#include <gtest/gtest.h>

#include <cmath>

#include "core/actuator_failures.hpp"
#include "core/wrench_map.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
namespace {

TEST(ActuatorFailures, MotorOutRemovesTheArmAndKeepsTheOthersInOrder) {
  const Airframe af = load_airframe(test::geometry("momav"));
  ActuatorFailures f;
  f.fail_motor(2);
  const DegradedAirframe d = apply_failures(af, f);
  ASSERT_EQ(d.airframe.arm_count(), 5);
  EXPECT_EQ(d.original_arm, (std::vector<int>{0, 1, 3, 4, 5}));
  EXPECT_EQ(d.push_only, 0u);
  EXPECT_TRUE(d.fully_actuated());  // 10 force coordinates left
  EXPECT_EQ((d.airframe.arms[2].position_m - af.arms[3].position_m).norm(), 0.0);
  EXPECT_EQ(f.count(), 1);
}

TEST(ActuatorFailures, JammedArmIsAPushOnlyFixedThrusterAlongItsJammedDirection) {
  const Airframe af = load_airframe(test::geometry("momav"));
  ActuatorFailures f;
  f.jam_arm(4, 0.7);
  const DegradedAirframe d = apply_failures(af, f);
  ASSERT_EQ(d.airframe.arm_count(), 6);
  EXPECT_EQ(d.airframe.arms[4].kind, ArmKind::Fixed);
  EXPECT_EQ(d.push_only, 1u << 4);
  // n(a) = cos a z + sin a (x cross z) (docs/conventions.md).
  const Arm& a = af.arms[4];
  const Eigen::Vector3d n = std::cos(0.7) * a.thrust_at_zero + std::sin(0.7) * a.rotation_axis.cross(a.thrust_at_zero);
  EXPECT_LT((d.airframe.arms[4].thrust_direction - n).norm(), 1e-12);
  // 5 rotating arms (10) + 1 fixed: 11 force coordinates, still fully actuated.
  EXPECT_EQ(d.airframe.dof(), 11);
  EXPECT_TRUE(d.fully_actuated());
  const HoverLimits lim = degraded_limits(d, HoverLimits{});
  EXPECT_TRUE(lim.push_only(4));
  EXPECT_FALSE(lim.push_only(3));
}

TEST(ActuatorFailures, SixActuatorDofAirframesLoseFullActuationWithAnyFailure) {
  // hex_fix and oct_fix: six fixed-tilt arms, exactly 6 force coordinates.
  for (const char* name : {"hex_fix", "oct_fix"}) {
    const Airframe af = load_airframe(test::geometry(name));
    ASSERT_EQ(af.dof(), 6);
    EXPECT_EQ(actuation_rank(af), 6);
    for (const ActuatorFailures& f : motor_failure_sets(af.arm_count(), 1)) {
      const DegradedAirframe d = apply_failures(af, f);
      EXPECT_EQ(d.rank, 5) << name;
      EXPECT_FALSE(d.fully_actuated());
    }
  }
}

TEST(ActuatorFailures, FailureSetsAreAllSubsetsOfSizeK) {
  EXPECT_EQ(motor_failure_sets(6, 1).size(), 6u);
  const auto two = motor_failure_sets(6, 2);
  ASSERT_EQ(two.size(), 15u);
  for (const auto& f : two) EXPECT_EQ(f.count(), 2);
  EXPECT_EQ(two.front().motor_out, 0b11u);
  EXPECT_EQ(two.back().motor_out, 0b110000u);
  EXPECT_THROW(apply_failures(load_airframe(test::geometry("tet_rot")), [] {
                 ActuatorFailures f;
                 f.fail_motor(5);
                 return f;
               }()),
               std::invalid_argument);
}

}  // namespace
}  // namespace momav
