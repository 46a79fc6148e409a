#include "hardware/serial_port.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include "io/errors.hpp"

namespace momav::hw {
namespace {

speed_t standard_speed(int baud) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 500000: return B500000;
    case 921600: return B921600;
    case 1000000: return B1000000;
    default: return 0;
  }
}

}  // namespace

namespace {

SerialStatus status_from(const termios& t) {
  SerialStatus s;
  s.parity = (t.c_cflag & PARENB) ? ((t.c_cflag & PARODD) ? 'O' : 'E') : 'N';
  s.stop_bits = (t.c_cflag & CSTOPB) ? 2 : 1;
  switch (t.c_cflag & CSIZE) {
    case CS5: s.data_bits = 5; break;
    case CS6: s.data_bits = 6; break;
    case CS7: s.data_bits = 7; break;
    default: s.data_bits = 8;
  }
  s.raw = !(t.c_lflag & (ICANON | ECHO | ISIG | IEXTEN)) && !(t.c_oflag & OPOST) &&
          !(t.c_iflag & (ICRNL | INLCR | IGNCR | ISTRIP | IXON));
  s.flow_control = (t.c_cflag & CRTSCTS) || (t.c_iflag & (IXON | IXOFF));
  s.vmin = t.c_cc[VMIN];
  s.vtime = t.c_cc[VTIME];
  return s;
}

// The raw line settings for s on top of t (everything but a non-standard rate).
void make_raw(const SerialSettings& s, termios& t) {
  ::cfmakeraw(&t);
  t.c_iflag &= ~tcflag_t(IXON | IXOFF | IXANY | INPCK | IGNPAR | PARMRK);
  t.c_cflag &= ~tcflag_t(CSIZE | PARENB | PARODD | CSTOPB | CRTSCTS);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cflag |= s.data_bits == 5 ? CS5 : s.data_bits == 6 ? CS6 : s.data_bits == 7 ? CS7 : CS8;
  if (s.parity != 'N') t.c_cflag |= PARENB;
  if (s.parity == 'O') t.c_cflag |= PARODD;
  if (s.stop_bits == 2) t.c_cflag |= CSTOPB;
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = cc_t(std::clamp(int(std::lround(s.read_timeout_s * 10)), 0, 255));
  const speed_t sp = standard_speed(s.baud);
  if (sp) {
    ::cfsetispeed(&t, sp);
    ::cfsetospeed(&t, sp);
  }
}

}  // namespace

SerialStatus requested_serial_status(const SerialSettings& s) {
  termios t{};
  make_raw(s, t);
  SerialStatus st = status_from(t);
  st.baud_in = st.baud_out = unsigned(s.baud);
  st.custom_rate = standard_speed(s.baud) == 0;
  return st;
}

SerialStatus serial_status(int fd) {
  termios t{};
  if (::tcgetattr(fd, &t) != 0) return {};
  SerialStatus s = status_from(t);
  unsigned cflag = 0, is = 0, os = 0;
  bool bother = false;
  if (detail::get_termios2(fd, cflag, is, os, bother) == 0) {
    s.baud_in = is;
    s.baud_out = os;
    s.custom_rate = bother;
  }
  return s;
}

SerialPort::SerialPort(const std::string& device, const SerialSettings& s) : device_(device) {
  if (s.baud <= 0) throw InputError(device, "baud", "must be > 0");
  if (s.parity != 'N' && s.parity != 'E' && s.parity != 'O') throw InputError(device, "parity", "none, even or odd");
  if (s.stop_bits != 1 && s.stop_bits != 2) throw InputError(device, "stop_bits", "1 or 2");
  if (s.data_bits < 5 || s.data_bits > 8) throw InputError(device, "data_bits", "5..8");
  fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw InputError(device, "", std::string("cannot open serial port: ") + std::strerror(errno));
  auto fail = [&](const std::string& why) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(device, "", why);
  };
  if (!::isatty(fd_)) fail("not a serial port (not a tty)");
  termios t{};
  if (::tcgetattr(fd_, &t) != 0) fail(std::string("tcgetattr failed: ") + std::strerror(errno));
  make_raw(s, t);
  const speed_t sp = standard_speed(s.baud);
  if (::tcsetattr(fd_, TCSANOW, &t) != 0) fail(std::string("tcsetattr failed: ") + std::strerror(errno));
  if (!sp) {
    const int e = detail::set_custom_baud(fd_, unsigned(s.baud));
    if (e < 0) fail(fmt::format("cannot set {} baud (termios2 BOTHER): {}", s.baud, std::strerror(-e)));
  }
  const SerialStatus got = serial_status(fd_);
  if (got.baud_out != unsigned(s.baud))
    fail(fmt::format("the driver did not accept {} baud (reports {})", s.baud, got.baud_out));
  ::tcflush(fd_, TCIFLUSH);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

int SerialPort::read(std::uint8_t* buf, int max) {
  const ssize_t n = ::read(fd_, buf, std::size_t(max));
  if (n >= 0) return int(n);
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0;
  return -errno;
}

bool SerialPort::wait_readable(double timeout_s) {
  pollfd p{fd_, POLLIN, 0};
  return ::poll(&p, 1, int(std::lround(timeout_s * 1e3))) > 0 && (p.revents & POLLIN);
}

SerialStatus SerialPort::status() const { return serial_status(fd_); }

}  // namespace momav::hw
