// The serial reader through a real pseudo-terminal pair (openpty): the real
// termios settings at both baud settings, SBUS frames written on the master
// side decoded from the port.
#include <gtest/gtest.h>

#include <pty.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "hardware/sbus_decoder.hpp"
#include "hardware/serial_port.hpp"
#include "io/errors.hpp"

using namespace momav::hw;

namespace {
struct Pty {
  int master = -1, slave = -1;
  std::string path;
  Pty() {
    char name[256];
    if (::openpty(&master, &slave, name, nullptr, nullptr) == 0) path = name;
  }
  ~Pty() {
    if (master >= 0) ::close(master);
    if (slave >= 0) ::close(slave);
  }
};

void read_frames(SerialPort& port, SbusDecoder& d, long want) {
  std::uint8_t buf[64];
  const auto t0 = std::chrono::steady_clock::now();
  while (d.frames() < want && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(3)) {
    const int n = port.read(buf, sizeof buf);
    ASSERT_GE(n, 0);
    if (n == 0) port.wait_readable(0.05);
    d.push(buf, std::size_t(n));
  }
}

void fly_frames(const SerialSettings& s, unsigned want_baud, char parity, int stop, bool custom) {
  Pty p;
  ASSERT_FALSE(p.path.empty()) << "openpty failed";
  SerialPort port(p.path, s);
  const SerialStatus st = port.status();
  EXPECT_EQ(st.baud_out, want_baud);
  EXPECT_EQ(st.baud_in, want_baud);
  EXPECT_EQ(st.custom_rate, custom);
  // What the port asks for; a pty's driver then drops parity (pty.c forces CS8, no PARENB).
  const SerialStatus req = requested_serial_status(s);
  EXPECT_EQ(req.parity, parity);
  EXPECT_EQ(req.stop_bits, stop);
  EXPECT_EQ(req.data_bits, 8);
  EXPECT_TRUE(req.raw);
  EXPECT_FALSE(req.flow_control);
  EXPECT_EQ(st.parity, 'N');
  EXPECT_EQ(st.stop_bits, stop);
  EXPECT_EQ(st.data_bits, 8);
  EXPECT_TRUE(st.raw);
  EXPECT_FALSE(st.flow_control);
  EXPECT_EQ(st.vmin, 0);
  EXPECT_EQ(st.vtime, 2);  // 0.2 s read time-out

  // Non-blocking: nothing waiting, read returns 0 at once.
  std::uint8_t buf[8];
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(port.read(buf, sizeof buf), 0);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 0.1);

  // Frames with every byte value that a line discipline could mangle (0x00, 0x0A, 0x0D, 0x11, 0x13, 0x7F, 0xFF).
  SbusFrame f;
  for (int c = 0; c < 16; ++c) f.channels[c] = std::uint16_t((c * 0x0A0D + 0x1113) & 0x7FF);
  f.failsafe = true;
  SbusBytes b = encode_sbus_frame(f);
  b[5] = 0x0A;  // make sure raw mode matters
  SbusFrame sent;
  ASSERT_TRUE(decode_sbus_frame(b.data(), sent));
  const std::uint8_t junk[] = {0x0D, 0x0A, 0x03, 0x11, 0x13, 0x7F};
  ASSERT_EQ(::write(p.master, junk, sizeof junk), ssize_t(sizeof junk));
  for (int k = 0; k < 3; ++k) {
    ASSERT_EQ(::write(p.master, b.data(), 10), 10);  // split across writes
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ASSERT_EQ(::write(p.master, b.data() + 10, 15), 15);
  }
  SbusDecoder d;
  read_frames(port, d, 3);
  EXPECT_EQ(d.frames(), 3);
  EXPECT_EQ(d.last_frame(), sent);
  EXPECT_EQ(d.discarded_bytes(), long(sizeof junk));
}
}  // namespace

TEST(SerialPort, UsbPassthrough115200_8N1OverAPseudoTerminal) {
  fly_frames(SerialSettings::usb_passthrough(), 115200, 'N', 1, false);
}

TEST(SerialPort, DirectSbus100000_8E2OverAPseudoTerminal) {
  fly_frames(SerialSettings::sbus_direct(), 100000, 'E', 2, true);
}

TEST(SerialPort, NotATtyOrMissingIsInputError) {
  try {
    SerialPort p("/dev/null", SerialSettings::usb_passthrough());
    FAIL();
  } catch (const momav::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/null"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not a serial port"), std::string::npos);
  }
  EXPECT_THROW(SerialPort("/nonexistent/ttyUSB9", SerialSettings::usb_passthrough()), momav::InputError);
}
