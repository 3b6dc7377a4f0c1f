// feeding_check.cpp - the cycle's path checks: every bowl's whole cycle checked against the
// table plane ahead of time, one segment a frame while the robot is idle, and the check an
// order makes before anything moves. See feeding.h.
#include "codegen.h" // first: see codegen.h
#include "feeding.h"
#include "kinematics.h"

#include <string.h>

namespace spoonful {

using proto::Error;

// Fletcher's two sums over the settings: what the path checks depend on (poses, calibration,
// table) changes it. The per-frame table check (robot.cpp) stays behind it whatever happens.
uint16_t FeedingCycle::settingsKey() const { return twoSums(settings_, sizeof(Settings)); }

// Modulo 256, to spare the Uno a division: they catch swapped and zeroed bytes alike.
uint16_t twoSums(const void *bytes, uint16_t n)
{
    const uint8_t *p = static_cast<const uint8_t *>(bytes);
    uint8_t a = 0x5A, b = 0xC3;
    for (uint16_t i = 0; i < n; ++i) {
        a = static_cast<uint8_t>(a + p[i]);
        b = static_cast<uint8_t>(b + a);
    }
    return static_cast<uint16_t>((b << 8) | a);
}

// Out of line: the check ahead and the order's check share it (and its two poses on the stack).
__attribute__((noinline)) bool FeedingCycle::segmentAbove(uint8_t bowl0, uint8_t seg, const int16_t *from)
{
    int16_t a[proto::kJoints], b[proto::kJoints];
    if (!from)
        from = cyclePose(bowl0, seg, a);
    return pathAboveTable(*settings_, from, cyclePose(bowl0, static_cast<uint8_t>(seg + 1), b));
}

// Work that depends only on the poses and the calibration is done when they change, not when
// food is ordered: while the robot is idle, one segment of every bowl's cycle a frame.
void FeedingCycle::checkAhead()
{
    uint16_t key = settingsKey();
    if (key != checkedKey_) {
        checkedKey_ = key;
        checkedOk_ = checkedBad_ = 0;
        checkNext_ = checkBowl_ = 0;
        return;
    }
    uint8_t bowl0 = checkBowl_, seg = checkNext_;
    if (bowl0 >= proto::kMaxBowls)
        return;
    uint8_t bit = static_cast<uint8_t>(1u << bowl0);
    if (!segmentAbove(bowl0, seg, nullptr))
        checkedBad_ |= bit;
    if (++checkNext_ == kCycleSteps) {
        if (!(checkedBad_ & bit))
            checkedOk_ |= bit;
        checkNext_ = 0;
        ++checkBowl_;
    }
}

// The whole cycle's path, before anything moves: known already if checkAhead() has seen
// these settings, and then only the way from here to the bowl's approach is new.
Error FeedingCycle::checkCycle(uint8_t bowl0)
{
    const int16_t *from = motion_->output();
    uint16_t key = settingsKey();
    uint8_t bit = static_cast<uint8_t>(1u << bowl0);
    bool known = key == checkedKey_ && ((checkedOk_ | checkedBad_) & bit);
    if (known && (checkedBad_ & bit))
        return Error::BelowTable;
    const int16_t *rest = settings_->pose(proto::kSlotRest);
    const bool atRest = memcmp(from, rest, 2 * proto::kJoints) == 0;
    for (uint8_t i = 0; i < kCycleSteps; ++i) {
        if (known && (i > 0 || atRest))
            break;
        if (!segmentAbove(bowl0, i, from))
            return Error::BelowTable;
        from = nullptr; // from the next step on, the cycle's own poses
    }
    cycleKey_ = key;
    return Error::None;
}

} // namespace spoonful
