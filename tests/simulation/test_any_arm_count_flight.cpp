// Airframes of other arm counts than the real drone's six fly in simulation
// on the hardware file's simulation_layout (hardware_config.hpp); their hover
// matches the closed form of a symmetric frame, and the log carries their arms.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <fstream>

#include "core/airframe.hpp"
#include "io/errors.hpp"
#include "simulation/sim_flight.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::flight;
using namespace momav::simulation;

namespace {

constexpr double kMass = 2.5, kMu = 13.0, kG = 9.80665;

// N rotating arms at equal azimuths on a circle of radius 0.2 m in the body's
// x-y plane, each turning about its own direction with its thrust vertical at
// angle 0, spins alternating (the rotating-polygon family).
std::string polygon_airframe(int n, const std::string& dir) {
  std::string s = fmt::format(
      "name: polygon{}\nmass_kg: {}\ninertia_kg_m2: [0.03, 0.03, 0.05]\ngravity_m_s2: {}\n"
      "motor: {{thrust_constant_N: {}, torque_constant_Nm: 0.18, max_thrust_N: 13.0}}\narms:\n",
      n, kMass, kG, kMu);
  for (int k = 0; k < n; ++k) {
    const double az = 2 * M_PI * k / n;
    s += fmt::format("  - position_m: [{:.9f}, {:.9f}, 0]\n    rotation_axis: [{:.9f}, {:.9f}, 0]\n"
                     "    thrust_at_zero: [0, 0, 1]\n    spin: {}\n",
                     0.2 * std::cos(az), 0.2 * std::sin(az), std::cos(az), std::sin(az), k % 2 == 0 ? -1 : 1);
  }
  const std::string path = dir + fmt::format("/polygon{}.yaml", n);
  std::ofstream(path) << s;
  return path;
}

struct Hover {
  Fault fault;
  int arms, slots, boards;
  std::vector<double> mean_throttle;
  double max_abs_arm_angle_rad;
};

Hover hover(int n) {
  const std::string dir = test::temp_dir(fmt::format("hover{}", n));
  SetpointTrajectoryOptions o;
  o.rest_s = 3.0;
  o.origin_m = Eigen::Vector3d(0, 0, 1);
  TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::Hold, o)};
  SimFlightOptions opt;
  opt.airframe = polygon_airframe(n, dir);
  opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";  // the real drone's six slots
  SimFlight f(opt, sp);
  f.run();
  Hover h{f.loop().fault(), f.log().arm_count(), f.hardware().arm_count, f.hardware().arm_controller_count, {}, 0};
  // The last second of the hold: settled.
  const auto& rows = f.log().rows();
  const double t_end = rows.back().t_s;
  h.mean_throttle.assign(std::size_t(n), 0.0);
  int count = 0;
  for (const auto& r : rows) {
    if (r.t_s < t_end - 1.0 || r.state != std::uint8_t(ArmState::Armed)) continue;
    for (int i = 0; i < n; ++i) {
      h.mean_throttle[std::size_t(i)] += r.throttle[std::size_t(i)];
      h.max_abs_arm_angle_rad = std::max(h.max_abs_arm_angle_rad, double(std::abs(r.arm_angle_rad[std::size_t(i)])));
    }
    ++count;
  }
  for (double& u : h.mean_throttle) u /= std::max(count, 1);
  return h;
}

}  // namespace

// Symmetry: a level hover of a symmetric N-arm frame whose thrusts can all be
// vertical has the least-squares solution f_i = m g / N, vertical (arm angle
// 0), drag torques cancelling with alternating spins: throttle m g / (N mu).
TEST(AnyArmCountFlight, SymmetricFramesHoverAtTheClosedFormThrottle) {
  for (int n : {4, 8, 12}) {
    const Hover h = hover(n);
    ASSERT_EQ(h.fault, Fault::None) << n;
    EXPECT_EQ(h.arms, n);
    EXPECT_EQ(h.slots, n);
    EXPECT_EQ(h.boards, (n + 1) / 2);
    const double expected = kMass * kG / (n * kMu);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(h.mean_throttle[std::size_t(i)], expected, 0.01 * expected) << n << " arm " << i;
    EXPECT_LT(h.max_abs_arm_angle_rad, 0.02) << n;
  }
}

TEST(AnyArmCountFlight, ExplicitHardwareFileMustMatchTheArms) {
  const std::string dir = test::temp_dir("hover_mismatch");
  SetpointTrajectoryOptions o;
  o.rest_s = 1.0;
  TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::Hold, o)};
  SimFlightOptions opt;
  opt.airframe = polygon_airframe(8, dir);
  opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
  opt.fit_hardware_to_airframe = false;
  try {
    SimFlight f(opt, sp);
    FAIL() << "an 8-arm airframe on the six-slot file flew";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("8 arms"), std::string::npos) << what;
    EXPECT_NE(what.find("6 motor slots"), std::string::npos) << what;
  }
}
