// tst_sim_protocol.cpp - wire protocol v1 end to end: spoonful-sim through a real QSerialPort.
//
// The firmware logic has its own in-process tests; these prove the path a console takes: a
// separate simulator process, a pty, QSerialPort at 9600 8N1, and a client that reads the
// protocol only as docs/protocol.md describes it. The simulator runs 20 times faster than
// real time, so a feeding cycle (about 15 s simulated) takes under a second here. Telemetry
// comes every 50 ms of simulated time, so counting telemetry lines is the tests' clock.
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QtTest>

#include "sim_fixture.h"

using namespace simtest;
namespace proto = spoonful::proto;

namespace {

// How many lines a byte stream makes by the rules of docs/protocol.md: CR or LF ends a line;
// a line starting with '*' also ends at '#' or '.'; the pause ends the last one; blanks before
// a line are not part of it; real-time bytes are not part of any line, and RESET drops the
// line half received. starts gets the offset of each line's first byte.
int modelLines(const QByteArray &bytes, QVector<int> *starts)
{
    bool started = false, starred = false;
    int count = 0, start = -1;
    auto end = [&] {
        ++count;
        if (starts)
            starts->append(start);
        started = starred = false;
    };
    for (int i = 0; i < bytes.size(); ++i) {
        const uint8_t c = static_cast<uint8_t>(bytes[i]);
        if (proto::isRealtime(c)) {
            if (c == proto::kRtReset)
                started = starred = false;
            continue;
        }
        if (c == '\r' || c == '\n') {
            if (started)
                end();
            continue;
        }
        if (!started) {
            if (c == ' ' || c == '\t')
                continue;
            started = true;
            starred = c == '*';
            start = i;
            continue;
        }
        if (starred && (c == '#' || c == '.'))
            end();
    }
    if (started)
        end();
    return count;
}

struct Bad {
    QByteArray bytes;
    int error;
    bool lineLevel; // rejected before the line is looked at: the same code during a move
};

QVector<Bad> badLines()
{
    return {
        {QByteArray(200, 'a') + "\r", 4, true},
        {"$J 1 " + QByteArray(195, '1') + "\r", 4, true},
        {QByteArray("$V\0\r", 4), 5, true},
        {QByteArray("$J 1\0 5\r", 8), 5, true},
        {"$S\xff\r", 5, true},
        {"$J 1 \xff" "5\r", 5, true},
        {QByteArray("ri\0ce\r", 6), 5, true},
        {"$J 1 abc\r", 2, false},
        {"$J 1 1e5\r", 2, false},
        {"$J 1 5.25\r", 2, false},
        {"$J 1\r", 2, false},
        {"$P rest 1 2 3\r", 2, false},
        {"$T\r", 2, false},
        {"$speed=1000\r", 3, false},
        {"$speed=abc\r", 2, false},
        {"$J 2 170\r", 3, false},
        {"$J 7 5\r", 3, false},
        {"$P rest 90 170 90 90 90 73\r", 3, false},
        {"$T 26\r", 3, false},
        {"$F 9\r", 3, false},
        {"$Q\r", 1, true},
        {"$nosuch\r", 1, true},
        {"$nosuch=5\r", 1, true},
        {"pizza\r", 6, false},
    };
}

} // namespace

class TestSimProtocol : public QObject {
    Q_OBJECT

private slots:
    void init() { QVERIFY2(!SimProcess::program().isEmpty(), "SPOONFUL_SIM is not set: run through ctest"); }
    void cleanup()
    {
        const QString problems = f_.finish();
        QVERIFY2(problems.isEmpty(), qPrintable(problems));
    }

    void handshakeAndEveryCommand();
    void feedingCycleForEachBowl();
    void stopDuringCarryHoldsAndResumes();
    void badInputWhileIdle();
    void badInputDuringMove();
    void zxUnpluggedThenReplugged();
    void zxMissingAtStart();
    void teachMouthTakesZ();
    void line115200();

private:
    SimFixture f_;
};

