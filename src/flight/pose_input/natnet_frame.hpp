#pragma once
// OptiTrack NatNet frame-of-data packets (message id 7, NAT_FRAMEOFDATA), the
// layout published with the NatNet SDK's PacketClient sample, for NatNet
// 3.x and 4.x. 4.1 and later put a byte count after each section's count and
// add an "assets" section. Parsing is bounds-checked and allocation-free;
// the encoder writes complete frames (used by the loopback sender in tests
// and by `momav fly --natnet-replay`-style tools).
#include <array>
#include <cstdint>

namespace momav::flight::natnet {

constexpr std::uint16_t kFrameOfData = 7;
constexpr int kMaxRigidBodies = 32;
constexpr int kMaxPacket = 65503;

struct Version {
  int major = 4, minor = 1;
  bool has_section_sizes() const { return major > 4 || (major == 4 && minor >= 1); }
};

struct RigidBody {
  std::int32_t id = 0;
  float x = 0, y = 0, z = 0;               // metres, Motive's frame
  float qx = 0, qy = 0, qz = 0, qw = 1;
  float mean_error = 0;
  bool tracking_valid = true;
};

struct Frame {
  std::int32_t frame_number = 0;
  int rigid_body_count = 0;
  std::array<RigidBody, kMaxRigidBodies> rigid_bodies{};
  double timestamp_s = 0;
  std::uint64_t mid_exposure_ticks = 0, received_ticks = 0, transmit_ticks = 0;
  // Extra content the encoder puts in (and the parser skips) so frames look like Motive's.
  int marker_sets = 1, markers_per_set = 4, labeled_markers = 4;
};

// Returns nullptr on success, else a static description of what was wrong
// ("truncated", "not a frame of data", "too many rigid bodies", ...).
const char* parse_frame(const std::uint8_t* data, int len, Version v, Frame& out);
// Encodes a frame; returns its length in bytes, or -1 if it does not fit.
int encode_frame(const Frame& f, Version v, std::uint8_t* out, int capacity);

}  // namespace momav::flight::natnet
