// The allocators with failed actuators (Allocator::set_failures): a failed
// motor's throttle stays 0 and the others make up the wrench; a jammed arm
// stays at its angle and its motor keeps pushing. The wrench is checked with
// the intact airframe's own wrench map (core/wrench_map.hpp), which knows
// nothing about the failure. No re-initialisation: the arms do not jump.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rotation.hpp"
#include "core/wrench_map.hpp"
#include "flight/allocation/pinv_allocator.hpp"
#include "flight/allocation/sqp_allocator.hpp"
#include "heap_counter.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::flight;
namespace {

struct Fixture {
  Airframe af = load_airframe(test::geometry("momav"));
  AllocatorSettings settings = load_allocator_settings(test::geometry("momav"));
  AllocatorInput hover(double roll_deg, double pitch_deg) const {
    AllocatorInput in;
    in.orientation = quaternion_zyx(deg2rad(roll_deg), deg2rad(pitch_deg), 0.0);
    in.force_world_N = Eigen::Vector3d(0, 0, *af.mass_kg * af.gravity_m_s2);
    in.dt_s = 0.004;
    return in;
  }
  // Wrench error of an output, by the intact airframe's actuator model.
  double error(const AllocatorInput& in, const AllocatorOutput& o) const {
    const WrenchMap map(af, WrenchMap::Options{true});
    return (map.actuator_wrench(o.throttle, o.arm_angle_rad) - body_wrench(in)).norm();
  }
};

TEST(AllocatorFailures, SqpCarriesOnWithAMotorOut) {
  Fixture fx;
  for (int arm = 0; arm < 6; ++arm) {
    SqpAllocator sqp(fx.af, fx.settings);
    AllocatorInput in = fx.hover(10, 20);
    for (int k = 0; k < 200; ++k) sqp.allocate(in);
    ArmVector a_before = sqp.last().arm_angle_rad;
    ActuatorFailures f;
    f.fail_motor(arm);
    sqp.set_failures(f);
    double worst_step = 0, last_error = 1e9;
    for (int k = 0; k < 250; ++k) {
      in = fx.hover(10 + 0.02 * k, 20);  // keep moving a little
      const AllocatorOutput& o = sqp.allocate(in);
      ASSERT_NE(o.status, AllocatorStatus::Fault) << arm << " " << k;
      EXPECT_EQ(o.throttle(arm), 0.0) << arm;
      worst_step = std::max(worst_step, (o.arm_angle_rad - a_before).cwiseAbs().maxCoeff());
      a_before = o.arm_angle_rad;
      last_error = fx.error(in, o);
      for (int i = 0; i < 6; ++i) {
        EXPECT_GE(o.throttle(i), 0.0);
        EXPECT_LE(o.throttle(i), 1.0);
      }
    }
    EXPECT_LT(last_error, fx.settings.tol_G) << arm;
    // No flip: at most max_iter steps of da_max per tick.
    EXPECT_LE(worst_step, fx.settings.max_iter * fx.settings.da_max_rad + 1e-9) << arm;
    EXPECT_EQ(sqp.stats().faults, 0);
  }
}

TEST(AllocatorFailures, SqpHoldsAJammedArmAndUsesItsMotor) {
  Fixture fx;
  for (int arm = 0; arm < 6; ++arm) {
    SqpAllocator sqp(fx.af, fx.settings);
    AllocatorInput in = fx.hover(0, 0);
    for (int k = 0; k < 200; ++k) sqp.allocate(in);
    const double jam = sqp.last().arm_angle_rad(arm);
    ActuatorFailures f;
    f.jam_arm(arm, jam);
    sqp.set_failures(f);
    double max_err_late = 0;
    bool used = false;
    for (int k = 0; k < 500; ++k) {
      in = fx.hover(0.05 * k, 0.03 * k);  // to (25, 15) deg
      const AllocatorOutput& o = sqp.allocate(in);
      ASSERT_NE(o.status, AllocatorStatus::Fault) << arm;
      EXPECT_EQ(o.arm_angle_rad(arm), jam);
      used = used || o.throttle(arm) > 0.1;
      if (k > 100) max_err_late = std::max(max_err_late, fx.error(in, o));
    }
    EXPECT_TRUE(used) << arm;
    EXPECT_LT(max_err_late, 10 * fx.settings.tol_G) << arm;
  }
}

TEST(AllocatorFailures, PinvDropsTheFailedMotorAndKeepsTheJammedAngle) {
  Fixture fx;
  PinvAllocator p(fx.af, fx.settings);
  ActuatorFailures f;
  f.fail_motor(1);
  p.set_failures(f);
  const AllocatorInput in = fx.hover(30, -40);
  const AllocatorOutput& o = p.allocate(in);
  EXPECT_EQ(o.throttle(1), 0.0);
  EXPECT_LT(fx.error(in, o), 1e-6);  // five rotating arms still span every wrench
  EXPECT_EQ(p.failures().motor_out, 1u << 1);
}

TEST(AllocatorFailures, SetFailuresAndSolvingWithThemAllocateNothing) {
  Fixture fx;
  SqpAllocator sqp(fx.af, fx.settings);
  const AllocatorInput in = fx.hover(5, 5);
  for (int k = 0; k < 50; ++k) sqp.allocate(in);
  ActuatorFailures f;
  f.fail_motor(3);
  f.jam_arm(0, sqp.last().arm_angle_rad(0));
  const long before = test::heap_allocations();
  sqp.set_failures(f);
  for (int k = 0; k < 100; ++k) sqp.allocate(in);
  EXPECT_EQ(test::heap_allocations() - before, 0);
}

}  // namespace
}  // namespace momav
