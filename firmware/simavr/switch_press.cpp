// switch_press.cpp - see switch_press.h.
#include "switch_press.h"

namespace avrsim {

void SwitchPresses::settle(uint8_t which0, uint64_t atMs, bool closed, unsigned bounces)
{
    std::vector<Change> &c = changes_[which0];
    for (unsigned i = 0; i < bounces; ++i) {
        c.push_back({atMs + 2 * i, closed});
        c.push_back({atMs + 2 * i + 1, !closed});
    }
    c.push_back({atMs + 2 * bounces, closed});
}

void SwitchPresses::press(uint8_t which0, uint64_t nowMs, uint32_t holdMs, unsigned bounces)
{
    which0 &= 1;
    if (bounces > kMaxBounces)
        bounces = kMaxBounces;
    // Two changes in one tick would be one (the last): the first contact comes at a tick of
    // its own, or the first bounce is lost.
    if (anyTick_ && nowMs <= ticked_)
        nowMs = ticked_ + 1;
    changes_[which0].clear();
    settle(which0, nowMs, true, bounces);
    // The release begins no sooner than the press has settled: a hold shorter than the bounce
    // is still one press.
    const uint64_t settled = nowMs + 2 * bounces + 1;
    const uint64_t release = nowMs + holdMs;
    settle(which0, release > settled ? release : settled, false, bounces);
}

void SwitchPresses::cancel(uint8_t which0) { changes_[which0 & 1].clear(); }

void SwitchPresses::tick(uint64_t nowMs, const std::function<void(uint8_t, bool)> &set)
{
    ticked_ = nowMs;
    anyTick_ = true;
    for (uint8_t i = 0; i < kSwitches; ++i) {
        std::vector<Change> &c = changes_[i];
        size_t due = 0;
        while (due < c.size() && c[due].ms <= nowMs)
            set(i, c[due++].closed);
        c.erase(c.begin(), c.begin() + static_cast<long>(due));
    }
}

} // namespace avrsim
