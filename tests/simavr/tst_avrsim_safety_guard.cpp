// tst_avrsim_safety_guard.cpp - the real firmware never takes the spoon from a person who is at
// it: after a stop, a $X or the RESET byte every request that would move the arm is refused
// (error:15) and no servo pulse changes; a RESET in a cycle reports the cycle's end once; and
// a stray 0x12 byte resumes nothing. Checked on the pins the harness decodes (docs/safety.md).
#include <QtTest>

#include "avrsim_fixture.h"

using namespace avrsimtest;
namespace proto = spoonful::proto;

namespace {

// The person leans in when the spoon is at the mouth, then stays there.
const QString kStays = "away; until-mouth; wait 0.6; glide 40 0.4";

// Starts a cycle from bowl 1 and waits until the person is at the spoon ([cycle 1 eating]).
void eatingAndStaying(AvrSimFixture &f)
{
    const int from = f.eventCount();
    const spoonful::RobotResult r = f.send("$F 1");
    QVERIFY2(r.ok, qPrintable(r.message()));
    QVERIFY2(f.waitEvent("cycle 1 eating", kCycleMs, from) >= 0, "the person never got to the spoon");
    QVERIFY(waitUntil([&] { return f.client()->telemetry().flags & proto::kFlagPresent; }, kReplyMs, &f.sim));
    QVERIFY2(maxDifference(f.servoPose(), f.pose(proto::kSlotMouth)) <= kPinTolerance,
             qPrintable("not at the mouth: " + poseText(f.servoPose())));
}

// Every request that would move the arm, each refused with error:15 while no pin changes.
// Resuming a cycle held while the person eats moves nothing (the cycle goes on waiting for them
// to draw back): it may be taken; with no cycle held there is nothing to resume (error:13).
void everyMoveRefused(AvrSimFixture &f, const char *after)
{
    const double t0 = f.settle();
    QVERIFY2(t0 >= 0, "the pins do not hold still");
    const Pose held = f.servoPose();
    const QByteArray food = QByteArray(f.client()->state().foods[1]); // bowl 2's name, by voice
    const QList<QByteArray> lines = {"$G rest",      "$G b2.dip", "$F 1",  "$F 2", "*" + food + " please#",
                                     "$JP" + poseArgs(f.pose(proto::kSlotRest)), "$J 1 5", "$J 2 -5",
                                     "$H",           "$R",        "resume"};
    for (const QByteArray &line : lines) {
        const spoonful::RobotResult r = f.send(line);
        const bool resume = line == "$R" || line == "resume";
        if (resume && !r.ok && r.error == int(proto::Error::NothingToResume))
            continue;
        if (resume && r.ok) {
            QVERIFY2(f.waitState('E', kReplyMs), qPrintable(QString("%1: \"%2\" resumed into state %3")
                                                                .arg(after, line).arg(f.state())));
            continue;
        }
        QVERIFY2(!r.ok && r.error == int(proto::Error::AtSpoon),
                 qPrintable(QString("%1: \"%2\" answered %3").arg(after, line, r.ok ? "ok" : r.message())));
    }
    QVERIFY(f.waitSimulated(2.0)); // a move would have begun
    const Servos s = f.servos();
    QVERIFY2(s.valid && s.lastChange < t0,
             qPrintable(QString("%1: a pin changed at t=%2 s (held since %3 s)").arg(after).arg(s.lastChange).arg(t0)));
    QVERIFY2(maxDifference(s.joints, held) <= kPinTolerance, qPrintable(poseText(s.joints)));
}

// Once the person has gone, and the draw-back time has passed, the arm may leave again (a
// cycle resumed into Eating would leave by itself: stop it first, a new move starts afresh).
void leavesOnceThePersonHasGone(AvrSimFixture &f)
{
    QVERIFY(f.send("$X").ok);
    QCOMPARE(f.sim.control("z away"), QByteArray("ok"));
    QVERIFY(waitUntil([&] { return !(f.client()->telemetry().flags & proto::kFlagPresent); }, kReplyMs, &f.sim));
    const int drawback = f.client()->state().values[int(proto::Setting::Drawback)]; // ms
    QVERIFY(f.waitSimulated(drawback / 1000.0 + 0.5));
    const int from = f.eventCount();
    const spoonful::RobotResult r = f.send("$G rest");
    QVERIFY2(r.ok, qPrintable("with nobody there: " + r.message()));
    QVERIFY2(f.waitEvent("move done", kCycleMs, from) >= 0, "the move to rest never ended");
    QVERIFY(f.settle() >= 0);
    QVERIFY2(maxDifference(f.servoPose(), f.pose(proto::kSlotRest)) <= kPinTolerance, qPrintable(poseText(f.servoPose())));
}

int count(const AvrSimFixture &f, const QString &text, int from = 0)
{
    int n = 0;
    for (int i = from; i < f.eventCount(); ++i)
        n += f.events()[i].text == text;
    return n;
}

} // namespace

class TestAvrSimSafetyGuard : public QObject {
    Q_OBJECT
private slots:
    void atTheSpoonAfterAStop();
    void atTheSpoonAfterReset();
    void resetInACycleEndsItOnce();
    void resumeByteResumesNothing();
};

