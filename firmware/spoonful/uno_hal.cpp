// uno_hal.cpp - UnoHal: the seam's methods mapped onto the Uno drivers.
#include "src/codegen.h" // first: see src/codegen.h
#include "uno_hal.h"

#include <avr/eeprom.h>
#include <avr/interrupt.h>
#include <avr/io.h>

#include "uno_pins.h"
#include "uno_power.h"
#include "uno_servos.h"
#include "uno_twi.h"
#include "uno_watchdog.h"

namespace {
constexpr uint16_t kEepromSize = 1024; // ATmega328P

// Not cleared by the C runtime at start-up: SRAM keeps its content through a watchdog or an
// external reset (only power-on leaves it undefined), so the logic finds here what it wrote
// before the reset, behind its own check value.
uint8_t retainedRam[spoonful::Hal::kRetainedBytes] __attribute__((section(".noinit")));
}

void UnoHal::begin(uint16_t ubrr)
{
    uno::watchdogBegin();  // the reset cause was saved in .init3, before this
    uno::powerBegin();     // servos unpowered until the logic ramps the power up
    uno::servosBegin();    // frames run, no pulses until the first setServo() of each joint
    uno::uartBegin(ubrr);
    uno::twiBegin();
    // The switches' pins are inputs with the pull-up on: open (or unplugged) reads high.
    DDRC &= static_cast<uint8_t>(~uno::kSwitchBits);
    PORTC |= uno::kSwitchBits;
    // The drivers' begin functions rely on interrupts being off until here (the chip comes out
    // of reset so): none guards its set-up with cli() of its own (18 B of the Uno's flash).
    sei(); // every driver is set up
}

uint32_t UnoHal::millis() { return uno::servoMillis(); }
uint16_t UnoHal::servoFrame() { return uno::servoFrames(); }
// Out-of-range values are refused (and change nothing): the logic checks limits first.
void UnoHal::setServo(uint8_t joint, int16_t decidegrees) { uno::servoSet(joint, decidegrees); }
void UnoHal::setServoPower(uint8_t level) { uno::powerSet(level); }

int16_t UnoHal::serialRead() { return uno::uartRead(); }
uint8_t UnoHal::serialRealtime() { return uno::uartRealtime(); }
uint16_t UnoHal::serialTxFree() { return uno::uartTxFree(); }
void UnoHal::serialWrite(const uint8_t *data, uint8_t length) { uno::uartWrite(data, length); }
uint16_t UnoHal::serialOverruns() { return uno::uartOverruns(); }

bool UnoHal::i2cRead(uint8_t address, uint8_t reg, uint8_t *data, uint8_t length)
{
    return uno::twiRead(address, reg, data, length);
}
bool UnoHal::i2cWrite(uint8_t address, uint8_t reg, uint8_t value)
{
    return uno::twiWrite(address, reg, value);
}

uint16_t UnoHal::storeSize() { return kEepromSize; }

uint8_t UnoHal::storeRead(uint16_t address)
{
    return address < kEepromSize ? eeprom_read_byte(reinterpret_cast<const uint8_t *>(address)) : 0xFF;
}

void UnoHal::storeWrite(uint16_t address, uint8_t value)
{
    if (address >= kEepromSize)
        return;
    // eeprom_update_byte() first waits for the previous write, up to 3.4 ms. A save that
    // changes every byte of the ~300-byte layout takes about a second, the watchdog's
    // timeout: each wait is bounded, so it counts as progress (store.cpp kicks as well).
    uno::watchdogKick();
    eeprom_update_byte(reinterpret_cast<uint8_t *>(address), value);
}

// One read of PINC samples both switches at the same instant; a closed contact reads low.
uint8_t UnoHal::switchesClosed() { return static_cast<uint8_t>(~PINC & uno::kSwitchBits); }

void UnoHal::watchdogKick() { uno::watchdogKick(); }
spoonful::ResetCause UnoHal::resetCause() { return uno::resetCause(); }
uint8_t *UnoHal::retained() { return retainedRam; }
