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
// The carry holds food: its acceleration, and its speed (the tip's centripetal acceleration on a
// turn), are what tilts the food; atan(a/g) < 4 degrees wants a tip acceleration under about
// 27 in/s^2, some 75 deg/s^2 of a joint at the spoon's reach: 42% of the speed, 0.7 s ramps.
const uint8_t kCarrySpeedPercent = 42, kCarryRamp = 35;
// The slow approach carries food too: 0.34 s ramps (88 deg/s^2 at the factory 30 deg/s).
const uint8_t kApproachRamp = 17;
const uint8_t kLiftPass = 10; // tenths of a degree a frame: 50 deg/s
} // namespace

// The point on the way from the present output to `to` where the slow approach begins.
void FeedingCycle::nearPoint(const int16_t *to, int16_t out[proto::kJoints]) const
{
    const int16_t *from = motion_->output();
    uint8_t fast = static_cast<uint8_t>(100 - settings_->value(Setting::Near));
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        out[j] = partWay(from[j], to[j], fast, 100);
}

Error FeedingCycle::plan(bool checked)
{
    int16_t near[proto::kJoints];
    const int16_t *target;
    uint16_t speed = static_cast<uint16_t>(settings_->value(Setting::Speed));
    const uint16_t slow = static_cast<uint16_t>(settings_->value(Setting::Approach));
    uint8_t ramp = kRampFrames, pass = 0;
    switch (state_) {
    case State::Scooping:
        target = settings_->pose(proto::bowlSlot(bowl0_, phase_));
        // Passed on the way: only the dip and the scoop stop in the food. The lift is left once
        // little is left of its turn to level: below 50 deg/s, slowing at 670 deg/s^2,
        // v^2 / 2a = 2 degrees of its fastest joint remain (0.5 degree of pitch for the factory lift).
        if (phase_ == proto::Approach)
            pass = 255;
        else if (phase_ == proto::Lift)
            pass = kLiftPass;
        break;
    case State::Carrying:
        nearPoint(settings_->pose(proto::kSlotMouth), near);
        target = near;
        ramp = kCarryRamp;
        speed = static_cast<uint16_t>(speed * kCarrySpeedPercent / 100);
        // Below half the approach speed (tenths a frame: speed / 10), or the pulses' resolution
        // of a tenth a frame: the two moves then add up to no more than the approach speed.
        pass = static_cast<uint8_t>((slow >= 20 ? slow / 10 : 1) + 1);
        break;
    case State::Approaching:
        target = settings_->pose(proto::kSlotMouth);
        speed = slow;
        ramp = kApproachRamp;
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
