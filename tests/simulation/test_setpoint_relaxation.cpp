// Orientation set-point relaxation and failure landing (flight/setpoint_relaxation.hpp).
// References: the fault analysis of `momav faults` (analysis/fault_analysis.hpp,
// its own solver chain) and Ipopt for the feasibility test; a closed-form
// bound for "no orientation can hover" (|sum f_i| <= sum |f_i|: four motors of
// 0.85 x 7 N = 23.8 N cannot carry 2.5 kg = 24.5 N); simulated flights for the
// reaction itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/fault_analysis.hpp"
#include "core/orientation_grid.hpp"
#include "core/rotation.hpp"
#include "flight/setpoint_relaxation.hpp"
#include "simulation/sim_flight.hpp"
#include "heap_counter.hpp"
#include "io/errors.hpp"
#include "test_support.hpp"

namespace momav {
using namespace momav::core;
using namespace momav::analysis;
using namespace momav::flight;
using namespace momav::simulation;
namespace {

class ConstantSetpoint final : public SetpointSource {
 public:
  ConstantSetpoint(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, double duration) : d_(duration) {
    s_.position_m = p;
    s_.orientation = q;
    s_.rpy_deg = euler_zyx(q.toRotationMatrix()) * 180.0 / M_PI;
  }
  Setpoint at(double) const override { return s_; }
  double duration_s() const override { return d_; }

