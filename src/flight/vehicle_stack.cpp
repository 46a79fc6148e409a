#include "flight/vehicle_stack.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "flight/allocation/allocator_settings.hpp"
#include "io/errors.hpp"

namespace momav::flight {
using namespace momav::core;

FlyableAirframe flyable_airframe(const AirframeFile& file) {
  if (!file.airframe.mass_kg) throw InputError(file.origin, "mass_kg", "missing (needed to fly)");
  return FlyableAirframe{file.origin, file.airframe, file};
}

FlyableAirframe load_flyable_airframe(const std::string& path) { return flyable_airframe(read_airframe_file(path)); }

void check_arm_slots(const Airframe& airframe, const std::string& airframe_path, const hw::HardwareConfig& hardware) {
  const int slots = hardware.arm_count;
  if (airframe.arm_count() != slots)
    throw InputError(airframe_path, "arms",
                     fmt::format("the airframe has {} arms, but the hardware file {} has {} motor slots", airframe.arm_count(),
                                 hardware.source_file.empty() ? std::string("(built in)") : hardware.source_file, slots));
}

VehicleStack::VehicleStack(const FlyableAirframe& af, const hw::HardwareConfig& hardware, hw::MomavLink& link,
                           PoseSource& pose, const SetpointSource& setpoints, FlightLog& log,
                           const VehicleStackOptions& o)
    : af_(af) {
  check_arm_slots(af_.airframe, af_.path, hardware);
  if ((o.remote == nullptr) != (o.radio == nullptr))
    throw InputError("", "remote", "a transmitter needs both its remote file and its radio");
  const Airframe& a = af_.airframe;
  log.set_arm_count(a.arm_count());
  alloc_af_ = a;
  curve_ = o.thrust_curve;
  double thrust_scale_N = 0;
  if (curve_) {
    if (!a.motor.has_thrust() || !(a.motor.thrust_constant_N > 0))
      throw InputError(af_.path, "motor.thrust_constant_N", "needed with a motor model (drag torque per newton)");
    thrust_scale_N = curve_->max_thrust_N(curve_->fallback_V());
    alloc_af_.motor.torque_constant_Nm = a.motor.torque_constant_Nm * thrust_scale_N / a.motor.thrust_constant_N;
    alloc_af_.motor.thrust_constant_N = thrust_scale_N;
  }
  AllocatorSettings settings = allocator_settings(af_.file);
  // In thrust, the band's lower edge is at least what the motor gives at the idle throttle upl.
  if (curve_) settings.upl = std::min(std::max(settings.upl, curve_->thrust_N(settings.upl, curve_->fallback_V()) / thrust_scale_N),
                                      0.5 * (settings.upl + settings.uph));
  alloc_ = make_allocator(o.allocator, alloc_af_, settings);
  pid_ = std::make_unique<PoseController>(pose_controller_gains(af_.file), *a.mass_kg, a.gravity_m_s2);
  if (a.inertia_kg_m2) pid_->set_inertia(*a.inertia_kg_m2);
  FlightLoopOptions lo = o.loop;
  lo.failure_detection = hardware.failure_detection;
  lo.shaper = setpoint_shaper_config(af_.file);
  lo.stale_pose = stale_pose_config(af_.file);
  loop_ = std::make_unique<FlightLoop>(a, *alloc_, *pid_, link, pose, setpoints, log, lo);
  if (curve_) loop_->set_thrust_curve(curve_.get(), thrust_scale_N);
  // After a detected failure: relax the orientation set-point, or land (docs/faults.md).
  const SetpointRelaxationConfig rc = setpoint_relaxation_config(af_.file);
  if (o.radio) {
    op_ = std::make_unique<OperatorLogic>(*o.remote, *o.radio, rc.level_first);  // its link-loss landing: level first
    loop_->set_operator(op_.get());
  }
  relax_ = std::make_unique<SetpointRelaxation>(a, rc);
  loop_->set_setpoint_relaxation(relax_.get());
}

VehicleStack::~VehicleStack() = default;

}  // namespace momav::flight
