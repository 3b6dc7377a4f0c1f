// robot.cpp - the main loop of the feeding robot: see robot.h.
#include "robot.h"
#include "commands.h"
#include "kinematics.h"

namespace spoonful {

namespace {
// Soft start: the shield's power rises over kRampMs (the Braccio library takes 6 s and blocks;
// we do not block), then the arm settles at rest before it takes commands.
const uint16_t kRampMs = 4000;
const uint16_t kSettleMs = 500;
}

Robot::Robot(Hal &hal) : hal_(hal) {}

void Robot::begin()
{
    uint32_t now = hal_.millis();
    report_.begin(hal_);
    // A reset can cut a line in half on the wire: end it, so the boot event stands alone.
    const uint8_t newline = '\n';
    if (hal_.serialTxFree() > 0)
        hal_.serialWrite(&newline, 1);
    report_.event(Event::Boot, static_cast<uint8_t>(hal_.resetCause()));
    storeStatus_ = storeLoad(hal_, settings_);
    report_.event(Event::Store, static_cast<uint8_t>(storeStatus_));
    unsaved_ = false;
    zx_.begin(hal_, now);
    zx_.takeFaultChange();
    report_.event(Event::Zx, static_cast<uint8_t>(zx_.fault()));
    // Rule 7: the only pose ever commanded at power-up is rest, and only with the power low.
    motion_.begin(settings_.pose(proto::kSlotRest));
    feeding_.begin(motion_, zx_, settings_, report_);
    hal_.setServoPower(0);
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        hal_.setServo(j, motion_.output()[j]);
    startedAt_ = now;
    lastFrame_ = hal_.servoFrame();
    overruns_ = hal_.serialOverruns();
    telemetryHz_ = 0;
}

void Robot::poll()
{
    uint32_t now = hal_.millis();
    hal_.watchdogKick();
    for (uint8_t b; (b = hal_.serialRealtime()) != 0;)
        realtime(b, now);
    // Rule 1 holds for a client that floods us too: a line that lost bytes on reception is
    // answered error:14 and never executed, whatever the remaining bytes spell.
    uint16_t overruns = hal_.serialOverruns();
    if (overruns != overruns_) {
        overruns_ = overruns;
        input_.lost();
    }
    // Ordinary bytes wait in the HAL while a finished line waits for room to reply.
    while (!input_.ready()) {
        int16_t c = hal_.serialRead();
        if (c < 0)
            break;
        input_.push(static_cast<uint8_t>(c), now);
    }
    input_.pause(now);
    if (input_.ready() && report_.canReply()) {
        Commands::execute(*this, input_.line(), now);
        input_.consume();
    }
    uint16_t frame = hal_.servoFrame();
    if (frame != lastFrame_) {
        lastFrame_ = frame;
        onFrame(now);
    }
    zx_.poll(hal_, now);
    if (zx_.takeFaultChange())
        report_.event(Event::Zx, static_cast<uint8_t>(zx_.fault()));
    ZxSensor::Gesture g = zx_.takeGesture();
    if (g != ZxSensor::Gesture::None)
        report_.event(Event::Gesture, static_cast<uint8_t>(g));
    report_.flushEvents(settings_);
    sendTelemetry(now);
}

void Robot::realtime(uint8_t b, uint32_t now)
{
    switch (b) {
    case proto::kRtStop:
        stop(now);
        break;
    case proto::kRtResume:
        if (feeding_.resume(now) == proto::Error::None)
            report_.event(Event::Resume);
        break;
    case proto::kRtStatus:
        statusRequested_ = true;
        break;
    case proto::kRtReset:
        feeding_.reset();
        input_.reset();
        report_.event(Event::Reset);
        break;
    default:
        break;
    }
}

void Robot::stop(uint32_t now)
{
    // A frame may have begun since the last look: step it first, so that "what is on the wire"
    // below is really what the servos are getting now.
    uint16_t frame = hal_.servoFrame();
    if (frame != lastFrame_) {
        lastFrame_ = frame;
        onFrame(now);
    }
    feeding_.stop();
    // Rewrite what is on the wire now, so the step planned for the next frame never shows.
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        hal_.setServo(j, motion_.output()[j]);
    report_.event(Event::Stop);
}

void Robot::onFrame(uint32_t now)
{
    if (feeding_.state() == proto::State::Starting) {
        uint32_t t = now - startedAt_;
        hal_.setServoPower(t >= kRampMs ? 255 : static_cast<uint8_t>(t * 255u / kRampMs));
        if (t >= kRampMs + kSettleMs)
            feeding_.startupDone();
    }
    motion_.step();
    if (motion_.moving() && !aboveTable(settings_, motion_.output())) {
        motion_.hold(); // rule 6, the last line of defence behind the path checks
        feeding_.safetyHold();
        report_.event(Event::FaultTable);
    }
    feeding_.onFrame(now);
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        hal_.setServo(j, motion_.output()[j]);
}

uint8_t Robot::statusFlags(uint32_t now) const
{
    uint8_t f = 0;
    if (zx_.present(now, settings_.value(proto::Setting::Presence)))
        f |= proto::kFlagPresent;
    if (zx_.ok())
        f |= proto::kFlagZxOk;
    if (storeStatus_ != StoreStatus::Ok)
        f |= proto::kFlagStoreFault;
    if (unsaved_)
        f |= proto::kFlagUnsaved;
    f = static_cast<uint8_t>(f | (feeding_.bowl() << proto::kFlagBowlShift));
    return f;
}

void Robot::telemetry(proto::Telemetry &t, uint32_t now) const
{
    t.state = feeding_.state();
    t.flags = statusFlags(now);
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        t.joints[j] = motion_.shown()[j];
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
