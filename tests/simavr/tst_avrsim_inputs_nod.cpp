// tst_avrsim_inputs_nod.cpp - a stop in the middle of the nod (docs/inputs.md "The nod") on the
// real Uno image: a long press, or the STOP byte, holds the spoon where the nod had taken it,
// within one servo frame, and drops the serve waiting for it. The presses and the STOP byte are
// put at moments of the chip's time (the harness's "at"), so that the stop falls inside the
// 1.28 s nod whatever the machine's load; the test checks on the decoded pins that it did.
#include <QtTest>

#include "avrsim_fixture.h"
#include "avrsim_inputs.h"

using namespace avrsimtest;
using namespace avrsimtest::inputs;
namespace proto = spoonful::proto;

class TestAvrSimInputsNod : public QObject {
    Q_OBJECT

private slots:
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
        const double t = ahead(f_, kAhead);
        QVERIFY(t > 0);
        control(f_, at(t, "press 2 1500 2"));
        control(f_, at(t + 0.03, "press 1 70 2"));
        const double stopAt = t + 0.504;
        const int notes0 = f_.sim.noteCount();
        askStop(f_, stopAt);
        clearPassesAt(f_, stopAt - 0.2);
        const double pass = longestPassUntil(f_, stopAt + 0.2);
        QVERIFY(pass >= 0);
        QVERIFY2(f_.waitEvent("stop", kCycleMs, from) >= 0, qPrintable(inputEvents(f_, from).join(", ")));
        QVERIFY(f_.settle() >= 0);
        const Servos held = f_.servos();
        qInfo("longest main-loop pass around the stop %.4f s", pass);
        QVERIFY2(pass < kFrame, "a long pass delayed the stop");
        checkStop(f_, stopAt, notes0);
        QVERIFY2(maxDifference(held.joints, rest.joints) > 20, qPrintable("stopped where the nod began: " + poseText(held.joints)));
        QVERIFY(f_.waitSimulated(3.0)); // nothing jumps back, nothing is served
        QVERIFY2(maxDifference(f_.servos().joints, held.joints) <= 2 * kPinTolerance, qPrintable(poseText(f_.servos().joints)));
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
        const double t = ahead(f_, kAhead);
        QVERIFY(t > 0);
        control(f_, at(t, "press 2 70 2")); // served at about t + 0.094 s
        control(f_, at(t + 0.35, "byte 18"));
        const int notes0 = f_.sim.noteCount();
        askStop(f_, t + 0.351); // the byte's stop bit, 1.04 ms after it goes onto the wire
        int index = -1;
        const QByteArray note = f_.sim.waitForNote("stop t=", kCycleMs, notes, &index);
        QVERIFY2(!note.isEmpty(), "the harness saw no STOP");
        QVERIFY2(f_.waitEvent("stop", kReplyMs, from) >= 0, "no stop");
        QVERIFY(f_.settle() >= 0);
        const Servos held = f_.servos();
        QVERIFY2(maxDifference(held.joints, rest.joints) > 20, qPrintable("stopped where the nod began: " + poseText(held.joints)));
        checkStop(f_, t + 0.351, notes0);
        // From the STOP's stop bit: the pass that takes it, then at most the frame in flight.
        qInfo("%s", note.constData());
        QVERIFY2(cyclesOf(note, "last-pulse-change") <= cyclesOf(note, "taken") + kWithinAFrame, note.constData());
        QVERIFY(f_.waitSimulated(3.0));
        QVERIFY2(maxDifference(f_.servos().joints, held.joints) <= 2 * kPinTolerance, qPrintable(poseText(f_.servos().joints)));
        QCOMPARE(inputEvents(f_, from), QStringList({"switch 2 press", "serve 1 rice", "stop"}));
        QCOMPARE(f_.state(), 'I');
        QCOMPARE(f_.finish(), QString());
    }
};

QTEST_GUILESS_MAIN(TestAvrSimInputsNod)
#include "tst_avrsim_inputs_nod.moc"
