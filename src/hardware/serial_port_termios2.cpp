// termios2 / BOTHER for non-standard rates (SBUS: 100000 baud). Kept apart
// from serial_port.cpp: <asm/termbits.h> clashes with glibc's <termios.h>.
#include <asm/termbits.h>
#include <cerrno>
#include <sys/ioctl.h>

#include "hardware/serial_port.hpp"

namespace momav::hw::detail {

int set_custom_baud(int fd, unsigned baud) {
  struct termios2 t {};
  if (::ioctl(fd, TCGETS2, &t) < 0) return -errno;
  t.c_cflag &= ~tcflag_t(CBAUD | (CBAUD << IBSHIFT));
  t.c_cflag |= BOTHER | (BOTHER << IBSHIFT);
  t.c_ispeed = baud;
  t.c_ospeed = baud;
  if (::ioctl(fd, TCSETS2, &t) < 0) return -errno;
  return 0;
}

int get_termios2(int fd, unsigned& cflag, unsigned& ispeed, unsigned& ospeed, bool& bother) {
  struct termios2 t {};
  if (::ioctl(fd, TCGETS2, &t) < 0) return -errno;
  cflag = t.c_cflag;
  ispeed = t.c_ispeed;
  ospeed = t.c_ospeed;
  bother = (t.c_cflag & CBAUD) == BOTHER;
  return 0;
}

}  // namespace momav::hw::detail
