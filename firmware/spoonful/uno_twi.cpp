// uno_twi.cpp - polled TWI master with bounded waits (see uno_twi.h).
//
// Each step starts a bus action and waits for TWINT, for at most kTimeoutUs. On a timeout
// or a status other than the expected one (the ATmega328P datasheet's master codes) the bus is
// released: STOP, TWI off and on again, and if a slave still holds SDA low (a reset that
// came in the middle of its reply) nine clock pulses let it finish its byte.
// Written from the datasheet's TWI chapter alone; the emulator's departures from it are mended
// in the emulator (firmware/simavr/twi_mend.h).
#include "src/codegen.h" // first: see src/codegen.h
#include "uno_twi.h"

#include <avr/io.h>
#include <util/delay.h>

namespace uno {
namespace {

constexpr uint32_t kBusHz = 100000;
constexpr uint16_t kTimeoutUs = 2000; // a byte at 100 kHz takes 90 us; slaves may stretch

// Status codes (TWSR & 0xF8), master modes.
constexpr uint8_t kStart = 0x08;
constexpr uint8_t kRepStart = 0x10;
constexpr uint8_t kSlaWAck = 0x18;
constexpr uint8_t kDataSentAck = 0x28;
constexpr uint8_t kSlaRAck = 0x40;
constexpr uint8_t kDataGotAck = 0x50;
constexpr uint8_t kDataGotNack = 0x58;

constexpr uint8_t kSdaBit = _BV(PC4);
constexpr uint8_t kSclBit = _BV(PC5);

// Waits until TWCR's bit reads want, for at most about kTimeoutUs: a pass of the loop is
// 16 cycles, 1 us at 16 MHz (the test, the count and 7 cycles of padding), counted rather than
// timed so that no timer is needed.
__attribute__((noinline)) bool waitFor(uint8_t bit, uint8_t want)
{
    for (uint16_t us = kTimeoutUs; us != 0; --us) {
        if ((TWCR & bit) == want)
            return true;
        __builtin_avr_delay_cycles(7);
    }
    return false;
}

inline uint8_t status() { return TWSR & 0xF8; }

// One bus action: writing a one to TWINT clears it and starts the action (with the extra
// control bits); the hardware sets TWINT again when it is over. Its status; 0 on a timeout.
uint8_t act(uint8_t control)
{
    TWCR = static_cast<uint8_t>(_BV(TWINT) | _BV(TWEN) | control);
    return waitFor(_BV(TWINT), _BV(TWINT)) ? status() : 0;
}

__attribute__((noinline)) bool sendByte(uint8_t b, uint8_t expected)
{
    TWDR = b;
    return act(0) == expected;
}

void enable()
{
    PORTC |= kSdaBit | kSclBit; // internal pull-ups, as the Wire library does
    TWSR = 0;                   // prescaler 1
    TWBR = static_cast<uint8_t>((F_CPU / kBusHz - 16) / 2); // 72: SCL = F_CPU / (16 + 2 TWBR)
    TWCR = _BV(TWEN);
}

// Frees a bus held by a slave that is still sending: with the TWI off, clock SCL by hand
// (open drain: drive low or release to the pull-up) until SDA is released, then a STOP.
void recoverBus()
{
    DDRC &= static_cast<uint8_t>(~(kSdaBit | kSclBit));
    PORTC |= kSdaBit | kSclBit;
    for (uint8_t i = 0; i < 9 && !(PINC & kSdaBit); ++i) {
        PORTC &= static_cast<uint8_t>(~kSclBit);
        DDRC |= kSclBit;
        _delay_us(5);
        DDRC &= static_cast<uint8_t>(~kSclBit);
        PORTC |= kSclBit;
        _delay_us(5);
    }
    // STOP: SDA low to high while SCL is high.
    PORTC &= static_cast<uint8_t>(~kSdaBit);
    DDRC |= kSdaBit;
    _delay_us(5);
    DDRC &= static_cast<uint8_t>(~kSdaBit);
    PORTC |= kSdaBit;
    _delay_us(5);
}

void stop()
{
    TWCR = _BV(TWINT) | _BV(TWEN) | _BV(TWSTO);
    // TWSTO clears itself once the STOP is on the bus (no TWINT for a STOP).
    waitFor(_BV(TWSTO), 0);
}

bool fail()
{
    stop();
    TWCR = 0;
    if (!(PINC & kSdaBit))
        recoverBus();
    enable();
    return false;
}

bool begin(uint8_t address)
{
    return address < 0x80 && act(_BV(TWSTA)) == kStart
        && sendByte(static_cast<uint8_t>(address << 1), kSlaWAck);
}

} // namespace

void twiBegin()
{
    TWCR = 0;
    if (!(PINC & kSdaBit))
        recoverBus();
    enable();
}

bool twiRead(uint8_t address, uint8_t reg, uint8_t *data, uint8_t length)
{
    if (!data || !length || address >= 0x80)
        return false;
    if (!begin(address) || !sendByte(reg, kDataSentAck))
        return fail();
    if (act(_BV(TWSTA)) != kRepStart || !sendByte(static_cast<uint8_t>((address << 1) | 1), kSlaRAck))
        return fail();
    for (uint8_t i = 0; i < length; ++i) {
        const bool last = i + 1 == length;
        if (act(last ? 0 : _BV(TWEA)) != (last ? kDataGotNack : kDataGotAck))
            return fail();
        data[i] = TWDR;
    }
    stop();
    return true;
}

bool twiWrite(uint8_t address, uint8_t reg, uint8_t value)
{
    if (address >= 0x80)
        return false;
    if (!begin(address) || !sendByte(reg, kDataSentAck) || !sendByte(value, kDataSentAck))
        return fail();
    stop();
    return true;
}

} // namespace uno
