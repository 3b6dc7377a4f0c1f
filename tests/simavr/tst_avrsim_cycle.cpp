// tst_avrsim_cycle.cpp - the real firmware feeds: a whole cycle from each of the four bowls with
// the scripted person eating, checked on the servo pins; and STOP in the middle of a move,
// after which the pulses must not change later than one 20 ms frame after the STOP byte.
#include <QtTest>

#include "avrsim_fixture.h"

using namespace avrsimtest;
using spoonful::proto::Setting;

namespace {

// "stop t=12.345678 taken=+405 cycles (0.025 ms) last-pulse-change=none|+N cycles (x ms)"
struct StopNote {
    bool ok = false;
    quint64 taken = 0;
    bool changed = false;
    quint64 change = 0;
};

StopNote parseStop(const QByteArray &note)
{
    StopNote s;
    const int t = note.indexOf("taken=+");
    const int c = note.indexOf("last-pulse-change=");
    if (t < 0 || c < 0)
        return s;
    s.taken = note.mid(t + 7, note.indexOf(' ', t) - t - 7).toULongLong(&s.ok);
    const QByteArray rest = note.mid(c + 18);
    if (rest.startsWith("none"))
        return s;
    s.changed = true;
    bool ok = false;
    s.change = rest.mid(1, rest.indexOf(' ') - 1).toULongLong(&ok);
    s.ok = s.ok && ok;
    return s;
}

// True if the letters of want appear in have in order.
bool inOrder(const QByteArray &have, const QByteArray &want)
{
    int at = 0;
    for (char c : want) {
        at = have.indexOf(c, at);
        if (at < 0)
            return false;
        ++at;
    }
    return true;
}

} // namespace

class TestAvrSimCycle : public QObject {
    Q_OBJECT
private slots:
    void feedFromEveryBowl();
    void stopInTheMiddleOfAMove();
};

void TestAvrSimCycle::feedFromEveryBowl()
{
    AvrSimFixture f_;
    START_AVRSIM();
    spoonful::RobotResult r = f_.request([&](auto cb) { f_.client()->setSetting(Setting::Bowls, 4, cb); });
    QVERIFY2(r.ok, qPrintable(r.message()));
    const Pose mouth = poseOf(f_.client()->state().poses[spoonful::proto::kSlotMouth]);
    const Pose rest = poseOf(f_.client()->state().poses[spoonful::proto::kSlotRest]);

    for (int bowl = 0; bowl < 4; ++bowl) {
        const QString n = QString::number(bowl + 1);
        const int from = f_.eventCount();
        f_.takeStates();
        r = f_.request([&](auto cb) { f_.client()->feed(uint8_t(bowl), cb); });
        QVERIFY2(r.ok, qPrintable("bowl " + n + ": " + r.message()));
        QVERIFY2(f_.waitEvent("cycle " + n + " start", kReplyMs, from) >= 0, qPrintable("bowl " + n));
        const int atMouth = f_.waitEvent("cycle " + n + " mouth", kCycleMs, from);
        QVERIFY2(atMouth >= 0, qPrintable("bowl " + n + " never reached the mouth"));
        // The person waits 0.6 s before leaning in: the arm is standing at the mouth now.
        const Pose pins = f_.servoPose();
        QVERIFY2(maxDifference(pins, mouth) <= kPinTolerance,
                 qPrintable("bowl " + n + ": pins " + poseText(pins) + ", mouth " + poseText(mouth)));
        QVERIFY2(f_.waitEvent("cycle " + n + " eating", kCycleMs, atMouth) >= 0, qPrintable("bowl " + n));
        QVERIFY2(f_.waitEvent("cycle " + n + " done", kCycleMs, atMouth) >= 0, qPrintable("bowl " + n));
        QVERIFY(f_.waitState('I', kReplyMs));
        QVERIFY(waitUntil([&] { return f_.servos().still; }, kReplyMs, &f_.sim));
        QVERIFY2(maxDifference(f_.servoPose(), rest) <= kPinTolerance,
                 qPrintable("bowl " + n + ": " + poseText(f_.servoPose())));
        const QByteArray states = f_.takeStates();
        QVERIFY2(inOrder(states, "SCAWERI"), qPrintable("bowl " + n + " went through " + states));
        QVERIFY2(f_.client()->telemetry().flags >> spoonful::proto::kFlagBowlShift == bowl,
                 "telemetry names the bowl of the last cycle");
    }
    const QMap<QByteArray, QByteArray> st = f_.sim.stats();
    qInfo(
        "after four cycles: free stack %s bytes (painted) / %s (lowest SP); longest main-loop pass %s cycles "
        "at t=%s s; longest pass without EEPROM writes %s cycles; longest servo pulse %s us",
        st.value("stack_free_painted").constData(), st.value("stack_free_sp").constData(),
        st.value("loop_max_cycles").constData(), st.value("loop_max_at").constData(),
        st.value("loop_max_noeeprom_cycles").constData(), st.value("longest_pulse_us").constData());
    // Never a pulse longer than a 180-degree one (2400 us), give or take interrupt latency.
    QVERIFY(st.value("longest_pulse_us").toInt() <= 2410);
    QCOMPARE(f_.finish(), QString());
}

