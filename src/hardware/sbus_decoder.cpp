#include "hardware/sbus_decoder.hpp"

#include <algorithm>
#include <cmath>

namespace momav::hw {

SbusBytes encode_sbus_frame(const SbusFrame& f) {
  SbusBytes b{};
  b[0] = kSbusHeader;
  for (int c = 0; c < kSbusChannels; ++c) {
    const unsigned v = f.channels[c] & 0x7FFu;
    for (int k = 0; k < 11; ++k) {
      const int bit = c * 11 + k;
      if (v & (1u << k)) b[1 + bit / 8] |= std::uint8_t(1u << (bit % 8));
    }
  }
  b[23] = std::uint8_t((f.ch17 ? 1 : 0) | (f.ch18 ? 2 : 0) | (f.frame_lost ? 4 : 0) | (f.failsafe ? 8 : 0));
  b[24] = kSbusFooter;
  return b;
}

bool decode_sbus_frame(const std::uint8_t* b, SbusFrame& out) {
  if (b[0] != kSbusHeader || b[24] != kSbusFooter) return false;
  for (int c = 0; c < kSbusChannels; ++c) {
    unsigned v = 0;
    for (int k = 0; k < 11; ++k) {
      const int bit = c * 11 + k;
      if (b[1 + bit / 8] & (1u << (bit % 8))) v |= 1u << k;
    }
    out.channels[c] = std::uint16_t(v);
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
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t byte = data[i];
    if (len_ == 0 && byte != kSbusHeader) {
      ++discarded_;
      continue;
    }
    buf_[len_++] = byte;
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
