// i2c_device.h - a device on the simulated I2C bus of the host build.
#ifndef SPOONFUL_HOST_I2C_DEVICE_H
#define SPOONFUL_HOST_I2C_DEVICE_H

#include <cstdint>

namespace spoonful {
namespace sim {

class I2cDevice {
public:
    virtual ~I2cDevice() = default;
    // Register-pointer transactions, as the ZX sensor does them. false = NACK.
    virtual bool read(uint8_t reg, uint8_t *data, uint8_t length) = 0;
    virtual bool write(uint8_t reg, uint8_t value) = 0;
    // Called every simulated millisecond, so devices can produce data on their own clock.
    virtual void tick(uint32_t nowMs) { (void)nowMs; }
};

} // namespace sim
} // namespace spoonful

#endif
