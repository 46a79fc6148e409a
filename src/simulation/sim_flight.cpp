#include "simulation/sim_flight.hpp"

#include <algorithm>
#include <limits>
#include <chrono>
#include <cmath>
#include <csignal>
#include <thread>

#include <fmt/format.h>

#include "core/rotation.hpp"
#include "flight/allocation/allocator_settings.hpp"
#include "flight/allocation/pinv_allocator.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "simulation/motor_thrust_curve.hpp"

namespace momav::simulation {
using namespace momav::core;
using namespace momav::flight;

SimPoseSource::SimPoseSource(const plant::MomavPlant& plant, SimPoseOptions o) : plant_(plant), o_(o), rng_(o.seed) {
  o_.latency_ticks = std::clamp(o_.latency_ticks, 0, kMaxLatencyTicks);
}

bool SimPoseSource::poll(PoseSample& out) {
  if (frozen) return false;
  PoseSample now;
  now.position_m = plant_.state().position_m;
  now.orientation = plant_.state().orientation;
  if (o_.noise_position_m > 0)
    now.position_m += o_.noise_position_m * Eigen::Vector3d(normal_(rng_), normal_(rng_), normal_(rng_));
  if (o_.noise_angle_rad > 0) {
    const Eigen::Vector3d r = o_.noise_angle_rad * Eigen::Vector3d(normal_(rng_), normal_(rng_), normal_(rng_));
    now.orientation = (Eigen::Quaterniond(Eigen::AngleAxisd(r.norm(), r.norm() > 0 ? Eigen::Vector3d(r.normalized())
                                                                                      : Eigen::Vector3d::UnitX())) *
                       now.orientation).normalized();
  }
  now.sequence = ++seq_;
  // Delay line: hand out the sample of latency_ticks polls ago.
  const int n = o_.latency_ticks + 1;
  delay_[head_] = now;
  head_ = (head_ + 1) % n;
  if (filled_ < n) ++filled_;
  out = filled_ < n ? delay_[0] : delay_[head_];
  return true;
}

SimFlight::SimFlight(const SimFlightOptions& o, const SetpointSource& sp) : o_(o), sp_(sp) {
  airframe_ = o.airframe_file ? flyable_airframe(*o.airframe_file)
                              : load_flyable_airframe(io::resolve_data_file(o.airframe, "geometries", ".yaml"));
  const std::string& af_path = airframe_.path;
  const Airframe& airframe = airframe_.airframe;
  hw_ = hw::load_hardware_config(io::resolve_data_file(o.hardware, "configs/hardware", ".yaml"));
  if (o.fit_hardware_to_airframe && airframe.arm_count() != hw_.arm_count) {
    std::array<bool, hw::kMaxArmSlots> rotating{};
    for (int i = 0; i < airframe.arm_count() && i < hw::kMaxArmSlots; ++i)
      rotating[std::size_t(i)] = airframe.arms[std::size_t(i)].kind == ArmKind::Rotating;
    if (airframe.arm_count() < hw::kMinArmSlots || airframe.arm_count() > hw::kMaxArmSlots)
      throw InputError(af_path, "arms",
                       fmt::format("the simulator flies {}-{} arms, not {}", hw::kMinArmSlots, hw::kMaxArmSlots,
                                   airframe.arm_count()));
    hw_ = hw::simulation_layout(hw_, airframe.arm_count(), rotating);
  }
  check_arm_slots(airframe, af_path, hw_);

  // Injections: each kind where the real fault enters (fault_injection.hpp).
  if (o.remote_script && o.radio) throw InputError("", "remote_script", "give a radio or a script, not both");
  for (const Injection& f : o.injections) {
    if (f.kind == InjectionKind::MotorOut || f.kind == InjectionKind::ArmJam) {
      if (f.arm >= airframe.arm_count())
        throw InputError("", "SimFlightOptions.injections", fmt::format("'{}': ARM must be 0..{}", format_injection(f), airframe.arm_count() - 1));
      o_.inject.push_back(InjectedFailure{f.kind == InjectionKind::MotorOut ? FailureKind::MotorOut : FailureKind::ArmJam,
                                          f.arm, f.at_s, false});
    }
    if (is_pose_fault(f.kind) && !o.use_mocap)
      throw InputError("", "SimFlightOptions.injections", fmt::format("'{}': pose faults need the simulated motion capture", format_injection(f)));
    if (is_radio_fault(f.kind) && !o.remote_script)
      throw InputError("", "SimFlightOptions.injections",
                       fmt::format("'{}': radio faults need a scripted transmitter (momav fly --remote-script)", format_injection(f)));
    if (f.kind == InjectionKind::SetpointStep && (o.radio || o.remote_script))
      throw InputError("", "SimFlightOptions.injections",
                       fmt::format("'{}': a transmitter's set-points are its sticks (try radio-channel)", format_injection(f)));
    if (f.kind == InjectionKind::Signal) signals_.push_back(f);
  }
  if (o.remote_script) {
    if (!o.remote) throw InputError("", "remote", "a remote script needs its remote file");
    receiver_ = std::make_unique<SimReceiver>(*o.remote_script, *o.remote);
    for (const Injection& f : o.injections)
      if (is_radio_fault(f.kind) && !receiver_->add_fault(f))
        throw InputError("", "SimFlightOptions.injections", fmt::format("at most {} radio faults", SimReceiver::kMaxFaults));
    o_.radio = receiver_.get();
  }
  RadioSource* const radio = o_.radio;

  // Start hovering at the first set-point, arms at the pseudoinverse hover angles.
  plant::PlantOptions po = o.plant;
  if (!po.motor_file.empty()) po.motor_file = io::resolve_data_file(po.motor_file, "configs/motors", ".yaml");
  {
    // A whole number of physics steps per control period.
    const double period = 1.0 / o.loop.rate_hz;
    po.physics_step_s = period / std::ceil(period / po.physics_step_s - 1e-9);
  }
  const Setpoint s0 = sp.at(0.0);
  po.initial.position_m = s0.position_m;
  po.initial.orientation = s0.orientation;
  po.ground = plant::ground_contact(airframe_.file);
  if (radio && !o.start_on_ground) throw InputError("", "radio", "a radio-operated simulated flight starts on the ground");
  if (radio && !o.remote) throw InputError("", "remote", "a radio needs its remote file");
  if (radio && !(o.max_duration_s > 0)) throw InputError("", "max_duration_s", "a radio-operated flight needs a duration");
  if (o.start_on_ground) {
    if (!po.ground) throw InputError(af_path, "ground_contact", "missing (needed to start on the ground)");
    // Resting level on the legs, body origin at z = 0 (ground_contact.hpp), arms at rest (angle 0).
    const double yaw = euler_zyx(s0.orientation.toRotationMatrix())[2];
    po.initial.position_m = radio ? Eigen::Vector3d::Zero() : Eigen::Vector3d(s0.position_m.x(), s0.position_m.y(), 0);
    po.initial.orientation = radio ? Eigen::Quaterniond::Identity() : quaternion_zyx(0, 0, yaw);
    po.initial_arm_angle_rad.fill(0.0);
  } else {
    PinvAllocator pinv(airframe, allocator_settings(airframe_.file));
    AllocatorInput in;
    in.orientation = s0.orientation;
    in.force_world_N = Eigen::Vector3d(0, 0, *airframe.mass_kg * airframe.gravity_m_s2);
    const AllocatorOutput& out = pinv.allocate(in);
    for (int i = 0; i < hw::kMaxArmSlots && i < airframe.arm_count(); ++i) po.initial_arm_angle_rad[i] = out.arm_angle_rad[i];
  }
  const SetpointSource* flown = &sp;
  if (o.start_on_ground && !radio) {
    grounded_ = std::make_unique<TakeoffLandingSetpoints>(sp, po.initial.position_m);
    flown = grounded_.get();
  }
  for (const Injection& f : o.injections) {
    if (f.kind != InjectionKind::SetpointStep) continue;
    if (!stepped_) stepped_ = std::make_unique<SteppedSetpoints>(*flown);
    if (!stepped_->add_step(f))
      throw InputError("", "SimFlightOptions.injections", fmt::format("at most {} set-point steps", SteppedSetpoints::kMaxSteps));
  }
  const double flown_duration_s = flown->duration_s();
  if (stepped_) flown = stepped_.get();
  plant_ = std::make_unique<plant::MomavPlant>(airframe, hw_, po);
  faulty_bus_ = std::make_unique<FaultyI2cBus>(plant_->bus());
  for (const Injection& f : o.injections)
    if (f.kind == InjectionKind::I2cError && !faulty_bus_->add_fault(f.address, f.count, f.at_s))
      throw InputError("", "SimFlightOptions.injections", fmt::format("at most {} i2c-error injections", FaultyI2cBus::kMaxFaults));
  link_ = std::make_unique<hw::MomavLink>(*faulty_bus_, hw_);
  pose_ = std::make_unique<SimPoseSource>(*plant_, o.pose);
  const double limit = o.max_duration_s > 0 ? o.max_duration_s : flown_duration_s + 1.0;
  if (o.use_mocap) {
    plant::MocapOptions mo = o.mocap;
    plant::validate(mo, "mocap");
    if (mo.occlusion_start_s < 0) mo.occlusion_start_s = 0.5 * std::min(limit, flown_duration_s);
    mocap_ = std::make_unique<SimMocapPoseSource>(*plant_, mo);
    for (const Injection& f : o.injections)
      if (is_pose_fault(f.kind) && !mocap_->add_fault(f))
        throw InputError("", "SimFlightOptions.injections", fmt::format("at most {} pose faults", SimMocapPoseSource::kMaxFaults));
  }
  PoseSource& pose = mocap_ ? static_cast<PoseSource&>(*mocap_) : static_cast<PoseSource&>(*pose_);
  VehicleStackOptions vo;
  vo.allocator = o.allocator;
  vo.loop = o.loop;
  vo.loop.auto_arm = !radio;
  vo.loop.gate_integrals_by_height = o.start_on_ground;
  if (!o.start_on_ground) vo.loop.setpoint_floor_below_arming_m = std::numeric_limits<double>::infinity();
  vo.remote = radio ? o.remote : nullptr;
  vo.radio = radio;
  vo.thrust_curve = load_thrust_curve_map(o.flight_motor == "plant" ? po.motor_file : o.flight_motor);
  stack_ = std::make_unique<VehicleStack>(airframe_, hw_, *link_, pose, *flown, log_, vo);
  // Without a given duration the limit counts from arming (run()), so a late arming (no pose yet) can
  // nearly double the flight.
  const double rows_s = o.max_duration_s > 0 ? limit : 2.0 * limit;
  log_.reserve(std::size_t((rows_s + kLandingBudgetS) * vo.loop.rate_hz) + 16);
}

SimFlight::~SimFlight() = default;

void SimFlight::run(const std::function<void(double)>& on_tick) {
  const double dt = 1.0 / o_.loop.rate_hz;
  const double flown_s = (grounded_ ? grounded_->duration_s() : sp_.duration_s()) + 1.0;
  double limit = o_.max_duration_s > 0 ? o_.max_duration_s : flown_s;
  const auto wall0 = std::chrono::steady_clock::now();
  if (!stack_->loop().start(plant_->time_s())) {
    stack_->loop().shutdown();
    return;
  }
  // At the time limit a flight started on the ground and now in the air lands (FlightLoop::request_landing); it has
  // kLandingBudgetS more to touch down, then the motors stop wherever it is.
  bool landing_requested = false;
  for (;;) {
    const double t = plant_->time_s();
    // No duration given: the set-points are flown from arming, so their end (+ 1 s) counts from there.
    if (!(o_.max_duration_s > 0) && !landing_requested && stack_->loop().first_armed_time_s() > 0)
      limit = stack_->loop().first_armed_time_s() + flown_s;
    // Flights started in the air (library tests) end at their limit where they are, as before.
    if (t >= limit && !landing_requested && o_.start_on_ground) {
      landing_requested = true;
      stack_->loop().request_landing("time limit reached");
    }
    if (t >= limit + (landing_requested ? kLandingBudgetS : 0.0)) break;
    if (on_tick) on_tick(t);
    apply_due_failures(o_.inject, t, *plant_);
    faulty_bus_->set_time(t);
    if (stepped_) stepped_->set_armed_at(stack_->loop().first_armed_time_s());
    for (Injection& s : signals_) {
      if (s.signal == 0 || t + 1e-12 < s.at_s) continue;
      if (o_.signals_to_process) std::raise(s.signal);
      else io::raise_flight_signal(s.signal);
      s.signal = 0;  // delivered
    }
    ++ticks_;
    const bool go = stack_->loop().tick(t);
    record_truth(t);
    if (!go || stack_->loop().fault() == Fault::Signal) break;
    plant_->advance(dt);
    if (!o_.fast) {
      // Paced: the next tick's deadline is its flight time on the wall clock; a tick (with the
      // plant's step) that ends after it is an overrun.
      const auto deadline = wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(plant_->time_s()));
      const auto now = std::chrono::steady_clock::now();
      if (now > deadline) log_.note_overrun(t, std::chrono::duration<double>(now - deadline).count());
      std::this_thread::sleep_until(deadline);
    }
  }
  stack_->loop().shutdown();
  if (o_.fall_after_cut && plant_->ground() && !stack_->loop().arming().armed()) {
    // The loop has stopped talking to the boards: the motor board's own failsafe stops the ESCs.
    for (double t_end = plant_->time_s() + 5.0; plant_->time_s() < t_end;) {
      if (plant_->ground()->legs_in_contact() > 0 && plant_->state().velocity_m_s.norm() < 0.01) break;
      plant_->advance(dt);
    }
  }
  // Error statistics over the trajectory itself, not the take-off and landing around it.
  if (grounded_ && stack_->loop().first_armed_time_s() >= 0) {
    const double t0 = stack_->loop().first_armed_time_s();
    log_.set_error_window(t0 + grounded_->inner_start_s(), t0 + grounded_->inner_end_s());
  }
}

