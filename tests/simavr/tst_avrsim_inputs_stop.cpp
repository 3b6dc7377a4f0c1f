// tst_avrsim_inputs_stop.cpp - the long press of docs/inputs.md on the real Uno image: it stops
// the arm mid-move in every mode, within one servo frame. The press is put at a moment of the
// chip's time (the harness's "at"), so that the stop falls where the test says whatever the
// machine's load; the test checks on the decoded pins that it did. The stop during a nod:
// tst_avrsim_inputs_nod.cpp (the same helpers, kept apart so each file runs in under a minute
// in the sanitized build).
#include <QtTest>

#include "avrsim_fixture.h"
#include "avrsim_inputs.h"

using namespace avrsimtest;
using namespace avrsimtest::inputs;
namespace proto = spoonful::proto;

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