void TestSimProtocol::handshakeAndEveryCommand()
{
    START_SIM({"--no-person"});
    LineClient &c = *f_.client;

    // $V, in either case.
    const QRegularExpression version("^\\$V spoonful proto=1 fw=\\d+\\.\\d+\\.\\d+ bowls=4 slots=18 state=-?\\d+$");
    for (const QByteArray cmd : {QByteArray("$V"), QByteArray("$v")}) {
        const Reply r = c.command(cmd);
        QVERIFY2(r.ok, r.text().constData());
        QVERIFY2(version.match(QString::fromLatin1(r.data)).hasMatch(), r.data.constData());
    }

    // $S agrees with telemetry.
    {
        const Pose now = f_.idleJoints();
        const Reply r = c.command("$S");
        QVERIFY(r.ok);
        const QRegularExpression status("^\\$S state=I j=([-0-9.,]+) z=4095 flags=(\\d+)$");
        const QRegularExpressionMatch m = status.match(QString::fromLatin1(r.data));
        QVERIFY2(m.hasMatch(), r.data.constData());
        const QStringList j = m.captured(1).split(',');
        QCOMPARE(j.size(), proto::kJoints);
        for (int i = 0; i < proto::kJoints; ++i)
            QCOMPARE(qRound(j[i].toDouble() * 10), now[i]);
    }

    // $T: off, one line on STATUS, out of range, malformed, on again.
    {
        Reply r = c.command("$T 0");
        QVERIFY(r.ok);
        const int after = r.index + 1;
        c.pump(200); // 4 s simulated
        QCOMPARE(int(c.telemetry(after).size()), 0);
        c.send(QByteArray(1, char(proto::kRtStatus)));
        QVERIFY(c.waitForTelemetry(after, 1, kReplyMs));
        c.pump(100);
        QCOMPARE(int(c.telemetry(after).size()), 1);
        QCOMPARE(c.command("$T 26").error, 3);
        QCOMPARE(c.command("$T x").error, 2);
        r = c.command("$T 20");
        QVERIFY(r.ok);
        QVERIFY(c.waitForTelemetry(r.index, kLinesPerSimSecond, kReplyMs));
    }

    // $P: read, write, read back, teach.
    Pose rest{}, mouth{};
    QVERIFY(f_.readPose("rest", rest));
    QVERIFY(f_.readPose("mouth", mouth));
    QCOMPARE(f_.idleJoints(), rest);
    Pose dip = rest;
    dip[0] += 100; // turning the base keeps the spoon's height
    {
        const Reply r = c.command("$P b4.dip " + poseText(dip).toLatin1());
        QVERIFY2(r.ok, r.text().constData());
        Pose back{};
        QVERIFY(f_.readPose("b4.dip", back));
        QCOMPARE(back, dip);
    }

    // $J and $JP: a short jog arrives and the arm is idle again. Judged by the telemetry's
    // last line (idle, at the target), not by a line in state J: a 5 degree jog may begin and
    // end between two lines, or its one J line may be the one skipped while a reply fills
    // the serial buffer.
    auto jogDone = [&](int mark, const Pose &want) {
        return c.waitFor([&] {
            const QVector<const Item *> t = c.telemetry(mark);
            return !t.isEmpty() && t.back()->state() == 'I' && jointsOf(t.back()) == want;
        }, kReplyMs);
    };
    {
        const int mark = c.size();
        const Reply r = c.command("$J 1 5");
        QVERIFY2(r.ok, r.text().constData());
        Pose want = rest;
        want[0] += 50;
        QVERIFY2(jogDone(mark, want), qPrintable(poseText(f_.idleJoints())));
        QCOMPARE(f_.idleJoints(), want);
    }
    Pose jogged = rest;
    jogged[0] -= 50;
    {
        const int mark = c.size();
        const Reply r = c.command("$JP " + poseText(jogged).toLatin1());
        QVERIFY2(r.ok, r.text().constData());
        QVERIFY2(jogDone(mark, jogged), qPrintable(poseText(f_.idleJoints())));
        QCOMPARE(f_.idleJoints(), jogged);
    }
    // $P slot here: the slot takes the present pose.
    {
        QVERIFY(c.command("$P b4.lift here").ok);
        Pose lift{};
        QVERIFY(f_.readPose("b4.lift", lift));
        QCOMPARE(lift, jogged);
    }
    // The dead-man: 60 degrees take a second at $speed 60, but jog lines stop after one, so
    // 500 ms later the arm holds about half way.
    {
        QVERIFY(c.command("$speed=60").ok); // the premise above (the factory speed is 120)
        const int mark = c.size();
        QVERIFY(c.command("$J 1 60").ok);
        QVERIFY(c.waitForEvent("[jog timeout]", mark, kReplyMs));
        const Pose stopped = f_.idleJoints();
        QCOMPARE(c.lastTelemetry()->state(), 'I');
        QVERIFY2(stopped[0] > jogged[0] + 100 && stopped[0] < jogged[0] + 500, qPrintable(poseText(stopped)));
        QVERIFY(c.waitForTelemetry(c.size(), kLinesPerSimSecond / 2, kReplyMs));
        QCOMPARE(f_.idleJoints(), stopped);
        QVERIFY(c.command("$speed=120").ok); // the factory speed again
    }

    // $G and $H.
    {
        int mark = c.size();
        QVERIFY(c.command("$G b4.dip").ok);
        QVERIFY(c.waitForEvent("[move done]", mark, kReplyMs));
        QVERIFY(stateRuns(c.telemetry(mark)).contains('M'));
        QCOMPARE(f_.idleJoints(), dip);
        mark = c.size();
        QVERIFY(c.command("$H").ok);
        QVERIFY(c.waitForEvent("[move done]", mark, kReplyMs));
        QCOMPARE(f_.idleJoints(), rest);
    }

    // $F, $X, $R, and $H abandoning the cycle. With nobody in front of the sensor the cycle
    // would wait at the mouth for ever ($wait 0).
    {
        int mark = c.size();
        Reply r = c.command("$F 1");
        QVERIFY2(r.ok, r.text().constData());
        QVERIFY(c.waitForEvent("[cycle 1 start]", mark, kReplyMs));
        QVERIFY(c.waitForState("S", mark, kReplyMs));
        mark = c.size();
        QVERIFY(c.command("$X").ok);
        QVERIFY(c.waitForEvent("[stop]", mark, kReplyMs));
        QVERIFY(c.waitForState("H", mark, kReplyMs));
        mark = c.size();
        QVERIFY(c.command("$R").ok);
        QVERIFY(c.waitForEvent("[resume]", mark, kReplyMs));
        QVERIFY(c.waitForState("SC", mark, kReplyMs));
        mark = c.size();
        QVERIFY(c.command("$H").ok);
        QVERIFY(c.waitForEvent("[cycle 1 abort]", mark, kReplyMs));
        QVERIFY(c.waitForEvent("[move done]", mark, kCycleMs));
        QCOMPARE(f_.idleJoints(), rest);
        QCOMPARE(c.lastTelemetry()->state(), 'I');
        QCOMPARE(c.command("$R").error, 13);
        QCOMPARE(c.command("$F 4").error, 3); // three bowls in use by default
        QCOMPARE(c.command("$F 0").error, 3);
    }

    // Settings: read, write, save, reload, defaults.
    auto value = [&](const QByteArray &name) {
        const Reply r = c.command("$" + name);
        return r.ok ? r.data : QByteArray("(" + r.text() + ")");
    };
    auto flags = [&] {
        c.waitForTelemetry(c.size(), 2, kReplyMs);
        return c.lastTelemetry()->t.flags;
    };
    QVERIFY(flags() & proto::kFlagStoreFault); // a blank EEPROM: defaults in use
    QCOMPARE(value("speed"), QByteArray("$speed=120"));
    QVERIFY(c.command("$SPEED=90").ok);
    QCOMPARE(value("speed"), QByteArray("$speed=90"));
    QVERIFY(flags() & proto::kFlagUnsaved);
    QCOMPARE(value("food4"), QByteArray("$food4=bread"));
    QVERIFY(c.command("$food4=toast").ok);
    QCOMPARE(value("Food4"), QByteArray("$food4=toast"));
    QVERIFY(c.command("$W").ok);
    QCOMPARE(flags() & (proto::kFlagUnsaved | proto::kFlagStoreFault), 0);
    QVERIFY(c.command("$speed=120").ok);
    QVERIFY(c.command("$L").ok);
    QCOMPARE(value("speed"), QByteArray("$speed=90"));
    QCOMPARE(flags() & proto::kFlagUnsaved, 0);
    QVERIFY(c.command("$D").ok);
    QCOMPARE(value("speed"), QByteArray("$speed=120"));
    QCOMPARE(value("food4"), QByteArray("$food4=bread"));
    QVERIFY(c.command("$L").ok);
    QCOMPARE(value("speed"), QByteArray("$speed=90"));
    QCOMPARE(value("food4"), QByteArray("$food4=toast"));
    Pose lift{};
    QVERIFY(f_.readPose("b4.lift", lift)); // $L brought back what $W saved
    QCOMPARE(lift, jogged);

    // Every setting of the table reads back as name=value.
    for (const char *name : {"speed", "approach", "near", "presence", "drawback", "mouthz", "wait",
                             "bowls", "table", "off1", "off2", "off3", "off4", "dir1", "dir2", "dir3",
                             "dir4", "food1", "food2", "food3", "food4"}) {
        const QByteArray v = value(name);
        QVERIFY2(v.startsWith("$" + QByteArray(name) + "="), v.constData());
    }
    QCOMPARE(value("bowls"), QByteArray("$bowls=3"));
    QCOMPARE(value("presence"), QByteArray("$presence=80"));
}

