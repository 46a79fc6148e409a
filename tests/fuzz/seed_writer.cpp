// Writes the encoder-made seeds of tests/fuzz/corpus (docs/reliability.md):
// natnet_frame, pose_datagram, sbus_stream, telemetry_datagram.
//   cmake --build build-fuzz --target fuzz_seed_writer && build-fuzz/tests/fuzz/fuzz_seed_writer tests/fuzz/corpus
#include <cstdio>
#include <string>
#include "flight/pose_input/natnet_frame.hpp"
#include "flight/pose_input/udp_pose_source.hpp"
#include "flight/telemetry/telemetry_codec.hpp"
#include "hardware/sbus_decoder.hpp"
using namespace momav;
using namespace momav::flight;
static void dump(const std::string& p, const std::uint8_t* d, int n) { FILE* f = std::fopen(p.c_str(), "wb"); std::fwrite(d, 1, n, f); std::fclose(f); }
int main(int, char** argv) {
  std::string dir = argv[1];
  natnet::Version vs[3] = {{3, 0}, {4, 0}, {4, 1}};
  static std::uint8_t buf[1 + natnet::kMaxPacket];
  for (int k = 0; k < 3; ++k) {
    for (int nrb : {0, 1, 3}) {
      natnet::Frame f;
      f.frame_number = 1000 + nrb;
      f.rigid_body_count = nrb;
      for (int i = 0; i < nrb; ++i) { auto& b = f.rigid_bodies[i]; b.id = i + 1; b.x = 0.1f * i; b.y = 1.2f; b.z = -0.3f; b.qx = 0; b.qy = 0.7071f; b.qz = 0; b.qw = 0.7071f; b.tracking_valid = i != 2; }
      f.timestamp_s = 12.5;
      f.marker_sets = nrb == 3 ? 2 : 1; f.markers_per_set = nrb; f.labeled_markers = nrb;
      buf[0] = std::uint8_t(k);
      int n = natnet::encode_frame(f, vs[k], buf + 1, natnet::kMaxPacket);
      dump(dir + "/natnet_frame/v" + std::to_string(vs[k].major) + std::to_string(vs[k].minor) + "_rb" + std::to_string(nrb), buf, n + 1);
    }
  }
  PoseSample s; s.position_m = {0.5, -1.0, 1.2}; s.orientation = Eigen::Quaterniond(0.9238795, 0, 0, 0.3826834); s.sequence = 42;
  auto d = encode_pose_datagram(s, 3.25);
  dump(dir + "/pose_datagram/pose_seq42", d.data(), int(d.size()));
  s = PoseSample{}; auto e = encode_pose_datagram(s, 0);
  dump(dir + "/pose_datagram/pose_identity", e.data(), int(e.size()));
  // sbus_stream: byte 0 picks the chunk sizes, then the stream.
  hw::SbusFrame sf; for (int i = 0; i < hw::kSbusChannels; ++i) sf.channels[std::size_t(i)] = std::uint16_t(175 + 100 * i);
  std::string st(1, '\x07');
  const auto f1 = hw::encode_sbus_frame(sf); st.append(f1.begin(), f1.end());
  st += "\x0f\x12\x0f";  // garbage with headers inside
  sf.frame_lost = true; sf.ch17 = true; const auto f2 = hw::encode_sbus_frame(sf); st.append(f2.begin(), f2.end());
  sf.failsafe = true; sf.channels.fill(2047); const auto f3 = hw::encode_sbus_frame(sf); st.append(f3.begin(), f3.end());
  dump(dir + "/sbus_stream/three_frames_garbage", reinterpret_cast<const std::uint8_t*>(st.data()), int(st.size()));
  std::string one(1, '\0'); one.append(f1.begin(), f1.end());
  dump(dir + "/sbus_stream/one_frame", reinterpret_cast<const std::uint8_t*>(one.data()), int(one.size()));
  // telemetry_datagram: an idle frame and an armed one with an event.
  static std::uint8_t tb[kTelemetryMaxBytes];
  TelemetryFrame tf; tf.sequence = 1;
  std::size_t tn = encode_telemetry(tf, tb, sizeof tb);
  dump(dir + "/telemetry_datagram/idle", tb, int(tn));
  tf.sequence = 812; tf.t_s = 11.36; tf.arm_state = 1; tf.radio_link = 1; tf.iterations = 4; tf.arm_count = 6;
  tf.position_m = {0.1f, -0.2f, 1.0f}; tf.orientation_wxyz = {1, 0, 0, 0}; tf.throttle.fill(0.42f); tf.voltage_V = 22.9f;
  tf.event_count = 2; std::snprintf(tf.last_event.data(), tf.last_event.size(), "armed by the remote");
  tn = encode_telemetry(tf, tb, sizeof tb);
  dump(dir + "/telemetry_datagram/armed_event", tb, int(tn));
}