void TestAvrSimSafetyGuard::atTheSpoonAfterAStop()
{
    AvrSimFixture f_;
    START_AVRSIM({"--person", kStays});
    eatingAndStaying(f_);
    if (QTest::currentTestFailed())
        return;

    // $X: held at the mouth.
    int from = f_.eventCount();
    spoonful::RobotResult r = f_.send("$X");
    QVERIFY2(r.ok, qPrintable(r.message()));
    QVERIFY(f_.waitEvent("stop", kReplyMs, from) >= 0);
    QVERIFY(f_.waitState('H', kReplyMs));
    everyMoveRefused(f_, "after $X");
    if (QTest::currentTestFailed())
        return;

    // The STOP byte, and a voice "stop", change nothing about that.
    from = f_.eventCount();
    QVERIFY(f_.writeRaw(QByteArray(1, char(proto::kRtStop))));
    QVERIFY(f_.waitEvent("stop", kReplyMs, from) >= 0);
    everyMoveRefused(f_, "after the STOP byte");
    if (QTest::currentTestFailed())
        return;
    r = f_.send("stop");
    QVERIFY2(r.ok, qPrintable("stop is always allowed: " + r.message()));
    everyMoveRefused(f_, "after a voice stop");
    if (QTest::currentTestFailed())
        return;

    leavesOnceThePersonHasGone(f_);
    QCOMPARE(f_.finish(), QString());
}

void TestAvrSimSafetyGuard::atTheSpoonAfterReset()
{
    AvrSimFixture f_;
    START_AVRSIM({"--person", kStays});
    eatingAndStaying(f_);
    if (QTest::currentTestFailed())
        return;
    const int from = f_.eventCount();
    QVERIFY(f_.writeRaw(QByteArray(1, char(proto::kRtReset))));
    QVERIFY2(f_.waitEvent("reset", kReplyMs, from) >= 0, "no [reset]");
    QVERIFY(f_.waitState('I', kReplyMs));
    everyMoveRefused(f_, "after RESET");
    if (QTest::currentTestFailed())
        return;
    QCOMPARE(count(f_, "cycle 1 abort", from), 1);
    leavesOnceThePersonHasGone(f_);
    QCOMPARE(f_.finish(), QString());
}

void TestAvrSimSafetyGuard::resetInACycleEndsItOnce()
{
    AvrSimFixture f_;
    START_AVRSIM();
    // In the middle of the scoop, with the arm moving.
    const int from = f_.eventCount();
    const spoonful::RobotResult r = f_.send("$F 1");
    QVERIFY2(r.ok, qPrintable(r.message()));
    QVERIFY(f_.waitState('S', kReplyMs));
    QVERIFY(f_.writeRaw(QByteArray(1, char(proto::kRtReset))));
    QVERIFY2(f_.waitEvent("reset", kReplyMs, from) >= 0, "no [reset]");
    QVERIFY2(f_.waitEvent("cycle 1 abort", kReplyMs, from) >= 0, "the cycle's end was never reported");
    QVERIFY(f_.waitState('I', kReplyMs));
    QVERIFY(f_.waitSimulated(2.0));
    QCOMPARE(count(f_, "cycle 1 start", from), 1);
    QCOMPARE(count(f_, "cycle 1 abort", from), 1);
    QCOMPARE(count(f_, "cycle 1 done", from), 0);
    // Held where the RESET found it, and a new order starts a new cycle, reported as such.
    QVERIFY(f_.settle() >= 0);
    const int again = f_.eventCount();
    QVERIFY(f_.send("$F 1").ok);
    QVERIFY(f_.waitEvent("cycle 1 start", kReplyMs, again) >= 0);
    QVERIFY(f_.writeRaw(QByteArray(1, char(proto::kRtReset))));
    QVERIFY(f_.waitEvent("cycle 1 abort", kReplyMs, again) >= 0);
    QVERIFY(f_.waitSimulated(1.0));
    QCOMPARE(count(f_, "cycle 1 abort", again), 1);
    QCOMPARE(f_.finish(), QString());
}

void TestAvrSimSafetyGuard::resumeByteResumesNothing()
{
    AvrSimFixture f_;
    START_AVRSIM();
    int from = f_.eventCount();
    spoonful::RobotResult r = f_.send("$F 1");
    QVERIFY2(r.ok, qPrintable(r.message()));
    QVERIFY(f_.waitState('S', kReplyMs));
    QVERIFY(f_.writeRaw(QByteArray(1, char(proto::kRtStop))));
    QVERIFY(f_.waitEvent("stop", kReplyMs, from) >= 0);
    QVERIFY(f_.waitState('H', kReplyMs));
    const double t0 = f_.settle();
    QVERIFY(t0 >= 0);

    // One 0x12 byte, alone: after the pause it is a line of its own, refused.
    int lines = f_.lineCount();
    QVERIFY(f_.writeRaw(QByteArray(1, '\x12')));
    QVERIFY2(f_.waitLine("error:5", kReplyMs, lines) >= 0, "a lone 0x12 was not refused as a line");
    // Inside a line, the line is refused.
    lines = f_.lineCount();
    QVERIFY(f_.writeRaw("$R\x12\n"));
    QVERIFY2(f_.waitLine("error:5", kReplyMs, lines) >= 0, "\"$R 0x12\" was not refused");
    QVERIFY(f_.waitSimulated(1.0));
    QCOMPARE(f_.state(), 'H');
    Servos s = f_.servos();
    QVERIFY2(s.lastChange < t0, qPrintable(QString("a pin changed at t=%1 s").arg(s.lastChange)));
    for (int i = from; i < f_.eventCount(); ++i)
        QVERIFY2(f_.events()[i].text != "resume", "something resumed");

    // A whole line resumes.
    from = f_.eventCount();
    r = f_.send("$R");
    QVERIFY2(r.ok, qPrintable(r.message()));
    QVERIFY(f_.waitEvent("resume", kReplyMs, from) >= 0);
    QVERIFY(waitUntil([&] { return f_.servos().lastChange > t0; }, kReplyMs, &f_.sim));
    QCOMPARE(f_.finish(), QString());
}

QTEST_GUILESS_MAIN(TestAvrSimSafetyGuard)
#include "tst_avrsim_safety_guard.moc"
