// momav allocate: one solve of the flight allocator (from the pseudoinverse
// start), or --sweep: both allocators along the paper's orientation sweep.
#include <fmt/format.h>

#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "core/airframe.hpp"
#include "core/airframe_file.hpp"
#include "core/rotation.hpp"
#include "flight/allocation/allocator_sweep.hpp"
#include "flight/allocation/pinv_allocator.hpp"
#include "flight/allocation/sqp_allocator.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"

namespace momav::cli {
using namespace momav::core;
using namespace momav::flight;
namespace {

struct Args {
  std::string geometry = "momav";
  std::string orientation = "0,0,0";
  std::string force;
  std::string torque = "0,0,0";
  std::string allocator = "sqp";
  std::string variant;
  double rate_hz = 250.0;
  bool sweep = false;
  std::string trajectory = "orientation-sweep";
  bool json = false;
};

AllocatorSettings settings_for(const AirframeFile& file, const std::string& variant) {
  AllocatorSettings s = allocator_settings(file);
  if (!variant.empty()) s.variant = parse_sqp_variant(variant, "--variant");
  return s;
}

void run_once(const Args& a, const Airframe& af, const AllocatorSettings& s) {
  const Eigen::Vector3d rpy = parse_vec3(a.orientation, "--orientation");
  AllocatorInput in;
  in.orientation = quaternion_zyx(deg2rad(rpy(0)), deg2rad(rpy(1)), deg2rad(rpy(2)));
  if (a.force.empty()) {
    if (!af.mass_kg) throw InputError(af.source_file, "mass_kg", "missing (give --force)");
    in.force_world_N = Eigen::Vector3d(0, 0, *af.mass_kg * af.gravity_m_s2);
  } else {
    in.force_world_N = parse_vec3(a.force, "--force");
  }
  in.torque_world_Nm = parse_vec3(a.torque, "--torque");
  in.dt_s = 1.0 / require_positive(a.rate_hz, "--rate");
  auto alloc = make_allocator(parse_allocator_kind(a.allocator), af, s);
  const AllocatorOutput& o = alloc->allocate(in);  // fresh allocator: starts from the pseudoinverse
  const WrenchMap drag(af, {true});
  const Wrench achieved = drag.actuator_wrench(o.throttle, o.arm_angle_rad);
  const Eigen::Matrix3d R = in.orientation.toRotationMatrix();
  if (a.json) {
    nlohmann::json j;
    j["geometry"] = af.source_file;
    j["allocator"] = alloc->name();
    j["status"] = to_string(o.status);
    j["throttle"] = std::vector<double>(o.throttle.data(), o.throttle.data() + o.throttle.size());
    std::vector<double> deg;
    for (int i = 0; i < o.arm_angle_rad.size(); ++i) deg.push_back(rad2deg(o.arm_angle_rad(i)));
    j["arm_angle_deg"] = deg;
    j["iterations"] = o.iterations;
    j["residual"] = o.residual;
    j["objective"] = o.objective;
    const Eigen::Vector3d fw = R * achieved.head<3>(), mw = R * achieved.tail<3>();
    j["force_world_N"] = {fw.x(), fw.y(), fw.z()};
    j["torque_world_Nm"] = {mw.x(), mw.y(), mw.z()};
    j["thrust_N"] = nlohmann::json::array();
    for (int i = 0; i < o.throttle.size(); ++i) j["thrust_N"].push_back(af.motor.thrust_constant_N * o.throttle(i));
    print_json(j);
    return;
  }
  std::cout << fmt::format("{} allocator ({}), status {}, {} iterations, residual |G| {:.3e}, objective {:.6g}\n",
                           alloc->name(), af.source_file, to_string(o.status), o.iterations, o.residual, o.objective);
  std::cout << "arm  throttle  thrust_N  angle_deg\n";
  for (int i = 0; i < o.throttle.size(); ++i)
    std::cout << fmt::format("{:>3}  {:>8.4f}  {:>8.3f}  {:>9.2f}\n", i, o.throttle(i),
                             af.motor.thrust_constant_N * o.throttle(i), rad2deg(o.arm_angle_rad(i)));
  if (o.fault) set_exit_status(kExitAnswerNo);
}

void run_sweep(const Args& a, const Airframe& af, const AllocatorSettings& s) {
  AllocatorSweepOptions opt;
  opt.rate_hz = require_positive(a.rate_hz, "--rate");
  opt.trajectory = parse_trajectory_kind(a.trajectory);
  opt.arm_speed_bound_rad_s = s.aph_rad_s;
  opt.time_solves = false;
  io::install_interrupt_handler();
  SqpAllocator sqp(af, s);
  PinvAllocator pinv(af, s);
  const AllocatorSweepReport reports[2] = {run_allocator_sweep(sqp, af, opt), run_allocator_sweep(pinv, af, opt)};
  if (a.json) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& r : reports)
      arr.push_back({{"allocator", r.allocator},
                     {"rate_hz", r.rate_hz},
                     {"ticks", r.ticks},
                     {"max_arm_step_deg", rad2deg(r.max_arm_step_rad)},
                     {"max_arm_speed_rad_s", r.max_arm_speed_rad_s},
                     {"max_arm_step_time_s", r.max_arm_step_time_s},
                     {"max_arm_step_arm", r.max_arm_step_arm},
                     {"arm_speed_bound_rad_s", r.arm_speed_bound_rad_s},
                     {"ticks_over_bound", r.ticks_over_bound},
                     {"max_wrench_error", r.max_wrench_error},
                     {"max_wrench_error_time_s", r.max_wrench_error_time_s},
                     {"fallbacks", r.fallbacks},
                     {"max_iter_hits", r.max_iter_hits}});
    print_json({{"geometry", af.source_file}, {"trajectory", a.trajectory}, {"allocators", arr}});
    return;
  }
  std::cout << fmt::format("{} along {} at {:g} Hz (arm speed bound {:g} rad/s)\n", af.source_file, a.trajectory,
                           opt.rate_hz, s.aph_rad_s);
  std::cout << "allocator  max_step_deg  at_s    arm  max_speed_rad_s  ticks>bound  max_wrench_err  fallbacks\n";
  for (const auto& r : reports)
    std::cout << fmt::format("{:<9}  {:>12.2f}  {:>6.2f}  {:>3}  {:>15.2f}  {:>11}  {:>14.2e}  {:>9}\n", r.allocator,
                             rad2deg(r.max_arm_step_rad), r.max_arm_step_time_s, r.max_arm_step_arm,
                             r.max_arm_speed_rad_s, r.ticks_over_bound, r.max_wrench_error, r.fallbacks);
}