void SimFlight::record_truth(double t) {
  if (!stack_->loop().arming().armed() || log_.rows().empty()) {
    p_over_since_ = r_over_since_ = -1;
    return;
  }
  const FlightLogRow& row = log_.rows().back();
  const auto& st = plant_->state();
  const Eigen::Vector3d sp(row.setpoint_position_m[0], row.setpoint_position_m[1], row.setpoint_position_m[2]);
  const Eigen::Quaterniond qs(row.setpoint_orientation_wxyz[0], row.setpoint_orientation_wxyz[1],
                              row.setpoint_orientation_wxyz[2], row.setpoint_orientation_wxyz[3]);
  const double ep = (sp - st.position_m).norm();
  const double er = qs.norm() > 0.5 ? qs.normalized().angularDistance(st.orientation) * 180.0 / M_PI : 0.0;
  if (!truth_armed_) first_armed_z_ = st.position_m.z();
  truth_armed_ = true;
  last_armed_t_ = t;
  last_armed_z_ = st.position_m.z();
  truth_max_p_ = std::max(truth_max_p_, ep);
  truth_max_r_deg_ = std::max(truth_max_r_deg_, er);
  const OutcomeThresholds th;
  if (ep > th.position_error_m) {
    if (p_over_since_ < 0) p_over_since_ = t;
    p_over_longest_ = std::max(p_over_longest_, t - p_over_since_);
  } else {
    p_over_since_ = -1;
  }
  if (er > th.orientation_error_deg) {
    if (r_over_since_ < 0) r_over_since_ = t;
    r_over_longest_ = std::max(r_over_longest_, t - r_over_since_);
  } else {
    r_over_since_ = -1;
  }
}