void TestSimProtocol::feedingCycleForEachBowl()
{
    START_SIM();
    LineClient &c = *f_.client;
    Pose mouth{};
    QVERIFY(f_.readPose("mouth", mouth));

    struct Case {
        int bowl;
        const char *food;
        QByteArray phrase; // as some phone app sends it
    };
    const Case cases[] = {
        {1, "rice", "*Rice please#"},
        {2, "soup", "soup\r\n"},
        {3, "yogurt", "yogurt"}, // no terminator: the pause ends it
        {4, "bread", "*bread."},
    };
    for (const Case &k : cases) {
        const QByteArray n = QByteArray::number(k.bowl);
        if (k.bowl == 4) {
            QVERIFY(c.command("$bowls=4").ok);
            QVERIFY(c.command("$food4=bread").ok);
        }
        const int mark = c.size();
        const Reply r = c.request(k.phrase, kReplyMs);
        QVERIFY2(r.ok, (printable(k.phrase) + ": " + r.text()).constData());
        QVERIFY2(c.waitForEvent("[cycle " + n + " done]", mark, kCycleMs),
                 ("no [cycle " + n + " done]; events: " + c.events(mark).join(' ')).constData());
        const int done = c.indexOfEvent("[cycle " + n + " done]", mark);
        QVERIFY(c.waitForTelemetry(done, 3, kReplyMs));

        // Events in order, nothing else about this cycle.
        QList<QByteArray> cycle;
        for (const QByteArray &e : c.events(mark))
            if (e.startsWith("[cycle " + n + " "))
                cycle << e;
        const QList<QByteArray> want{"[cycle " + n + " start]", "[cycle " + n + " mouth]",
                                     "[cycle " + n + " eating]", "[cycle " + n + " done]"};
        QCOMPARE(cycle, want);
        const int voice = c.indexOfEvent("[voice food " + n + " " + k.food + "]", mark);
        QVERIFY2(voice >= 0 && voice < c.indexOfEvent(want[0], mark), c.events(mark).join(' ').constData());

        // States: scoop, carry, approach, at the mouth, eating, return, idle.
        QByteArray runs = stateRuns(c.telemetry(mark));
        while (runs.startsWith('I'))
            runs.remove(0, 1);
        QCOMPARE(runs, QByteArray("SCAWERI"));

        // At the mouth the arm is at the taught mouth pose, and the bowl is in the flags.
        int atMouth = 0;
        for (const Item *t : c.telemetry(mark, done)) {
            if (t->state() != 'I')
                QCOMPARE(t->t.flags >> proto::kFlagBowlShift, k.bowl - 1);
            if (t->state() != 'W')
                continue;
            ++atMouth;
            QVERIFY2(maxDifference(jointsOf(t), mouth) <= 10,
                     qPrintable(poseText(jointsOf(t)) + " vs mouth " + poseText(mouth)));
        }
        QVERIFY(atMouth > 0);
        QCOMPARE(c.finals(mark), 1); // the phrase's reply and nothing else (the LF is blank)
        QVERIFY2(movedWhileStill(c.telemetry(mark)).isEmpty(), qPrintable(movedWhileStill(c.telemetry(mark))));

        const int lines = c.telemetry(c.indexOfEvent(want[0], mark), done).size();
        qInfo("bowl %d (%s): cycle %.2f s simulated (%d telemetry lines start..done)", k.bowl,
              printable(k.phrase).constData(), lines * kTelemetrySimMs / 1000.0, lines);
    }
}

