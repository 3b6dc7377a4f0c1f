// twi_mend.h - the chip's TWI master as the ATmega328P datasheet describes it, over simavr 1.6.
//
// The firmware's TWI driver (uno_twi.cpp) is written from the datasheet's TWI chapter alone.
// simavr 1.6 departs from that chapter twice, and this mends both on the TWCR write:
// - TWINT: the datasheet clears the flag when the program writes a one to it, and sets it again
//   when the action it started is over, with the new status in TWSR. simavr keeps the flag set
//   (its TWI vector is "sticky"), so a polled driver saw the action finished at once, with the
//   old status. The mend clears TWINT after every write that carries a one in it; simavr's own
//   timer sets it again with the status, as the chip does.
// - The address phase of a write: simavr posts the data-phase codes (0x28 for an acknowledged
//   SLA+W, 0x30 for a refused one) where the datasheet has 0x18 and 0x20. The mend rewrites the
//   status simavr has queued for that phase before it is posted.
// Not mended: a byte takes about 9 us whatever TWBR says (90 us at 100 kHz on the chip).
#ifndef SPOONFUL_AVRSIM_TWI_MEND_H
#define SPOONFUL_AVRSIM_TWI_MEND_H

#include <cstdint>

#include "simavr_api.h"

namespace avrsim {

class TwiMend {
public:
    bool attach(avr_t *avr); // false: the chip has no TWI
    uint64_t flagsCleared() const { return flagsCleared_; }
    uint64_t addressCodesMended() const { return addressCodesMended_; }

private:
    static void beforeTwcr(void *owner, avr_t *avr, uint16_t addr, uint8_t value);
    static void afterTwcr(void *owner, avr_t *avr, uint16_t addr, uint8_t value);

    avr_twi_t *twi_ = nullptr;
    WriteHook hook_;
    bool addressing_ = false; // a START is on the bus and no address has gone out yet
    uint64_t flagsCleared_ = 0, addressCodesMended_ = 0;
};

} // namespace avrsim

#endif