GroundTruth SimFlight::ground_truth(const OutcomeThresholds& th) const {
  GroundTruth g;
  g.ever_armed = truth_armed_;
  g.max_position_error_m = truth_max_p_;
  g.max_orientation_error_deg = truth_max_r_deg_;
  g.longest_position_excursion_s = p_over_longest_;
  g.longest_orientation_excursion_s = r_over_longest_;
  if (!truth_armed_) return g;
  // Where the motors stopped: the last armed tick, unless the flight ended armed (then the plant's state now).
  const bool still_armed = stack_->loop().arming().armed();
  g.motors_stopped_height_m = (still_armed ? plant_->state().position_m.z() : last_armed_z_) - first_armed_z_;
  if (const plant::GroundContact* gc = plant_->ground()) {
    bool airborne = false;
    for (int k = 0; k < gc->events(); ++k) {
      const plant::ContactEvent& e = gc->event(k);
      if (!e.touchdown) {
        airborne = true;
        continue;
      }
      if (!airborne) continue;
      const double v = -e.vertical_speed_m_s;
      g.max_touchdown_speed_m_s = std::max(g.max_touchdown_speed_m_s, v);
      if (e.t_s <= last_armed_t_ + 1.5 / o_.loop.rate_hz || still_armed)
        g.max_armed_touchdown_speed_m_s = std::max(g.max_armed_touchdown_speed_m_s, v);
    }
  }
  // Anything but a leg tip touching the ground while armed (a propeller or motor in the ground, the
  // drone on its back or side): a crash.
  if (const plant::GroundContact* gc = plant_->ground()) {
    const double armed_at = stack_->loop().first_armed_time_s();
    for (int k = 0; k < std::min(gc->frame_contacts(), plant::GroundContact::kMaxEvents); ++k) {
      const plant::FrameContactEvent& e = gc->frame_contact(k);
      if (e.t_s + 1e-9 < armed_at || !(e.t_s <= last_armed_t_ + 1.5 / o_.loop.rate_hz || still_armed)) continue;
      g.frame_contact_while_armed = true;
      g.frame_contact = fmt::format("{} {} at {:.3f} s", plant::to_string(e.part), e.index, e.t_s);
      break;
    }
  }
  g.crashed = g.max_armed_touchdown_speed_m_s > th.touchdown_speed_m_s || g.motors_stopped_height_m > th.cut_height_m ||
              g.frame_contact_while_armed;
  g.lost_control = p_over_longest_ > th.error_hold_s || r_over_longest_ > th.error_hold_s;
  return g;
}