 private:
  Setpoint s_;
  double d_;
};

// A copy of momav.yaml whose motors are rated `max_thrust_N` (the simulated
// motors still give their 13 N thrust constant).
std::string momav_rated(double max_thrust_N, const std::string& tag) {
  std::ifstream in(test::geometry("momav"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string key = "max_thrust_N: 13.0";
  const auto at = text.find(key);
  if (at == std::string::npos) return "";
  text.replace(at, key.size(), "max_thrust_N: " + std::to_string(max_thrust_N));
  const std::string path = test::temp_dir(tag) + "/momav_rated.yaml";
  std::ofstream(path) << text;
  return path;
}

ActuatorFailures motors(std::initializer_list<int> arms) {
  ActuatorFailures f;
  for (int a : arms) f.fail_motor(a);
  return f;
}

Eigen::Quaterniond orientation_with_up(const Eigen::Vector3d& up_b) {
  double roll, pitch;
  roll_pitch_from_up(up_b, roll, pitch);
  return quaternion_zyx(roll, pitch, 0.0);
}

// The in-flight test agrees with the analysis of `momav faults` (same limits:
// 0.85 x 13 N per motor, drag torque on) at every point of a sphere grid, for
// the intact airframe and a double failure, and it does not allocate.
TEST(SetpointRelaxation, FeasibilityAgreesWithTheFaultAnalysisAndDoesNotAllocate) {
  const Airframe af = load_airframe(test::geometry("momav"));
  HoverFeasibility feas(af, 0.85);
  const OrientationGrid grid = make_grid("sphere:300");
  FaultOptions o;
  o.mass_kg = 2.5;
  o.max_thrust_N = 0.85 * 13.0;
  o.drag_torque = true;
  o.margins = false;
  o.threads = 1;
  o.progress = false;
  for (const ActuatorFailures& f : {ActuatorFailures{}, motors({0, 1}), motors({0, 3})}) {
    const FaultCase c = analyze_fault_case(af, f, grid, o);
    const long before = test::heap_allocations();
    feas.set_failures(f);
    std::size_t agree = 0, infeasible = 0;
    for (std::size_t k = 0; k < grid.points.size(); ++k) {
      const bool ok = feas.feasible(grid.points[k].up_body);
      agree += ok == (c.status[k] == HoverStatus::Optimal);
      infeasible += !ok;
    }
    EXPECT_EQ(test::heap_allocations() - before, 0);
    EXPECT_EQ(agree, grid.points.size()) << c.label();
    if (!f.any()) EXPECT_EQ(infeasible, 0u);  // intact: 6.13 N needed at most
    else EXPECT_GT(infeasible, 0u) << c.label();  // 12.26 N needed somewhere > 11.05 N
  }
}

// The relaxed orientation is feasible (checked by Ipopt on the degraded
// map), a pure tilt towards a feasible direction, and the bisection stops at
// the boundary: a little less tilt is infeasible.
TEST(SetpointRelaxation, RelaxedTargetIsFeasibleAndOnTheBoundary) {
  const Airframe af = load_airframe(test::geometry("momav"));
  SetpointRelaxation relax(af);
  FlightLog log;
  const ActuatorFailures f = motors({0, 1});
  relax.on_failures(f, 0.0, log);
  Setpoint cmd;
  cmd.position_m = Eigen::Vector3d(0, 0, 1);
  // Finish the sphere scan.
  for (int k = 0; k < 200 && relax.mode() == RelaxationMode::Scanning; ++k)
    relax.step(cmd, 0.004 * k, 0.004, cmd.position_m, Eigen::Vector3d::Zero(), log);
  ASSERT_EQ(relax.mode(), RelaxationMode::Relaxing);
  EXPECT_GT(relax.feasible_directions(), 0);
  const HoverFeasibility& feas = relax.feasibility();
  const WrenchMap map(feas.degraded().airframe, WrenchMap::Options{true});
  const OrientationGrid grid = make_grid("sphere:80");
  HoverLimits wider = feas.limits();
  wider.max_thrust *= 1.001;
  int relaxed = 0;
  for (const Orientation& p : grid.points) {
    if (feas.feasible(p.up_body)) continue;
    const Eigen::Quaterniond q = quaternion_zyx(p.roll_deg * M_PI / 180, p.pitch_deg * M_PI / 180, 0.3);
    const Eigen::Quaterniond r = relax.relax_target(q);
    const Eigen::Vector3d up_r = r.conjugate() * Eigen::Vector3d::UnitZ();
    Wrench t;
    t << up_r, Eigen::Vector3d::Zero();
    // (It is on the boundary: Ipopt decides it with the limits 0.1 % wider.)
    EXPECT_TRUE(solve_hover_ipopt(map, wider, t).ok()) << p.roll_deg << "," << p.pitch_deg;
    // A pure tilt: the body rotation q^-1 r is about an axis orthogonal to the commanded up.
    const Eigen::AngleAxisd d(q.conjugate() * r);
    EXPECT_NEAR(d.axis().dot(p.up_body) * std::sin(d.angle()), 0.0, 1e-9);
    // On the boundary: the bisection's last infeasible point is 1/1024 of the
    // way (at most pi/1024 rad) less tilted.
    const double less = std::max(0.0, d.angle() - M_PI / 1024.0);
    const Eigen::Vector3d up_less = Eigen::AngleAxisd(less, d.axis()).toRotationMatrix().transpose() * p.up_body;
    EXPECT_FALSE(feas.feasible(up_less));
    ++relaxed;
  }
  EXPECT_GT(relaxed, 0);
}

TEST(SetpointRelaxation, ConfigIsReadAndChecked) {
  const SetpointRelaxationConfig c = load_setpoint_relaxation_config(test::geometry("momav"));
  EXPECT_DOUBLE_EQ(c.thrust_reserve, 0.15);
  EXPECT_TRUE(parse_setpoint_relaxation_config("name: x\n", "x").enabled);
  for (const char* bad : {"flight: {setpoint_relaxation: {thrust_reserve: 1.0}}",
                          "flight: {setpoint_relaxation: {max_rate_rad_s: -1}}",
                          "flight: {setpoint_relaxation: {bisection_steps: 0}}",
                          "flight: {setpoint_relaxation: {checks_per_tick: 0}}",
                          "flight: {setpoint_relaxation: {checks_per_tick: 129}}",
                          "flight: {setpoint_relaxation: {checks_per_tick: 2.5}}",
                          "flight: {setpoint_relaxation: {enabled: maybe}}",
                          "flight: {setpoint_relaxation: {rate: 1}}", "flight: {setpoint_relaxation: 3}"})
    EXPECT_THROW(parse_setpoint_relaxation_config(bad, "f.yaml"), InputError) << bad;
}

// The check spread over ticks (checks_per_tick feasibility tests per tick)
// ends where the whole check done at once does (relax_target), whatever the
// budget; no tick does more tests than the budget; the scan takes
// ceil(128 / budget) ticks and a check 1 + bisection_steps tests.
TEST(SetpointRelaxation, ChecksSpreadOverTicksEndWhereTheWholeCheckDoes) {
  const Airframe af = load_airframe(test::geometry("momav"));
  const ActuatorFailures f = motors({0, 1});
  // An orientation where hover with motors 0 and 1 out is infeasible.
  HoverFeasibility feas(af, 0.85);
  feas.set_failures(f);
  const OrientationGrid grid = make_grid("sphere:80");
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  bool found = false;
  for (const Orientation& p : grid.points)
    if (!found && !feas.feasible(p.up_body))
      q = quaternion_zyx(p.roll_deg * M_PI / 180, p.pitch_deg * M_PI / 180, -0.4), found = true;
  ASSERT_TRUE(found);
  Setpoint cmd;
  cmd.position_m = Eigen::Vector3d(0, 0, 1);
  cmd.orientation = q;
  Eigen::Quaterniond reference = Eigen::Quaterniond::Identity();
  for (int budget : {1, 3, 8, 128}) {
    SetpointRelaxationConfig c;
    c.checks_per_tick = budget;
    SetpointRelaxation relax(af, c);
    FlightLog log;
    relax.on_failures(f, 0.0, log);
    int scan_ticks = 0;
    RelaxationStep out;
    const double dt = 0.004;
    for (int k = 0; k < 2000; ++k) {
      out = relax.step(cmd, dt * k, dt, cmd.position_m, Eigen::Vector3d::Zero(), log);
      if (relax.mode() == RelaxationMode::Scanning) scan_ticks = k + 1;
    }
    EXPECT_EQ(scan_ticks + 1, (SetpointRelaxation::kSphere + budget - 1) / budget) << budget;
    EXPECT_LE(relax.max_checks_per_step(), budget);
    EXPECT_EQ(relax.max_checks_per_step(), budget) << "the scan uses the whole budget";
    if (budget == 1) reference = relax.relax_target(q);
    // 8 s at 0.5 rad/s: the flown orientation has reached the check's target.
    EXPECT_LT(out.setpoint.orientation.angularDistance(reference), 1e-9) << budget;
    EXPECT_GT(out.setpoint.orientation.angularDistance(q), 1e-3) << budget;
  }
}

struct FlightResult {
  Fault fault = Fault::None;
  int detections = 0;
  RelaxationMode mode = RelaxationMode::Off;
  double max_relax_deg = 0;
  double throttle_min = 1, throttle_max = 0;
  double end_pos_mm = 0, end_ori_deg = 0;  // max over the last 2 s, against the flown set-point
  double peak_pos_mm = 0;
  Eigen::Quaterniond final_setpoint = Eigen::Quaterniond::Identity();
  bool touched_down = false, armed_at_end = true;
  int legs_down = 0;
  double touchdown_speed = -1;
  double end_s = 0;
  long allocator_faults = 0;
  double max_compute_us = 0;
  int max_checks_per_tick = 0, checks_budget = 0;
};

FlightResult fly(const std::string& airframe, const Eigen::Quaterniond& q, double t_fail, double duration) {
  ConstantSetpoint sp(Eigen::Vector3d(0, 0, 1), q, duration);
  SimFlightOptions opt;
  opt.airframe = airframe;
  opt.hardware = test::repo_dir() + "/configs/hardware/momav.yaml";
  opt.max_duration_s = duration;
  opt.inject.push_back({FailureKind::MotorOut, 0, t_fail, false});
  opt.inject.push_back({FailureKind::MotorOut, 1, t_fail, false});
  SimFlight f(opt, sp);
  f.run();
  FlightResult r;
  r.fault = f.loop().fault();
  r.detections = f.loop().failure_detector().detected_count();
  r.mode = f.setpoint_relaxation().mode();
  r.max_relax_deg = f.setpoint_relaxation().max_relaxation_rad() * 180 / M_PI;
  r.touched_down = f.setpoint_relaxation().touched_down();
  r.armed_at_end = f.loop().arming().armed();
  r.allocator_faults = f.allocator().stats().faults;
  r.max_checks_per_tick = f.setpoint_relaxation().max_checks_per_step();
  r.checks_budget = f.setpoint_relaxation().config().checks_per_tick;
  const auto& rows = f.log().rows();
  r.end_s = rows.back().t_s;
  for (const FlightLogRow& row : rows) {
    for (float u : row.throttle) r.throttle_min = std::min(r.throttle_min, double(u)), r.throttle_max = std::max(r.throttle_max, double(u));
    if (row.t_s >= t_fail) {
      r.peak_pos_mm = std::max(r.peak_pos_mm, double(row.position_error_mm));
      r.max_compute_us = std::max(r.max_compute_us, double(row.compute_us));
    }
    if (row.t_s >= r.end_s - 2.0) {
      r.end_pos_mm = std::max(r.end_pos_mm, double(row.position_error_mm));
      r.end_ori_deg = std::max(r.end_ori_deg, double(row.orientation_error_deg));
    }
  }
  const auto& w = rows.back().setpoint_orientation_wxyz;
  r.final_setpoint = Eigen::Quaterniond(w[0], w[1], w[2], w[3]).normalized();
  if (const plant::GroundContact* g = f.plant().ground()) {
    r.legs_down = g->legs_in_contact();
    for (int k = 0; k < g->events(); ++k)
      if (g->event(k).touchdown && r.touchdown_speed < 0) r.touchdown_speed = -g->event(k).vertical_speed_m_s;
  }
  return r;
}

// MOMAV rated 10 N per motor (airframe file) hovering at the orientation where
// motors 0 and 1 out leave the least room: even the min-max allocation needs
// more than 0.85 x 10 N there. The set-point is relaxed to a feasible
// orientation and the flight goes on.
TEST(SetpointRelaxation, DoubleMotorFailureRelaxesTheOrientationSetpoint) {
  const std::string path = momav_rated(10.0, "relax_double");
  ASSERT_FALSE(path.empty());
  const Airframe af = load_airframe(path);
  HoverFeasibility feas(af, 0.85);
  feas.set_failures(motors({0, 1}));
  FaultOptions o;
  o.mass_kg = 2.5;
  o.margins = false;
  o.drag_torque = true;
  o.progress = false;
  o.objective = HoverObjective::MinMax;
  const OrientationGrid grid = make_grid("sphere:400");
  const FaultCase c = analyze_fault_case(af, motors({0, 1}), grid, o);
  const Eigen::Vector3d up = grid.points[c.worst_index].up_body;
  ASSERT_GT(c.max_thrust_needed_N, 0.85 * 10.0);
  ASSERT_FALSE(feas.feasible(up));
  const FlightResult r = fly(path, orientation_with_up(up), 2.0, 9.0);
  std::printf("relaxed by up to %.1f deg; peak %.1f mm; last 2 s: %.1f mm / %.2f deg; throttle %.3f..%.3f; max tick %.0f us\n",
              r.max_relax_deg, r.peak_pos_mm, r.end_pos_mm, r.end_ori_deg, r.throttle_min, r.throttle_max,
              r.max_compute_us);
  EXPECT_EQ(r.fault, Fault::None);
  EXPECT_EQ(r.allocator_faults, 0);
  EXPECT_EQ(r.detections, 2);
  EXPECT_EQ(r.mode, RelaxationMode::Relaxing);
  EXPECT_GT(r.max_checks_per_tick, 0);
  EXPECT_LE(r.max_checks_per_tick, r.checks_budget);
  EXPECT_NEAR(r.end_s, 9.0, 0.01);  // flown on to the end
  EXPECT_GT(r.max_relax_deg, 1.0);
  EXPECT_LT(r.max_relax_deg, 90.0);
  EXPECT_GE(r.throttle_min, 0.0);
  EXPECT_LE(r.throttle_max, 1.0);
  // The flown set-point at the end is feasible (Ipopt on the degraded map).
  const WrenchMap map(feas.degraded().airframe, WrenchMap::Options{true});
  Wrench t;
  t << r.final_setpoint.conjugate() * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero();
  HoverLimits wider = feas.limits();
  wider.max_thrust *= 1.001;  // on the boundary of the feasible set by construction
  EXPECT_TRUE(solve_hover_ipopt(map, wider, t).ok());
  // Bounded error once relaxed (against the flown set-point).
  EXPECT_LT(r.end_pos_mm, 60.0);
  EXPECT_LT(r.end_ori_deg, 5.0);
}

// A MOMAV whose motors give 7 N (airframe file): with two motors out no
// orientation can hover within 0.85 x 7 N (closed form above): it lands and disarms.
TEST(SetpointRelaxation, NoFeasibleOrientationLandsAndDisarms) {
  const std::string path = momav_rated(7.0, "relax_land");
  ASSERT_FALSE(path.empty());
  const FlightResult r = fly(path, quaternion_zyx(0.3, 0.2, 0), 2.0, 15.0);
  std::printf("landing: touchdown %.2f m/s at %.2f s; throttle %.3f..%.3f; max tick %.0f us\n", r.touchdown_speed,
              r.end_s, r.throttle_min, r.throttle_max, r.max_compute_us);
  EXPECT_EQ(r.fault, Fault::None);
  EXPECT_EQ(r.allocator_faults, 0);
  EXPECT_EQ(r.detections, 2);
  EXPECT_EQ(r.mode, RelaxationMode::Landing);
  EXPECT_TRUE(r.touched_down);
  EXPECT_FALSE(r.armed_at_end);
  EXPECT_LT(r.end_s, 14.0);  // ended by the touchdown, not the time limit
  EXPECT_GT(r.legs_down, 0);
  EXPECT_GT(r.touchdown_speed, 0.0);
  EXPECT_LT(r.touchdown_speed, 0.6);
  EXPECT_GE(r.throttle_min, 0.0);
  EXPECT_LE(r.throttle_max, 1.0);
}

}  // namespace
}  // namespace momav
