#include "flight/pose_input/natnet_frame.hpp"

#include <cstring>

namespace momav::flight::natnet {
namespace {

class Reader {
 public:
  Reader(const std::uint8_t* p, int n) : p_(p), end_(p + n) {}
  bool ok() const { return ok_; }
  template <class T>
  T get() {
    T v{};
    if (end_ - p_ < int(sizeof(T))) {
      ok_ = false;
      p_ = end_;
      return v;
    }
    std::memcpy(&v, p_, sizeof(T));  // NatNet is little-endian, as is every host we build for
    p_ += sizeof(T);
    return v;
  }
  void skip(long n) {
    if (n < 0 || end_ - p_ < n) {
      ok_ = false;
      p_ = end_;
    } else {
      p_ += n;
    }
  }
  void skip_string() {
    const void* z = std::memchr(p_, 0, std::size_t(end_ - p_));
    if (!z) {
      ok_ = false;
      p_ = end_;
    } else {
      p_ = static_cast<const std::uint8_t*>(z) + 1;
    }
  }
  // A count of items; negative or absurd counts are errors.
  int count(int max = 1 << 20) {
    const std::int32_t n = get<std::int32_t>();
    if (n < 0 || n > max) ok_ = false;
    return ok_ ? n : 0;
  }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
  bool ok_ = true;
};

class Writer {
 public:
  Writer(std::uint8_t* p, int cap) : p_(p), begin_(p), end_(p + cap) {}
  template <class T>
  void put(T v) {
    if (end_ - p_ < int(sizeof(T))) {
      ok_ = false;
      return;
    }
    std::memcpy(p_, &v, sizeof(T));
    p_ += sizeof(T);
  }
  void put_string(const char* s) {
    const int n = int(std::strlen(s)) + 1;
    if (end_ - p_ < n) {
      ok_ = false;
      return;
    }
    std::memcpy(p_, s, std::size_t(n));
    p_ += n;
  }
  std::uint8_t* here() { return p_; }
  int size() const { return int(p_ - begin_); }
  bool ok() const { return ok_; }

