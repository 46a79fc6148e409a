// Writes the encoder-made seeds of tests/fuzz/corpus (docs/reliability.md):
//   cmake --build build-fuzz --target fuzz_seed_writer && build-fuzz/tests/fuzz/fuzz_seed_writer tests/fuzz/corpus
#include <cstdio>
#include <string>
#include "flight/natnet_frame.hpp"
#include "flight/udp_pose_source.hpp"
using namespace momav;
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
}
