// uno_watchdog.cpp - reset cause capture and the 1 s watchdog (see uno_watchdog.h).
#include "src/codegen.h" // first: see src/codegen.h
#include "uno_watchdog.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/wdt.h>

#include "uno_servos.h"

namespace {

constexpr uint16_t kWatchdogMarker = 0x5744; // "WD", left by the watchdog interrupt

// .noinit: neither zeroed nor copied at start-up, so they survive a reset with power on.
uint8_t savedFlags __attribute__((section(".noinit")));
uint16_t marker __attribute__((section(".noinit")));

// The timed sequence: WDCE|WDE, then the new value within four cycles.
inline void watchdogWrite(uint8_t value)
{
    __asm__ __volatile__("sts %0, %1\n\t"
                         "sts %0, %2\n\t"
                         :
                         : "n"(_SFR_MEM_ADDR(WDTCSR)), "r"(static_cast<uint8_t>(_BV(WDCE) | _BV(WDE))),
                           "r"(value)
                         : "memory");
}

} // namespace

// Runs in .init3: after the stack and the zero register are set up (.init2), before .data
// and .bss are initialised (.init4). Naked: no prologue or return, it falls through.
extern "C" void spoonful_capture_reset_flags(void) __attribute__((naked, used, section(".init3")));
extern "C" void spoonful_capture_reset_flags(void)
{
    uint8_t flags = MCUSR;
    MCUSR = 0; // first: a set WDRF forces WDE on
    // The watchdog off, as wdt_disable() but without its interrupt guard and its read of
    // WDTCSR: interrupts are off here (SREG was cleared in .init2), and the timed sequence
    // writes WDCE and WDE whatever the register held.
    wdt_reset();
    watchdogWrite(0);
    if (flags == 0 && marker == kWatchdogMarker)
        flags = _BV(WDRF); // the bootloader took the flags, the marker tells
    marker = 0;
    savedFlags = flags;
}

namespace uno {

void watchdogBegin()
{
    wdt_reset();
    watchdogWrite(_BV(WDIE) | _BV(WDE) | _BV(WDP2) | _BV(WDP1)); // 1 s, interrupt then reset
}

void watchdogKick() { wdt_reset(); }

uint8_t resetFlags() { return savedFlags; }

spoonful::ResetCause resetCause()
{
    const uint8_t f = savedFlags;
    if (f & (_BV(PORF) | _BV(BORF)))
        return spoonful::ResetCause::PowerOn; // SRAM and everything else was lost
    if (f & _BV(WDRF))
        return spoonful::ResetCause::Watchdog;
    if (f & _BV(EXTRF))
        return spoonful::ResetCause::External;
    return spoonful::ResetCause::PowerOn;
}

} // namespace uno

// The main loop has not kicked for 1 s. Stop the pulses now (a pulse cut short is harmless,
// one held high for 16 ms is not), leave the marker and reset without a second timeout.
// Naked: it never returns, so nothing of the interrupted code is saved (8 B of flash); only the
// zero register, which a multiplication may have been using, is made zero for the code below.
ISR(WDT_vect, ISR_NAKED)
{
    __asm__ __volatile__("clr __zero_reg__");
    uno::servosHalt();
    marker = kWatchdogMarker;
    watchdogWrite(_BV(WDE)); // reset mode, 16 ms
    for (;;) {
    }
}
