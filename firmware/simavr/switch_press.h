// switch_press.h - presses of the accessibility switches timed on the chip's clock.
//
// "switch N down|up" acts when the harness reads the line, so the length of a press made of two
// commands is whatever the wall clock put between them, several times longer in simulated time
// at --speed 0 and longer still on a loaded machine: a test could not tell a short press from a
// long one. A Press is laid out in simulated milliseconds instead, with contact bounce as a
// real switch has it: at each end the contact springs back `bounces` times, 1 ms each, before it
// settles (2 * bounces + 1 changes), so the firmware's debounce sees 2 * bounces changes to
// filter at either end (its "[bounce N K]" counts them, when its loop samples every one).
#ifndef SPOONFUL_AVRSIM_SWITCH_PRESS_H
#define SPOONFUL_AVRSIM_SWITCH_PRESS_H

#include <cstdint>
#include <functional>
#include <vector>

namespace avrsim {

class SwitchPresses {
public:
    static constexpr int kSwitches = 2;
    static constexpr unsigned kMaxBounces = 50;

    // Switch which0 closes at nowMs (or at the next tick, if the one of nowMs has been) and
    // opens holdMs after its first contact; replaces any press of that switch under way.
    void press(uint8_t which0, uint64_t nowMs, uint32_t holdMs, unsigned bounces);
    void cancel(uint8_t which0); // "switch N down|up": the person's hand takes over
    // Every change due by nowMs, in order, through set(which0, closed).
    void tick(uint64_t nowMs, const std::function<void(uint8_t, bool)> &set);

private:
    struct Change {
        uint64_t ms;
        bool closed;
    };
    void settle(uint8_t which0, uint64_t atMs, bool closed, unsigned bounces);

    std::vector<Change> changes_[kSwitches]; // in time order
    uint64_t ticked_ = 0;                    // the last tick's ms
    bool anyTick_ = false;
};

} // namespace avrsim

#endif
