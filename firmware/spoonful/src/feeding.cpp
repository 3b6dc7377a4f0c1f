// feeding.cpp - see feeding.h.
#include "feeding.h"
#include "kinematics.h"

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

bool FeedingCycle::moveState(State s) const
{
    return s == State::Scooping || s == State::Carrying || s == State::Approaching ||
           s == State::Returning || s == State::Moving;
}

bool FeedingCycle::cycleActive() const
{
    State s = state_ == State::Held ? held_ : state_;
    return s == State::Scooping || s == State::Carrying || s == State::Approaching ||
           s == State::AtMouth || s == State::Eating || s == State::Returning;
}

bool FeedingCycle::mayEditSettings() const
{
    return state_ == State::Idle || state_ == State::Held || state_ == State::Jogging;
}

void FeedingCycle::enter(State s, uint32_t now)
{
    state_ = s;
    since_ = now;
}

// The point on the way from lift to mouth where the slow approach begins.
void FeedingCycle::nearPoint(int16_t out[proto::kJoints]) const
{
    const int16_t *lift = settings_->pose(proto::bowlSlot(bowl0_, proto::Lift));
    const int16_t *mouth = settings_->pose(proto::kSlotMouth);
    int32_t fast = 100 - settings_->value(Setting::Near);
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        out[j] = static_cast<int16_t>(lift[j] + (static_cast<int32_t>(mouth[j] - lift[j]) * fast) / 100);
}

Error FeedingCycle::plan(uint32_t now)
{
    int16_t near[proto::kJoints];
    const int16_t *target;
    uint16_t speed = static_cast<uint16_t>(settings_->value(Setting::Speed));
    switch (state_) {
    case State::Scooping: target = settings_->pose(proto::bowlSlot(bowl0_, phase_)); break;
    case State::Carrying: nearPoint(near); target = near; break;
    case State::Approaching:
        target = settings_->pose(proto::kSlotMouth);
        speed = static_cast<uint16_t>(settings_->value(Setting::Approach));
        break;
    case State::Returning: target = settings_->pose(proto::kSlotRest); break;
    case State::Moving: target = settings_->pose(goal_); break;
    default: return Error::None;
    }
    if (!pathAboveTable(*settings_, motion_->output(), target)) {
        held_ = state_;
        enter(State::Held, now);
        report_->event(Event::FaultTable);
        return Error::BelowTable;
    }
    motion_->moveTo(target, speed);
    return Error::None;
}

Error FeedingCycle::feed(uint8_t bowl0, uint32_t now)
{
    if (state_ == State::Starting)
        return Error::NotReady;
    if (state_ != State::Idle && state_ != State::Held)
        return Error::Busy;
    if (bowl0 >= settings_->value(Setting::Bowls))
        return Error::OutOfRange;
    if (!zx_->ok())
        return Error::SensorFault;
    // The whole cycle's path, before anything moves.
    const int16_t *from = motion_->output();
    const uint8_t order[] = {proto::bowlSlot(bowl0, proto::Approach), proto::bowlSlot(bowl0, proto::Dip),
                             proto::bowlSlot(bowl0, proto::Scoop), proto::bowlSlot(bowl0, proto::Lift),
                             proto::kSlotMouth, proto::kSlotRest};
    for (uint8_t i = 0; i < sizeof(order); ++i) {
        if (!pathAboveTable(*settings_, from, settings_->pose(order[i])))
            return Error::BelowTable;
        from = settings_->pose(order[i]);
    }
    if (cycleActive())
        cycleEvent(CycleEvent::Abort);
    bowl0_ = bowl0;
    phase_ = proto::Approach;
    cycleEvent(CycleEvent::Start);
    enter(State::Scooping, now);
    return plan(now);
}

Error FeedingCycle::goTo(uint8_t slot, uint32_t now)
{
    if (state_ == State::Starting)
        return Error::NotReady;
    if (state_ != State::Idle && state_ != State::Held && state_ != State::Jogging &&
        state_ != State::Moving)
        return Error::Busy;
    if (!pathAboveTable(*settings_, motion_->output(), settings_->pose(slot)))
        return Error::BelowTable;
    if (cycleActive())
        cycleEvent(CycleEvent::Abort);
    goal_ = slot;
    enter(State::Moving, now);
    return plan(now);
}

Error FeedingCycle::home(uint32_t now)
{
    if (state_ == State::Starting)
        return Error::NotReady;
    // Never pull the spoon away from a person who is still at it.
    State s = state_ == State::Held ? held_ : state_;
    if ((s == State::Eating || s == State::AtMouth) && zx_->present(now, settings_->value(Setting::Presence)))
        return Error::Busy;
    if (!pathAboveTable(*settings_, motion_->output(), settings_->pose(proto::kSlotRest)))
        return Error::BelowTable;
    if (cycleActive())
        cycleEvent(CycleEvent::Abort);
    goal_ = proto::kSlotRest;
    enter(State::Moving, now);
    return plan(now);
}

