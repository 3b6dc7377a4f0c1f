// servo_probe.cpp - pulse decoding on the servo pins and the soft-start watch (servo_probe.h).
#include "servo_probe.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>

#include "uno_pins.h" // the sketch's own pin table: the probe watches what the firmware drives

namespace avrsim {

namespace {

// Interrupt latency moves single pulses by up to about 6 us (Timer0 and UART interrupts, at
// random), and the main loop's short cli() sections, which follow the frame, can shorten a
// pulse by about 3 us for two or three frames in a row. A change is a step of more than 4 us
// (0.4 degree, about a servo's dead band) that the next pulse confirms. While the console reads
// the whole state (about 40 replies in a row) the two together have been seen to shorten the
// first channel's pulse by 8-9 us in two frames running with the arm held still, then let it
// back: a change whose next pulse comes back to the width held before it is taken back.
constexpr uint32_t kJitterCycles = 4 * 16;
constexpr uint32_t kAgreeCycles = 16; // two pulses this close are the same command
constexpr uint64_t kSilentCycles = 40 * kCyclesPerMs; // two frames without a pulse
constexpr size_t kChangeLog = 8192;

char portOf(uint8_t pin) { return uno::onPortD(pin) ? 'D' : 'B'; }
int bitOf(uint8_t pin) { return pin < 8 ? pin : pin - 8; }

uint32_t difference(uint32_t a, uint32_t b) { return a > b ? a - b : b - a; }

} // namespace

const char *powerName(ServoProbe::Power p)
{
    switch (p) {
    case ServoProbe::Power::Off: return "off";
    case ServoProbe::Power::Ramp: return "ramp";
    case ServoProbe::Power::Full: return "full";
    }
    return "?";
}

bool ServoProbe::attach(avr_t *avr)
{
    avr_ = avr;
    for (int i = 0; i <= kJoints; ++i) {
        const uint8_t pin = i < kJoints ? uno::kServoPin[i] : uno::kSoftStartPin;
        avr_irq_t *irq = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(portOf(pin)), bitOf(pin));
        if (!irq)
            return false;
        pins_[i].owner = this;
        pins_[i].index = i;
        avr_irq_register_notify(irq, &ServoProbe::onEdge, &pins_[i]);
    }
    return true;
}

void ServoProbe::onEdge(avr_irq_t *, uint32_t value, void *param)
{
    Pin *p = static_cast<Pin *>(param);
    p->owner->edge(*p, value != 0, p->owner->avr_->cycle);
}

void ServoProbe::edge(Pin &p, bool high, uint64_t now)
{
    if (high == p.high)
        return;
    p.high = high;
    if (high) {
        p.rise = now;
        if (p.index < kJoints)
            ++rises_;
        return;
    }
    const uint32_t w = static_cast<uint32_t>(now - p.rise);
    p.lastFall = now;
    if (p.index == kJoints) {
        powerHigh_ += w;
        return;
    }
    if (p.cutByReset) {
        p.cutByReset = false;
        ++cut_;
        return;
    }
    if (w > longest_)
        longest_ = w;
    if (p.awaitingFirst) {
        p.awaitingFirst = false;
        p.firstWidth = w;
        p.firstRise = p.rise;
        if (--awaitingFirst_ == 0 && onFirstPulses) {
            int tenths[kJoints];
            uint64_t last = 0;
            for (int i = 0; i < kJoints; ++i) {
                tenths[i] = static_cast<int>(std::lround((pins_[i].firstWidth / 16.0 - 544.0) * 1800.0 / 1856.0));
                last = std::max(last, pins_[i].firstRise);
            }
            onFirstPulses(tenths, resetAt_, last);
        }
    }
    const uint32_t previous = p.width;
    p.width = w;
    if (p.tentative) {
        p.tentative = false;
        if (difference(w, p.heldBefore) <= kJitterCycles) {
            for (uint64_t rise : p.changeRises) {
                for (size_t i = changes_.size(); rise && i-- > 0;) {
                    if (changes_[i] == rise) {
                        changes_.erase(changes_.begin() + static_cast<std::ptrdiff_t>(i));
                        break;
                    }
                }
            }
            if (p.motionSerial == motionSerial_)
                lastMotion_ = p.motionBefore; // no other pin has moved since
            p.held = p.heldBefore;
            p.candidate = false;
            return;
        }
    }
    if (!p.haveHeld) {
        p.haveHeld = true;
        p.held = w;
        changes_.push_back(p.rise);
        lastMotion_ = p.rise;
        ++motionSerial_;
    } else if (difference(w, p.held) <= kJitterCycles) {
        // Near the held width: jitter, or a step too small to count. Two pulses that agree
        // to 1 us re-anchor the held width, so small steps do not pile up into a false change.
        if (difference(w, previous) <= kAgreeCycles)
            p.held = w;
        p.candidate = false;
    } else if (p.candidate) {
        // Two pulses in a row off the held width: a change (or a move), not jitter. Both are
        // changes if they differ from each other too.
        p.tentative = true;
        p.heldBefore = p.held;
        p.motionBefore = lastMotion_;
        p.changeRises[0] = p.candidateRise;
        p.changeRises[1] = 0;
        changes_.push_back(p.candidateRise);
        if (difference(w, p.candidateWidth) > kJitterCycles) {
            changes_.push_back(p.rise);
            p.changeRises[1] = p.rise;
        }
        lastMotion_ = p.rise;
        p.motionSerial = ++motionSerial_;
        p.held = w;
        p.candidate = false;
    } else {
        p.candidate = true;
        p.candidateWidth = w;
        p.candidateRise = p.rise;
    }
    if (changes_.size() > kChangeLog)
        changes_.erase(changes_.begin(), changes_.begin() + kChangeLog / 2);
}

