// motion.h - joint-space motion, stepped once per 20 ms servo frame.
//
// A move takes every joint from where it is to its target on one minimum-jerk profile
// (s^3 (10 - 15 s + 6 s^2)), timed so the joint that travels furthest peaks at the requested
// speed. Because all joints share the same profile, they start and arrive together and every
// linear combination of them moves monotonically from start to end - in particular the spoon's
// pitch theta2 + theta3 + theta4, so a move between two level poses keeps the spoon level all
// the way. (The Braccio library steps each joint one degree per pass instead: the joints
// finish at different times and the spoon tilts on the way.)
//
// Jogging uses tracking instead of profiles: each frame the joints step towards the jog target
// at the jog speed, all scaled to arrive together, so a stream of small jog targets glides.
// Integer arithmetic only, so the Uno and the host compute the same pulses.
#ifndef SPOONFUL_MOTION_H
#define SPOONFUL_MOTION_H

#include <stdint.h>
#include "protocol.h"

namespace spoonful {

class Motion {
public:
    static constexpr uint16_t kFrameMs = 20;

    void begin(const int16_t pose[proto::kJoints]); // hold here, nothing moving
    // Profiled move from the present output to target, fastest joint at degPerS (deg/s).
    void moveTo(const int16_t target[proto::kJoints], uint16_t degPerS);
    // Tracking move (jogging) towards target at degPerS.
    void track(const int16_t target[proto::kJoints], uint16_t degPerS);
    // Stop: the next frame repeats the one on the wire now, and nothing moves after it.
    // Also takes back a step that a safety check refused.
    void hold();
    // Once per frame. Returns true on the frame a move arrives.
    bool step();

    bool moving() const { return mode_ != Mode::Still; }
    const int16_t *output() const { return out_; } // written for the next frame
    const int16_t *shown() const { return shown_; } // on the wire this frame
    const int16_t *target() const { return to_; }
    uint16_t framesLeft() const { return mode_ == Mode::Profile ? frames_ - frame_ : 0; }

    // Frames a profiled move of the given largest joint travel (tenths) takes at degPerS.
    static uint16_t profileFrames(uint16_t maxTravel, uint16_t degPerS);

private:
    enum class Mode : uint8_t { Still, Profile, Track };
    Mode mode_ = Mode::Still;
    int16_t from_[proto::kJoints] = {};
    int16_t to_[proto::kJoints] = {};
    int16_t out_[proto::kJoints] = {};
    int16_t shown_[proto::kJoints] = {};
    uint16_t frames_ = 0, frame_ = 0;
    uint16_t trackStep_ = 0; // tenths per frame for the furthest joint
};

} // namespace spoonful

#endif
