// tst_avrsim_inputs_stop.cpp - the stops of docs/inputs.md on the real Uno image: a long press
// stops the arm mid-move in every mode, and a stop in the middle of a nod (a long press, or the
// STOP byte) holds the spoon where the nod had taken it, within one servo frame, and drops the
// serve waiting for it. The presses and the STOP byte are put at moments of the chip's time
// (the harness's "at"), so that the stop falls where the test says whatever the machine's load;
// each test checks on the decoded pins that it did.
#include <QtTest>

#include "avrsim_fixture.h"

using namespace avrsimtest;
namespace proto = spoonful::proto;

namespace {

constexpr double kFrame = 0.020;
// A stop is taken within a main-loop pass; the width latched for the next frame may still go
// out, and a change is dated by its first pulse (up to 2.5 ms wide).
constexpr double kWithinAFrame = kFrame + 0.005;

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

// "last-pulse-change=+N cycles" of the harness's note on the STOP byte, in seconds (0: none).
double stopSettle(const QByteArray &note)
{
    const int at = note.indexOf("last-pulse-change=+");
    return at < 0 ? 0 : note.mid(at + 19).split(' ').value(0).toDouble() / 16e6;
}

} // namespace

class TestAvrSimInputsStop : public QObject {
    Q_OBJECT

private slots:
    // With $speed at 30 deg/s the way to bowl 1 takes seconds. The press goes down at t and
    // bounces 2 times (4 ms), so the stop is due at t + 0.604 s, mid-move.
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
        set(f_, "speed=30");
        const Servos rest = f_.servos();
        const int from = f_.eventCount();
        const spoonful::RobotResult r = f_.send("$F 1");
        QVERIFY2(r.ok, qPrintable(r.message()));
        const double t = ahead(f_, 0.5);
        QVERIFY(t > 0);
        const QString n = QString::number(sw);
        control(f_, at(t, "press " + n.toLatin1() + " 2500 2"));
        QVERIFY2(f_.waitEvent("switch " + n + " hold", kCycleMs, from) >= 0, "no long press");
        QVERIFY2(f_.waitEvent("stop", kReplyMs, from) >= 0, "no stop");
        const double stopAt = t + 0.604;
        QVERIFY(f_.settle() >= 0);
        const Servos stopped = f_.servos();
        // Moving up to the stop, still from then on.
        QVERIFY2(stopped.lastChange > stopAt - 0.1, qPrintable(QString("the pins stood still from t=%1 s, the stop came at %2 s").arg(stopped.lastChange).arg(stopAt)));
        QVERIFY2(stopped.lastChange <= stopAt + kWithinAFrame, qPrintable(QString("a pin changed %1 s after the stop").arg(stopped.lastChange - stopAt)));
        QVERIFY2(maxDifference(stopped.joints, rest.joints) > 20, "the arm had not left");
        QVERIFY2(maxDifference(stopped.joints, f_.pose(proto::bowlSlot(0, proto::Approach))) > 20,
                 "the move had already ended: the stop was not mid-move");
        QVERIFY(f_.waitSimulated(3.0)); // released at t + 2.5 s: a long press is never a short one too
        const Servos after = f_.servos();
        QCOMPARE(after.lastChange, stopped.lastChange);
        QCOMPARE(f_.state(), 'H');
        QCOMPARE(inputEvents(f_, from), QStringList({"cycle 1 start", "switch " + n + " hold", "stop"}));
        QCOMPARE(f_.finish(), QString());
    }

    // Switch 1 selects bowl 1 (the "selected" nod, 1.28 s, from about t + 0.124 s); switch 2,
    // down from t, is a long press: the stop at t + 0.504 s falls 0.38 s into the nod.
    void longPressStopsTheNod()
    {
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        set(f_, "switches=2");
        set(f_, "hold=500");
        set(f_, "nod=10");
        QVERIFY(f_.waitSimulated(0.1));
        const Servos rest = f_.servos();
        const int from = f_.eventCount();
        const double t = ahead(f_, 0.5);
        QVERIFY(t > 0);
        control(f_, at(t, "press 2 1500 2"));
        control(f_, at(t + 0.03, "press 1 70 2"));
        QVERIFY2(f_.waitEvent("stop", kCycleMs, from) >= 0, qPrintable(inputEvents(f_, from).join(", ")));
        const double stopAt = t + 0.504;
        QVERIFY(f_.settle() >= 0);
        const Servos held = f_.servos();
        QVERIFY2(maxDifference(held.joints, rest.joints) > 20, qPrintable("stopped where the nod began: " + poseText(held.joints)));
        QVERIFY2(held.lastChange > stopAt - 0.1, qPrintable(QString("the nod stood still from t=%1 s").arg(held.lastChange)));
        QVERIFY2(held.lastChange <= stopAt + kWithinAFrame, qPrintable(QString("a pin changed %1 s after the stop").arg(held.lastChange - stopAt)));
        QVERIFY(f_.waitSimulated(3.0)); // nothing jumps back, nothing is served
        QCOMPARE(f_.servos().lastChange, held.lastChange);
        QCOMPARE(f_.servos().joints, held.joints);
        QCOMPARE(inputEvents(f_, from), QStringList({"switch 1 press", "select 1 rice", "switch 2 hold", "stop"}));
        QCOMPARE(f_.state(), 'I');
        QCOMPARE(f_.finish(), QString());
    }

    // Bowl 1 selected and its nod over, switch 2 serves it: the "serving" nod (two of 0.77 s)
    // runs before the cycle. The STOP byte 0.25 s into it holds the spoon there and drops the serve.
    void stopByteStopsTheServingNod()
    {
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        set(f_, "switches=2");
        set(f_, "hold=5000");
        set(f_, "nod=10");
        QVERIFY(f_.waitSimulated(0.1));
        const Servos rest = f_.servos();
        int from = f_.eventCount();
        control(f_, "press 2 70 2");
        QVERIFY(f_.waitEvent("select 1 rice", kReplyMs, from) >= 0);
        QVERIFY(f_.waitSimulated(1.5)); // the "selected" nod is over
        QVERIFY(f_.settle() >= 0);
        QVERIFY2(maxDifference(f_.servos().joints, rest.joints) <= kPinTolerance, "the nod did not come back");
        from = f_.eventCount();
        const int notes = f_.sim.noteCount();
        const double t = ahead(f_, 0.5);
        QVERIFY(t > 0);
        control(f_, at(t, "press 2 70 2")); // served at about t + 0.094 s
        control(f_, at(t + 0.35, "byte 18"));
        int index = -1;
        const QByteArray note = f_.sim.waitForNote("stop t=", kCycleMs, notes, &index);
        QVERIFY2(!note.isEmpty(), "the harness saw no STOP");
        QVERIFY2(f_.waitEvent("stop", kReplyMs, from) >= 0, "no stop");
        QVERIFY(f_.settle() >= 0);
        const Servos held = f_.servos();
        QVERIFY2(maxDifference(held.joints, rest.joints) > 20, qPrintable("stopped where the nod began: " + poseText(held.joints)));
        QVERIFY2(held.lastChange > t + 0.35 - 0.1, qPrintable(QString("the nod stood still from t=%1 s").arg(held.lastChange)));
        QVERIFY2(stopSettle(note) <= kWithinAFrame, note.constData());
        QVERIFY(f_.waitSimulated(3.0));
        QCOMPARE(f_.servos().lastChange, held.lastChange);
        QCOMPARE(inputEvents(f_, from), QStringList({"switch 2 press", "serve 1 rice", "stop"}));
        QCOMPARE(f_.state(), 'I');
        QCOMPARE(f_.finish(), QString());
    }
};

QTEST_GUILESS_MAIN(TestAvrSimInputsStop)
#include "tst_avrsim_inputs_stop.moc"