int ServoProbe::angle(int joint, uint64_t now) const
{
    if (joint < 0 || joint >= kJoints)
        return -1;
    const Pin &p = pins_[joint];
    if (!p.haveHeld || (!p.high && now - p.lastFall > kSilentCycles))
        return -1;
    const double us = p.held / 16.0;
    return static_cast<int>(std::lround((us - 544.0) * 1800.0 / (2400.0 - 544.0)));
}

int ServoProbe::widthUs(int joint) const
{
    if (joint < 0 || joint >= kJoints)
        return 0;
    return static_cast<int>(std::lround(pins_[joint].held / 16.0));
}

void ServoProbe::markReset(uint64_t cycle)
{
    resetAt_ = cycle;
    awaitingFirst_ = kJoints;
    for (int i = 0; i < kJoints; ++i) {
        pins_[i].awaitingFirst = true;
        pins_[i].cutByReset = pins_[i].high;
    }
}

bool ServoProbe::anyHigh() const
{
    for (int i = 0; i < kJoints; ++i)
        if (pins_[i].high)
            return true;
    return false;
}

uint64_t ServoProbe::lastChangeIn(uint64_t from, uint64_t to) const
{
    uint64_t last = 0;
    for (uint64_t c : changes_)
        if (c >= from && c < to && c > last)
            last = c;
    return last;
}

uint64_t ServoProbe::firstChangeIn(uint64_t from, uint64_t to) const
{
    uint64_t first = 0;
    for (uint64_t c : changes_)
        if (c >= from && c < to && (first == 0 || c < first))
            first = c;
    return first;
}

void ServoProbe::tick(uint64_t now)
{
    // High time so far, counting a pulse that is still high up to now.
    const Pin &d12 = pins_[kJoints];
    const uint64_t high = powerHigh_ + (d12.high ? now - d12.rise : 0);
    powerSamples_[sampleIndex_] = high;
    const unsigned window = 20;
    const unsigned oldest = (sampleIndex_ + 21 - window) % 21;
    sampleIndex_ = (sampleIndex_ + 1) % 21;
    if (samples_ <= window) {
        ++samples_;
        return;
    }
    duty_ = static_cast<double>(high - powerSamples_[oldest]) / (window * kCyclesPerMs);
    Power p = duty_ <= 0.0 ? Power::Off : duty_ >= 0.999 ? Power::Full : Power::Ramp;
    if (p != power_) {
        power_ = p;
        if (onPower)
            onPower(p, now);
    }
}

} // namespace avrsim
