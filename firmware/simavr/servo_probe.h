// servo_probe.h - what the Braccio would see on its six servo lines and the soft-start line.
//
// Each servo pin's high time is measured to the cycle and read as an angle the way a servo
// reads it: tenths = (us - 544) * 1800 / (2400 - 544). Interrupts that delay an edge make a
// single pulse a few microseconds off, so a change of pulse width counts only when the next
// pulse confirms it: two pulses in a row more than 4 us off the held width are a change (two,
// if they also differ from each other by more than 4 us), each dated by the rise of its pulse,
// and the later one becomes the held width. A lone pulse off the held width is jitter; two
// pulses within 4 us of it that agree to 1 us re-anchor it quietly (a step too small to count). The
// stop latency and "still" are read from those dated changes; a change is known one frame
// after it began.
// D12 (soft start) is watched as a duty cycle over the last 20 ms: off, ramping or full.
#ifndef SPOONFUL_AVRSIM_SERVO_PROBE_H
#define SPOONFUL_AVRSIM_SERVO_PROBE_H

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "simavr_api.h"

namespace avrsim {

class ServoProbe {
public:
    static constexpr int kJoints = 6;
    enum class Power { Off, Ramp, Full };

    bool attach(avr_t *avr);
    void tick(uint64_t now); // once a simulated millisecond: the soft-start watch

    // Angle in tenths of joint j's held (confirmed) pulse width, or -1 if the pin gave no pulse
    // in 40 ms. While the arm moves it lags by up to two frames.
    int angle(int joint, uint64_t now) const;
    int widthUs(int joint) const; // the held width, rounded; 0 before the first pulse
    // No confirmed change of any servo pulse for this long.
    bool still(uint64_t now, uint64_t cycles) const { return now - lastMotion_ >= cycles; }
    uint64_t lastMotion() const { return lastMotion_; }
    double powerDuty() const { return duty_; } // 0..1 over the last 20 ms
    Power power() const { return power_; }

    // Confirmed pulse-width changes: the latest rise of a change's first pulse in [from, to), or 0.
    uint64_t lastChangeIn(uint64_t from, uint64_t to) const;
    uint64_t firstChangeIn(uint64_t from, uint64_t to) const; // the earliest such rise, or 0
    uint64_t rises() const { return rises_; }         // servo pulses started, all pins
    uint64_t pulsesCut() const { return cut_; }       // pulses a reset ended early (see markReset)
    uint32_t longestPulseUs() const { return static_cast<uint32_t>(longest_ / 16); }
    bool anyHigh() const;

    // Called on every soft-start phase change (off, ramp, full) with the cycle it happened.
    std::function<void(Power, uint64_t)> onPower;
    // After markReset(), called once every servo pin has given its first pulse, with those
    // pulses' angles in tenths (single pulses: interrupt jitter of up to 6 us included).
    // A pulse under way at the reset is cut short by it (the pin goes low with the port): a
    // real servo sees that short pulse, but it is no pulse the firmware meant, so it is counted
    // apart and neither taken as a first pulse nor as a change of width.
    void markReset(uint64_t cycle);
    std::function<void(const int *tenths, uint64_t resetAt, uint64_t lastFirstRise)> onFirstPulses;

private:
    struct Pin {
        ServoProbe *owner = nullptr;
        int index = 0;
        bool high = false;
        uint64_t rise = 0;
        uint64_t lastFall = 0;
        uint32_t width = 0;      // last pulse, cycles
        bool haveHeld = false;
        uint32_t held = 0;       // the confirmed width
        bool candidate = false;  // one pulse off the held width, awaiting confirmation
        uint32_t candidateWidth = 0;
        uint64_t candidateRise = 0;
        // The last change, until the pulse after it: one that comes back to the width held
        // before takes it back (interrupt latency, two frames long), as if it had not been.
        bool tentative = false;
        uint32_t heldBefore = 0;
        uint64_t motionBefore = 0, changeRises[2] = {};
        uint64_t motionSerial = 0;
        bool awaitingFirst = false; // since markReset()
        bool cutByReset = false;    // high at markReset(): its fall ends a cut pulse
        uint32_t firstWidth = 0;
        uint64_t firstRise = 0;
    };
    static void onEdge(avr_irq_t *irq, uint32_t value, void *param);
    void edge(Pin &p, bool high, uint64_t now);

    avr_t *avr_ = nullptr;
    Pin pins_[kJoints + 1]; // the servos, then D12
    std::vector<uint64_t> changes_;
    uint64_t lastMotion_ = 0;
    uint64_t motionSerial_ = 0; // counts every setting of lastMotion_
    uint64_t resetAt_ = 0;
    int awaitingFirst_ = 0;
    uint64_t rises_ = 0;
    uint64_t cut_ = 0;
    uint64_t longest_ = 0;
    // Soft start: cumulative high time of D12, sampled each millisecond over 20 ms.
    uint64_t powerHigh_ = 0;
    uint64_t powerSamples_[21] = {};
    unsigned sampleIndex_ = 0;
    unsigned samples_ = 0;
    double duty_ = 0;
    Power power_ = Power::Off;
};

const char *powerName(ServoProbe::Power p);

} // namespace avrsim

#endif