void run(const Args& a) {
  const std::string path = io::resolve_data_file(a.geometry, "geometries", ".yaml");
  const AirframeFile file = read_airframe_file(path);
  const Airframe& af = file.airframe;
  const AllocatorSettings s = settings_for(file, a.variant);
  if (a.sweep) run_sweep(a, af, s);
  else run_once(a, af, s);
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand(
      "allocate", "flight allocation: throttles and arm angles for a world-frame force and torque (paper Alg. 1)");
  c->add_option("--geometry,--airframe", args->geometry, "airframe file (with an allocator: section for its settings)")
      ->capture_default_str();
  c->add_option("--orientation", args->orientation, "body orientation roll,pitch,yaw in degrees (R = Rz Ry Rx)")
      ->capture_default_str();
  c->add_option("--force", args->force, "desired world-frame force FX,FY,FZ in N (default: hover, m g up)");
  c->add_option("--torque", args->torque, "desired world-frame torque MX,MY,MZ in Nm")->capture_default_str();
  c->add_option("--allocator", args->allocator, "sqp | pinv")->capture_default_str();
  c->add_option("--variant", args->variant, "SQP variant: paper | guarded (default: the file's, else guarded)");
  c->add_option("--rate", args->rate_hz, "loop rate, Hz (sets dt in the arm-velocity terms)")->capture_default_str();
  c->add_flag("--sweep", args->sweep,
              "drive SQP and the pseudoinverse along the paper's orientation sweep at hover: largest arm step per "
              "tick and wrench error");
  c->add_option("--trajectory", args->trajectory, "with --sweep: orientation-sweep | position-sweep | roll-revolutions")
      ->capture_default_str();
  c->add_flag("--json", args->json, "print the result as JSON on stdout");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
