// zx_slave.h - a SparkFun ZX distance and gesture sensor on the simulated chip's TWI bus.
//
// An I2C slave at 0x10 built on simavr's TWI messages: it acknowledges its address and the
// bytes written to it, takes the first written byte as the register pointer and later ones as
// register writes, and answers reads from consecutive registers. The register file and the
// sample clock are spoonful-sim's (firmware/host/zx_model.h), on simulated milliseconds.
// Unplugged, it acknowledges nothing and comes back with its power-on registers.
// Not modelled: the bus timing of 100 kHz (simavr 1.6 completes a byte in about 9 us whatever
// TWBR says) and the DR line (the firmware polls and leaves D2 unconnected).
#ifndef SPOONFUL_AVRSIM_ZX_SLAVE_H
#define SPOONFUL_AVRSIM_ZX_SLAVE_H

#include <cstdint>

#include "simavr_api.h"
#include "zx_model.h"
#include "src/zx_registers.h"

namespace avrsim {

class ZxSlave {
public:
    static constexpr uint8_t kAddress = spoonful::zxreg::kAddress;

    bool attach(avr_t *avr);
    void tick(uint64_t now); // the sample clock; call at least once a simulated millisecond

    void setDistance(int z) { model_.setDistance(z); } // 0-240; anything else: nothing in range
    int distance() const { return model_.distance(); }
    void swipe(uint8_t code) { model_.swipe(code); } // 0x01 right, 0x02 left, 0x03 up
    void hover() { model_.hover(); }
    void setPlugged(bool plugged);
    bool plugged() const { return model_.plugged(); }
    uint64_t transactions() const { return transactions_; } // addressed to us, acknowledged or not

private:
    static void onMessage(avr_irq_t *irq, uint32_t value, void *param);
    void message(uint8_t msg, uint8_t addr, uint8_t data);
    void reply(uint8_t msg, uint8_t data);

    avr_t *avr_ = nullptr;
    avr_irq_t *irq_ = nullptr; // ours: [0] into the TWI, [1] out of it

    spoonful::sim::ZxModel model_;
    bool selected_ = false;
    uint8_t selectedAddr_ = 0;
    unsigned written_ = 0; // bytes written since SLA+W
    uint8_t pointer_ = 0;
    uint64_t transactions_ = 0;
};

} // namespace avrsim

#endif
