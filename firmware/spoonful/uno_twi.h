// uno_twi.h - a polled I2C (TWI) master on A4 (SDA) / A5 (SCL) at 100 kHz.
//
// Our own instead of the Wire library: no 5 x 32-byte buffers in SRAM, and every wait is
// bounded, so a missing or stuck ZX sensor costs a couple of milliseconds and a false, never a
// hang. Register oriented, as hal.h asks.
#ifndef SPOONFUL_UNO_TWI_H
#define SPOONFUL_UNO_TWI_H

#include <stdint.h>

namespace uno {

void twiBegin();
// START, SLA+W, reg, repeated START, SLA+R, length bytes (ACK all but the last), STOP.
bool twiRead(uint8_t address, uint8_t reg, uint8_t *data, uint8_t length);
// START, SLA+W, reg, value, STOP.
bool twiWrite(uint8_t address, uint8_t reg, uint8_t value);

} // namespace uno

#endif
