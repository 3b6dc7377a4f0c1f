// jogrepeater.h - the console's half of the firmware's dead-man jog (docs/protocol.md).
//
// Each jog line keeps the arm going for 500 ms only. While a button, key or slider is held this
// repeats the jog every 150 ms (a step hold waits 300 ms first, so that a tap is exactly one
// step), never more than one line in flight, so a slow link cannot pile jogs up. Letting go of a
// step hold that repeated stops the arm where it is (the target may be a step ahead); a slider's
// target is absolute, so letting go simply stops repeating and the dead-man ends the move.
// A clicked Cartesian step (follow) repeats its target until the arm is there: near the mouth
// the robot jogs at its slow approach speed, and one jog line would not last the way. A stop
// sent by anyone ends every repeat at once: nothing here may set a stopped arm going again.
#ifndef SPOONFUL_APP_JOGREPEATER_H
#define SPOONFUL_APP_JOGREPEATER_H

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <array>

#include "protocol.h"

namespace spoonful {
class RobotClient;
}

namespace spoonful::ui {

class JogRepeater : public QObject {
    Q_OBJECT
public:
    using Pose = std::array<int16_t, proto::kJoints>;
    static constexpr int kFirstRepeatMs = 300; // under the 500 ms dead-man, over a tap
    static constexpr int kRepeatMs = 150;

    explicit JogRepeater(spoonful::RobotClient *client, QObject *parent = nullptr);

    // Jogs joint (1-6) by degrees now and again every 150 ms until release().
    void holdStep(int joint, double degrees);
    // A slider is held: its target is repeated until release(); setTarget() changes it.
    void holdTarget(int joint);
    // Jogs to target now (or as soon as the jog in flight is answered).
    void setTarget(const Pose &target);
    // Jogs to target and repeats it every 150 ms until the arm is there, the jog ends
    // otherwise (refused, held short, a fault) or kFollowMs pass; release() ends it too. A jog
    // the dead-man timed out (the console was late) is sent again.
    void follow(const Pose &target);
    static constexpr int kFollowMs = 10000;
    bool following() const { return following_; }
    void release();

    int heldJoint() const { return joint_; }
    bool holdingTarget() const { return joint_ && target_; }

signals:
    // The robot refused a jog: error is the protocol's (proto::Error), message readable.
    void refused(int joint, int error, const QString &message);

private:
    void tick();
    void sendStep();
    void sendTarget();
    bool ready() const;

    QPointer<spoonful::RobotClient> client_;
    QTimer timer_;
    int joint_ = 0;         // 0: nothing held
    double degrees_ = 0;    // the step of a step hold
    bool target_ = false;   // a slider hold
    bool repeated_ = false;
    bool inFlight_ = false;
    bool pending_ = false;  // a target waits for the jog in flight
    bool following_ = false; // a Cartesian step is being followed to pose_
    bool sawJogging_ = false; // ... and the robot has reported jogging towards it
    QElapsedTimer followClock_;
    QElapsedTimer sentClock_; // since the follow began, or was sent again after a timeout
    Pose pose_{};
};

} // namespace spoonful::ui

#endif
