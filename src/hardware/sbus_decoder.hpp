#pragma once
// SBUS frames (../shared/reference/operator-interface.md): 25 bytes,
// header 0x0F, 22 bytes holding 16 channels of 11 bits (least significant bit
// first, channel 0 from bit 0 of byte 1), a flags byte (bit 0 digital channel
// 17, bit 1 channel 18, bit 2 frame lost, bit 3 failsafe active), footer 0x00.
//
// SbusDecoder takes the byte stream as it comes off a serial port (frames may
// be split over reads, garbage may sit between them) and hands out each
// complete frame: a candidate starts at a 0x0F header and is accepted when its
// 25th byte is the 0x00 footer; otherwise the decoder slides to the next 0x0F
// inside the candidate (resynchronisation). No allocation.
#include <array>
#include <cstddef>
#include <cstdint>

namespace momav::hw {

constexpr int kSbusFrameBytes = 25;
constexpr int kSbusChannels = 16;
constexpr std::uint8_t kSbusHeader = 0x0F;
constexpr std::uint8_t kSbusFooter = 0x00;
constexpr int kSbusRawMax = 2047;  // 11 bits

struct SbusFrame {
  std::array<std::uint16_t, kSbusChannels> channels{};  // raw 11-bit values
  bool ch17 = false, ch18 = false;                      // the two digital channels
  bool frame_lost = false;                              // receiver missed a frame (values held)
  bool failsafe = false;                                // receiver in failsafe (transmitter gone)
  bool operator==(const SbusFrame& o) const {
    return channels == o.channels && ch17 == o.ch17 && ch18 == o.ch18 && frame_lost == o.frame_lost &&
           failsafe == o.failsafe;
  }
};

using SbusBytes = std::array<std::uint8_t, kSbusFrameBytes>;

// Byte-exact frame for the given values (raw values above 2047 are masked to 11 bits).
SbusBytes encode_sbus_frame(const SbusFrame& f);
// Decodes one 25-byte frame; false when header or footer is wrong.
bool decode_sbus_frame(const std::uint8_t* bytes25, SbusFrame& out);

// Raw channel value to [0, 1]: (raw - raw_min) / (raw_max - raw_min), clamped
// (reference: (raw - 175) / (2000 - 2 * 175)).
double normalise_sbus(std::uint16_t raw, double raw_min = 175.0, double raw_max = 1825.0);

class SbusDecoder {
 public:
  // Feeds n bytes; returns how many complete frames they finished. The newest
  // one is in last_frame(); on_frame (if set) is called for each, in order.
  int push(const std::uint8_t* data, std::size_t n);
  const SbusFrame& last_frame() const { return last_; }
  long frames() const { return frames_; }
  long discarded_bytes() const { return discarded_; }  // bytes that were not part of a valid frame
  void reset() { len_ = 0; }

  using Callback = void (*)(const SbusFrame& f, void* user);
  void set_callback(Callback cb, void* user) {
    cb_ = cb;
    user_ = user;
  }

 private:
  void resync();
  SbusBytes buf_{};
  int len_ = 0;
  SbusFrame last_;
  long frames_ = 0, discarded_ = 0;
  Callback cb_ = nullptr;
  void* user_ = nullptr;
};

}  // namespace momav::hw
