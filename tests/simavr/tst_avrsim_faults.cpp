// tst_avrsim_faults.cpp - the real firmware when things go wrong: the ZX sensor unplugged (no
// approach to the mouth, a fault reported), and a watchdog reset (the pulses stop at the
// watchdog interrupt, the chip resets, reports why, soft-starts, and the console reconnects).
#include <QtTest>

#include "avrsim_fixture.h"

using namespace avrsimtest;

namespace {

// The value of "key=" in a harness note, as a number.
double noteValue(const QByteArray &note, const QByteArray &key)
{
    const int at = note.indexOf(key + "=");
    if (at < 0)
        return -1;
    QByteArray v = note.mid(at + key.size() + 1);
    int end = 0;
    while (end < v.size() && (isdigit(uchar(v[end])) || v[end] == '.'))
        ++end;
    return v.left(end).toDouble();
}

// Watchdog reset and recovery; optiboot: the bootloader clears MCUSR, so only the firmware's
// marker in .noinit SRAM tells the cause.
void watchdogResetAndRecovery(bool optiboot)
{
    AvrSimFixture f_;
    START_AVRSIM(optiboot ? QStringList{"--optiboot"} : QStringList{});
    const Pose rest = poseOf(f_.client()->state().poses[spoonful::proto::kSlotRest]);
    // Leave the arm away from rest: the restart must hold it there, not bring it back.
    spoonful::RobotResult r = f_.request([&](auto cb) { f_.client()->jog(1, 20.0, cb); });
    QVERIFY2(r.ok, qPrintable(r.message()));
    QVERIFY(
        waitUntil([&] { return f_.servos().still && f_.servoPose()[0] > rest[0] + 150; }, kReplyMs, &f_.sim));
    const Pose before = f_.servoPose();

    const int notes = f_.sim.noteCount();
    const int events = f_.eventCount();
    const int lostBefore = f_.lostCount();
    QCOMPARE(f_.sim.control("watchdog"), QByteArray("ok"));
    int at = -1;
    const QByteArray interrupt = f_.sim.waitForNote("watchdog interrupt", kReadyMs, notes, &at);
    QVERIFY2(!interrupt.isEmpty(), "the watchdog never fired");
    // The firmware's own timeout: 1 s (1024 ms at simavr's exact 128 kHz) after the last kick.
    const double sinceKick = noteValue(interrupt, "last-wdr");
    QVERIFY2(sinceKick > 990 && sinceKick < 1060, interrupt.constData());
    const QByteArray reset = f_.sim.waitForNote("reset watchdog", kReplyMs, at);
    QVERIFY2(!reset.isEmpty(), "no reset after the watchdog interrupt");
    qInfo("%s", interrupt.constData());
    qInfo("%s", reset.constData());
    // Interrupt, then reset 16 ms later; no servo pulse began in between and none was cut
    // off high by the reset.
    const double gap = noteValue(reset, "interrupt");
    QVERIFY2(gap > 15 && gap < 18, reset.constData());
    QVERIFY2(reset.contains("pulses-begun-after-interrupt=0"), reset.constData());
    QVERIFY2(reset.contains("pin-high-at-reset=no"), reset.constData());

    // The robot says why it reset, and soft-starts again: power off, a ramp of about 4 s, full.
    QVERIFY2(f_.waitEvent("boot watchdog", kReplyMs, events) >= 0, "no [boot watchdog]");
    int i = at;
    const QByteArray ramp = f_.sim.waitForNote("power ramp", kReplyMs, at, &i);
    QVERIFY(!ramp.isEmpty());
    // Rule 7: the SRAM kept the last commanded pose, so the first pulse on every servo line
    // after the reset is that pose (no jump, not even to rest), sent while the shield's power
    // is still ramping.
    const QByteArray first = f_.sim.waitForNote("first pulses after reset", kReplyMs, at);
    QVERIFY2(!first.isEmpty(), "no servo pulses after the reset");
    qInfo("%s", first.constData());
    QVERIFY2(first.contains("power=ramp"), first.constData());
    Pose firstPose{};
    const QList<QByteArray> parts = first.mid(first.indexOf("j=") + 2).split(',');
    QCOMPARE(parts.size(), 6);
    for (int j = 0; j < 6; ++j)
        firstPose[j] = qRound(parts[j].toDouble() * 10);
    // Single pulses: interrupt jitter (up to about 6 us) is in them.
    QVERIFY2(maxDifference(firstPose, before) <= 8, qPrintable(poseText(firstPose) + " vs before " + poseText(before)));
    const QByteArray full = f_.sim.waitForNote("power full", kReadyMs, i);
    QVERIFY(!full.isEmpty());
    const double rampSeconds = noteValue(full, "t") - noteValue(ramp, "t");
    QVERIFY2(rampSeconds > 3.0, qPrintable(QString("soft start took %1 s").arg(rampSeconds)));
    QVERIFY2(maxDifference(f_.servoPose(), before) <= kPinTolerance, qPrintable(poseText(f_.servoPose())));

    // The console noticed the silence, reconnected and read the robot again.
    QVERIFY2(waitUntil([&] { return f_.lostCount() > lostBefore; }, kReadyMs, &f_.sim),
             "the client never noticed");
    QVERIFY(f_.waitReady(kReadyMs));
    QVERIFY(f_.waitState('I', kReadyMs));
    r = f_.send("$V");
    QVERIFY2(r.ok, qPrintable(r.message()));
    const QMap<QByteArray, QByteArray> st = f_.sim.stats();
    QCOMPARE(st.value("resets_watchdog").toInt(), 1);
    QVERIFY(st.value("longest_pulse_us").toInt() <= 2410);
    QCOMPARE(f_.finish(), QString());
}

} // namespace