void TestSimProtocol::stopDuringCarryHoldsAndResumes()
{
    // At a tenth of the usual pace (a telemetry line every 25 ms of wall time): the stop byte
    // must land inside the carry and the count of lines before its event must not depend on
    // how long a loaded machine keeps this test or the simulator off the CPU.
    START_SIM({"--speed", "2"});
    LineClient &c = *f_.client;
    Pose mouth{};
    QVERIFY(f_.readPose("mouth", mouth));

    int mark = c.size();
    QVERIFY(c.command("$F 1").ok);
    QVERIFY(c.waitForState("C", mark, kCycleMs));
    // Well inside the carry.
    QVERIFY(c.waitForTelemetry(c.size(), 3, kReplyMs));
    QCOMPARE(c.lastTelemetry()->state(), 'C');

    c.pump(0);
    const int sent = c.size();
    c.send(QByteArray(1, char(proto::kRtStop)));
    QVERIFY(c.waitForEvent("[stop]", sent, kReplyMs));
    const int stopAt = c.indexOfEvent("[stop]", sent);
    // Lines generated after the stop byte acted come after its event: every one is Held, and
    // the first of them is the next telemetry period. The few lines before the event were on
    // their way already (transmit ring, pty).
    QVERIFY(c.waitForTelemetry(stopAt, kLinesPerSimSecond + 1, kReplyMs));
    const QVector<const Item *> before = c.telemetry(sent, stopAt);
    QVERIFY2(before.size() <= 2, qPrintable(QString("%1 telemetry lines between the stop byte and its event")
                                                .arg(before.size())));
    const QVector<const Item *> held = c.telemetry(stopAt);
    const Pose heldAt = jointsOf(held.first());
    for (const Item *t : held) {
        QCOMPARE(t->state(), 'H');
        QCOMPARE(jointsOf(t), heldAt); // one simulated second and more without a twitch
    }
    QVERIFY2(maxDifference(heldAt, mouth) > 10, "stopped at the mouth, not in the carry");
    qInfo("stop: %d telemetry line(s) between the byte and its event, first line after it %c",
          int(before.size()), held.first()->state());

    // $R (a whole line: no single byte resumes) carries on from there to the mouth, not from the bowl.
    mark = c.size();
    c.send("$R\n");
    QVERIFY(c.waitForEvent("[resume]", mark, kReplyMs));
    QVERIFY(c.waitForEvent("[cycle 1 mouth]", mark, kCycleMs));
    QByteArray runs = stateRuns(c.telemetry(c.indexOfEvent("[resume]", mark)));
    while (runs.startsWith('H'))
        runs.remove(0, 1);
    QVERIFY2(runs.startsWith('C') || runs.startsWith('A'), runs.constData());
    QVERIFY(!runs.contains('S'));
    QVERIFY(c.waitForEvent("[cycle 1 done]", mark, kCycleMs));
    for (const Item *t : c.telemetry(mark))
        if (t->state() == 'W')
            QVERIFY2(maxDifference(jointsOf(t), mouth) <= 10, qPrintable(poseText(jointsOf(t))));
    QCOMPARE(c.indexOfEvent("[cycle 1 abort]", 0), -1);
}

