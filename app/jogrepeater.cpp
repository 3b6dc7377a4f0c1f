// jogrepeater.cpp - see jogrepeater.h.
#include "jogrepeater.h"

#include <algorithm>

#include "robotclient.h"
#include "robotwords.h"

namespace spoonful::ui {

JogRepeater::JogRepeater(RobotClient *client, QObject *parent) : QObject(parent), client_(client)
{
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &JogRepeater::tick);
    if (client_)
        connect(client_, &RobotClient::lineSent, this, [this](const QByteArray &line) {
            if (line == "<STOP>") { // RobotClient::stop(), from the Stop bar or anywhere
                joint_ = 0;
                target_ = repeated_ = following_ = false;
                pending_ = false;
                timer_.stop();
            }
        });
    if (client_)
        connect(client_, &RobotClient::eventReceived, this, [this](const QString &event) {
            // A console too busy to repeat in time (a loaded machine) lets the dead-man end a
            // followed step halfway. The caregiver asked for the whole step and nobody stopped
            // it, so the follow goes on, within kFollowMs; a stop still ends it at once.
            if (following_ && event == QLatin1String("jog timeout")) {
                sawJogging_ = false;
                sentClock_.start();
            }
        });
}

void JogRepeater::follow(const Pose &target)
{
    release();
    if (!ready())
        return;
    pose_ = target;
    following_ = true;
    sawJogging_ = false;
    followClock_.start();
    sentClock_.start();
    if (inFlight_)
        pending_ = true;
    else
        sendTarget();
    timer_.start(kRepeatMs);
}

bool JogRepeater::ready() const
{
    return client_ && client_->status() == RobotClient::Status::Ready;
}

void JogRepeater::holdStep(int joint, double degrees)
{
    release();
    if (!ready() || joint < 1 || joint > proto::kJoints)
        return;
    joint_ = joint;
    degrees_ = degrees;
    sendStep();
    timer_.start(kFirstRepeatMs);
}

void JogRepeater::holdTarget(int joint)
{
    release();
    if (!ready() || joint < 1 || joint > proto::kJoints)
        return;
    joint_ = joint;
    target_ = true;
    timer_.start(kRepeatMs);
}

void JogRepeater::setTarget(const Pose &target)
{
    pose_ = target;
    if (inFlight_)
        pending_ = true;
    else
        sendTarget();
}

void JogRepeater::release()
{
    const bool stepRepeated = joint_ && !target_ && repeated_;
    joint_ = 0;
    target_ = repeated_ = following_ = false;
    timer_.stop();
    if (stepRepeated && ready() && client_->telemetry().state == proto::State::Jogging)
        client_->stop();
}

void JogRepeater::tick()
{
    timer_.setInterval(kRepeatMs);
    if (following_) {
        if (!ready() || followClock_.elapsed() > kFollowMs) {
            release();
            return;
        }
        const proto::Telemetry &t = client_->telemetry();
        const bool there = std::equal(pose_.begin(), pose_.end(), t.joints);
        if (t.state == proto::State::Jogging)
            sawJogging_ = true;
        // Arrived, or the jog ended on the robot's side ([close], [jog timeout], a fault): no
        // more lines. Until the first telemetry shows the jog, it is on its way.
        if (there || (sawJogging_ && t.state != proto::State::Jogging) ||
            (!sawJogging_ && sentClock_.elapsed() > 1000)) {
            release();
            return;
        }
        if (!inFlight_)
            sendTarget();
        return;
    }
    if (!joint_ || !ready()) {
        release();
        return;
    }
    if (inFlight_)
        return; // the next tick sends
    repeated_ = true;
    if (target_)
        sendTarget();
    else
        sendStep();
}

void JogRepeater::sendStep()
{
    if (!ready())
        return;
    const int joint = joint_;
    inFlight_ = true;
    QPointer<JogRepeater> self(this);
    client_->jog(joint, degrees_, [self, joint](const RobotResult &r) {
        if (!self)
            return;
        self->inFlight_ = false;
        if (!r.ok) {
            self->release();
            emit self->refused(joint, r.error, resultWords(r));
        }
        if (self->pending_)
            self->sendTarget();
    });
}

void JogRepeater::sendTarget()
{
    pending_ = false;
    if (!ready())
        return;
    inFlight_ = true;
    const int joint = joint_;
    QPointer<JogRepeater> self(this);
    client_->jogTo(pose_.data(), [self, joint](const RobotResult &r) {
        if (!self)
            return;
        self->inFlight_ = false;
        if (!r.ok) {
            if (self->following_)
                self->release();
            emit self->refused(joint, r.error, resultWords(r));
        }
        if (self->pending_)
            self->sendTarget();
    });
}

} // namespace spoonful::ui
