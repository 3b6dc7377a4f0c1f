// tst_avrsim_burst.cpp - a burst of line noise at the real firmware, at 9600 and at 115200
// baud (the sketch built for each rate): it keeps running, moves nothing, drops what it cannot
// take (lines that lost bytes are answered error:14, never executed) and answers the console
// right afterwards. The receive overruns are counted by the harness's model of the chip's
// 2-byte FIFO and by the firmware itself.
#include <QRandomGenerator>
#include <QtTest>
#include <memory>

#include "avrsim_fixture.h"

using namespace avrsimtest;

namespace {

// Noise as a line at the wrong speed or a loose wire would bring: any byte, line ends
// included, but no letters, '$' or '*' (noise that spelled a food or a command would be obeyed,
// rightly) and no real-time bytes (a STOP in the noise would hold the arm, rightly too).
QByteArray noise(int length, quint32 seed)
{
    QRandomGenerator random(seed);
    QByteArray out;
    while (out.size() < length) {
        const char c = char(random.bounded(256));
        const uchar u = uchar(c);
        if ((u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') || u == '$' || u == '*' ||
            spoonful::proto::isRealtime(u))
            continue;
        out += c;
        if (random.bounded(40) == 0)
            out += '\n'; // some short lines among the long ones
    }
    return out.left(length);
}

struct Counts {
    int dor = 0;      // bytes the chip's FIFO lost (the harness's model)
    int firmware = 0; // the driver's own count: DOR, a full ring or real-time queue
    int answered14 = 0;
};

// Sends the noise (after `first`, a command line, if any), waits until it has all reached the
// chip and the robot has answered it, and says what was lost.
Counts sendNoise(AvrSimFixture &f, int bytes, quint32 seed, const QByteArray &first = QByteArray())
{
    Counts c;
    const QMap<QByteArray, QByteArray> before = f.sim.stats();
    const int errors14 = f.errorLinesSeen(14);
    struct Reply {
        bool done = false;
        spoonful::RobotResult result;
    };
    auto reply = std::make_shared<Reply>(); // outlives this function if the robot never answers
    reply->done = first.isEmpty();
    if (!first.isEmpty())
        f.client()->send(first, [reply](const spoonful::RobotResult &r) {
            reply->result = r;
            reply->done = true;
        });
    const QByteArray junk = noise(bytes, seed);
    if (f.connection()->link()->write(junk) != junk.size())
        return c;
    const int framesBefore = before.value("rx_frames").toInt() + (first.isEmpty() ? 0 : first.size() + 1);
    waitUntil([&] { return f.sim.stats().value("rx_frames").toInt() >= framesBefore + bytes && reply->done; },
              kReadyMs, &f.sim);
    // A simulated second for the robot's replies to the last lines, whatever the host's load:
    // half a second of the wall clock can be too little for a sanitized build on a loaded
    // machine, and a RESET that finds the receive ring still full cannot mark its place in it
    // (the drain then takes what follows it too), which most likely left the $V after it
    // unanswered there once.
    f.waitSimulated(1.0, kCycleMs); // (a chip that stopped is what the checks after this report)
    const QMap<QByteArray, QByteArray> after = f.sim.stats();
    c.dor = after.value("rx_overruns").toInt() - before.value("rx_overruns").toInt();
    c.firmware = after.value("fw_overruns").toInt() - before.value("fw_overruns").toInt();
    c.answered14 = f.errorLinesSeen(14) - errors14;
    if (!first.isEmpty() && !reply->result.ok)
        c.firmware = -1; // the command itself failed: the caller's check reports it
    return c;
}

void burst(qint32 baud, const QStringList &args)
{
    AvrSimFixture f_;
    START_AVRSIM(args, baud);
    QCOMPARE(f_.sim.stats().value("host_baud").toInt(), int(baud));
    const Pose pins = f_.servoPose();
    const Pose told = f_.telemetryJoints();

    // 1. Noise at an idle robot, back to back at the line's rate (4000 bytes: 4.2 s at 9600).
    const int kBytes = 4000;
    Counts idle = sendNoise(f_, kBytes, 20240605u + quint32(baud));
    // A half line may be left in the robot's input: RESET drops it, as a console does.
    f_.connection()->link()->write(QByteArray(1, char(spoonful::proto::kRtReset)));
    // The chip may still be working through the burst's lines (4000 bytes are 0.35 simulated
    // s at 115200), which a sanitized build on a loaded machine can take longer than kReplyMs
    // to simulate: what is checked is that it answers, not how soon.
    f_.client()->setRequestTimeout(kCycleMs);
    spoonful::RobotResult r = f_.request([&](auto cb) { f_.client()->send("$V", cb); }, kCycleMs);
    f_.client()->setRequestTimeout(kReplyMs);
    QVERIFY2(r.ok, qPrintable("after the burst: " + r.message()));
    qInfo("%d bytes of noise at %d baud, robot idle: %d lost in the receive FIFO (DOR), firmware counted %d "
          "overruns, %d lines answered error:14",
          kBytes, baud, idle.dor, idle.firmware, idle.answered14);
    QVERIFY(idle.firmware >= idle.dor);
    if (idle.firmware > 0)
        QVERIFY2(idle.answered14 > 0, "lines that lost bytes must be answered error:14");

    // 2. Noise right behind "$W" (a client that does not wait for the reply): the first save
    // of a blank EEPROM writes 305 cells, 3.4 ms each, in one main-loop pass of about a second.
    const int kSaveBytes = baud == 9600 ? 1500 : 16000;
    Counts save = sendNoise(f_, kSaveBytes, 7u + quint32(baud), "$W");
    QVERIFY2(save.firmware >= 0, "the save failed");
    // Let the chip work through what is left of the burst in its ring before RESET and $V come.
    QVERIFY(f_.waitSimulated(1.0, kCycleMs));
    f_.connection()->link()->write(QByteArray(1, char(spoonful::proto::kRtReset)));
    // The chip works through the whole burst and the save first (about 2.4 simulated s at
    // 115200), which a sanitized build on a loaded machine may take well over kReplyMs to run.
    f_.client()->setRequestTimeout(kCycleMs);
    r = f_.request([&](auto cb) { f_.client()->send("$V", cb); }, kCycleMs);
    f_.client()->setRequestTimeout(kReplyMs);
    QVERIFY2(r.ok, qPrintable("after the save burst: " + r.message()));
    qInfo("%d bytes of noise behind $W at %d baud: %d lost in the receive FIFO (DOR), firmware counted %d "
          "overruns, %d lines answered error:14",
          kSaveBytes, baud, save.dor, save.firmware, save.answered14);
    QVERIFY2(save.firmware > 0, "a second of no reading must overflow the 64-byte ring");
    QVERIFY2(save.answered14 > 0, "lines that lost bytes must be answered error:14");
    QVERIFY(!(f_.client()->telemetry().flags & spoonful::proto::kFlagStoreFault));

    // Nothing moved, and the robot is as it was.
    QCOMPARE(f_.state(), 'I');
    QVERIFY2(maxDifference(f_.servoPose(), pins) <= kPinTolerance, qPrintable(poseText(f_.servoPose())));
    QCOMPARE(f_.telemetryJoints(), told);
    QCOMPARE(f_.lostCount(), 0);
    qInfo("longest main-loop pass %s cycles", f_.sim.stats().value("loop_max_cycles").constData());
    QCOMPARE(f_.finish(), QString());
}

// The chip's receive FIFO holds two bytes and the shift register a third: with interrupts off
// longer than that (the watchdog interrupt spins for 16 ms with them off before the reset),
// bytes are lost as data overruns. This checks the harness's FIFO model on the real binary.
void dataOverrunWithInterruptsOff()
{
    AvrSimFixture f_;
    START_AVRSIM({"--baud", "115200"}, 115200);
    const QMap<QByteArray, QByteArray> before = f_.sim.stats();
    const int notes = f_.sim.noteCount();
    QCOMPARE(f_.sim.control("watchdog"), QByteArray("ok"));
    // 1.7 s of noise at 115200: it is still arriving when the watchdog fires 1 s later.
    const QByteArray junk = noise(20000, 99u);
    QCOMPARE(f_.connection()->link()->write(junk), qint64(junk.size()));
    QVERIFY(!f_.sim.waitForNote("reset watchdog", kReadyMs, notes).isEmpty());
    QVERIFY(waitUntil(
        [&] {
            return f_.sim.stats().value("rx_frames").toInt() >= before.value("rx_frames").toInt() + 20000;
        },
        kReadyMs, &f_.sim));
    const QMap<QByteArray, QByteArray> after = f_.sim.stats();
    const int dor = after.value("rx_overruns").toInt() - before.value("rx_overruns").toInt();
    // 16 ms at 11,765 bytes/s is about 188 frames; all but the two in the FIFO and the one in
    // the shift register are lost (give or take the frames in flight at either end).
    qInfo("16 ms with interrupts off at 115200 baud: %d bytes lost as data overruns", dor);
    QVERIFY2(dor > 170 && dor < 200, qPrintable(QString::number(dor)));
    QCOMPARE(f_.finish(), QString());
}

} // namespace

class TestAvrSimBurst : public QObject {
    Q_OBJECT
private slots:
    void noiseAt9600() { burst(9600, {}); }
    void noiseAt115200() { burst(115200, {"--baud", "115200"}); }
    void dataOverrunWhileInterruptsAreOff() { dataOverrunWithInterruptsOff(); }
};

QTEST_GUILESS_MAIN(TestAvrSimBurst)
#include "tst_avrsim_burst.moc"