void TestSimProtocol::badInputWhileIdle()
{
    START_SIM({"--no-person"});
    LineClient &c = *f_.client;
    Pose rest{};
    QVERIFY(f_.readPose("rest", rest));
    const int mark = c.size();
    const QVector<Bad> bad = badLines();
    for (const Bad &b : bad) {
        const Reply r = c.request(b.bytes, kReplyMs);
        QVERIFY2(r.received && !r.ok && r.error == b.error,
                 (printable(b.bytes) + " -> " + r.text() + ", want error:" + QByteArray::number(b.error)).constData());
    }
    const Reply v = c.command("$V");
    QVERIFY(v.ok && v.data.startsWith("$V spoonful proto=1 "));
    // One reply per line, also a second later.
    QVERIFY(c.waitForTelemetry(c.size(), kLinesPerSimSecond, kReplyMs));
    QCOMPARE(c.finals(mark), int(bad.size()) + 1);

    // Nothing moved, nothing changed.
    const QVector<const Item *> t = c.telemetry(mark);
    QVERIFY(t.size() > kLinesPerSimSecond);
    for (const Item *i : t) {
        QCOMPARE(i->state(), 'I');
        QCOMPARE(jointsOf(i), rest);
        QCOMPARE(i->t.flags & proto::kFlagUnsaved, 0);
    }
    Pose after{};
    QVERIFY(f_.readPose("rest", after));
    QCOMPARE(after, rest);
    QCOMPARE(c.command("$speed").data, QByteArray("$speed=120"));
}

