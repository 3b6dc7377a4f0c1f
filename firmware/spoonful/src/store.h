// store.h - the settings in the EEPROM, with a layout version and a checksum.
//
// Bad content of any kind (blank chip, other layout, wrong checksum, a value out of range)
// yields the defaults and a reason: the arm never moves to a pose read from garbage.
#ifndef SPOONFUL_STORE_H
#define SPOONFUL_STORE_H

#include <stdint.h>
#include "hal.h"
#include "settings.h"

namespace spoonful {

enum class StoreStatus : uint8_t {
    Ok = 0,
    Blank,       // never written (all 0xFF), the normal state of a new Uno
    BadHeader,   // another program's data, or another layout version
    BadChecksum, // torn write or worn cell
    BadContent,  // checksum fine but a value out of range (written by a buggy build)
};

// Reads the store into s. On anything but Ok, s holds the defaults.
StoreStatus storeLoad(Hal &hal, Settings &s);
// Checks the header and checksum without touching any settings in RAM.
StoreStatus storeCheck(Hal &hal);
// The numeric settings of the stored image (call after storeCheck() said Ok).
void storeReadValues(Hal &hal, int16_t values[proto::kNumericSettings]);
// Writes s (only bytes that differ, to spare the cells) and reads it back. False on mismatch.
bool storeSave(Hal &hal, const Settings &s);
// Bytes of EEPROM the layout uses, header included.
uint16_t storeBytes();

} // namespace spoonful

#endif
