#include "hardware/sbus_decoder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace momav::hw {

SbusBytes encode_sbus_frame(const SbusFrame& f) {
  SbusBytes b{};
  b[0] = kSbusHeader;
  // Channel c is bits c*11 .. c*11+10 of bytes 1..22, least significant bit
  // first: shifted through an accumulator a byte at a time (the same bits as
  // one bit at a time, with far fewer operations).
  std::uint32_t acc = 0;
  int bits = 0, byte = 1;
  for (int c = 0; c < kSbusChannels; ++c) {
    acc |= std::uint32_t(f.channels[c] & 0x7FFu) << bits;
    bits += 11;
    for (; bits >= 8; bits -= 8, acc >>= 8) b[byte++] = std::uint8_t(acc & 0xFFu);
  }
  b[23] = std::uint8_t((f.ch17 ? 1 : 0) | (f.ch18 ? 2 : 0) | (f.frame_lost ? 4 : 0) | (f.failsafe ? 8 : 0));
  b[24] = kSbusFooter;
  return b;
}

bool decode_sbus_frame(const std::uint8_t* b, SbusFrame& out) {
  if (b[0] != kSbusHeader || b[24] != kSbusFooter) return false;
  std::uint32_t acc = 0;  // bit layout: encode_sbus_frame
  int bits = 0, byte = 1;
  for (int c = 0; c < kSbusChannels; ++c) {
    for (; bits < 11; bits += 8) acc |= std::uint32_t(b[byte++]) << bits;
    out.channels[c] = std::uint16_t(acc & 0x7FFu);
    acc >>= 11;
    bits -= 11;
  }
  out.ch17 = b[23] & 1;
  out.ch18 = b[23] & 2;
  out.frame_lost = b[23] & 4;
  out.failsafe = b[23] & 8;
  return true;
}

double normalise_sbus(std::uint16_t raw, double lo, double hi) {
  const double x = (double(raw) - lo) / (hi - lo);
  if (!(x > 0)) return 0.0;
  return std::min(1.0, x);
}

void SbusDecoder::resync() {
  // Drop the candidate's header and everything up to the next 0x0F in it.
  int k = 1;
  while (k < len_ && buf_[k] != kSbusHeader) ++k;
  discarded_ += k;
  std::copy(buf_.begin() + k, buf_.begin() + len_, buf_.begin());
  len_ -= k;
}

int SbusDecoder::push(const std::uint8_t* data, std::size_t n) {
  int done = 0;
  std::size_t i = 0;
  while (i < n) {
    if (len_ == 0) {  // between frames: skip to the next header byte
      const void* h = std::memchr(data + i, kSbusHeader, n - i);
      const std::size_t at = h ? std::size_t(static_cast<const std::uint8_t*>(h) - data) : n;
      discarded_ += long(at - i);
      i = at;
      if (i == n) break;
    }
    // Up to a whole candidate frame at once (the same as byte by byte: nothing
    // is decided before 25 bytes are in).
    const std::size_t take = std::min(n - i, std::size_t(kSbusFrameBytes - len_));
    std::memcpy(buf_.data() + len_, data + i, take);
    len_ += int(take);
    i += take;
    while (len_ == kSbusFrameBytes) {
      SbusFrame f;
      if (decode_sbus_frame(buf_.data(), f)) {
        last_ = f;
        ++frames_;
        ++done;
        len_ = 0;
        if (cb_) cb_(f, user_);
      } else {
        resync();
      }
    }
  }
  return done;
}

}  // namespace momav::hw
