// feeding.h - the feeding cycle and every other reason the arm moves.
//
// One state machine owns the arm's purpose (proto::State): the power-up soft start, jogging,
// moves to a pose, and the cycle itself - bowl (approach, dip, scoop, lift), carry with the
// spoon level round behind the face to the front pose, the slow straight approach from in front,
// waiting for the person, waiting until they have drawn back, and the return to rest. Every request is checked first and either refused with
// a reason, changing nothing, or accepted; the arm never moves for any other reason.
//
// Safety rules it carries (../docs/safety.md): stop holds at once and keeps what was going on
// for resume; no approach to the mouth without a healthy ZX sensor; at the mouth the arm waits
// while the person is at the spoon and leaves only after they have stayed away for the
// draw-back time; on the way in it slows near the mouth and stops where it is if the face comes
// closer than the taught mouth distance; jogging stops when jog commands stop coming; every
// segment's path is checked against the table plane before it starts.
//
// Rules 3 and 4 are not the cycle's alone: every request passes the same two gates. atSpoon()
// refuses anything that would move a spoon that is at the person's face while they are at it
// (or drew back less than the draw-back time ago), whatever came before: a stop, a reset, a
// restart. And any move or jog that ends in the mouth zone (kinematics.h nearMouth) is an
// approach: it needs the sensor, goes at the approach speed near the face, and holds short when
// the face is closer than the taught mouth.
#ifndef SPOONFUL_FEEDING_H
#define SPOONFUL_FEEDING_H

#include <stdint.h>
#include "motion.h"
#include "protocol.h"
#include "report.h"
#include "settings.h"
#include "zx.h"

namespace spoonful {
// Fletcher's two running sums over n bytes: a cheap check that they changed (the retained
// block, the settings a path check was made under).
uint16_t twoSums(const void *bytes, uint16_t n);
}

namespace spoonful {

class FeedingCycle {
public:
    // How much of the base's turn the carry's turn point has made (cyclePose).
    static constexpr uint8_t kTurnPercent = 30;

    void begin(Motion &motion, ZxSensor &zx, const Settings &settings, Report &report);

    proto::State state() const { return state_; }
    uint8_t bowl() const { return bowl0_; }
    bool cycleActive() const; // a cycle is running or held
    const int16_t *jogTarget() const { return jogTarget_; }

    // Requests from commands and voice. Error::None means accepted. start false: the checks
    // alone, nothing starts (a switch's serve is refused before the spoon nods for it).
    proto::Error feed(uint8_t bowl0, uint32_t now, bool start = true);
    proto::Error mayFeed(uint8_t bowl0, uint32_t now) { return feed(bowl0, now, false); }
    // To a pose slot; anyState: also from a running cycle or move ($H, which abandons it).
    proto::Error goTo(uint8_t slot, uint32_t now, bool anyState = false);
    proto::Error home(uint32_t now) { return goTo(proto::kSlotRest, now, true); }
    proto::Error jog(const int16_t target[proto::kJoints], uint32_t now);
    proto::Error resume(uint32_t now);
    void stop() { holdHere(); }
    void reset();
    // Settings may change only when nothing relies on the old ones.
    bool mayEditSettings() const;

    void startupDone();                        // the soft start has finished
    void onFrame(uint32_t now);                // after Motion::step(), once per frame
    void safetyHold() { holdHere(); }          // a frame was refused (table plane)
    // After a reset that cut cycle bowl0 short: report its end (the cycle is gone).
    void cycleLost(uint8_t bowl0) { bowl0_ = bowl0; cycleEvent(CycleEvent::Abort); }