class TestAvrSimFaults : public QObject {
    Q_OBJECT
private slots:
    void unpluggedSensorWhileIdle();
    void unpluggedSensorDuringACycle();
    void watchdogReset() { watchdogResetAndRecovery(false); }
    void watchdogResetBehindOptiboot() { watchdogResetAndRecovery(true); }
};

void TestAvrSimFaults::unpluggedSensorWhileIdle()
{
    AvrSimFixture f_;
    START_AVRSIM();
    const int events = f_.eventCount();
    QCOMPARE(f_.sim.control("zx unplug"), QByteArray("ok"));
    QVERIFY2(f_.waitEvent("zx fault none", kReplyMs, events) >= 0, "no [zx fault none]");
    QVERIFY(waitUntil([&] { return !(f_.client()->telemetry().flags & spoonful::proto::kFlagZxOk); },
                      kReplyMs, &f_.sim));
    const Pose before = f_.servoPose();
    const spoonful::RobotResult r = f_.request([&](auto cb) { f_.client()->feed(0, cb); });
    QVERIFY(!r.ok);
    QCOMPARE(r.error, int(spoonful::proto::Error::SensorFault));
    QTest::qWait(300);
    QVERIFY2(maxDifference(f_.servoPose(), before) <= kPinTolerance, "a refused feed moved the arm");
    QCOMPARE(f_.state(), 'I');

    // Plugged back in, it is found again within the firmware's 1 s retry.
    const int again = f_.eventCount();
    QCOMPARE(f_.sim.control("zx plug"), QByteArray("ok"));
    QVERIFY2(f_.waitEvent("zx ok", kReplyMs, again) >= 0, "no [zx ok] after plugging in");
    QCOMPARE(f_.finish(), QString());
}

void TestAvrSimFaults::unpluggedSensorDuringACycle()
{
    AvrSimFixture f_;
    START_AVRSIM();
    const Pose mouth = poseOf(f_.client()->state().poses[spoonful::proto::kSlotMouth]);
    const Pose lift = poseOf(f_.client()->state().poses[spoonful::proto::bowlSlot(0, spoonful::proto::Lift)]);
    const int events = f_.eventCount();
    spoonful::RobotResult r = f_.request([&](auto cb) { f_.client()->feed(0, cb); });
    QVERIFY2(r.ok, qPrintable(r.message()));
    QVERIFY(f_.waitState('S', kReplyMs));
    QCOMPARE(f_.sim.control("zx unplug"), QByteArray("ok"));
    QVERIFY2(f_.waitEvent("zx fault none", kReplyMs, events) >= 0, "no [zx fault none]");

    // The scoop finishes, then the arm holds: it never sets off towards the mouth.
    QVERIFY2(f_.waitState('H', kCycleMs), qPrintable(QString("state %1").arg(f_.state())));
    QVERIFY(waitUntil([&] { return f_.servos().still; }, kReplyMs, &f_.sim));
    QTest::qWait(500); // about 3 simulated seconds
    const Pose held = f_.servoPose();
    QVERIFY2(maxDifference(held, lift) <= kPinTolerance, qPrintable("held at " + poseText(held)));
    QVERIFY2(maxDifference(held, mouth) > 100, qPrintable("too near the mouth: " + poseText(held)));
    for (int i = events; i < f_.eventCount(); ++i)
        QVERIFY2(!f_.events()[i].text.endsWith(" mouth"), qPrintable(f_.events()[i].text));
    QVERIFY(!(f_.client()->telemetry().flags & spoonful::proto::kFlagZxOk));
    // Resuming towards the mouth is refused while the sensor is missing.
    r = f_.send("$R");
    QVERIFY(!r.ok);
    QCOMPARE(r.error, int(spoonful::proto::Error::SensorFault));
    QCOMPARE(f_.state(), 'H');
    QCOMPARE(f_.finish(), QString());
}

QTEST_GUILESS_MAIN(TestAvrSimFaults)
#include "tst_avrsim_faults.moc"
