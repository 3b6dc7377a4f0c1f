// feeding_plan.cpp - the motion each state of the cycle asks for: its target, speed, ramp and
// where it may blend into the next. See feeding.h and docs/figures.md (motion through the
// whole cycle).
#include "codegen.h" // first: see codegen.h
#include "feeding.h"
#include "kinematics.h"

namespace spoonful {

using proto::Error;
using proto::Setting;
using proto::State;

namespace {
// Ramps: frames to full speed, so that the acceleration is speed / ramp and $speed and
// $approach scale time and acceleration alike (docs/figures.md: what the servos follow).
// Free moves: 0.18 s, 670 deg/s^2 at the factory 120 deg/s.
const uint8_t kRampFrames = 9;
// The first move, to the bowl's approach, with no food and passed as it slows down: its ramp
// sets only how the arm leaves, since the dip begins at the same frame whatever it is. 0.12 s
// (1,000 deg/s^2 at 120 deg/s): its second frame on the wire is 0.8 degree on the way, past a
// servo's dead band of some 4 us, rather than 0.5 (docs/figures.md).
const uint8_t kStartRamp = 6;
// The carry holds food: its acceleration, and its speed (the tip's centripetal acceleration on a
// turn), are what tilts the food; atan(a/g) < 4 degrees wants a tip acceleration under about
// 27 in/s^2, some 75 deg/s^2 of a joint at the spoon's reach. Where the mouth has no front pose
// the carry swings at that reach: 42% of the speed, 0.8 s ramps (63 deg/s^2).
const uint8_t kCarrySpeedPercent = 42, kCarryRamp = 40;
// The slow approach carries food too: from the front pose 0.26 s ramps (173 deg/s^2 at the
// factory 45 deg/s, 15% more than 0.2 s gave at 30 deg/s; the straight approach's tip is at
// most 5.4 in/s in spoonful-bench); without one, 0.52 s (87 deg/s^2), as its way swings the tip
// round as well.
const uint8_t kApproachRamp = 13, kSwingApproachRamp = 26;
const uint8_t kLiftPass = 10; // tenths of a degree a frame: 50 deg/s
// The way to the front pose (feeding.h kTurnStep), both of its steps at 80% of the speed: the
// spoon pulled in while the base makes 30% of its turn, with 0.6 s ramps (its fastest joint is
// the wrist, which keeps the spoon level and moves the tip little), passed as soon as it slows
// down; then the rest of the turn at the front pose's reach, some 12 in rather than the bowls'
// 19.5, where the speed costs the food less: kCarryRamp, 0.8 s. The two measured: a worst
// effective tilt of 4.6 degrees (docs/figures.md).
const uint8_t kTurnSpeedPercent = 80, kTurnRamp = 30;
} // namespace

// The cycle's way in steps (kCycleSteps): rest, the bowl's approach, dip, scoop and lift, the
// turn point and the front pose, the mouth, rest. Worked out rather than read from a table (a
// table in RAM was the last of the image's .data; with none the start-up's copy of it is not
// linked), and the front pose each time (some 40 sines, docs/kinematics.md) rather than
// kept: RAM and flash are dearer than the time.
const int16_t *FeedingCycle::cyclePose(uint8_t bowl0, uint8_t i, int16_t buf[proto::kJoints])
{
    // One slot's pose looked up: the rest, the mouth, or the bowl's, the lift for the two steps
    // of the way from it.
    const uint8_t phase = static_cast<uint8_t>(i - 1);
    const uint8_t slot = i == 0 || i == kCycleSteps ? proto::kSlotRest
                       : i == kCycleSteps - 1       ? proto::kSlotMouth
                       : proto::bowlSlot(bowl0, phase < proto::Lift ? phase
                                                                    : static_cast<uint8_t>(proto::Lift));
    const int16_t *pose = settings_->pose(slot);
    if (slot < proto::kFirstBowlSlot || i <= proto::kPhases)
        return pose;
    frontOk_ = frontPose(*settings_, buf);
    if (!frontOk_) {
        // No front pose for this mouth: the carry's step is the point of the straight joint-space
        // way from the lift to the mouth where its last `near` percent, the slow approach, begins
        // (docs/safety.md says what that gives up).
        const int16_t *mouth = settings_->pose(proto::kSlotMouth);
        const uint8_t fast = static_cast<uint8_t>(100 - settings_->value(Setting::Near));
        for (uint8_t j = 0; j < proto::kJoints; ++j)
            buf[j] = partWay(pose[j], mouth[j], fast, 100);
    } else if (i == kTurnStep) {
        buf[proto::Base] = partWay(pose[proto::Base], buf[proto::Base], kTurnPercent, 100);
    }
    return buf;
}

Error FeedingCycle::plan(bool checked)
{
    int16_t near[proto::kJoints];
    const int16_t *target;
    uint16_t speed = static_cast<uint16_t>(settings_->value(Setting::Speed));
    uint16_t slow = static_cast<uint16_t>(settings_->value(Setting::Approach));
    if (slow > speed)
        slow = speed; // the slow part never faster than the rest: $speed=20 is slow at the face too
    uint8_t ramp = kRampFrames, pass = 0;
    switch (state_) {
    case State::Scooping:
        target = settings_->pose(proto::bowlSlot(bowl0_, phase_));
        // Passed on the way: only the dip and the scoop stop in the food. The lift is left once
        // little is left of its turn to level: below 50 deg/s, slowing at 670 deg/s^2,
        // v^2 / 2a = 2 degrees of its fastest joint remain (0.5 degree of pitch for the factory lift).
        if (phase_ == proto::Approach) {
            pass = 255;
            ramp = kStartRamp;
        } else if (phase_ == proto::Lift)
            pass = kLiftPass;
        break;
    case State::Carrying:
        // Below half the approach speed (tenths a frame: speed / 10), or the pulses' resolution
        // of a tenth a frame: the two moves then add up to no more than the approach speed.
        // Never above 15 deg/s, so that what is left of the turn then (v^2 / 2a, under a
        // degree) is too little to count as a joint of the approach's own, which all arrive
        // together: at 20 deg/s the base went on for 3 degrees and stopped 0.7 s early.
        pass = static_cast<uint8_t>((slow >= 30 ? 3 : slow >= 20 ? slow / 10 : 1) + 1);
        target = cyclePose(bowl0_, static_cast<uint8_t>(kTurnStep + phase_), near);
        speed = static_cast<uint16_t>(speed * (frontOk_ ? kTurnSpeedPercent : kCarrySpeedPercent) / 100);
        ramp = kCarryRamp;
        if (phase_ == 0 && frontOk_) {
            ramp = kTurnRamp;
            pass = 255;
        }
        break;
    case State::Approaching:
        target = settings_->pose(proto::kSlotMouth);
        speed = slow;
        ramp = frontOk_ ? kApproachRamp : kSwingApproachRamp;
        break;
    case State::Returning: target = settings_->pose(proto::kSlotRest); break;
    case State::Moving:
        target = settings_->pose(goal_);
        if (goalNear_)
            speed = slow; // a move to the face comes in slowly, all of it
        break;
    default: return Error::None;
    }
    const int16_t *from = motion_->handover() ? motion_->target() : motion_->output();
    if (!checked && !pathAboveTable(*settings_, from, target)) {
        holdAs(state_);
        report_->event(Event::FaultTable);
        return Error::BelowTable;
    }
    motion_->moveTo(target, speed, ramp, pass);
    return Error::None;
}

} // namespace spoonful
