// switches.cpp - see switches.h.
//
// The filter waits for quiet rather than counting equal samples: the loop's passes vary from
// microseconds to tens of milliseconds (an EEPROM write, an I2C poll), and a level that has
// not changed for the debounce time is settled however many samples saw it.
#include "codegen.h" // first: see codegen.h
#include "switches.h"

namespace spoonful {

Contact::Sample Contact::sample(bool closed, uint16_t now, uint8_t debounceMs, uint16_t holdMs)
{
    Sample out = {Change::None, 0};
    uint8_t f = flags_;
    if (!(f & kSeen)) {
        // Before the first sample nothing is known: the contact is taken as open, so a closed
        // first sample is a change that settles like any other, unarmed.
        f |= kSeen;
        changedAt_ = now;
        if (closed) {
            f |= kRaw;
            edges_ = 1;
        }
        flags_ = f;
        return out;
    }
    if (closed != ((f & kRaw) != 0)) {
        f ^= kRaw;
        changedAt_ = now;
        if (edges_ < 255)
            ++edges_;
    }
    const bool quiet = static_cast<uint16_t>(now - changedAt_) >= debounceMs;
    if (edges_ > 0 && quiet) {
        const bool level = (f & kRaw) != 0;
        const bool changed = level != ((f & kStable) != 0);
        out.bounces = static_cast<uint8_t>(edges_ - (changed ? 1 : 0));
        edges_ = 0;
        if (changed) {
            f ^= kStable;
            if (level) {
                f &= static_cast<uint8_t>(~(kCounts | kHeld));
                if (f & kArmed) {
                    f |= kCounts;
                    pressedAt_ = changedAt_; // when the contact closed for good
                    out.change = Change::Down;
                }
            } else {
                if ((f & (kCounts | kHeld)) == kCounts)
                    out.change = Change::Press;
                f &= static_cast<uint8_t>(~kCounts);
            }
        }
    } else if ((f & (kCounts | kHeld | kRaw | kStable)) == (kCounts | kRaw | kStable) &&
               static_cast<uint16_t>(now - pressedAt_) >= holdMs) {
        // Held closed (not bouncing open) for the hold time: a long press, reported now.
        f |= kHeld;
        out.change = Change::Hold;
    }
    if (!(f & kRaw) && edges_ == 0 && quiet)
        f |= kArmed; // settled open: from now on a press counts
    flags_ = f;
    return out;
}

} // namespace spoonful
