// tst_avrsim_inputs_stop.cpp - the long press of docs/inputs.md on the real Uno image: it stops
// the arm mid-move in every mode, within one servo frame. The press is put at a moment of the
// chip's time (the harness's "at"), so that the stop falls where the test says whatever the
// machine's load; the test checks on the decoded pins that it did. The stop during a nod:
// tst_avrsim_inputs_nod.cpp (the same helpers, kept apart so each file runs in under a minute
// in the sanitized build).
#include <QtTest>

#include "avrsim_fixture.h"

using namespace avrsimtest;
namespace proto = spoonful::proto;

namespace {

constexpr double kFrame = 0.020;
// A stop is taken within a main-loop pass; the width latched for the next frame may still go
// out, and a change is dated by its first pulse (up to 2.5 ms wide).
constexpr double kWithinAFrame = kFrame + 0.005;
// How far ahead of the chip's clock a test puts its "at" commands: room for the control
// channel's round trips, each of which can take a tenth of a simulated second on a loaded machine.
constexpr double kAhead = 1.5;

void set(AvrSimFixture &f, const QByteArray &assign)
{
    const spoonful::RobotResult r = f.send("$" + assign);
    QVERIFY2(r.ok, qPrintable(assign + ": " + r.message()));
}

void control(AvrSimFixture &f, const QByteArray &command)
{
    QCOMPARE(f.sim.control(command), QByteArray("ok"));
}

double ahead(AvrSimFixture &f, double dt)
{
    const double now = f.simulatedTime();
    return now < 0 ? -1 : QByteArray::number(now + dt, 'f', 3).toDouble();
}

QByteArray at(double t, const QByteArray &command)
{
    return "at " + QByteArray::number(t, 'f', 3) + " " + command;
}

QStringList inputEvents(const AvrSimFixture &f, int from)
{
    static const QRegularExpression kInputs("^(switch|select|offer|serve|scan end|ignored|input error|stop|cycle \\d start)");
    QStringList out;
    for (int i = from; i < f.eventCount(); ++i)
        if (kInputs.match(f.events()[i].text).hasMatch())
            out << f.events()[i].text;
    return out;
}

// "key=+N cycles" (or "key=N") of a harness note or stats line, in seconds (0: none).
double cyclesOf(const QByteArray &note, const QByteArray &key)
{
    const int at = note.indexOf(key + "=");
    if (at < 0)
        return 0;
    QByteArray v = note.mid(at + key.size() + 1).split(' ').value(0);
    if (v.startsWith('+'))
        v = v.mid(1);
    return v.toDouble() / 16e6;
}

// A stop is seen by the main loop's next pass: a pass that is long then (a cycle's planning
// between phases, a command's) makes it later by as much. "stats clear" before the stop and
// "stats" after it, each at a moment of the chip's time, give the longest pass in between.
void clearPassesAt(AvrSimFixture &f, double t)
{
    control(f, at(t, "stats clear"));
}
// The decoded pins at simulated moment t, from the harness's note of "at t servos" (asked for
// with askPins before t). The pins' own record, not the time of their last change: the
// harness's "last-change=" can move with pulse jitter that it takes back (servo_probe.cpp),
// while the pins stay within a tenth.
void askPins(AvrSimFixture &f, double t)
{
    control(f, at(t, "servos"));
}
Pose pinsAt(AvrSimFixture &f, double t, int notes)
{
    Pose p{-1, -1, -1, -1, -1, -1};
    const QByteArray line = f.sim.waitForNote(at(t, "servos: servos "), kCycleMs, notes);
    const QList<QByteArray> parts = line.mid(line.indexOf("j=") + 2).split(' ').value(0).split(',');
    for (int j = 0; j < 6 && parts.size() == 6; ++j)
        p[j] = qRound(parts[j].toDouble() * 10);
    return p;
}

// The stop at stopAt holds the arm: the pins moved in the 0.1 s before it, and those of
// kInFlight after it (the frame in flight and the pulse that confirms it) are the ones held
// 0.5 s later, to twice the decoder's dead band (4 us, 0.4 degree: a slow joint's steps below it
// show late, servo_probe.cpp). At 20 deg/s a frame moves a joint 0.4 degree at most, so this
// bounds what follows the stop's frame to one frame more. notes: the count before askStop().
void askStop(AvrSimFixture &f, double stopAt)
{
    askPins(f, stopAt - 0.1);
    askPins(f, stopAt + AvrSimFixture::kInFlight);
    askPins(f, stopAt + 0.5);
}
void checkStop(AvrSimFixture &f, double stopAt, int notes)
{
    const Pose before = pinsAt(f, stopAt - 0.1, notes);
    const Pose after = pinsAt(f, stopAt + AvrSimFixture::kInFlight, notes);
    const Pose later = pinsAt(f, stopAt + 0.5, notes);
    qInfo("pins 0.1 s before the stop %s, a frame after %s, 0.5 s after %s", qPrintable(poseText(before)),
          qPrintable(poseText(after)), qPrintable(poseText(later)));
    QVERIFY2(before[0] >= 0 && after[0] >= 0 && later[0] >= 0, "the harness did not note the pins");
    QVERIFY2(maxDifference(before, after) > 10, "the arm was not moving up to the stop");
    QVERIFY2(maxDifference(after, later) <= 2 * kPinTolerance, "the arm moved on after the stop's frame");
}
double longestPassUntil(AvrSimFixture &f, double t)
{
    const int notes = f.sim.noteCount();
    control(f, at(t, "stats"));
    const QByteArray line = f.sim.waitForNote(at(t, "stats: stats "), kCycleMs, notes);
    return line.isEmpty() ? -1 : cyclesOf(line, "loop_max_cycles");
}

} // namespace

