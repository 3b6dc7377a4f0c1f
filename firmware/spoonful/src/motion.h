// motion.h - joint-space motion, stepped once per 20 ms servo frame.
//
// A move takes every joint from where it is to its target on one trapezoidal profile (speed
// rising evenly, holding, falling evenly), timed so the joint that travels furthest stays within
// the requested speed and acceleration: the quickest move those two limits allow.
// Because all joints share the same profile, they start and arrive together and every linear
// combination of them moves monotonically from start to end - in particular the spoon's pitch
// theta2 + theta3 + theta4, so a move between two level poses keeps the spoon level all the
// way. (The Braccio library steps each joint one degree per pass instead: the joints finish at
// different times and the spoon tilts on the way.) The profile starts with its full
// acceleration (a minimum-jerk one starts with none), so the arm is visibly on its way within a
// frame or two; its speed is continuous, its acceleration bounded.
//
// A move to a via pose may be passed rather than stopped at: once it is slowing down for it and
// its fastest joint is below the move's pass speed, handover() says so, and the next moveTo() starts
// at once, overlapping its end. The output is the sum of both profiles, so the speed never steps
// and the corner is rounded inside the triangle of the two moves; the pitch of a passed via is
// reached as the next move starts. The next move never ends before the first.
//
// Jogging uses tracking instead of profiles: each frame the joints step towards the jog target
// at the jog speed, all scaled to arrive together, so a stream of small jog targets glides.
// Integer arithmetic only, so the Uno and the host compute the same pulses.
#ifndef SPOONFUL_MOTION_H
#define SPOONFUL_MOTION_H

#include <stdint.h>
#include "protocol.h"

namespace spoonful {

// a + (b - a) * part / whole, truncated towards a: exact at both ends. |b - a| * part < 2^31.
int16_t partWay(int16_t a, int16_t b, uint32_t part, uint32_t whole);

class Motion {
public:
    static constexpr uint16_t kFrameMs = 20;

    void begin(const int16_t pose[proto::kJoints]); // hold here, nothing moving
    // Profiled move to target, fastest joint at most degPerS (deg/s), reaching it in rampFrames
    // (so accelerating at most degPerS / (rampFrames * 20 ms)). From
    // the present output; or, while handover() is true, from the target of the move under way,
    // blending into its end. passBelow (tenths of a degree a frame, 0: none) makes the target a
    // via pose that the next move may pass once the fastest joint is slower than that.
    void moveTo(const int16_t target[proto::kJoints], uint16_t degPerS, uint8_t rampFrames,
                uint8_t passBelow = 0);
    // Tracking move (jogging) towards target at degPerS.
    void track(const int16_t target[proto::kJoints], uint16_t degPerS);
    // The same towards the present output with the base and the wrist pitch at these (a nod).
    void trackBaseWrist(int16_t base, int16_t wristPitch, uint16_t degPerS)
    {
        track(out_, degPerS);
        to_[proto::Base] = base;
        to_[proto::WristPitch] = wristPitch;
    }
    // Stop: the next frame repeats the one on the wire now, and nothing moves after it.
    // Also takes back a step that a safety check refused.
    void hold();
    // Once per frame. Returns true on the frame a move arrives: its last pulse is on the wire.
    bool step();
    // The move under way ends at a via pose and its successor may start now.
    bool handover() const;

    bool moving() const { return mode_ != Mode::Still; }
    // A move begun since a step that found the arm still: the caller may step it at once
    // rather than wait for the next frame (a move planned on an arrival's frame is not one).
    bool starting() const { return idle_ && mode_ != Mode::Still; }
    const int16_t *output() const { return out_; } // written for the next frame
    const int16_t *shown() const { return shown_; } // on the wire this frame
    const int16_t *target() const { return to_; }
    uint16_t framesLeft() const { return mode_ == Mode::Profile ? frames_ - frame_ : 0; }

    // Frames a profiled move of the given largest joint travel (tenths) takes (see moveTo).
    static uint16_t profileFrames(uint16_t maxTravel, uint16_t degPerS, uint16_t rampFrames);

private:
    // frames and ramp (in: the ramp wanted) of a move of travel tenths at degPerS.
    static void timing(uint16_t travel, uint16_t degPerS, uint16_t &frames, uint16_t &ramp);
    enum class Mode : uint8_t { Still, Profile, Track };
    // The single values ahead of the poses: within the first 64 bytes, the AVR reaches each
    // with one instruction from the object's address.
    Mode mode_ = Mode::Still;
    uint8_t passBelow_ = 0;  // the move ends at a via pose: see moveTo
    uint8_t lastStep_ = 0;   // tenths the fastest joint moved in the last frame
    bool idle_ = false;      // the last step found the arm still (see starting())
    // The passed move runs from_ -> via_ (frames framesA_, now at frameA_), the present one
    // via_ -> to_; with no move to blend, from_ = via_ and framesA_ = 0.
    uint16_t framesA_ = 0, frameA_ = 0, rampA_ = 0;
    uint16_t frames_ = 0, frame_ = 0, ramp_ = 0; // ramp: frames of speeding up, and of slowing
    uint16_t trackStep_ = 0; // tenths per frame for the furthest joint
    int16_t from_[proto::kJoints] = {};
    int16_t via_[proto::kJoints] = {};
    int16_t to_[proto::kJoints] = {};
    int16_t out_[proto::kJoints] = {};
    int16_t shown_[proto::kJoints] = {};
};

} // namespace spoonful

#endif
