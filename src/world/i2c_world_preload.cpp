// libmomav_i2c_world.so: with LD_PRELOAD and MOMAV_I2C_WORLD=PATH (the
// socket `momav world --i2c PATH` listens on), an unchanged program's Linux
// i2c-dev calls reach the simulated boards: open() of /dev/i2c-N connects to
// the world's socket instead (the descriptor is that socket), and on such a
// descriptor ioctl(I2C_FUNCS), ioctl(I2C_SLAVE / I2C_SLAVE_FORCE), ioctl(I2C_SMBUS)
// quick write, ioctl(I2C_RDWR), read(), write() and close() become transfers
// of i2c_world_protocol.hpp. Everything else goes to the C library.
// Without MOMAV_I2C_WORLD nothing is intercepted. With MOMAV_I2C_WORLD_TIMES=FILE
// the start and duration of every transfer (CLOCK_MONOTONIC, ns; the first
// 2^19) are written to FILE at exit, one "start_ns duration_ns" line each
// (momav bench sitl: how much of a flight tick is the socket's round trips).
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <linux/i2c-dev.h>
#include <linux/i2c.h>
#include <stdarg.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>

#include <atomic>
#include <cstdint>
#include <cstdlib>

#include "world/i2c_world_protocol.hpp"

namespace {
using momav::world::kI2cMaxTransfer;
constexpr int kMaxFd = 4096;
std::atomic<int> g_addr[kMaxFd];      // selected slave address + 1 (0: not ours)
std::atomic<bool> g_ours[kMaxFd];

template <class F>
F real(const char* name) {
  return reinterpret_cast<F>(::dlsym(RTLD_NEXT, name));
}

bool is_i2c_dev(const char* path) { return path && strncmp(path, "/dev/i2c-", 9) == 0; }
const char* world_socket() {
  const char* p = getenv("MOMAV_I2C_WORLD");
  return p && *p ? p : nullptr;
}
bool ours(int fd) { return fd >= 0 && fd < kMaxFd && g_ours[fd].load(); }

int connect_world(int flags) {
  const char* path = world_socket();
  const int fd = ::socket(AF_UNIX, SOCK_SEQPACKET | ((flags & O_CLOEXEC) ? SOCK_CLOEXEC : 0), 0);
  if (fd < 0) return -1;
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  strncpy(a.sun_path, path, sizeof a.sun_path - 1);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) < 0 || fd >= kMaxFd) {
    const int e = fd >= kMaxFd ? EMFILE : ENOENT;  // no world: as if the adapter did not exist
    ([]{ static const auto f = real<int (*)(int)>("close"); return f; }())(fd);
    errno = e;
    return -1;
  }
  g_ours[fd] = true;
  g_addr[fd] = 0;
  return fd;
}

// Transfer times for MOMAV_I2C_WORLD_TIMES (fixed capacity, no allocation).
constexpr int kMaxTimes = 1 << 19;
std::int64_t g_start_ns[kMaxTimes], g_dur_ns[kMaxTimes];
std::atomic<int> g_times{0};
std::int64_t now_ns() {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}
struct TimesWriter {
  ~TimesWriter() {
    const char* path = getenv("MOMAV_I2C_WORLD_TIMES");
    if (!path || !*path) return;
    if (FILE* f = std::fopen(path, "w")) {
      const int n = g_times.load() < kMaxTimes ? g_times.load() : kMaxTimes;
      for (int k = 0; k < n; ++k) std::fprintf(f, "%lld %lld\n", (long long)g_start_ns[k], (long long)g_dur_ns[k]);
      std::fclose(f);
    }
  }
} g_times_writer;
bool record_times() {
  static const bool on = [] {
    const char* p = getenv("MOMAV_I2C_WORLD_TIMES");
    return p && *p;
  }();
  return on;
}

int transfer_once(int fd, char op, int addr, const void* out, int n, void* in);
// One transfer; returns bytes transferred or -errno.
int transfer(int fd, char op, int addr, const void* out, int n, void* in) {
  if (!record_times()) return transfer_once(fd, op, addr, out, n, in);
  const std::int64_t t0 = now_ns();
  const int r = transfer_once(fd, op, addr, out, n, in);
  const int k = g_times.fetch_add(1);
  if (k < kMaxTimes) {
    g_start_ns[k] = t0;
    g_dur_ns[k] = now_ns() - t0;
  }
  return r;
}

int transfer_once(int fd, char op, int addr, const void* out, int n, void* in) {
  if (n < 0 || n > kI2cMaxTransfer) return -EINVAL;
  std::uint8_t req[4 + kI2cMaxTransfer];
  req[0] = std::uint8_t(op);
  req[1] = std::uint8_t(addr);
  req[2] = std::uint8_t(n & 0xFF);
  req[3] = std::uint8_t(n >> 8);
  if (op == momav::world::kI2cWrite && n > 0) memcpy(req + 4, out, std::size_t(n));
  const int len = 4 + (op == momav::world::kI2cWrite ? n : 0);
  if (::send(fd, req, std::size_t(len), MSG_NOSIGNAL) != len) return -EIO;
  std::uint8_t rep[4 + kI2cMaxTransfer];
  ssize_t r;
  do {
    r = ::recv(fd, rep, sizeof rep, 0);
  } while (r < 0 && errno == EINTR);
  if (r < 4) return -EIO;  // the world is gone: as a bus that stopped answering
  std::int32_t res;
  memcpy(&res, rep, 4);
  if (op == momav::world::kI2cRead && res > 0) {
    const int got = int(r) - 4 < res ? int(r) - 4 : res;
    memcpy(in, rep + 4, std::size_t(got));
  }
  return res;
}