class TestAvrSimInputsStop : public QObject {
    Q_OBJECT

private slots:
    // With $speed at 20 deg/s the way to bowl 1 takes about 4 s. The press goes down at t (1.5 s
    // after the order) and bounces 2 times (4 ms), so the stop is due at t + 0.604 s, mid-move.
    void longPressStopsMidMove_data()
    {
        QTest::addColumn<QByteArray>("mode");
        QTest::addColumn<int>("sw");
        QTest::newRow("two switches, switch 1") << QByteArray("switches=2") << 1;
        QTest::newRow("two switches, switch 2") << QByteArray("switches=2") << 2;
        QTest::newRow("one switch, scanning") << QByteArray("switches=1") << 1;
        QTest::newRow("gestures and one switch") << QByteArray("switches=1;gestures=1") << 1;
    }
    void longPressStopsMidMove()
    {
        QFETCH(QByteArray, mode);
        QFETCH(int, sw);
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        for (const QByteArray &a : mode.split(';'))
            set(f_, a);
        set(f_, "hold=600");
        set(f_, "speed=20");
        const Servos rest = f_.servos();
        const int from = f_.eventCount();
        const spoonful::RobotResult r = f_.send("$F 1");
        QVERIFY2(r.ok, qPrintable(r.message()));
        const double t = ahead(f_, kAhead);
        QVERIFY(t > 0);
        const QString n = QString::number(sw);
        control(f_, at(t, "press " + n.toLatin1() + " 1200 2"));
        const double stopAt = t + 0.604;
        const int notes0 = f_.sim.noteCount();
        askStop(f_, stopAt);
        clearPassesAt(f_, stopAt - 0.2);
        const double pass = longestPassUntil(f_, stopAt + 0.2);
        QVERIFY(pass >= 0);
        QVERIFY2(f_.waitEvent("switch " + n + " hold", kCycleMs, from) >= 0, "no long press");
        QVERIFY2(f_.waitEvent("stop", kReplyMs, from) >= 0, "no stop");
        QVERIFY(f_.settle() >= 0);
        const Servos stopped = f_.servos();
        qInfo("longest main-loop pass around the stop %.4f s", pass);
        QVERIFY2(pass < kFrame, "a long pass delayed the stop"); // else the frame after it is later
        checkStop(f_, stopAt, notes0);
        QVERIFY2(maxDifference(stopped.joints, rest.joints) > 20, "the arm had not left");
        QVERIFY2(maxDifference(stopped.joints, f_.pose(proto::bowlSlot(0, proto::Approach))) > 20,
                 "the move had already ended: the stop was not mid-move");
        QVERIFY(f_.waitSimulated(1.5)); // released at t + 1.2 s: a long press is never a short one too
        QVERIFY2(maxDifference(f_.servos().joints, stopped.joints) <= 2 * kPinTolerance, qPrintable(poseText(f_.servos().joints)));
        QCOMPARE(f_.state(), 'H');
        QCOMPARE(inputEvents(f_, from), QStringList({"cycle 1 start", "switch " + n + " hold", "stop"}));
        QCOMPARE(f_.finish(), QString());
    }

};

QTEST_GUILESS_MAIN(TestAvrSimInputsStop)
#include "tst_avrsim_inputs_stop.moc"
