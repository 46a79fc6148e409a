// The thrust-curve map in a simulated flight: the plant's fitted motors
// (sizing::MotorModel at the battery's terminal voltage, plant/simulated_motor.hpp)
// give each motor the thrust the allocator solved for, and the allocator's
// constants follow the curve (flight/allocation/thrust_curve_map.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "flight/setpoint_source.hpp"
#include "simulation/sim_flight.hpp"
#include "sizing/motor_model.hpp"
#include "test_support.hpp"

using namespace momav::flight;
using namespace momav::simulation;

namespace momav {
namespace {

const std::string kFitted = test::repo_dir() + "/configs/motors/tmotor_f100_8331.yaml";

// Hover at 1 m, then the orientation sweep's first move (level to roll 90 deg over 6 s).
struct Mismatch {
  double max_rel = 0, mean_rel = 0;  // |plant thrust - allocator thrust| / allocator thrust, steady ticks
  int samples = 0;
  double mu_alloc = 0;
};
Mismatch fly(const std::string& flight_motor) {
  SetpointTrajectoryOptions t;
  t.rest_s = 2.0;
  t.origin_m = Eigen::Vector3d(0, 0, 1);
  TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::OrientationSweep, t)};
  SimFlightOptions o;
  o.airframe = test::geometry("momav");
  o.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
  o.plant.motor_file = kFitted;
  o.flight_motor = flight_motor;
  o.max_duration_s = 6.0;
  SimFlight f(o, sp);
  Mismatch m;
  m.mu_alloc = f.allocation_airframe().motor.thrust_constant_N;
  double sum = 0;
  f.run([&](double now) {
    if (now < 1.0) return;  // the spin-up after the start has settled
    const hw::ArmArray& u = f.loop().commanded_throttle();
    const AllocatorOutput& out = f.allocator().last();
    for (int i = 0; i < f.airframe().arm_count(); ++i) {
      // Compare where the command has held (the motor's 20 ms lag settled): this tick's throttle
      // within 0.2 % of the motor's effective throttle.
      const auto& motor = f.plant().motor(i);
      if (std::abs(motor.effective_throttle() - u[std::size_t(i)]) > 2e-3) continue;
      const double want = out.throttle[i] * m.mu_alloc;
      if (!(want > 0.5)) continue;
      const double rel = std::abs(motor.thrust_N() - want) / want;
      m.max_rel = std::max(m.max_rel, rel);
      sum += rel;
      ++m.samples;
    }
  });
  m.mean_rel = m.samples ? sum / m.samples : 0;
  return m;
}

}  // namespace

TEST(ThrustCurveFlight, FittedMotorsGiveTheThrustTheAllocatorSolvedFor) {
  const Mismatch curve = fly("plant");
  const Mismatch raw = fly("linear");
  std::printf("plant thrust vs allocator thrust, relative: with the curve mean %.4f max %.4f (%d samples), "
              "without mean %.4f max %.4f (%d samples)\n",
              curve.mean_rel, curve.max_rel, curve.samples, raw.mean_rel, raw.max_rel, raw.samples);
  // The allocator's full scale: the curve's thrust at throttle 1 at the stand's voltage (the map's
  // fallback), torque per newton as the file's tau / mu.
  const sizing::MotorModel m = sizing::load_motor_model(kFitted);
  EXPECT_NEAR(curve.mu_alloc, m.thrust_extrapolated(1.0), 1e-3);
  EXPECT_EQ(raw.mu_alloc, 13.0);
  ASSERT_GT(curve.samples, 1000);
  ASSERT_GT(raw.samples, 1000);
  // With the map the motors give what was solved for, up to the voltage one tick old and the table.
  EXPECT_LT(curve.max_rel, 0.01);
  EXPECT_LT(curve.mean_rel, 0.002);
  // Without it the fitted curve and the allocator's 13 N x u disagree (the mismatch the map removes).
  EXPECT_GT(raw.mean_rel, 10 * curve.mean_rel);
}

}  // namespace momav