    // Rule 3's gate: the spoon is at the face and the person is at it, or was less than the
    // draw-back time ago. While true, nothing but stop is accepted that would move the arm.
    bool atSpoon(uint32_t now) const;
    bool personNear(uint32_t now) const;      // seen now, or less than the draw-back time ago
    // The spoon is on its way to the face, there, or held on the way (switches and gestures
    // order nothing then).
    bool faceBound() const;

private:
    // Starts the motion of the present state; checked: its path is known to be above the table.
    proto::Error plan(bool checked);
    uint16_t settingsKey() const;
    void checkAhead();
    // The whole path of bowl0's cycle from here, before an order starts it (sets cycleKey_).
    proto::Error checkCycle(uint8_t bowl0);
    // The running cycle goes from slot to slot on the settings its path was checked under.
    bool cycleChecked() const { return settingsKey() == cycleKey_; }
    proto::Error mayAsk(uint32_t now) const;  // not starting, not at the spoon
    proto::Error mayMove(uint32_t now, const int16_t *target) const; // both gates
    proto::Error mayGo(uint32_t now, const int16_t *target) const;   // and the path
    void enter(proto::State s, uint32_t now);
    void holdAs(proto::State interrupted);     // Held, remembering what to resume
    // Stops the arm where it is: Held if there is something to resume, else Idle.
    void holdHere();
    // Rule 3: stops the arm at the face; in a cycle the person is eating (closer: they came
    // nearer than the taught mouth), outside one it ends the move.
    void holdAtFace(bool closer, uint32_t now);
    void endCycle(CycleEvent e);               // Abort or Done, once per cycle
    void startMove(uint8_t slot, uint32_t now);
    void arrived(uint32_t now);
    void cycleEvent(CycleEvent e) { report_->event(Event::Cycle, bowl0_, static_cast<uint8_t>(e)); }
    bool moveState(proto::State s) const;
    bool inCycle(proto::State s) const;
    bool approaching() const;                  // the motion under way ends at the face
    // The pose after step i of bowl0's cycle (0: rest, kCycleSteps: rest again; feeding_plan.cpp).
    // A pose of the way rather than a slot is written to buf. Step kTurnStep is the turn point:
    // the spoon pulled in to the front pose's reach and height (kinematics.h frontPose) while
    // the base has made kTurnPercent of its turn, so that the tip comes round behind the face,
    // not beside it; the step after it is the front pose.
    static constexpr uint8_t kTurnStep = proto::kPhases + 1, kCycleSteps = proto::kPhases + 4;
    const int16_t *cyclePose(uint8_t bowl0, uint8_t i, int16_t buf[proto::kJoints]);
    // Step seg of bowl0's cycle to the next above the table; from `from` rather than the pose of
    // step seg when it is given.
    bool segmentAbove(uint8_t bowl0, uint8_t seg, const int16_t *from);

    Motion *motion_ = nullptr;
    ZxSensor *zx_ = nullptr;
    const Settings *settings_ = nullptr;
    Report *report_ = nullptr;

    // No state at all until begin() (zero bytes, see robot.h); then Starting.
    proto::State state_ = proto::State(0);
    proto::State held_ = proto::State(0);    // what Held interrupted
    uint8_t bowl0_ = 0;
    uint8_t phase_ = 0;                       // bowl phase while Scooping, step of the carry
    uint8_t goal_ = 0;                        // slot of a Moving state
    bool goalNear_ = false;                   // the Moving goal is in the mouth zone
    bool jogNear_ = false;                    // the jog target is in the mouth zone
    bool cycleOpen_ = false;                  // a cycle started and has not reported its end
    int16_t jogTarget_[proto::kJoints] = {};
    uint32_t lastJog_ = 0;
    uint32_t since_ = 0;                      // entry into AtMouth, or last presence in Eating
    bool seen_ = false;                       // the person has been seen (lastSeen_ valid)
    uint32_t lastSeen_ = 0;                   // last frame the sensor saw the person
    // checkAhead(): the settings checked (key), the bowls whose cycle is above the table and
    // those whose cycle is not, the next bowl and segment to check; the key of the running
    // cycle's check.
    uint16_t checkedKey_ = 0, cycleKey_ = 0;
    uint8_t checkedOk_ = 0, checkedBad_ = 0, checkBowl_ = 0, checkNext_ = 0;
    bool frontOk_ = false;                    // cyclePose() found a front pose
};

} // namespace spoonful

#endif
