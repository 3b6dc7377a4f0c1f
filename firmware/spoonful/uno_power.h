// uno_power.h - the Braccio shield's soft-start line (D12) as a power level.
//
// 0 holds D12 LOW (servos unpowered), 255 holds it HIGH (full power); a level in between is a
// software PWM at 2 kHz with a duty of about level/255, made by Timer2 interrupts, so the ramp
// (decided by the logic) never blocks the sketch. At 0 and 255 Timer2 is stopped entirely.
//
// The official library does the same by hand: D12 HIGH for about 80 us then LOW for about
// 450 us (a 15% duty, period about 0.53 ms) for about 6 s, then HIGH for good.
#ifndef SPOONFUL_UNO_POWER_H
#define SPOONFUL_UNO_POWER_H

#include <stdint.h>

namespace uno {

void powerBegin();              // D12 an output, LOW; with interrupts off (UnoHal::begin)
void powerSet(uint8_t level);
uint8_t powerLevel();

// High time in 2 us ticks of a 250-tick (500 us) period, kept 4 ticks away from both ends so
// that a late interrupt cannot swap the two edges (see uno_power.cpp).
constexpr uint8_t kPowerPeriodTicks = 250;
constexpr uint8_t kPowerMinHigh = 4;
constexpr uint8_t kPowerMaxHigh = kPowerPeriodTicks - 5;
// The nearest tick to level * 250 / 255, clamped to those bounds.
constexpr uint8_t powerHighTicksExact(uint8_t level)
{
    return static_cast<uint8_t>(
        (static_cast<uint16_t>(level) * kPowerPeriodTicks + 127) / 255 < kPowerMinHigh ? kPowerMinHigh
        : (static_cast<uint16_t>(level) * kPowerPeriodTicks + 127) / 255 > kPowerMaxHigh ? kPowerMaxHigh
        : (static_cast<uint16_t>(level) * kPowerPeriodTicks + 127) / 255);
}
constexpr uint8_t powerClamp(uint8_t ticks)
{
    return ticks < kPowerMinHigh ? kPowerMinHigh : ticks > kPowerMaxHigh ? kPowerMaxHigh : ticks;
}
// The same by a multiplication and the high byte, without the division (some 200 cycles and
// 20 B of flash): equal for every level between 0 and 255, which are not PWM (checked below).
constexpr uint8_t powerHighTicks(uint8_t level)
{
    return powerClamp(static_cast<uint8_t>((static_cast<uint16_t>(level) * 251u + 125u) >> 8));
}
constexpr bool powerTicksAgree(uint8_t level = 1)
{
    return level == 255 || (powerHighTicks(level) == powerHighTicksExact(level)
                            && powerTicksAgree(static_cast<uint8_t>(level + 1)));
}
static_assert(powerTicksAgree(), "the high time is the nearest tick to level/255 of the period");
static_assert(powerHighTicks(1) == kPowerMinHigh && powerHighTicks(128) == 125
                  && powerHighTicks(254) == kPowerMaxHigh,
              "duty about level/255");

} // namespace uno

#endif
