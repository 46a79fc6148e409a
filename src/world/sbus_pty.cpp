#include "world/sbus_pty.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "hardware/sbus_decoder.hpp"
#include "io/errors.hpp"

namespace momav::world {
using namespace momav::flight;

SbusPty::SbusPty(const RemoteScript& s, double raw_min, double raw_max, double period)
    : s_(s), raw_min_(raw_min), raw_max_(raw_max), period_(period) {
  master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master_ < 0 || ::grantpt(master_) < 0 || ::unlockpt(master_) < 0)
    throw InputError("", "WorldOptions.remote_script", "cannot open a pseudo-terminal");
  const char* name = ::ptsname(master_);
  if (!name) throw InputError("", "WorldOptions.remote_script", "cannot name the pseudo-terminal");
  slave_ = name;
  // Raw line discipline until the flight sets its own (it opens the slave raw, 115200 8N1).
  termios t{};
  if (::tcgetattr(master_, &t) == 0) {
    ::cfmakeraw(&t);
    ::tcsetattr(master_, TCSANOW, &t);
  }
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
}

SbusPty::~SbusPty() {
  if (master_ >= 0) ::close(master_);
}

void SbusPty::advance(double now, double script_s) {
  while (row_ + 1 < s_.rows.size() && s_.rows[row_ + 1].t_s <= script_s) ++row_;
  while (next_s_ <= now) {
    if (!s_.rows.empty() && s_.rows[row_].link) {
      hw::SbusFrame f;
      for (int k = 0; k < 16; ++k) {
        const double v = std::clamp(s_.rows[row_].ch[std::size_t(k)], 0.0, 1.0);
        f.channels[std::size_t(k)] = std::uint16_t(std::lround(raw_min_ + v * (raw_max_ - raw_min_)));
      }
      const hw::SbusBytes b = hw::encode_sbus_frame(f);
      if (::write(master_, b.data(), b.size()) == ssize_t(b.size())) ++frames_;
    }
    next_s_ += period_;
  }
  // Whatever the slave side writes back (echo before it is raw) is dropped.
  std::uint8_t junk[512];
  while (::read(master_, junk, sizeof junk) > 0) {
  }
}

}  // namespace momav::world
