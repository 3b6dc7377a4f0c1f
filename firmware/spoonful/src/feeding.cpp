// feeding.cpp - the cycle's states, its gates and what it reports: see feeding.h. The motion
// of each state is planned in feeding_plan.cpp, the paths are checked in feeding_check.cpp.
#include "codegen.h" // first: see codegen.h
#include "feeding.h"
#include "kinematics.h"

#include <string.h>

namespace spoonful {

using proto::Error;
using proto::Setting;
using proto::State;

void FeedingCycle::begin(Motion &motion, ZxSensor &zx, const Settings &settings, Report &report)
{
    motion_ = &motion;
    zx_ = &zx;
    settings_ = &settings;
    report_ = &report;
    state_ = State::Starting;
}

// Inline: with the code generation options of codegen.h, out of line cost the Uno 8 B more
// flash (without them, 4 B less).
bool FeedingCycle::moveState(State s) const
{
    return s == State::Scooping || s == State::Carrying || s == State::Approaching ||
           s == State::Returning || s == State::Moving;
}

bool FeedingCycle::inCycle(State s) const
{
    return s == State::Scooping || s == State::Carrying || s == State::Approaching ||
           s == State::AtMouth || s == State::Eating || s == State::Returning;
}

bool FeedingCycle::cycleActive() const { return inCycle(state_ == State::Held ? held_ : state_); }

bool FeedingCycle::mayEditSettings() const
{
    return state_ == State::Idle || state_ == State::Held || state_ == State::Jogging;
}

void FeedingCycle::enter(State s, uint32_t now)
{
    state_ = s;
    since_ = now;
}

void FeedingCycle::holdAs(State interrupted)
{
    held_ = interrupted;
    state_ = State::Held;
}

void FeedingCycle::holdHere()
{
    motion_->hold();
    if (state_ == State::Starting || state_ == State::Held)
        return;
    if (state_ == State::Idle || state_ == State::Jogging)
        state_ = State::Idle; // nothing to come back to
    else
        holdAs(state_);
}

void FeedingCycle::holdAtFace(bool closer, uint32_t now)
{
    motion_->hold();
    if (inCycle(state_)) {
        if (closer)
            cycleEvent(CycleEvent::Close);
        cycleEvent(CycleEvent::Eating);
        enter(State::Eating, now);
    } else {
        report_->event(Event::Close);
        enter(State::Idle, now);
    }
}

void FeedingCycle::endCycle(CycleEvent e)
{
    if (!cycleOpen_)
        return;
    cycleOpen_ = false;
    cycleEvent(e);
}

bool FeedingCycle::personNear(uint32_t now) const
{
    if (zx_->present(now, settings_->value(Setting::Presence)))
        return true;
    return seen_ && now - lastSeen_ < static_cast<uint32_t>(settings_->value(Setting::Drawback));
}

bool FeedingCycle::atSpoon(uint32_t now) const
{
    return personNear(now) && nearMouth(*settings_, motion_->output());
}

Error FeedingCycle::mayMove(uint32_t now, const int16_t *target) const
{
    if (atSpoon(now))
        return Error::AtSpoon; // rule 3, whatever asks
    if (nearMouth(*settings_, target) && !zx_->ok())
        return Error::SensorFault; // rule 4: no way to the face without the sensor
    // A path that only passes the face is held where it would enter the mouth zone while the
    // person is there (onFrame): no frame ever takes the spoon into it.
    return Error::None;
}

// Both gates, then the straight way there from the present output above the table.
Error FeedingCycle::mayGo(uint32_t now, const int16_t *target) const
{
    Error e = mayMove(now, target);
    if (e == Error::None && !pathAboveTable(*settings_, motion_->output(), target))
        e = Error::BelowTable;
    return e;
}

bool FeedingCycle::faceBound() const
{
    switch (state_ == State::Held ? held_ : state_) {
    case State::Carrying:
    case State::Approaching:
    case State::AtMouth:
    case State::Eating: return true;
    case State::Moving: return goalNear_;
    case State::Jogging: return jogNear_;
    default: return false;
    }
}

bool FeedingCycle::approaching() const
{
    switch (state_) {
    case State::Carrying:
    case State::Approaching: return true;
    case State::Moving: return goalNear_;
    case State::Jogging: return jogNear_;
    default: return false;
    }
}

// The first two refusals of every request that moves the arm, in this order.
__attribute__((noinline)) Error FeedingCycle::mayAsk(uint32_t now) const
{
    if (state_ == State::Starting)
        return Error::NotReady;
    if (atSpoon(now))
        return Error::AtSpoon; // the truest reason first, whatever the state
    return Error::None;
}

Error FeedingCycle::feed(uint8_t bowl0, uint32_t now, bool start)
{
    Error e = mayAsk(now);
    if (e != Error::None)
        return e;
    if (state_ != State::Idle && state_ != State::Held)
        return Error::Busy;
    if (bowl0 >= settings_->value(Setting::Bowls))
        return Error::OutOfRange;
    e = mayMove(now, settings_->pose(proto::bowlSlot(bowl0, proto::Approach)));
    if (e != Error::None)
        return e;
    if (!zx_->ok())
        return Error::SensorFault; // the cycle ends at the mouth
    e = checkCycle(bowl0);
    if (e != Error::None || !start)
        return e;
    endCycle(CycleEvent::Abort);
    bowl0_ = bowl0;
    phase_ = proto::Approach;
    cycleOpen_ = true;
    cycleEvent(CycleEvent::Start);
    enter(State::Scooping, now);
    return plan(true);
}

void FeedingCycle::startMove(uint8_t slot, uint32_t now)
{
    endCycle(CycleEvent::Abort);
    goal_ = slot;
    goalNear_ = nearMouth(*settings_, settings_->pose(slot));
    enter(State::Moving, now);
}

Error FeedingCycle::goTo(uint8_t slot, uint32_t now, bool anyState)
{
    Error e = mayAsk(now);
    if (e != Error::None)
        return e;
    if (!anyState && state_ != State::Idle && state_ != State::Held && state_ != State::Jogging &&
        state_ != State::Moving)
        return Error::Busy;
    e = mayGo(now, settings_->pose(slot));
    if (e != Error::None)
        return e;
    startMove(slot, now);
    return plan(true);
}

Error FeedingCycle::jog(const int16_t target[proto::kJoints], uint32_t now)
{
    Error e = mayAsk(now);
    if (e != Error::None)
        return e;
    if (state_ != State::Idle && state_ != State::Held && state_ != State::Jogging)
        return Error::Busy;
    e = mayGo(now, target);
    if (e != Error::None)
        return e;
    endCycle(CycleEvent::Abort);
    memcpy(jogTarget_, target, sizeof jogTarget_);
    lastJog_ = now;
    jogNear_ = nearMouth(*settings_, target);
    enter(State::Jogging, now);
    // Slow near the face: the approach speed, or the speed where that is slower still.
    int16_t speed = settings_->value(Setting::Speed);
    if (jogNear_ && settings_->value(Setting::Approach) < speed)
        speed = settings_->value(Setting::Approach);
    motion_->track(jogTarget_, static_cast<uint16_t>(speed));
    return Error::None;
}

Error FeedingCycle::resume(uint32_t now)
{
    if (state_ != State::Held)
        return Error::NothingToResume;
    // Resuming the wait at the mouth moves nothing; resuming a motion passes both gates.
    bool toFace = held_ == State::Carrying || held_ == State::Approaching || held_ == State::AtMouth ||
                  held_ == State::Eating ||
                  (held_ == State::Moving && goalNear_);
    if (moveState(held_) && atSpoon(now))
        return Error::AtSpoon;
    if (toFace && !zx_->ok())
        return Error::SensorFault;
    enter(held_, now);
    return plan(false);
}

void FeedingCycle::reset()
{
    motion_->hold();
    endCycle(CycleEvent::Abort); // if one is open
    if (state_ != State::Starting)
        state_ = State::Idle;
}

void FeedingCycle::startupDone()
{
    if (state_ == State::Starting) {
        state_ = State::Idle;
        report_->event(Event::Ready);
    }
}

void FeedingCycle::arrived(uint32_t now)
{
    switch (state_) {
    case State::Scooping:
        if (phase_ + 1 < proto::kPhases) {
            ++phase_;
            break;
        }
        if (!zx_->ok()) { // rule 4: no approach to the mouth without the sensor
            if (motion_->moving())
                return; // finish the lift, then hold
            phase_ = 0;
            holdAs(State::Carrying);
            return;
        }
        phase_ = 0; // the carry's own steps: to the turn point, then to the front pose
        enter(State::Carrying, now);
        break;
    case State::Carrying:
        if (phase_ == 0 && frontOk_)
            phase_ = 1;
        else
            enter(State::Approaching, now);
        break;
    case State::Approaching:
        cycleEvent(CycleEvent::Mouth);
        enter(State::AtMouth, now);
        return;
    case State::Returning:
        endCycle(CycleEvent::Done);
        enter(State::Idle, now);
        return;
    case State::Moving:
        report_->event(Event::MoveDone);
        enter(State::Idle, now);
        return;
    default:
        return;
    }
    plan(cycleChecked()); // the cycle's next step, on the settings its path was checked under
}

void FeedingCycle::onFrame(uint32_t now)
{
    int16_t presence = settings_->value(Setting::Presence);
    if (zx_->present(now, presence)) {
        seen_ = true;
        lastSeen_ = now;
    }
    // Rule 3 on the way in: the face is closer than the taught mouth. And for motion already
    // under way: the person came to the spoon while it was leaving or passing the face.
    bool closer = false, atFace;
    if (approaching()) {
        if (!zx_->ok()) { // rule 4 on the way in, whatever brought the arm here
            holdHere();
            return;
        }
        uint16_t z = zx_->z(now);
        int16_t mouthZ = settings_->value(Setting::MouthZ);
        closer = mouthZ > 0 && z != proto::kNoDistance && z < static_cast<uint16_t>(mouthZ);
        atFace = closer;
    } else {
        atFace = motion_->moving() && personNear(now) && nearMouth(*settings_, motion_->output());
    }
    if (atFace) {
        holdAtFace(closer, now);
        return;
    }
    switch (state_) {
    case State::Jogging:
        if (!motion_->moving()) {
            enter(State::Idle, now);
        } else if (now - lastJog_ > proto::kJogDeadmanMs) {
            motion_->hold(); // rule 5: the link went quiet
            report_->event(Event::JogTimeout);
            enter(State::Idle, now);
        }
        return;
    case State::AtMouth:
        if (!zx_->ok()) {
            holdHere();
        } else if (zx_->present(now, presence)) {
            cycleEvent(CycleEvent::Eating);
            enter(State::Eating, now);
        } else if (settings_->value(Setting::Wait) > 0 &&
                   now - since_ >= static_cast<uint32_t>(settings_->value(Setting::Wait)) * 1000u) {
            cycleEvent(CycleEvent::Timeout);
            enter(State::Returning, now);
            plan(false);
        }
        return;
    case State::Eating:
        if (!zx_->ok()) {
            holdHere();
        } else if (zx_->present(now, presence)) {
            since_ = now; // still there: the draw-back time starts again
        } else if (now - since_ >= static_cast<uint32_t>(settings_->value(Setting::Drawback))) {
            enter(State::Returning, now);
            plan(false);
        }
        return;
    default:
        break;
    }
    if (moveState(state_) && (!motion_->moving() || motion_->handover()))
        arrived(now); // or passing a via pose: the next move blends into this one's end
    else if (state_ == State::Idle && !motion_->moving())
        checkAhead();
}

} // namespace spoonful