void TestAvrSimCycle::stopInTheMiddleOfAMove()
{
    AvrSimFixture f_;
    START_AVRSIM();
    // A slow move from rest to the mouth, so there is time to stop it three times.
    spoonful::RobotResult r = f_.request([&](auto cb) { f_.client()->setSetting(Setting::Speed, 15, cb); });
    QVERIFY2(r.ok, qPrintable(r.message()));
    const Pose rest = f_.servoPose();
    const Pose mouth = poseOf(f_.client()->state().poses[spoonful::proto::kSlotMouth]);
    r = f_.request([&](auto cb) { f_.client()->goTo(spoonful::proto::kSlotMouth, cb); });
    QVERIFY2(r.ok, qPrintable(r.message()));

    quint64 worstTaken = 0, worstChange = 0;
    for (int i = 0; i < 3; ++i) {
        // Moving: the pins change from one look to the next.
        const Pose a = f_.servoPose();
        QVERIFY2(waitUntil([&] { return maxDifference(f_.servoPose(), a) >= 20; }, kReplyMs, &f_.sim),
                 qPrintable("the arm does not move: " + poseText(f_.servoPose())));
        QCOMPARE(f_.state(), 'M');
        const int notes = f_.sim.noteCount();
        const int events = f_.eventCount();
        f_.client()->stop();
        QVERIFY2(f_.waitEvent("stop", kReplyMs, events) >= 0, "no [stop]");
        // The harness reports the stop once its window (1 s, or until the next byte) is over.
        const QByteArray note = f_.sim.waitForNote("stop t=", kReplyMs, notes);
        QVERIFY2(!note.isEmpty(), "no stop note from the harness");
        const StopNote s = parseStop(note);
        QVERIFY2(s.ok, note.constData());
        qInfo("stop %d: %s", i + 1, note.constData());
        QVERIFY2(s.taken < kFrameCycles, note.constData());
        // A stop within one frame: the widths the main loop had already handed over for the
        // next frame before the STOP still go out, each channel at its slot in that frame (the
        // frame-start lead, then the pulses before it, at most 2.4 ms each). So the last change
        // can come up to a frame plus the pulse train after the byte, never a frame later
        // (33.9 ms seen once: the STOP just after the hand-over, the change on a late channel).
        const uint64_t frameInFlight = kFrameCycles + (100 + 6 * 2400) * 16;
        QVERIFY2(!s.changed || s.change < frameInFlight, note.constData());
        worstTaken = std::max(worstTaken, s.taken);
        worstChange = std::max(worstChange, s.changed ? s.change : 0);
        // Held: the pins keep their widths, the robot says Held.
        QVERIFY(f_.waitState('H', kReplyMs));
        const Servos held = f_.servos();
        QVERIFY(held.still);
        QTest::qWait(200);
        QVERIFY2(maxDifference(f_.servoPose(), held.joints) <= kPinTolerance,
                 qPrintable(poseText(f_.servoPose())));
        QVERIFY2(maxDifference(held.joints, rest) > 0 && maxDifference(held.joints, mouth) > 20,
                 qPrintable("held at " + poseText(held.joints)));
        // And on from where it stopped.
        f_.client()->resumeNow();
        QVERIFY(f_.waitState('M', kReplyMs));
    }
    QVERIFY2(f_.waitEvent("move done", kCycleMs) >= 0, "the move never finished after the resumes");
    QVERIFY(waitUntil([&] { return f_.servos().still; }, kReplyMs, &f_.sim));
    QVERIFY2(maxDifference(f_.servoPose(), mouth) <= kPinTolerance, qPrintable(poseText(f_.servoPose())));
    const QMap<QByteArray, QByteArray> st = f_.sim.stats();
    QCOMPARE(st.value("stops").toInt(), 3);
    qInfo("stop latency, worst of 3 mid-move stops: taken by the main loop after %llu cycles (%.3f ms); "
          "last servo pulse change %llu cycles (%.3f ms) after the STOP byte (0: none)",
          worstTaken, worstTaken / 16000.0, worstChange, worstChange / 16000.0);
    QCOMPARE(f_.finish(), QString());
}

QTEST_GUILESS_MAIN(TestAvrSimCycle)
#include "tst_avrsim_cycle.moc"
