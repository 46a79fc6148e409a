#pragma once
// A whole flight in simulation: the flight loop driving the simulated bus of
// a MomavPlant, the pose taken from the model. `fast` runs it as fast as the
// machine can (same fixed step); otherwise ticks are paced to real time.
// Tests reach in between ticks (on_tick) to inject faults.
#include <array>
#include <functional>
#include <random>
#include <memory>
#include <string>

#include "flight/fault_injection.hpp"
#include "flight/flight_loop.hpp"
#include "hardware/hardware_config.hpp"
#include "sim/momav_plant.hpp"

namespace momav {

// Motion-capture imperfections for simulated flights (default: none).
struct SimPoseOptions {
  int latency_ticks = 0;         // the pose handed to the loop is this many ticks old
  double noise_position_m = 0;   // Gaussian sigma per axis
  double noise_angle_rad = 0;    // Gaussian sigma of a small rotation per axis
  unsigned seed = 1;
};

// The model's pose as a pose source; can be frozen (stops delivering) to test
// the stale-pose failsafe. No allocation after construction.
class SimPoseSource final : public PoseSource {
 public:
  static constexpr int kMaxLatencyTicks = 64;
  SimPoseSource(const sim::MomavPlant& plant, SimPoseOptions o = {});
  bool poll(PoseSample& out) override;
  const char* name() const override { return "sim"; }
  bool frozen = false;

 private:
  const sim::MomavPlant& plant_;
  SimPoseOptions o_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::array<PoseSample, kMaxLatencyTicks + 1> delay_{};
  int head_ = 0, filled_ = 0;
  std::uint64_t seq_ = 0;
};

struct SimFlightOptions {
  std::string airframe = "momav";                   // geometries/ name or path
  std::string hardware = "configs/hardware/momav.yaml";
  AllocatorKind allocator = AllocatorKind::Sqp;
  FlightLoopOptions loop;
  sim::PlantOptions plant;
  SimPoseOptions pose;
  bool fast = true;
  double max_duration_s = 0;  // 0: the trajectory's duration + 1 s
  std::vector<InjectedFailure> inject;  // failures injected into the plant at their times
};

class SimFlight {
 public:
  // `setpoints` must outlive the SimFlight.
  SimFlight(const SimFlightOptions& options, const SetpointSource& setpoints);
  ~SimFlight();
  // Runs until the loop ends (trajectory complete, fault, signal) or the
  // time limit; on_tick(t) is called before every tick.
  void run(const std::function<void(double t_s)>& on_tick = {});

  sim::MomavPlant& plant() { return *plant_; }
  SimPoseSource& pose_source() { return *pose_; }
  FlightLoop& loop() { return *loop_; }
  FlightLog& log() { return log_; }
  const Airframe& airframe() const { return airframe_; }
  Allocator& allocator() { return *alloc_; }
  long ticks() const { return ticks_; }
  const std::vector<InjectedFailure>& injected() const { return o_.inject; }

 private:
  SimFlightOptions o_;
  Airframe airframe_;
  hw::HardwareConfig hw_;
  const SetpointSource& sp_;
  std::unique_ptr<sim::MomavPlant> plant_;
  std::unique_ptr<hw::MomavLink> link_;
  std::unique_ptr<Allocator> alloc_;
  std::unique_ptr<PoseController> pid_;
  std::unique_ptr<SimPoseSource> pose_;
  FlightLog log_;
  std::unique_ptr<FlightLoop> loop_;
  long ticks_ = 0;
};

}  // namespace momav