Error FeedingCycle::jog(const int16_t target[proto::kJoints], uint32_t now)
{
    if (state_ == State::Starting)
        return Error::NotReady;
    if (state_ != State::Idle && state_ != State::Held && state_ != State::Jogging)
        return Error::Busy;
    if (!pathAboveTable(*settings_, motion_->output(), target))
        return Error::BelowTable;
    if (cycleActive())
        cycleEvent(CycleEvent::Abort);
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        jogTarget_[j] = target[j];
    lastJog_ = now;
    enter(State::Jogging, now);
    motion_->track(jogTarget_, static_cast<uint16_t>(settings_->value(Setting::Speed)));
    return Error::None;
}

void FeedingCycle::stop()
{
    motion_->hold();
    if (state_ == State::Starting || state_ == State::Held)
        return;
    if (state_ == State::Idle || state_ == State::Jogging) {
        state_ = State::Idle; // nothing to come back to
        return;
    }
    held_ = state_;
    state_ = State::Held;
}

Error FeedingCycle::resume(uint32_t now)
{
    if (state_ != State::Held)
        return Error::NothingToResume;
    if ((held_ == State::Carrying || held_ == State::Approaching || held_ == State::AtMouth ||
         held_ == State::Eating) && !zx_->ok())
        return Error::SensorFault;
    enter(held_, now);
    return plan(now);
}

void FeedingCycle::reset()
{
    motion_->hold();
    if (state_ != State::Starting)
        state_ = State::Idle;
}

void FeedingCycle::safetyHold()
{
    if (state_ == State::Jogging || state_ == State::Idle) {
        state_ = State::Idle;
        return;
    }
    if (state_ != State::Held && state_ != State::Starting) {
        held_ = state_;
        state_ = State::Held;
    }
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
            plan(now);
            return;
        }
        if (!zx_->ok()) { // rule 4: no approach to the mouth without the sensor
            held_ = State::Carrying;
            state_ = State::Held;
            return;
        }
        enter(State::Carrying, now);
        plan(now);
        return;
    case State::Carrying:
        enter(State::Approaching, now);
        plan(now);
        return;
    case State::Approaching:
        cycleEvent(CycleEvent::Mouth);
        enter(State::AtMouth, now);
        return;
    case State::Returning:
        cycleEvent(CycleEvent::Done);
        enter(State::Idle, now);
        return;
    case State::Moving:
        report_->event(Event::MoveDone);
        enter(State::Idle, now);
        return;
    default:
        return;
    }
}

void FeedingCycle::onFrame(uint32_t now)
{
    int16_t presence = settings_->value(Setting::Presence);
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
    case State::Carrying:
    case State::Approaching: {
        if (!zx_->ok()) {
            motion_->hold();
            held_ = state_;
            state_ = State::Held;
            return;
        }
        uint16_t z = zx_->z(now);
        int16_t mouthZ = settings_->value(Setting::MouthZ);
        if (mouthZ > 0 && z != proto::kNoDistance && z < static_cast<uint16_t>(mouthZ)) {
            motion_->hold(); // rule 3: the face is closer than the taught mouth
            cycleEvent(CycleEvent::Close);
            cycleEvent(CycleEvent::Eating);
            enter(State::Eating, now);
            return;
        }
        break;
    }
    case State::AtMouth:
        if (!zx_->ok()) {
            held_ = state_;
            state_ = State::Held;
        } else if (zx_->present(now, presence)) {
            cycleEvent(CycleEvent::Eating);
            enter(State::Eating, now);
        } else if (settings_->value(Setting::Wait) > 0 &&
                   now - since_ >= static_cast<uint32_t>(settings_->value(Setting::Wait)) * 1000u) {
            cycleEvent(CycleEvent::Timeout);
            enter(State::Returning, now);
            plan(now);
        }
        return;
    case State::Eating:
        if (!zx_->ok()) {
            held_ = state_;
            state_ = State::Held;
        } else if (zx_->present(now, presence)) {
            since_ = now; // still there: the draw-back time starts again
        } else if (now - since_ >= static_cast<uint32_t>(settings_->value(Setting::Drawback))) {
            enter(State::Returning, now);
            plan(now);
        }
        return;
    default:
        break;
    }
    if (moveState(state_) && !motion_->moving())
        arrived(now);
}

} // namespace spoonful
