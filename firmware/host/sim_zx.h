// sim_zx.h - a ZX distance and gesture sensor at register level, for the host build.
//
// Answers the registers in ../shared hardware notes (STATUS 0x00, DRE 0x01, DRCFG 0x02,
// GESTURE 0x04, GSPEED 0x05, DCM 0x06, XPOS 0x08, ZPOS 0x0A, LRNG 0x0C, RRNG 0x0E,
// REGVER 0xFE, MODEL 0xFF), produces a position sample every 20 ms while something is in
// range, and clears data bits when STATUS is read, as the real part does.
#ifndef SPOONFUL_HOST_SIM_ZX_H
#define SPOONFUL_HOST_SIM_ZX_H

#include <cstdint>
#include "i2c_device.h"

namespace spoonful {
namespace sim {

class SimZxSensor : public I2cDevice {
public:
    bool read(uint8_t reg, uint8_t *data, uint8_t length) override;
    bool write(uint8_t reg, uint8_t value) override;
    void tick(uint32_t nowMs) override;

    // The scene in front of the sensor: distance 0-240 (larger = farther) or out of range.
    void setDistance(int z);     // z < 0 or z > 240: nothing in range
    int distance() const { return z_; }
    void swipe(uint8_t code);    // 0x01 right, 0x02 left, 0x03 up
    void hover();
    // Faults.
    void setConnected(bool on) { connected_ = on; } // unplugged: every transaction NACKs
    bool connected() const { return connected_; }
    void setModel(uint8_t model) { model_ = model; } // a wrong part on the bus
    uint32_t transactions() const { return transactions_; }

private:
    uint8_t readRegister(uint8_t reg); // one byte as the bus sees it, clear-on-read included

    bool connected_ = true;
    uint8_t model_ = 0x01;
    int z_ = -1;
    uint8_t status_ = 0;
    uint8_t gesture_ = 0;
    uint8_t zpos_ = 0;
    uint8_t xpos_ = 120;
    uint8_t dre_ = 0x3F;
    uint8_t drcfg_ = 0x81;
    uint32_t lastSample_ = 0;
    uint32_t transactions_ = 0;
};

} // namespace sim
} // namespace spoonful

#endif
