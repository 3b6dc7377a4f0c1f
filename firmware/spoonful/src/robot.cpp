// robot.cpp - the main loop of the feeding robot: see robot.h.
#include "codegen.h" // first: see codegen.h
#include "robot.h"
#include "commands.h"
#include "kinematics.h"

#include <stddef.h>
#include <string.h>

namespace spoonful {

namespace {
// Soft start: the shield's power rises over kRampMs (the Braccio library takes 6 s and blocks;
// we do not block), then the arm settles at rest before it takes commands.
const uint16_t kRampMs = 4000;
const uint16_t kSettleMs = 500;
}

void Robot::begin(Board &hal)
{
    hal_ = &hal;
    uint32_t now = hal_->millis();
    report_.begin(*hal_);
    // A reset can cut a line in half on the wire: end it, so the boot event stands alone.
    const uint8_t newline = '\n';
    if (hal_->serialTxFree() > 0)
        hal_->serialWrite(&newline, 1);
    const ResetCause cause = hal_->resetCause();
    report_.event(Event::Boot, static_cast<uint8_t>(cause));
    store_.begin(*hal_);
    report_.event(Event::Store, static_cast<uint8_t>(store_.status()));
    zx_.begin(*hal_, now);
    zx_.takeFaultChange();
    report_.event(Event::Zx, static_cast<uint8_t>(zx_.fault()));
    // Rule 7: after power-up the only pose commanded is rest, and only with the power low.
    // A watchdog or external reset leaves the SRAM intact: the arm is then held where it was
    // last sent, if that pose is still sound (rule 3 then decides when it may leave the face).
    Retained kept;
    bool resume = cause != ResetCause::PowerOn && retainedRead(kept);
    motion_.begin(resume ? kept.pose : store_.settings().pose(proto::kSlotRest));
    feeding_.begin(motion_, zx_, store_.settings(), report_);
    if (resume && kept.cycle)
        feeding_.cycleLost(kept.bowl); // the reset ended it
    hal_->setServoPower(0);
    rewriteServos();
    startedAt_ = now;
    lastFrame_ = hal_->servoFrame();
    telemetryHz_ = 0;
}

// The retained block: magic, the cycle under way (bit 7) and its bowl, the pose, a check value.
namespace {
const uint8_t kRetainedMagic = 0xA7;
const uint8_t kRetainedLength = 2 + 2 * proto::kJoints;
static_assert(kRetainedLength + 2 <= Hal::kRetainedBytes, "the retained block fits");

uint16_t retainedCheck(const uint8_t *p) { return twoSums(p, kRetainedLength); }
} // namespace

bool Robot::retainedRead(Retained &out)
{
    const uint8_t *p = hal_->retained();
    uint16_t check = static_cast<uint16_t>(p[kRetainedLength] | (p[kRetainedLength + 1] << 8));
    if (p[0] != kRetainedMagic || check != retainedCheck(p))
        return false;
    out.cycle = (p[1] & 0x80) != 0;
    out.bowl = static_cast<uint8_t>(p[1] & 0x03);
    // Byte for byte in the machine's own order: the same chip reads what it wrote.
    memcpy(out.pose, p + 2, sizeof out.pose);
    // The settings come from the EEPROM again: the pose must be sound under them too.
    return validPose(out.pose) && aboveTable(store_.settings(), out.pose);
}

void Robot::retainedWrite()
{
    uint8_t *p = hal_->retained();
    p[0] = kRetainedMagic;
    p[1] = static_cast<uint8_t>((feeding_.cycleActive() ? 0x80 : 0) | (feeding_.bowl() & 0x03));
    memcpy(p + 2, motion_.output(), 2 * proto::kJoints);
    uint16_t check = retainedCheck(p);
    p[kRetainedLength] = static_cast<uint8_t>(check & 0xFF);
    p[kRetainedLength + 1] = static_cast<uint8_t>(check >> 8);
}

void Robot::poll()
{
    uint32_t now = hal_->millis();
    hal_->watchdogKick();
    for (uint8_t b; (b = hal_->serialRealtime()) != 0;)
        realtime(b, now);
    // Ordinary bytes wait in the HAL while a finished line waits for room to reply. Rule 1
    // holds for a client that floods us too: the HAL marks where bytes were lost, and the line
    // the mark falls in is answered error:14 and never executed, whatever its bytes spell.
    while (!input_.ready()) {
        int16_t c = hal_->serialRead();
        if (c < 0)
            break;
        input_.push(c, now);
    }
    input_.pause(now);
    if (input_.ready() && report_.canReply()) {
        Commands::execute(*this, input_.line(), now);
        input_.consume();
    }
    // The sensor before the frame: after a long pass (an EEPROM save, a stall) the first step
    // must not go out on a distance read before it, with a person come to the spoon meanwhile.
    zx_.poll(*hal_, now);
    catchUpFrame(now);
    if (zx_.takeFaultChange())
        report_.event(Event::Zx, static_cast<uint8_t>(zx_.fault()));
    ZxSensor::Gesture g = zx_.takeGesture();
    if (g != ZxSensor::Gesture::None)
        report_.event(Event::Gesture, static_cast<uint8_t>(g));
    pollInputs(g, now);
    report_.flushEvents(store_.settings());
    sendTelemetry(now);
}

static_assert(static_cast<uint8_t>(proto::Setting::Scan) == static_cast<uint8_t>(proto::Setting::Hold) + 1 &&
                  static_cast<uint8_t>(proto::Setting::Dwell) == static_cast<uint8_t>(proto::Setting::Hold) + 2 &&
                  offsetof(InputSettings, scanMs) == offsetof(InputSettings, holdMs) + 2 &&
                  offsetof(InputSettings, dwellMs) == offsetof(InputSettings, holdMs) + 4,
              "the inputs' three times follow each other as the settings do");
static_assert(static_cast<uint8_t>(Event::Ignored) - static_cast<uint8_t>(Event::Switch) ==
                  static_cast<uint8_t>(InputKind::Ignored) - static_cast<uint8_t>(InputKind::Hold),
              "the inputs' events follow InputKind's order");

void Robot::pollInputs(ZxSensor::Gesture g, uint32_t now)
{
    using proto::Setting;
    using proto::State;
    const Settings &s = store_.settings();
    // $hold, $scan and $dwell as one run of words, as they are (each in range, never negative):
    // 18 B less of the Uno's flash than three copies.
    InputSettings in;
    in.switches = static_cast<uint8_t>(s.value(Setting::Switches));
    in.gestures = static_cast<uint8_t>(s.value(Setting::Gestures));
    in.debounceMs = static_cast<uint8_t>(s.value(Setting::Debounce));
    in.bowls = static_cast<uint8_t>(s.value(Setting::Bowls));
    memcpy(&in.holdMs, &s.values[static_cast<uint8_t>(Setting::Hold)], 3 * sizeof(uint16_t));
    const State st = feeding_.state();
    // Near the face is where the commanded spoon is, or where the arm is bound. Only gestures
    // ask: with them off the loop spends no kinematics on it.
    const InputPass pass = {now, hal_->switchesClosed(), g, zx_.z(now) != proto::kNoDistance,
                            (st == State::Idle || st == State::Held) && !serve_,
                            in.gestures && (feeding_.faceBound() || nearMouth(s, motion_.output()))};
    inputs_.poll(in, pass);
    for (InputOutput o; (o = inputs_.take()).kind != InputKind::None;) {
        const uint8_t k = static_cast<uint8_t>(o.kind);
        if (o.kind == InputKind::Stop) {
            stop(now); // "[stop]", as the STOP byte
            continue;
        }
        // One report: a press and a hold are "[switch N press|hold]", the rest one event each.
        uint8_t e = static_cast<uint8_t>(k - static_cast<uint8_t>(InputKind::Hold)), b = o.b;
        if (o.kind <= InputKind::Hold) {
            e = 0;
            b = static_cast<uint8_t>(k - static_cast<uint8_t>(InputKind::Press));
        }
        report_.event(static_cast<Event>(static_cast<uint8_t>(Event::Switch) + e), o.a, b);
        if (o.kind == InputKind::Serve)
            serve(o.a, now);
        else if ((o.kind == InputKind::Select || o.kind == InputKind::Offer) && !nodKind_)
            nod(NodKind::Selected, o.a, now); // a nod under way finishes first
    }
}

// A serve goes through the cycle's gates like any order, first without starting, so that a
// refused one never nods; then the "serving" nod (after the one under way), then the cycle.
void Robot::serve(uint8_t bowl0, uint32_t now)
{
    const proto::Error e = feeding_.mayFeed(bowl0, now);
    if (e != proto::Error::None) {
        report_.event(Event::InputError, bowl0, static_cast<uint8_t>(e));
        return;
    }
    serve_ = static_cast<uint8_t>(bowl0 + 1);
    if (!nodKind_ && !nod(NodKind::Serving, bowl0, now))
        feedServed(now); // no nod here: at once
}

void Robot::feedServed(uint32_t now)
{
    const uint8_t bowl0 = static_cast<uint8_t>(serve_ - 1);
    serve_ = 0;
    const proto::Error e = feeding_.feed(bowl0, now); // the gates again: time has passed
    if (e != proto::Error::None)
        report_.event(Event::InputError, bowl0, static_cast<uint8_t>(e));
}

namespace {
// Faster than any nod moves (at most a degree a frame, nod.h): the track follows it exactly.
const uint16_t kNodTrackDegPerS = 100;
}

bool Robot::nod(NodKind kind, uint8_t bowl0, uint32_t now)
{
    const Settings &s = store_.settings();
    const int16_t *at = motion_.output();
    const uint8_t size = static_cast<uint8_t>(s.value(proto::Setting::Nod));
    // Set first, though the nod may not start: they count only once nodKind_ is set (it is 0
    // here), and the Uno then keeps fewer values across the checks.
    nodSize_ = size;
    nodAt_ = static_cast<uint16_t>(now);
    nodFrom_[0] = at[proto::Base];
    nodFrom_[1] = at[proto::WristPitch];
    // Never at the face, and only from stillness (no nod on top of a move).
    if (feeding_.state() != proto::State::Idle || motion_.moving() || nearMouth(s, at) ||
        !nodDirections(s, at, bowl0, kind, size, nodBase_, nodWrist_))
        return false;
    nodKind_ = static_cast<uint8_t>(static_cast<uint8_t>(kind) + 1);
    return true;
}

// Before the frame's step: the pose the nod has reached by then, for the motion to track.
__attribute__((noinline)) void Robot::nodFrame(uint32_t now)
{
    if (feeding_.state() != proto::State::Idle) {
        endNod(); // something else set the arm going: it starts from where the nod was
        return;
    }
    if (!nodKind_) {
        if (serve_ && !nod(NodKind::Serving, static_cast<uint8_t>(serve_ - 1), now))
            feedServed(now); // the "selected" nod has ended, and no serving one fits here
        return;
    }
    const NodKind kind = static_cast<NodKind>(nodKind_ - 1);
    NodOffset o;
    const bool on = nodOffset(kind, static_cast<uint16_t>(static_cast<uint16_t>(now) - nodAt_), nodSize_,
                              nodBase_, nodWrist_, o);
    if (!on) {
        nodKind_ = 0;
        if (kind == NodKind::Serving && serve_) {
            feedServed(now); // from where the spoon is: the hump's end is within a tenth of it
            return;
        }
    }
    motion_.trackBaseWrist(static_cast<int16_t>(nodFrom_[0] + o.base), static_cast<int16_t>(nodFrom_[1] + o.wrist),
                           kNodTrackDegPerS);
}

// Out of line: inlined into the loop it cost 6 B more of the Uno's flash.
__attribute__((noinline)) void Robot::realtime(uint8_t b, uint32_t now)
{
    switch (b) {
    case proto::kRtStop:
        stop(now);
        break;
    case proto::kRtStatus:
        statusRequested_ = true;
        break;
    case proto::kRtReset:
        catchUpFrame(now);
        endNod();
        feeding_.reset();
        rewriteServos();
        // Abandon every byte that came before the RESET, whole lines included: they were sent
        // before it, so their motion is what the RESET takes back. The mark ends the drain.
        input_.reset();
        for (int16_t c; (c = hal_->serialRead()) >= 0 && c != Hal::kResetHere;) {
        }
        report_.event(Event::Reset);
        break;
    default:
        break;
    }
}

// A frame may have begun since the last look: step it first, so that "what is on the wire"
// is really what the servos are getting now. A move begun from standstill since the last step
// (an order, a resume, a jog) takes its first step at once, on the wire from the next frame
// rather than the one after: the arm is on its way within two frames of the order.
// Should a frame begin while that step is worked out, its values reach the wire a frame later,
// and that frame is then counted as stepped, so that no step is overwritten before it shows.
void Robot::catchUpFrame(uint32_t now)
{
    uint16_t frame = hal_->servoFrame();
    if (frame != lastFrame_) {
        lastFrame_ = frame;
        onFrame(now);
    } else if (motion_.starting()) {
        onFrame(now);
        lastFrame_ = hal_->servoFrame();
    }
}

// After a hold: rewrite what is on the wire now, so the step planned for the next frame never
// shows.
void Robot::rewriteServos()
{
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        hal_->setServo(j, motion_.output()[j]);
    retainedWrite();
}

void Robot::stop(uint32_t now)
{
    catchUpFrame(now);
    endNod(); // the spoon holds where the nod had taken it; a serve waiting for it is dropped
    feeding_.stop();
    rewriteServos();
    report_.event(Event::Stop);
}

// Out of line: inlined into catchUpFrame() it cost 22 B more of the Uno's flash (linked in
// the IDE's order; in another order it had paid inline by 4 B).
__attribute__((noinline)) void Robot::onFrame(uint32_t now)
{
    if (feeding_.state() == proto::State::Starting) {
        uint32_t t = now - startedAt_;
        hal_->setServoPower(t >= kRampMs ? 255 : static_cast<uint8_t>(t * 255u / kRampMs));
        if (t >= kRampMs + kSettleMs)
            feeding_.startupDone();
    }
    nodFrame(now);
    motion_.step();
    if (motion_.moving() && !aboveTable(store_.settings(), motion_.output())) {
        feeding_.safetyHold(); // rule 6, the last line of defence behind the path checks
        report_.event(Event::FaultTable);
    }
    feeding_.onFrame(now);
    rewriteServos();
}

uint8_t Robot::statusFlags(uint32_t now) const
{
    uint8_t f = 0;
    if (zx_.present(now, store_.settings().value(proto::Setting::Presence)))
        f |= proto::kFlagPresent;
    if (zx_.ok())
        f |= proto::kFlagZxOk;
    if (store_.status() != StoreStatus::Ok)
        f |= proto::kFlagStoreFault;
    if (store_.unsaved())
        f |= proto::kFlagUnsaved;
    f = static_cast<uint8_t>(f | (feeding_.bowl() << proto::kFlagBowlShift));
    return f;
}

void Robot::telemetry(proto::Telemetry &t, uint32_t now) const
{
    t.state = feeding_.state();
    t.flags = statusFlags(now);
    memcpy(t.joints, motion_.shown(), sizeof t.joints);
    t.z = zx_.z(now);
}

void Robot::sendTelemetry(uint32_t now)
{
    bool due = telemetryHz_ > 0 && now - lastTelemetry_ >= 1000u / telemetryHz_;
    if (!due && !statusRequested_)
        return;
    proto::Telemetry t;
    telemetry(t, now);
    if (report_.telemetry(t)) {
        statusRequested_ = false;
        if (due)
            lastTelemetry_ = now;
    }
}

} // namespace spoonful