void TestSimProtocol::badInputDuringMove()
{
    START_SIM();
    LineClient &c = *f_.client;
    const int mark0 = c.size();
    QVERIFY(c.command("$F 1").ok);
    QVERIFY(c.waitForState("S", mark0, kReplyMs));

    // Each bad line gets its one reply and the cycle goes on. Which check answers first
    // (the value, or "busy") is not the protocol's business, so both are accepted there.
    for (const Bad &b : badLines()) {
        const Reply r = c.request(b.bytes, kReplyMs);
        const bool right = r.received && !r.ok && (r.error == b.error || (!b.lineLevel && r.error == 8));
        QVERIFY2(right, (printable(b.bytes) + " -> " + r.text()).constData());
    }
    QVERIFY(QByteArray("SCAWER").contains(c.lastTelemetry()->state()));

    // 2 KB of noise without line ends or real-time bytes: one line, far too long.
    QRandomGenerator random(20240613);
    QByteArray noise;
    while (noise.size() < 2048) {
        const uint8_t b = static_cast<uint8_t>(random.bounded(256));
        if (b != '\r' && b != '\n' && !proto::isRealtime(b))
            noise.append(static_cast<char>(b));
    }
    noise[0] = 'x'; // not a '*' phrase, which '#' or '.' could end
    QCOMPARE(modelLines(noise, nullptr), 1);
    int before = c.finals();
    int mark = c.size();
    c.send(noise);
    QVERIFY(c.waitFor([&] { return c.finals() > before; }, 15000));
    QCOMPARE(c.reply(before).error, 4);
    QVERIFY(c.waitForTelemetry(c.size(), kLinesPerSimSecond, kReplyMs));
    QCOMPARE(c.finals(), before + 1);
    // 2 KB take 2.1 s at 9600 baud: the robot went on reporting meanwhile.
    QVERIFY2(c.telemetry(mark).size() >= 2 * kLinesPerSimSecond,
             qPrintable(QString::number(c.telemetry(mark).size())));
    Reply v = c.command("$V");
    QVERIFY2(v.ok && v.data.startsWith("$V spoonful proto=1 "), v.text().constData());

    // 2 KB of noise with everything in it: line ends, '*' phrases, STOP, RESUME, STATUS and
    // RESET. Lines that would be commands are defused ('$' -> '!'): the point is the
    // framing, not what a lucky "$H" would do.
    QByteArray burst;
    while (burst.size() < 2048)
        burst.append(static_cast<char>(random.bounded(256)));
    QVector<int> starts;
    modelLines(burst, &starts);
    for (int s : starts)
        if (burst[s] == '$')
            burst[s] = '!';
    starts.clear();
    const int expected = modelLines(burst, &starts);
    QVERIFY(expected > 5);
    before = c.finals();
    mark = c.size();
    c.send(burst);
    const bool all = c.waitFor([&] { return c.finals() >= before + expected; }, 20000);
    QVERIFY(c.waitForTelemetry(c.size(), kLinesPerSimSecond, kReplyMs));
    QVERIFY2(all && c.finals() == before + expected,
             qPrintable(QString("%1 replies to %2 lines").arg(c.finals() - before).arg(expected)));
    v = c.command("$V");
    QVERIFY2(v.ok && v.data.startsWith("$V spoonful proto=1 "), v.text().constData());
    QVERIFY(c.command("$S").ok);
    QVERIFY(c.waitForTelemetry(c.size(), 2, kReplyMs)); // still reporting
    int resets = 0;
    for (char b : burst)
        resets += static_cast<uint8_t>(b) == proto::kRtReset;
    qInfo("burst: %d lines, %d RESET bytes, %d events", expected, resets, int(c.events(mark).size()));

    // Whatever the noise did, the arm never moved while idle or held.
    const QString moved = movedWhileStill(c.telemetry(mark0));
    QVERIFY2(moved.isEmpty(), qPrintable(moved));
}

