#include "flight/pose_input/udp_pose_source.hpp"

#include <cmath>
#include <cstring>

namespace momav::flight {
namespace {
template <class T>
void put(std::uint8_t*& p, T v) {
  std::memcpy(p, &v, sizeof v);
  p += sizeof v;
}
template <class T>
T get(const std::uint8_t*& p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  p += sizeof v;
  return v;
}
}  // namespace

PoseDatagram encode_pose_datagram(const PoseSample& s, double t) {
  PoseDatagram d{};
  std::uint8_t* p = d.data();
  std::memcpy(p, "MPOS", 4);
  p += 4;
  put<std::uint32_t>(p, std::uint32_t(s.sequence));
  put<double>(p, t);
  for (int k = 0; k < 3; ++k) put<float>(p, float(s.position_m[k]));
  put<float>(p, float(s.orientation.w()));
  put<float>(p, float(s.orientation.x()));
  put<float>(p, float(s.orientation.y()));
  put<float>(p, float(s.orientation.z()));
  return d;
}

bool decode_pose_datagram(const std::uint8_t* data, int n, PoseSample& out) {
  if (n != kPoseDatagramBytes || std::memcmp(data, "MPOS", 4) != 0) return false;
  const std::uint8_t* p = data + 4;
  const auto seq = get<std::uint32_t>(p);
  get<double>(p);
  float v[7];
  for (float& x : v) {
    x = get<float>(p);
    if (!std::isfinite(x)) return false;
  }
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (q.norm() < 0.5 || q.norm() > 1.5) return false;
  out.sequence = seq;
  out.position_m = {v[0], v[1], v[2]};
  out.orientation = q.normalized();
  return true;
}

UdpPoseSource::UdpPoseSource(const std::string& bind_ip, int port) : rx_("udp pose", bind_ip, port) {}

bool UdpPoseSource::poll(PoseSample& out) {
  bool got = false;
  for (;;) {
    const int n = rx_.receive(buf_.data(), int(buf_.size()));
    if (n < 0) break;
    if (decode_pose_datagram(buf_.data(), n, out))
      got = true;
    else
      ++bad_;
  }
  return got;
}

}  // namespace momav::flight