int slave(int fd) { return g_addr[fd].load() - 1; }
}  // namespace

extern "C" {

// The mode argument exists only with O_CREAT / O_TMPFILE.
#define MOMAV_MODE_ARG(flags, mode)      \
  mode_t mode = 0;                       \
  if ((flags) & (O_CREAT | O_TMPFILE)) { \
    va_list ap;                          \
    va_start(ap, flags);                 \
    mode = mode_t(va_arg(ap, int));      \
    va_end(ap);                          \
  }

int open(const char* path, int flags, ...) {
  MOMAV_MODE_ARG(flags, mode)
  if (world_socket() && is_i2c_dev(path)) return connect_world(flags);
  return ([]{ static const auto f = real<int (*)(const char*, int, ...)>("open"); return f; }())(path, flags, mode);
}

int open64(const char* path, int flags, ...) {
  MOMAV_MODE_ARG(flags, mode)
  if (world_socket() && is_i2c_dev(path)) return connect_world(flags);
  return ([]{ static const auto f = real<int (*)(const char*, int, ...)>("open64"); return f; }())(path, flags, mode);
}

int openat(int dirfd, const char* path, int flags, ...) {
  MOMAV_MODE_ARG(flags, mode)
  if (world_socket() && is_i2c_dev(path)) return connect_world(flags);
  return ([]{ static const auto f = real<int (*)(int, const char*, int, ...)>("openat"); return f; }())(dirfd, path, flags, mode);
}

int __open_2(const char* path, int flags) {
  if (world_socket() && is_i2c_dev(path)) return connect_world(flags);
  return ([]{ static const auto f = real<int (*)(const char*, int)>("__open_2"); return f; }())(path, flags);
}

int __open64_2(const char* path, int flags) {
  if (world_socket() && is_i2c_dev(path)) return connect_world(flags);
  return ([]{ static const auto f = real<int (*)(const char*, int)>("__open64_2"); return f; }())(path, flags);
}

int ioctl(int fd, unsigned long request, ...) {
  va_list ap;
  va_start(ap, request);
  void* arg = va_arg(ap, void*);
  va_end(ap);
  if (!ours(fd)) return ([]{ static const auto f = real<int (*)(int, unsigned long, void*)>("ioctl"); return f; }())(fd, request, arg);
  auto fail = [](int e) {
    errno = e;
    return -1;
  };
  switch (request) {
    case I2C_FUNCS:
      *static_cast<unsigned long*>(arg) = I2C_FUNC_I2C | I2C_FUNC_SMBUS_QUICK;
      return 0;
    case I2C_SLAVE:
    case I2C_SLAVE_FORCE: {
      const unsigned long a = reinterpret_cast<unsigned long>(arg);
      if (a > 0x7F) return fail(EINVAL);
      g_addr[fd] = int(a) + 1;
      return 0;
    }
    case I2C_SMBUS: {
      const auto* d = static_cast<const i2c_smbus_ioctl_data*>(arg);
      if (d->size != I2C_SMBUS_QUICK || slave(fd) < 0) return fail(EOPNOTSUPP);
      const int r = transfer(fd, momav::world::kI2cQuick, slave(fd), nullptr, 0, nullptr);
      return r < 0 ? fail(-r) : 0;
    }
    case I2C_RDWR: {
      const auto* d = static_cast<const i2c_rdwr_ioctl_data*>(arg);
      for (unsigned k = 0; k < d->nmsgs; ++k) {
        const i2c_msg& m = d->msgs[k];
        const bool rd = m.flags & I2C_M_RD;
        const int r = transfer(fd, rd ? momav::world::kI2cRead : momav::world::kI2cWrite, m.addr, m.buf, m.len, m.buf);
        if (r < 0) return fail(-r);
      }
      return int(d->nmsgs);
    }
    default:
      return fail(ENOTTY);
  }
}

ssize_t read(int fd, void* buf, size_t n) {
  if (!ours(fd)) return ([]{ static const auto f = real<ssize_t (*)(int, void*, size_t)>("read"); return f; }())(fd, buf, n);
  if (slave(fd) < 0) {
    errno = EINVAL;
    return -1;
  }
  const int r = transfer(fd, momav::world::kI2cRead, slave(fd), nullptr, int(n), buf);
  if (r < 0) {
    errno = -r;
    return -1;
  }
  return r;
}

ssize_t write(int fd, const void* buf, size_t n) {
  if (!ours(fd)) return ([]{ static const auto f = real<ssize_t (*)(int, const void*, size_t)>("write"); return f; }())(fd, buf, n);
  if (slave(fd) < 0) {
    errno = EINVAL;
    return -1;
  }
  const int r = transfer(fd, momav::world::kI2cWrite, slave(fd), buf, int(n), nullptr);
  if (r < 0) {
    errno = -r;
    return -1;
  }
  return r;
}

int close(int fd) {
  if (ours(fd)) {
    g_ours[fd] = false;
    g_addr[fd] = 0;
  }
  return ([]{ static const auto f = real<int (*)(int)>("close"); return f; }())(fd);
}

}  // extern "C"
