#include "hardware/linux_i2c_bus.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <linux/i2c-dev.h>
#include <linux/i2c.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "io/errors.hpp"

namespace momav::hw {

LinuxI2cBus::LinuxI2cBus(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd_ < 0) throw InputError(path, "", std::string("cannot open I2C adapter: ") + std::strerror(errno));
  unsigned long funcs = 0;
  if (::ioctl(fd_, I2C_FUNCS, &funcs) < 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    throw InputError(path, "", std::string("not an I2C adapter (I2C_FUNCS failed: ") + std::strerror(e) + ")");
  }
  if (!(funcs & I2C_FUNC_I2C)) {
    ::close(fd_);
    fd_ = -1;
    throw InputError(path, "", "adapter does not support plain I2C transfers");
  }
}

LinuxI2cBus::~LinuxI2cBus() {
  if (fd_ >= 0) ::close(fd_);
}

int LinuxI2cBus::select(std::uint8_t addr) {
  if (current_addr_ == addr) return 0;
  if (::ioctl(fd_, I2C_SLAVE, static_cast<unsigned long>(addr)) < 0) {
    current_addr_ = -1;
    return -errno;
  }
  current_addr_ = addr;
  return 0;
}

int LinuxI2cBus::write(std::uint8_t addr, const std::uint8_t* data, int n) {
  if (const int e = select(addr); e < 0) return e;
  const ssize_t r = ::write(fd_, data, std::size_t(n));
  return r < 0 ? -errno : int(r);
}

int LinuxI2cBus::read(std::uint8_t addr, std::uint8_t* data, int n) {
  if (const int e = select(addr); e < 0) return e;
  const ssize_t r = ::read(fd_, data, std::size_t(n));
  return r < 0 ? -errno : int(r);
}

bool LinuxI2cBus::probe(std::uint8_t addr) {
  if (select(addr) < 0) return false;
  i2c_smbus_ioctl_data args{};
  args.read_write = I2C_SMBUS_WRITE;
  args.command = 0;
  args.size = I2C_SMBUS_QUICK;
  args.data = nullptr;
  return ::ioctl(fd_, I2C_SMBUS, &args) >= 0;
}

}  // namespace momav::hw
