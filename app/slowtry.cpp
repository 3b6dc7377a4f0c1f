// slowtry.cpp - see slowtry.h. What an event means comes from core (describeEvent).
#include "slowtry.h"

#include "consolemodel.h"
#include "robotclient.h"
#include "robotwords.h"

namespace spoonful::ui {

SlowTry::SlowTry(RobotClient *client, QObject *parent) : QObject(parent), client_(client)
{
    if (!client)
        return;
    connect(client, &RobotClient::telemetryReceived, this, &SlowTry::onTelemetry);
    connect(client, &RobotClient::eventReceived, this, &SlowTry::onEvent);
    connect(client, &RobotClient::synced, this, [this] {
        if (!running_)
            restoreSpeed(); // a try that ended while the link was down
    });
}

void SlowTry::start(int slowSpeed, const Command &command)
{
    if (!client_ || client_->status() != RobotClient::Status::Ready)
        return;
    if (running_) {
        emit message(tr("A try is under way: wait for it to end, or stop it."));
        return;
    }
    const int normal = client_->state().value(proto::Setting::Speed);
    QPointer<SlowTry> self(this);
    auto go = [self, command] {
        if (!self)
            return;
        command([self](bool ok, const QString &text) {
            if (!self)
                return;
            if (!ok) {
                self->restoreSpeed();
                emit self->message(tr("The robot refused the try: %1").arg(text));
                return;
            }
            self->running_ = true;
            self->sawBusy_ = false;
            emit self->message(self->loweredTo_
                                   ? tr("Trying at %1 deg/s; the speed goes back to %2 deg/s afterwards.")
                                         .arg(self->loweredTo_)
                                         .arg(self->normalSpeed_)
                                   : tr("Trying at the robot's speed (%1 deg/s).")
                                         .arg(self->client_->state().value(proto::Setting::Speed)));
        });
    };
    if (slowSpeed >= normal || loweredTo_) {
        go(); // slow enough already (or still lowered by an earlier try)
        return;
    }
    client_->setSetting(proto::Setting::Speed, slowSpeed, [self, go, normal, slowSpeed](const RobotResult &r) {
        if (!self)
            return;
        if (!r.ok) {
            emit self->message(tr("Could not slow the robot down for the try: %1").arg(resultWords(r)));
            return;
        }
        self->normalSpeed_ = normal;
        self->loweredTo_ = slowSpeed;
        go();
    });
}

void SlowTry::onTelemetry(const proto::Telemetry &t)
{
    if (!running_)
        return;
    if (t.state != proto::State::Idle)
        sawBusy_ = true;
    else if (sawBusy_)
        finish();
}

void SlowTry::onEvent(const QString &text)
{
    const RobotEvent e = describeEvent(text);
    if (running_ && (endsCycle(e) || e.is(proto::Event::MoveDone) ||
                     e.kind == RobotEvent::Kind::Reset || e.kind == RobotEvent::Kind::Close))
        finish();
}

void SlowTry::finish()
{
    if (!running_)
        return;
    running_ = false;
    const bool lowered = loweredTo_ != 0;
    restoreSpeed();
    emit message(lowered ? tr("Try over: the speed goes back to %1 deg/s.").arg(normalSpeed_) : tr("Try over."));
}

void SlowTry::restoreSpeed()
{
    if (!loweredTo_ || !client_ || client_->status() != RobotClient::Status::Ready)
        return;
    if (client_->state().value(proto::Setting::Speed) != loweredTo_) {
        loweredTo_ = 0; // someone changed it since (an upload): theirs stands
        return;
    }
    QPointer<SlowTry> self(this);
    client_->setSetting(proto::Setting::Speed, normalSpeed_, [self](const RobotResult &r) {
        if (self && r.ok)
            self->loweredTo_ = 0; // else tried again after the next try or connection
    });
}

} // namespace spoonful::ui
