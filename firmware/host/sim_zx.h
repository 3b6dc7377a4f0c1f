// sim_zx.h - the ZX distance and gesture sensor on the host build's I2C seam.
//
// The register file and sample clock are zx_model.h's (the emulated Uno's sensor uses the same);
// this adds the bus: a transaction reads consecutive registers from a pointer (wrapping 0xFF ->
// 0x00) or writes one, and an unplugged sensor NACKs everything. transactions() counts every
// attempt, NACKed ones too (they occupy the bus as well).
#ifndef SPOONFUL_HOST_SIM_ZX_H
#define SPOONFUL_HOST_SIM_ZX_H

#include <cstdint>
#include "i2c_device.h"
#include "zx_model.h"

namespace spoonful {
namespace sim {

class SimZxSensor : public I2cDevice, public ZxModel {
public:
    bool read(uint8_t reg, uint8_t *data, uint8_t length) override;
    bool write(uint8_t reg, uint8_t value) override;
    void tick(uint32_t nowMs) override { ZxModel::tick(nowMs); }

    void setConnected(bool on) { setPlugged(on); } // unplugged: every transaction NACKs
    bool connected() const { return plugged(); }
    uint32_t transactions() const { return transactions_; }

private:
    uint32_t transactions_ = 0;
};

} // namespace sim
} // namespace spoonful

#endif