void TestSimProtocol::zxUnpluggedThenReplugged()
{
    START_SIM({"--no-person"});
    LineClient &c = *f_.client;
    auto zxOk = [&] { return c.lastTelemetry() && (c.lastTelemetry()->t.flags & proto::kFlagZxOk); };
    QVERIFY(c.waitFor(zxOk, kReplyMs));

    int mark = c.size();
    QCOMPARE(f_.sim->control("zx unplug"), QByteArray("ok"));
    QVERIFY(c.waitFor([&] { return !zxOk(); }, kReplyMs));
    QVERIFY(c.waitForEvent("[zx fault none]", mark, kReplyMs));

    mark = c.size();
    QCOMPARE(c.request("*rice#", kReplyMs).error, 9);
    QCOMPARE(c.command("$F 2").error, 9);
    QVERIFY(c.waitForTelemetry(c.size(), kLinesPerSimSecond, kReplyMs));
    const QVector<const Item *> t = c.telemetry(mark);
    for (const Item *i : t) {
        QCOMPARE(i->state(), 'I');
        QCOMPARE(jointsOf(i), jointsOf(t.first()));
    }

    mark = c.size();
    QCOMPARE(f_.sim->control("zx plug"), QByteArray("ok"));
    QVERIFY(c.waitFor(zxOk, kReplyMs));
    QVERIFY(c.waitForEvent("[zx ok]", mark, kReplyMs));
    mark = c.size();
    QVERIFY(c.request("*rice#", kReplyMs).ok);
    QVERIFY(c.waitForEvent("[cycle 1 start]", mark, kReplyMs));
    QVERIFY(c.waitForState("S", mark, kReplyMs));
}

void TestSimProtocol::zxMissingAtStart()
{
    START_SIM({"--no-zx", "--no-person"});
    LineClient &c = *f_.client;
    QCOMPARE(c.lastTelemetry()->t.flags & proto::kFlagZxOk, 0);
    int mark = c.size();
    QCOMPARE(c.request("*rice#", kReplyMs).error, 9);
    QVERIFY(c.waitForTelemetry(c.size(), kLinesPerSimSecond, kReplyMs));
    for (const Item *i : c.telemetry(mark)) {
        QCOMPARE(i->state(), 'I');
        QCOMPARE(jointsOf(i), jointsOf(c.telemetry(mark).first()));
    }
    mark = c.size();
    QCOMPARE(f_.sim->control("zx plug"), QByteArray("ok"));
    QVERIFY(c.waitForEvent("[zx ok]", mark, kReplyMs));
    QVERIFY(c.request("*rice#", kReplyMs).ok);
}

void TestSimProtocol::teachMouthTakesZ()
{
    // "$P mouth here" also takes the present ZX z, less a margin of 5, as mouthz
    // (docs/protocol.md, Commands).
    START_SIM({"--no-person"});
    LineClient &c = *f_.client;
    QCOMPARE(f_.sim->control("z 50"), QByteArray("ok"));
    QVERIFY(c.waitFor([&] { return c.lastTelemetry()->t.z == 50; }, kReplyMs));
    QVERIFY(c.command("$P mouth here").ok);
    Pose mouth{};
    QVERIFY(f_.readPose("mouth", mouth));
    QCOMPARE(mouth, f_.idleJoints());
    QCOMPARE(c.command("$mouthz").data, QByteArray("$mouthz=45"));
}

void TestSimProtocol::line115200()
{
    START_SIM({"--no-person", "--baud", "115200"}, 115200);
    LineClient &c = *f_.client;
    const Reply r = c.command("$V");
    QVERIFY(r.ok && r.data.startsWith("$V spoonful proto=1 "));
    const int mark = c.size();
    for (int i = 0; i < 20; ++i)
        QVERIFY(c.command("$P mouth").ok);
    QVERIFY(c.waitForTelemetry(mark, 3, kReplyMs));
}

QTEST_GUILESS_MAIN(TestSimProtocol)
#include "tst_sim_protocol.moc"