 private:
  std::uint8_t* p_;
  std::uint8_t* begin_;
  std::uint8_t* end_;
  bool ok_ = true;
};

// In 4.1+, a section's count is followed by its size in bytes.
struct SizeSlot {
  std::uint8_t* at = nullptr;
  int start = 0;
};
SizeSlot open_section(Writer& w, Version v) {
  SizeSlot s;
  if (v.has_section_sizes()) {
    s.at = w.here();
    w.put<std::int32_t>(0);
    s.start = w.size();
  }
  return s;
}
void close_section(Writer& w, const SizeSlot& s) {
  if (!s.at || !w.ok()) return;
  const std::int32_t n = w.size() - s.start;
  std::memcpy(s.at, &n, 4);
}

}  // namespace

const char* parse_frame(const std::uint8_t* data, int len, Version v, Frame& out) {
  if (v.major < 3) return "NatNet versions before 3.0 are not supported";
  Reader r(data, len);
  const auto id = r.get<std::uint16_t>();
  const auto nbytes = r.get<std::uint16_t>();
  if (!r.ok()) return "truncated header";
  if (id != kFrameOfData) return "not a frame of data";
  if (int(nbytes) + 4 > len) return "truncated (shorter than its byte count)";
  Reader p(data + 4, nbytes);
  out.frame_number = p.get<std::int32_t>();
  auto section_size = [&] {
    if (v.has_section_sizes()) p.get<std::int32_t>();
  };
  // marker sets
  const int nsets = p.count(10000);
  section_size();
  for (int i = 0; i < nsets && p.ok(); ++i) {
    p.skip_string();
    p.skip(12L * p.count());
  }
  // legacy "other" markers
  const int nother = p.count();
  section_size();
  p.skip(12L * nother);
  // rigid bodies
  const int nrb = p.count(100000);
  section_size();
  if (!p.ok()) return "truncated before the rigid bodies";
  if (nrb > kMaxRigidBodies) return "too many rigid bodies";
  out.rigid_body_count = nrb;
  for (int i = 0; i < nrb; ++i) {
    RigidBody& b = out.rigid_bodies[i];
    b.id = p.get<std::int32_t>();
    b.x = p.get<float>();
    b.y = p.get<float>();
    b.z = p.get<float>();
    b.qx = p.get<float>();
    b.qy = p.get<float>();
    b.qz = p.get<float>();
    b.qw = p.get<float>();
    b.mean_error = p.get<float>();
    b.tracking_valid = (p.get<std::int16_t>() & 0x01) != 0;
  }
  if (!p.ok()) return "truncated inside the rigid bodies";
  // skeletons
  const int nskel = p.count(10000);
  section_size();
  for (int i = 0; i < nskel && p.ok(); ++i) {
    p.skip(4);
    p.skip(38L * p.count());
  }
  // assets (4.1+): count, size, then opaque data
  if (v.has_section_sizes()) {
    p.count();
    p.skip(p.get<std::int32_t>());
  }
  // labeled markers: id, x, y, z, size, params(short), residual
  const int nlab = p.count();
  section_size();
  p.skip(26L * nlab);
  // force plates and devices: id, channels, per channel frames of floats
  for (int kind = 0; kind < 2 && p.ok(); ++kind) {
    const int n = p.count(10000);
    section_size();
    for (int i = 0; i < n && p.ok(); ++i) {
      p.skip(4);
      const int nch = p.count(10000);
      for (int c = 0; c < nch && p.ok(); ++c) p.skip(4L * p.count());
    }
  }
  p.skip(8);  // timecode, timecode sub
  out.timestamp_s = p.get<double>();
  out.mid_exposure_ticks = p.get<std::uint64_t>();
  out.received_ticks = p.get<std::uint64_t>();
  out.transmit_ticks = p.get<std::uint64_t>();
  p.get<std::int16_t>();  // frame params
  p.get<std::int32_t>();  // end-of-data tag
  if (!p.ok()) return "truncated after the rigid bodies";
  return nullptr;
}

int encode_frame(const Frame& f, Version v, std::uint8_t* out, int cap) {
  Writer w(out, cap);
  w.put<std::uint16_t>(kFrameOfData);
  w.put<std::uint16_t>(0);  // byte count, filled in below
  w.put<std::int32_t>(f.frame_number);
  // marker sets (named, with marker positions)
  w.put<std::int32_t>(f.marker_sets);
  SizeSlot s = open_section(w, v);
  for (int i = 0; i < f.marker_sets; ++i) {
    w.put_string(i == 0 ? "momav" : "all");
    w.put<std::int32_t>(f.markers_per_set);
    for (int m = 0; m < f.markers_per_set; ++m)
      for (int k = 0; k < 3; ++k) w.put<float>(0.1f * float(m + k));
  }
  close_section(w, s);
  w.put<std::int32_t>(0);  // other markers
  close_section(w, open_section(w, v));
  w.put<std::int32_t>(f.rigid_body_count);
  s = open_section(w, v);
  for (int i = 0; i < f.rigid_body_count; ++i) {
    const RigidBody& b = f.rigid_bodies[i];
    w.put<std::int32_t>(b.id);
    for (float x : {b.x, b.y, b.z, b.qx, b.qy, b.qz, b.qw, b.mean_error}) w.put<float>(x);
    w.put<std::int16_t>(b.tracking_valid ? 1 : 0);
  }
  close_section(w, s);
  w.put<std::int32_t>(0);  // skeletons
  close_section(w, open_section(w, v));
  if (v.has_section_sizes()) {
    w.put<std::int32_t>(0);  // assets
    w.put<std::int32_t>(0);
  }
  w.put<std::int32_t>(f.labeled_markers);
  s = open_section(w, v);
  for (int i = 0; i < f.labeled_markers; ++i) {
    w.put<std::int32_t>(i + 1);
    for (float x : {0.01f * float(i), 0.02f, 0.03f, 0.014f}) w.put<float>(x);
    w.put<std::int16_t>(0x04);
    w.put<float>(0.0002f);
  }
  close_section(w, s);
  w.put<std::int32_t>(0);  // force plates
  close_section(w, open_section(w, v));
  w.put<std::int32_t>(0);  // devices
  close_section(w, open_section(w, v));
  w.put<std::uint32_t>(0);  // timecode
  w.put<std::uint32_t>(0);  // timecode sub
  w.put<double>(f.timestamp_s);
  w.put<std::uint64_t>(f.mid_exposure_ticks);
  w.put<std::uint64_t>(f.received_ticks);
  w.put<std::uint64_t>(f.transmit_ticks);
  w.put<std::int16_t>(0);   // params
  w.put<std::int32_t>(0);   // end of data tag
  if (!w.ok() || w.size() - 4 > 0xffff) return -1;
  const std::uint16_t n = std::uint16_t(w.size() - 4);
  std::memcpy(out + 2, &n, 2);
  return w.size();
}

}  // namespace momav::flight::natnet
