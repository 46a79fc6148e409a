#pragma once
// The I2C master interface the flight loop talks through. Two implementations:
// LinuxI2cBus (/dev/i2c-N via i2c-dev) and SimulatedI2cBus (devices in memory,
// with fault injection). No heap allocation per transfer.
#include <cstdint>
#include <string>

namespace momav::hw {

class I2cBus {
 public:
  virtual ~I2cBus() = default;
  // Writes n bytes to the slave at addr. Returns the number of bytes written
  // (n on success, fewer on a short transfer) or -errno on failure.
  virtual int write(std::uint8_t addr, const std::uint8_t* data, int n) = 0;
  // Reads n bytes from addr into data. Returns bytes read or -errno.
  virtual int read(std::uint8_t addr, std::uint8_t* data, int n) = 0;
  // True when a slave acknowledges at addr (SMBus quick write on Linux).
  virtual bool probe(std::uint8_t addr) = 0;
  virtual std::string name() const = 0;
};

// A slave device on the simulated bus.
class I2cDevice {
 public:
  virtual ~I2cDevice() = default;
  // The master wrote n bytes; false = NACK (the bus reports -EIO).
  virtual bool on_write(const std::uint8_t* data, int n) = 0;
  // The master reads n bytes; fill data and return how many the slave sent.
  virtual int on_read(std::uint8_t* data, int n) = 0;
};

}  // namespace momav::hw
