// zx_model.h - the ZX distance and gesture sensor's register file and sample clock, once for
// both simulators: spoonful-sim puts it on the host's I2C seam (sim_zx.h), spoonful-avrsim on
// simavr's TWI bus (firmware/simavr/zx_slave.h).
//
// The registers are those of shared/hardware.md, by the names in zx_registers.h: STATUS (DAV,
// OVF, SWP, HOVER; the data bits clear when STATUS is read), DRE and DRCFG (stored), GESTURE,
// XPOS and ZPOS (latched by each sample), REGVER (0x01) and MODEL (0x01 unless set). GSPEED,
// DCM, LRNG, RRNG and every unlisted register read 0. While something is in range a sample is
// taken every 20 ms (about 50 a second, like the part). Choices where the part's behaviour is
// not documented, made the simple way:
// - writes to read-only registers are taken and ignored;
// - unplugged means unpowered: no samples, no gestures, and the power-on registers when it is
//   plugged in again. The bus side (NACKs) is the simulator's.
#ifndef SPOONFUL_HOST_ZX_MODEL_H
#define SPOONFUL_HOST_ZX_MODEL_H

#include <cstdint>

namespace spoonful {
namespace sim {

class ZxModel {
public:
    // The scene in front of the sensor: distance 0-240 (larger = farther) or out of range.
    void setDistance(int z); // z < 0 or z > 240: nothing in range
    int distance() const { return z_; }
    void swipe(uint8_t code); // 0x01 right, 0x02 left, 0x03 up
    void hover();
    void setPlugged(bool plugged);
    bool plugged() const { return plugged_; }
    void setModel(uint8_t model) { model_ = model; } // a wrong part on the bus

    void tick(uint64_t nowMs); // the sample clock; call at least once a simulated millisecond
    uint8_t read(uint8_t reg); // one byte as the bus sees it, clear-on-read included
    void write(uint8_t reg, uint8_t value);

private:
    void powerOn();

    bool plugged_ = true;
    uint8_t model_ = 0x01;
    int z_ = -1;
    uint64_t now_ = 0, lastSample_ = 0;
    uint8_t status_ = 0, gesture_ = 0, zpos_ = 0, xpos_ = 120, dre_ = 0x3F, drcfg_ = 0x81;
};

} // namespace sim
} // namespace spoonful

#endif
