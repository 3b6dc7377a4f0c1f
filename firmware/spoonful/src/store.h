// store.h - the settings in the EEPROM, with a layout version and a checksum.
//
// Bad content of any kind (blank chip, other layout, wrong checksum, a value out of range)
// yields the defaults and a reason: the arm never moves to a pose read from garbage.
#ifndef SPOONFUL_STORE_H
#define SPOONFUL_STORE_H

#include <stdint.h>
#include "board.h"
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
StoreStatus storeLoad(Board &hal, Settings &s);
// Checks the header and checksum without touching any settings in RAM.
StoreStatus storeCheck(Board &hal);
// The numeric settings of the stored image (call after storeCheck() said Ok).
void storeReadValues(Board &hal, int16_t values[proto::kNumericSettings]);
// Writes s (only bytes that differ, to spare the cells) and reads it back. False on mismatch.
bool storeSave(Board &hal, const Settings &s);
// Bytes of EEPROM the layout uses, header included.
uint16_t storeBytes();
// Whether every taught pose of s is above s's table plane (and arm, if given, too): valid
// fields can still disagree, and a set that fails this is neither loaded nor saved.
bool posesAboveTable(const Settings &s, const int16_t *arm = nullptr);

// The settings in RAM and what the EEPROM holds of them: their one owner. Commands change the
// settings through edit() and say so with edited(); save() ($W) and load() ($L) are the only
// ways the two meet after start-up, and each says whether RAM and EEPROM agree again.
// Zero bytes until begin(), like every part of the Robot (robot.h).
class SettingsStore {
public:
    void begin(Board &hal) { load(hal); }
    const Settings &settings() const { return settings_; }
    Settings &edit() { return settings_; }
    void edited() { unsaved_ = true; }
    bool unsaved() const { return unsaved_; }
    StoreStatus status() const { return status_; }
    bool save(Board &hal);        // false when the EEPROM did not take them
    StoreStatus load(Board &hal); // anything but Ok leaves the defaults, as at start-up
    // $L and $D bring a whole new set: would the arm at `arm` stay above the table plane
    // under the stored (fromStore) or the factory values?
    bool keepsAbove(Board &hal, bool fromStore, const int16_t *arm);
    void defaults()             // $D: the factory settings, not yet saved
    {
        loadDefaults(settings_);
        unsaved_ = true;
    }

private:
    // The flags ahead of the settings: the AVR reaches them from the object's address in one
    // instruction.
    StoreStatus status_ = StoreStatus::Ok;
    bool unsaved_ = false;
    Settings settings_ = {};
};

} // namespace spoonful

#endif
