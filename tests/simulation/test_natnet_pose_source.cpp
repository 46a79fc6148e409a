// The flight loop flying the simulated drone with its pose coming over UDP
// loopback as real NatNet 4.1 frames (what the drone does with Motive), then
// the stream stopping: stale-pose failsafe.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "flight/pose_input/natnet_pose_source.hpp"
#include "flight/allocation/pinv_allocator.hpp"
#include "flight/flight_loop.hpp"
#include "flight/pose_input/udp_socket.hpp"
#include "hardware/momav_link.hpp"
#include "plant/momav_plant.hpp"
#include "test_support.hpp"

using namespace momav;
using namespace momav::core;
using namespace momav::flight;

TEST(NatNetPoseSource, FlightLoopFliesOnLoopbackMocapAndCutsWhenItStops) {
  const std::string af_path = test::geometry("momav");
  const Airframe af = load_airframe(af_path);
  const hw::HardwareConfig hwc = hw::load_hardware_config(test::repo_dir() + "/configs/hardware/momav.yaml");
  const AllocatorSettings settings = load_allocator_settings(af_path);
  plant::PlantOptions po;
  po.initial.position_m = {0, 0, 1};
  {
    PinvAllocator pinv(af, settings);
    AllocatorInput in;
    in.force_world_N = {0, 0, *af.mass_kg * af.gravity_m_s2};
    const auto& out = pinv.allocate(in);
    for (int i = 0; i < 6; ++i) po.initial_arm_angle_rad[i] = out.arm_angle_rad[i];
  }
  plant::MomavPlant plant(af, hwc, po);
  hw::MomavLink link(plant.bus(), hwc);
  auto alloc = make_allocator(AllocatorKind::Sqp, af, settings);
  PoseController pid(load_pose_controller_gains(af_path), *af.mass_kg, af.gravity_m_s2);
  NatNetOptions no;
  no.bind_ip = "127.0.0.1";
  no.port = 0;
  no.multicast_group = "";
  no.version = {4, 1};
  no.rigid_body_id = 5;
  NatNetPoseSource mocap(no);
  UdpSender motive("127.0.0.1", mocap.port());
  SetpointTrajectoryOptions to;
  to.rest_s = 10;
  to.origin_m = {0, 0, 1};
  TrajectorySetpoints sp{SetpointTrajectory(TrajectoryKind::Hold, to)};
  FlightLog log;
  log.reserve(1000);
  FlightLoopOptions lo;
  lo.auto_arm = true;
  FlightLoop loop(af, *alloc, pid, link, mocap, sp, log, lo);

  std::vector<std::uint8_t> buf(natnet::kMaxPacket);
  auto send_frame = [&](int n) {
    natnet::Frame f;
    f.frame_number = n;
    f.rigid_body_count = 1;
    const auto& s = plant.state();
    const Eigen::Quaterniond& q = s.orientation;
    f.rigid_bodies[0] = {5, float(s.position_m.x()), float(s.position_m.y()), float(s.position_m.z()),
                         float(q.x()), float(q.y()), float(q.z()), float(q.w()), 0.0002f, true};
    motive.send(buf.data(), natnet::encode_frame(f, no.version, buf.data(), int(buf.size())));
  };
  ASSERT_TRUE(loop.start(0.0));
  const int stop_at = 375;  // 1.5 s of frames at 250 Hz, then Motive goes quiet
  int k = 0;
  for (; k < 600; ++k) {
    if (k < stop_at) send_frame(k);
    // Loopback delivery is asynchronous: give the kernel a moment, as a real frame would arrive mid-period.
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    if (!loop.tick(plant.time_s())) break;
    plant.advance(0.004);
  }
  EXPECT_EQ(loop.fault(), Fault::StalePose);
  // While the frames came, the drone held its position.
  double worst = 0;
  for (const auto& r : log.rows())
    if (r.state == std::uint8_t(ArmState::Armed) && r.t_s > 0.2) worst = std::max(worst, double(r.position_error_mm));
  EXPECT_LT(worst, 30.0);
  // The fault came about 100 ms after the last frame.
  double t_fault = -1;
  for (const auto& r : log.rows())
    if (t_fault < 0 && r.state == std::uint8_t(ArmState::Faulted)) t_fault = r.t_s;
  EXPECT_GT(t_fault, (stop_at - 1) * 0.004 + 0.1 - 1e-9);
  EXPECT_LT(t_fault, (stop_at - 1) * 0.004 + 0.1 + 0.02);
  std::uint8_t wire[64];
  ASSERT_EQ(plant.bus().last_write(0x09, wire), 24);
  for (int b = 0; b < 24; ++b) EXPECT_EQ(wire[b], 0);
}