FlightOutcome SimFlight::outcome() const {
  // The ground rule counts from the arming height as the rest height: only for a flight armed on the ground.
  OutcomeThresholds th = outcome_thresholds(airframe_.file);
  if (!o_.start_on_ground) th.ground.reset();
  FlightOutcome r = flight_outcome(log_, stack_->loop(), stack_->operator_logic(), th);
  const plant::GroundContact* g = plant_->ground();
  if (!g) return r;
  // Ground truth: lift-off = the last leg leaves the ground (after arming, staying up 0.2 s);
  // touchdown = a leg meets the ground again.
  r.takeoff_at_s.reset();
  r.touchdown_speed_m_s.reset();
  const double armed = stack_->loop().first_armed_time_s();
  bool airborne = false;
  for (int k = 0; k < g->events(); ++k) {
    const plant::ContactEvent& e = g->event(k);
    if (armed < 0 || e.t_s < armed) continue;
    if (!e.touchdown && !r.takeoff_at_s) {
      const bool stays = k + 1 >= g->events() || g->event(k + 1).t_s - e.t_s >= 0.2;
      if (stays) r.takeoff_at_s = e.t_s;
    }
    if (!e.touchdown && r.takeoff_at_s) airborne = true;
    if (e.touchdown && airborne) {
      const double v = -e.vertical_speed_m_s;
      if (!r.touchdown_speed_m_s || v > *r.touchdown_speed_m_s) r.touchdown_speed_m_s = v;
    }
  }
  // A contact counts as an impact while armed; one after the motors stopped is judged by the
  // height they stopped at (classify_outcome), as a drop from a few centimetres is harmless.
  double last_armed = -1;
  for (const auto& row : log_.rows())
    if (row.state == std::uint8_t(ArmState::Armed)) last_armed = row.t_s;
  r.impact_speed_m_s.reset();
  airborne = false;
  for (int k = 0; k < g->events(); ++k) {
    const plant::ContactEvent& e = g->event(k);
    if (armed < 0 || e.t_s < armed || !r.takeoff_at_s) continue;
    if (!e.touchdown && e.t_s >= *r.takeoff_at_s) airborne = true;
    if (e.touchdown && airborne && e.t_s <= last_armed + 1.5 / o_.loop.rate_hz) {
      const double v = -e.vertical_speed_m_s;
      if (!r.impact_speed_m_s || v > *r.impact_speed_m_s) r.impact_speed_m_s = v;
    }
  }
  const auto& st = plant_->state();
  r.landed = r.takeoff_at_s.has_value() && g->legs_in_contact() > 0 && st.velocity_m_s.norm() < 0.1 &&
             stack_->loop().arming().state() != ArmState::Armed;
  classify_outcome(r, log_, th);
  return r;
}

}  // namespace momav::simulation
