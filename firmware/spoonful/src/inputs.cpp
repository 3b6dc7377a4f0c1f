// inputs.cpp - see inputs.h.
//
// Time stamps are the low 16 bits of millis(), as in zx.h: every span timed here (debounce,
// hold, scan pace, hover dwell) is far below the 65.5 s that 16 bits count, and the loop
// passes far more often than that.
#include "codegen.h" // first: see codegen.h
#include "inputs.h"

namespace spoonful {

using Gesture = ZxSensor::Gesture;

void Inputs::push(InputKind k, uint8_t a, uint8_t b)
{
    uint8_t at;
    if (count_ < kQueue) {
        at = static_cast<uint8_t>((head_ + count_++) % kQueue);
    } else if (k == InputKind::Stop) {
        at = static_cast<uint8_t>((head_ + kQueue - 1) % kQueue); // a stop is never lost
    } else {
        return;
    }
    queue_[at] = InputOutput{k, a, b};
}

InputOutput Inputs::take()
{
    if (count_ == 0)
        return InputOutput{InputKind::None, 0, 0};
    InputOutput o = queue_[head_];
    head_ = static_cast<uint8_t>((head_ + 1) % kQueue);
    --count_;
    return o;
}

void Inputs::poll(const InputSettings &s, const InputPass &p)
{
    const uint16_t now = static_cast<uint16_t>(p.now);
    if (s.switches != mode_) {
        // Switches plugged in, moved or turned off: each is armed afresh once seen open. Zero
        // bytes are a Contact as after power-up; cleared as one run of bytes rather than field
        // by field (34 B less of the Uno's flash).
        uint8_t *c = reinterpret_cast<uint8_t *>(contact_);
        for (uint8_t i = 0; i < sizeof contact_; ++i)
            c[i] = 0;
        mode_ = s.switches;
        scanLeft_ = latched_ = 0;
    }
    if (scanLeft_ && !p.ready) {
        // Something else set the arm going (a voice order, the console): the offer is over.
        scanLeft_ = latched_ = selected_ = 0;
        push(InputKind::ScanEnd);
    }
    switchPass(s, p, now);
    if (s.switches == 1 && scanLeft_)
        scanPass(s, p, now);
    gesturePass(s, p, now);
}

void Inputs::switchPass(const InputSettings &s, const InputPass &p, uint16_t now)
{
    const uint8_t n = s.switches < 2 ? s.switches : 2;
    uint8_t closed = p.closed; // switch i's contact in bit 0 on pass i
    for (uint8_t i = 0; i < n; ++i, closed = static_cast<uint8_t>(closed / 2u)) {
        Contact::Sample r = contact_[i].sample((closed & 1) != 0, now, s.debounceMs, s.holdMs);
        if (r.bounces)
            push(InputKind::Bounce, i, r.bounces);
        switch (r.change) {
        case Contact::Change::Down:
            // The scan's press serves what was offered when it went down, not what the scan
            // may have moved on to by the release (a slow hand is not a wrong order).
            latched_ = scanLeft_ ? static_cast<uint8_t>(offered_ + 1) : 0;
            break;
        case Contact::Change::Press:
            push(InputKind::Press, i);
            shortPress(s, p, i, now);
            break;
        case Contact::Change::Hold:
            push(InputKind::Hold, i);
            stop();
            break;
        default:
            break;
        }
    }
}

// Out of line: inlined by LTO into the switches' pass it cost 22 B more of the Uno's flash.
__attribute__((noinline)) void Inputs::shortPress(const InputSettings &s, const InputPass &p, uint8_t sw, uint16_t now)
{
    // While the robot is busy, or the other switch is being held for a stop, a short press
    // orders nothing: the stop is what the person means.
    if (!p.ready || contact_[sw ^ 1].held()) {
        push(InputKind::Ignored, static_cast<uint8_t>(InputIgnored::Busy));
        return;
    }
    if (s.switches == 1) {
        if (latched_) {
            serve(static_cast<uint8_t>(latched_ - 1));
        } else {
            // Asleep: the press wakes the scan, which starts at the bowl served last.
            scanLeft_ = static_cast<uint8_t>(kScanRounds * bowls(s));
            offer(last_ < bowls(s) ? last_ : 0, now);
        }
        return;
    }
    // Two switches: step, or serve what is selected. A serve with nothing selected only shows
    // the bowl it would serve: nothing is served that was not shown first.
    if (sw == 0 || !selected_ || selected_ > bowls(s))
        step(s, sw == 0 ? 1 : 0);
    else
        serve(static_cast<uint8_t>(selected_ - 1));
}

void Inputs::scanPass(const InputSettings &s, const InputPass &, uint16_t now)
{
    // A press under way holds the offer still until it is decided.
    if (contact_[0].down() || static_cast<uint16_t>(now - offeredAt_) < s.scanMs)
        return;
    if (--scanLeft_ == 0) {
        selected_ = 0;
        push(InputKind::ScanEnd);
        return;
    }
    offer(static_cast<uint8_t>((offered_ + 1) % bowls(s)), now);
}

void Inputs::gesturePass(const InputSettings &s, const InputPass &p, uint16_t now)
{
    if (!s.gestures) {
        hover_ = false;
        return;
    }
    // A hover serves only while the hand stays, the chosen bowl stays chosen, and the spoon
    // is away from the face.
    if (hover_ && (!p.handInRange || !p.ready || p.nearMouth || !selected_))
        hover_ = false;
    const Gesture g = p.gesture;
    if (g == Gesture::None || g == Gesture::Up) {
        if (hover_ && static_cast<uint16_t>(now - hoverAt_) >= s.dwellMs)
            serve(static_cast<uint8_t>(selected_ - 1));
        return;
    }
    if (p.nearMouth) {
        push(InputKind::Ignored, static_cast<uint8_t>(InputIgnored::Mouth));
        return;
    }
    if (!p.ready) {
        push(InputKind::Ignored, static_cast<uint8_t>(InputIgnored::Busy));
        return;
    }
    if (g == Gesture::Hover) {
        if (selected_ && !hover_) {
            hover_ = true;
            hoverAt_ = now;
        }
        return;
    }
    step(s, g == Gesture::Right ? 1 : -1);
}

void Inputs::stop() { settle(InputKind::Stop, 0); }

// A stop or a serve ends the choice under way: nothing selected, no scan, no hover. Out of
// line: one body for both (20 B less of the Uno's flash).
__attribute__((noinline)) void Inputs::settle(InputKind k, uint8_t bowl0)
{
    selected_ = scanLeft_ = latched_ = 0;
    hover_ = false;
    push(k, bowl0);
}

// The first step shows where stepping starts (the bowl served last); later ones move on.
void Inputs::step(const InputSettings &s, int8_t by)
{
    const uint8_t n = bowls(s);
    uint8_t b;
    if (!selected_ || selected_ > n)
        b = last_ < n ? last_ : 0;
    else {
        // selected_ is 1..n here and by -1..1: a step wraps round at either end (no division).
        b = static_cast<uint8_t>(selected_ - 1 + by);
        if (b == 0xFF)
            b = static_cast<uint8_t>(n - 1);
        else if (b >= n)
            b = 0;
    }
    scanLeft_ = latched_ = 0;
    select(b);
}

void Inputs::select(uint8_t bowl0)
{
    selected_ = static_cast<uint8_t>(bowl0 + 1);
    hover_ = false;
    push(InputKind::Select, bowl0);
}

void Inputs::offer(uint8_t bowl0, uint16_t now)
{
    offered_ = bowl0;
    offeredAt_ = now;
    selected_ = static_cast<uint8_t>(bowl0 + 1);
    push(InputKind::Offer, bowl0);
}

void Inputs::serve(uint8_t bowl0)
{
    last_ = bowl0;
    settle(InputKind::Serve, bowl0);
}

} // namespace spoonful
