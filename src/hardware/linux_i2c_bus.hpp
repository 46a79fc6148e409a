#pragma once
// I2C over Linux i2c-dev: open("/dev/i2c-N", O_RDWR), ioctl(I2C_SLAVE, addr)
// per transfer target, plain write()/read(); probe = SMBus quick write.
#include "hardware/i2c_bus.hpp"

namespace momav::hw {

class LinuxI2cBus final : public I2cBus {
 public:
  // Opens the adapter. Throws InputError naming the path when it cannot be
  // opened or is not an I2C adapter (I2C_FUNCS ioctl fails).
  explicit LinuxI2cBus(const std::string& path);
  ~LinuxI2cBus() override;
  LinuxI2cBus(const LinuxI2cBus&) = delete;
  LinuxI2cBus& operator=(const LinuxI2cBus&) = delete;

  int write(std::uint8_t addr, const std::uint8_t* data, int n) override;
  int read(std::uint8_t addr, std::uint8_t* data, int n) override;
  bool probe(std::uint8_t addr) override;
  std::string name() const override { return path_; }

 private:
  int select(std::uint8_t addr);
  std::string path_;
  int fd_ = -1;
  int current_addr_ = -1;
};

}  // namespace momav::hw
