// uno_watchdog.h - the watchdog (1 s) and why the chip last reset.
//
// The reset flags (MCUSR) are saved and cleared in .init3, before the C runtime, and the
// watchdog is turned off there: after a watchdog reset it stays on with its shortest timeout
// and would otherwise reset the chip again before main() (a reset loop).
//
// The Uno's bootloader (optiboot 4.4) reads and clears MCUSR itself, so a sketch started
// through it usually finds no flags at all. To still tell a watchdog reset, the watchdog runs
// in interrupt-and-reset mode: its first timeout runs an interrupt that stops the servo pulses,
// leaves a marker in .noinit SRAM (kept across the reset) and resets 16 ms later. With no
// flags and no marker the cause is reported as PowerOn.
#ifndef SPOONFUL_UNO_WATCHDOG_H
#define SPOONFUL_UNO_WATCHDOG_H

#include <stdint.h>

#include "src/hal.h"

namespace uno {

void watchdogBegin(); // 1 s timeout, interrupt then reset; with interrupts off (UnoHal::begin)
void watchdogKick();
spoonful::ResetCause resetCause();
uint8_t resetFlags(); // MCUSR as found at start-up (or WDRF from the marker)

} // namespace uno

#endif
