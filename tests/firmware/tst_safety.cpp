// tst_safety.cpp - the safety rules of docs/safety.md, one test (or more) each, against the
// firmware logic on the simulated Uno, Braccio and ZX sensor.
#include <QtTest>
#include <array>
#include <cmath>

#include "harness.h"
#include "kinematics.h"

using namespace spoonful;
using spoonful::test::Harness;
using spoonful::test::Reply;

namespace {
const QByteArray kStop(1, char(proto::kRtStop));

// Runs until the robot is in state s, then a little more.
bool reach(Harness &h, proto::State s, uint32_t maxMs = 20000) { return h.waitState(s, maxMs); }

// Rule 3 on the way in of cycle `bowl`: a face closer than mouthz (30) gives "[cycle N close]",
// eating, and the arm held where it is for a second; `stopped` is that pose.
void closerFaceHolds(Harness &h, int bowl, std::array<int16_t, proto::kJoints> &stopped)
{
    h.sim.zx().setDistance(10);
    h.run(60);
    QVERIFY(h.events.contains(QString("cycle %1 close").arg(bowl)));
    QCOMPARE(h.sim.robot().state(), proto::State::Eating);
    stopped = h.pulses();
    h.run(1000);
    QCOMPARE(h.pulses(), stopped); // it does not push on towards the face
}
}

class TestSafety : public QObject {
    Q_OBJECT
private slots:
    // Rule 1: nothing moves unless a command asked for it.
    void rule1_idleArmNeverMoves()
    {
        Harness h;
        QVERIFY(h.boot());
        auto rest = h.pulses();
        h.sim.zx().setDistance(40); // a person leaning in is not a command
        h.run(3000);
        h.sim.zx().swipe(0x01);
        h.run(3000);
        QCOMPARE(h.pulses(), rest);
    }
    void rule1_rejectedLinesMoveNothing()
    {
        Harness h;
        QVERIFY(h.boot());
        auto rest = h.pulses();
        uint32_t changed = h.sim.lastPulseChangeAt();
        for (const char *line : {"$J 1 500", "$J 9 1", "$JP 0 0 0 0 0 0", "$G b9.dip", "$F 9",
                                 "$F", "hello there", "$P rest 90 20 0 0 90 73", "*#", "rice soup"}) {
            Reply r = h.command(line);
            QVERIFY2(!r.ok(), line);
        }
        h.run(500);
        QCOMPARE(h.pulses(), rest);
        QCOMPARE(h.sim.lastPulseChangeAt(), changed);
    }

    // Rule 2: stop halts every joint within one servo frame of the byte's arrival.
    void rule2_stopByteWithinOneFrame_data()
    {
        QTest::addColumn<int>("afterMs");
        for (int ms : {150, 700, 1300, 2900, 4100, 5300})
            QTest::newRow(qPrintable(QString("%1 ms").arg(ms))) << ms;
    }
    void rule2_stopByteWithinOneFrame()
    {
        QFETCH(int, afterMs);
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("*rice#").ok());
        h.run(uint32_t(afterMs));
        QVERIFY(h.sim.robot().state() != proto::State::Idle);
        h.send(kStop);
        h.run(2); // the byte is on the wire for ~1 ms at 9600 baud
        uint32_t arrived = h.sim.lastByteDeliveredAt();
        auto held = h.pulses();
        h.run(2000);
        QCOMPARE(h.sim.robot().state(), proto::State::Held);
        QVERIFY(h.events.contains("stop"));
        uint32_t last = h.sim.lastPulseChangeAt();
        QVERIFY2(last <= arrived + 20, qPrintable(QString("last change %1 ms after the byte").arg(int(last) - int(arrived))));
        Q_UNUSED(held);
    }
    // A STOP right behind the order, sent with it, at every millisecond of a frame: the order's
    // first step is taken in the pass that accepts it (docs/figures.md, the first step), and
    // nothing on the wire changes after the STOP byte has arrived. (The loop here takes the
    // order before the STOP's byte is in; an order still waiting in the input when a STOP
    // overtakes it is not covered: docs/safety.md, what the rules do not cover.)
    void rule2_stopRightBehindTheOrder()
    {
        for (uint32_t phase = 0; phase < 20; ++phase) {
            Harness h;
            QVERIFY(h.boot());
            h.run(1000 + phase);
            const auto rest = h.pulses();
            h.send(QByteArray("*rice#") + kStop);
            QVERIFY(h.sim.runUntil([&] { return h.sim.pendingToRobot() == 0; }, 100));
            const uint32_t arrived = h.sim.lastByteDeliveredAt();
            h.run(2000);
            QVERIFY(h.events.contains("stop"));
            QVERIFY2(h.sim.robot().state() == proto::State::Held || h.sim.robot().state() == proto::State::Idle,
                     qPrintable(QString("phase %1: state %2").arg(phase).arg(char(h.sim.robot().state()))));
            const uint32_t last = h.sim.lastPulseChangeAt();
            QVERIFY2(last <= arrived, qPrintable(QString("phase %1: a pulse changed %2 ms after the STOP")
                                                     .arg(phase).arg(int(last) - int(arrived))));
            for (uint8_t j = 0; j < proto::kJoints; ++j) // at most the first step, a fraction of a degree
                QVERIFY2(std::abs(h.pulses()[j] - rest[j]) <= 3, qPrintable(QString("phase %1").arg(phase)));
        }
    }
    void rule2_stopWordInEveryFormat_data()
    {
        QTest::addColumn<QByteArray>("phrase");
        QTest::newRow("bt voice") << QByteArray("*Stop#");
        QTest::newRow("dot") << QByteArray("*stop.");
        QTest::newRow("bare lf") << QByteArray("stop\n");
        QTest::newRow("crlf") << QByteArray("STOP\r\n");
        QTest::newRow("no terminator") << QByteArray("stop");
        QTest::newRow("in a sentence") << QByteArray("*please stop the rice#");
    }
    void rule2_stopWordInEveryFormat()
    {
        QFETCH(QByteArray, phrase);
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("$G b1.approach").ok());
        h.run(400);
        h.send(phrase);
        QVERIFY(h.waitEvent("voice stop", 1000));
        QCOMPARE(h.sim.robot().state(), proto::State::Held);
        uint32_t at = h.sim.now();
        h.run(1000);
        QVERIFY(h.sim.lastPulseChangeAt() <= at + 20);
    }
    void rule2_stopWhileInputBackedUp()
    {
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("$G b1.approach").ok());
        h.run(300);
        // A long unterminated line fills the input; the stop byte still acts on arrival.
        h.send(QByteArray(200, 'x') + kStop);
        h.run(300);
        QCOMPARE(h.sim.robot().state(), proto::State::Held);
    }

    // Rule 3: waits while the person is at the spoon, leaves only after they drew back;
    // slows near the mouth; stops if the face comes closer than the taught mouth.
    void rule3_waitsForPersonAndDrawback()
    {
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("*rice#").ok());
        QVERIFY(reach(h, proto::State::AtMouth));
        h.run(5000); // nobody comes: it waits (wait=0 means for ever)
        QCOMPARE(h.sim.robot().state(), proto::State::AtMouth);
        h.sim.zx().setDistance(40);
        QVERIFY(reach(h, proto::State::Eating, 200));
        auto mouth = h.pulses();
        h.run(8000); // eating for a long time
        QCOMPARE(h.sim.robot().state(), proto::State::Eating);
        h.sim.zx().setDistance(200);
        h.run(1000); // shorter than drawback (1500 ms)
        h.sim.zx().setDistance(45); // came back for more
        h.run(1000);
        h.sim.zx().setDistance(-1);
        h.run(1000);
        QCOMPARE(h.sim.robot().state(), proto::State::Eating);
        QCOMPARE(h.pulses(), mouth);
        h.run(700);
        QCOMPARE(h.sim.robot().state(), proto::State::Returning);
        QVERIFY(h.waitEvent("cycle 1 done", 20000));
    }
    // The main loop stalls (a long pass, a hang short of the watchdog) while the spoon leaves
    // the face, and the person comes back to it meanwhile: the first frame after the stall is
    // worked out on the distance read then, so the arm holds rather than taking one more step.
    void rule3_aStallDoesNotHideAPersonWhoCame()
    {
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("$G mouth").ok());
        QVERIFY(h.sim.runUntil([&] { return h.sim.robot().state() == proto::State::Idle; }, 20000));
        QVERIFY(h.command("$G rest").ok());
        h.run(200); // well on its way, still in the mouth zone
        QVERIFY(h.sim.robot().motion().moving());
        QVERIFY(nearMouth(h.sim.robot().settings(), h.sim.robot().commanded()));
        const uint32_t stall = h.sim.now();
        h.sim.hang(300);
        h.sim.zx().setDistance(40);
        h.run(1000);
        // The step planned before the stall reaches the wire in its first frame; nothing after.
        QVERIFY2(h.sim.lastPulseChangeAt() <= stall + 20,
                 qPrintable(QString("a pulse changed %1 ms after the stall began").arg(int(h.sim.lastPulseChangeAt() - stall))));
        QVERIFY(!h.sim.robot().motion().moving());
    }
    void rule3_homeRefusedWhilePersonAtSpoon()
    {
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("*soup#").ok());
        QVERIFY(reach(h, proto::State::AtMouth));
        h.sim.zx().setDistance(40);
        QVERIFY(reach(h, proto::State::Eating, 200));
        QCOMPARE(h.command("$H").error(), int(proto::Error::AtSpoon));
        QCOMPARE(h.sim.robot().state(), proto::State::Eating);
    }
    void rule3_slowNearMouth()
    {
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("$approach=10").ok());
        QVERIFY(h.command("*rice#").ok());
        QVERIFY(reach(h, proto::State::Approaching));
        double fastest = 0;
        auto prev = h.pulses();
        while (h.sim.robot().state() == proto::State::Approaching) {
            h.run(20);
            auto now = h.pulses();
            for (int j = 0; j < 6; ++j)
                fastest = std::max(fastest, std::abs(now[j] - prev[j]) / 10.0 / 0.020);
            prev = now;
        }
        QCOMPARE(h.sim.robot().state(), proto::State::AtMouth);
        QVERIFY2(fastest <= 10.5, qPrintable(QString("%1 deg/s").arg(fastest)));
        QVERIFY(fastest > 5);
    }
    void rule3_faceTooCloseStopsApproach()
    {
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("*rice#").ok());
        QVERIFY(reach(h, proto::State::Carrying));
        h.run(300);
        std::array<int16_t, proto::kJoints> stopped{};
        closerFaceHolds(h, 1, stopped);
        if (QTest::currentTestFailed())
            return;
        QVERIFY(stopped != h.slot(proto::kSlotMouth));
        h.sim.zx().setDistance(-1);
        QVERIFY(h.waitEvent("cycle 1 done", 20000)); // after they draw back, it goes home
    }

    // The same in the turn behind the face to the front pose, where the carry is inside the
    // mouth zone's box at its own speed: a closer face holds it there.
    void rule3_faceTooCloseStopsTheTurnToTheFront()
    {
        Harness h;
        QVERIFY(h.boot());
        const Settings &s = h.sim.robot().settings();
        QVERIFY(h.command("*soup#").ok());
        QVERIFY(h.sim.runUntil([&] {
            return h.sim.robot().state() == proto::State::Carrying && nearMouth(s, h.sim.robot().commanded());
        }, 20000));
        std::array<int16_t, proto::kJoints> stopped{};
        closerFaceHolds(h, 2, stopped);
        if (QTest::currentTestFailed())
            return;
        h.sim.zx().setDistance(-1);
        QVERIFY(h.waitEvent("cycle 2 done", 20000));
    }

    // Rule 4: no ZX sensor, or a failing one: no approach to the mouth, and a clear fault.
    void rule4_noSensorNoCycle()
    {
        sim::Options o;
        o.zxConnected = false;
        Harness h(o);
        QVERIFY(h.boot());
        QVERIFY(h.events.contains("zx fault none"));
        auto rest = h.pulses();
        QCOMPARE(h.command("*rice#").error(), 9);
        QCOMPARE(h.command("$F 1").error(), 9);
        h.run(2000);
        QCOMPARE(h.pulses(), rest);
        QVERIFY(!(h.command("$S").data.contains("flags=2")));
        h.sim.zx().setConnected(true);
        QVERIFY(h.waitEvent("zx ok", 2500));
        QVERIFY(h.command("*rice#").ok());
    }
    void rule4_sensorFailsDuringScoop()
    {
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("*rice#").ok());
        QVERIFY(reach(h, proto::State::Scooping));
        h.sim.zx().setConnected(false);
        QVERIFY(h.waitEvent("zx fault none", 1000));
        QVERIFY(reach(h, proto::State::Held, 20000));
        auto lift = h.slot(proto::bowlSlot(0, proto::Lift));
        QCOMPARE(h.pulses(), lift); // it finished the scoop and went no further
        h.run(3000);
        QCOMPARE(h.pulses(), lift);
        QCOMPARE(h.command("$R").error(), 9);
    }
    void rule4_sensorFailsDuringCarry()
    {
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("*rice#").ok());
        QVERIFY(reach(h, proto::State::Carrying));
        h.run(200);
        h.sim.zx().setConnected(false);
        QVERIFY(reach(h, proto::State::Held, 1000));
        auto held = h.pulses();
        h.run(2000);
        QCOMPARE(h.pulses(), held);
    }

    // Rule 5: jogging needs a live link.
    void rule5_jogStopsWhenJogLinesStop()
    {
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("$speed=20").ok());
        QVERIFY(h.command("$J 1 -80").ok()); // 4 s of jogging at 20 deg/s
        for (int i = 0; i < 5; ++i) {
            h.run(150);
            QVERIFY(h.command("$J 1 0").ok()); // keep-alive: same target
        }
        uint32_t lastLine = h.sim.now();
        QVERIFY(h.waitEvent("jog timeout", 1000));
        QCOMPARE(h.sim.robot().state(), proto::State::Idle);
        uint32_t stoppedAt = h.sim.now();
        QVERIFY(stoppedAt - lastLine <= proto::kJogDeadmanMs + 40);
        h.run(1000);
        QVERIFY(h.sim.lastPulseChangeAt() <= stoppedAt + 20);
        QVERIFY(h.sim.pulse(0) > h.slot(proto::kSlotRest)[0] - 800); // it did not get there
    }

    // Rule 6: joint limits and the table plane.
    void rule6_limitsEverywhere()
    {
        Harness h;
        QVERIFY(h.boot());
        QCOMPARE(h.command("$P b1.dip 90 166 90 90 90 73").error(), 3);
        QCOMPARE(h.command("$P b1.dip 90 90 90 90 90 9").error(), 3);
        QCOMPARE(h.command("$P b1.dip 181 90 90 90 90 73").error(), 3);
        QCOMPARE(h.command("$JP 90 14.9 90 90 90 73").error(), 3);
        QCOMPARE(h.command("$J 2 -200").error(), 3);
    }
    void rule6_spoonNeverBelowTable()
    {
        Harness h;
        QVERIFY(h.boot());
        QCOMPARE(h.command("$P mouth 90 20 0 0 90 73").error(), 11);
        QCOMPARE(h.command("$JP 90 20 0 0 90 73").error(), 11);
        // Two poses above a low table whose straight joint path dips below it: both may be
        // taught, the arm goes to the first, but never along the path to the second.
        QVERIFY(h.command("$table=-70").ok());
        const Settings &st = h.sim.robot().settings();
        const int16_t a[6] = {900, 400, 0, 1500, 900, 730};
        const int16_t b[6] = {900, 150, 0, 0, 900, 730};
        QVERIFY(aboveTable(st, a) && aboveTable(st, b) && !pathAboveTable(st, a, b));
        QVERIFY(pathAboveTable(st, st.pose(proto::kSlotRest), a));
        QVERIFY(h.command("$P b1.approach 90 40 0 150 90 73").ok());
        QVERIFY(h.command("$P b1.dip 90 15 0 0 90 73").ok());
        QVERIFY(h.command("$G b1.approach").ok());
        QVERIFY(h.waitEvent("move done", 20000));
        h.run(40);
        auto before = h.pulses();
        QCOMPARE(h.command("$G b1.dip").error(), 11);
        QCOMPARE(h.command("*rice#").error(), 11); // the cycle's path is checked whole
        h.run(1000);
        QCOMPARE(h.pulses(), before);
        QVERIFY(h.command("$table=0").ok() == false); // b1.dip is below a table at 0
        // Raising the table under the taught poses is refused.
        QCOMPARE(h.command("$table=150").error(), 11);
    }

    // The way in from the front is checked too: a lift whose straight way to the mouth stays
    // above the table, but whose way to the turn point (the front pose's arm, the base
    // kTurnPercent of its turn) dips below it. The order is refused before anything moves, whether the check
    // ahead has seen these settings or not.
    void rule6_theWayInFromTheFrontIsChecked()
    {
        for (bool idleFirst : {false, true}) {
            Harness h;
            QVERIFY(h.boot());
            QVERIFY(h.command("$table=-68").ok());
            QVERIFY(h.command("$P b1.lift 150 124.5 180 171 90 73").ok());
            const Settings &st = h.sim.robot().settings();
            const int16_t *lift = st.pose(proto::bowlSlot(0, proto::Lift));
            int16_t turn[proto::kJoints];
            QVERIFY(frontPose(st, turn));
            turn[proto::Base] = partWay(lift[proto::Base], turn[proto::Base], FeedingCycle::kTurnPercent, 100);
            QVERIFY(pathAboveTable(st, lift, st.pose(proto::kSlotMouth))); // the way without a front pose
            QVERIFY(aboveTable(st, turn) && !pathAboveTable(st, lift, turn));
            if (idleFirst)
                h.run(1000); // the check ahead has been through every bowl
            auto before = h.pulses();
            QCOMPARE(h.command("*rice#").error(), 11);
            QCOMPARE(h.command("$F 1").error(), 11);
            h.run(500);
            QCOMPARE(h.pulses(), before);
            QVERIFY(h.command("*soup#").ok()); // bowl 2's way is another
            QVERIFY(h.waitEvent("cycle 2 mouth", 20000));
            QVERIFY(!h.events.contains("fault table"));
        }
    }

    // Rule 7: power-up and watchdog reset: a slow soft start to rest, never a jump.
    void rule7_softStartToRest()
    {
        Harness h;
        auto rest = h.slot(proto::kSlotRest);
        double fastest = 0;
        std::array<double, 6> prev{};
        for (int j = 0; j < 6; ++j)
            prev[j] = h.sim.physical(uint8_t(j));
        uint8_t lastPower = 0;
        while (!h.events.contains("ready") && h.sim.now() < 8000) {
            h.run(20);
            for (int j = 0; j < 6; ++j) {
                if (h.sim.attached(uint8_t(j)))
                    QCOMPARE(h.sim.pulse(uint8_t(j)), rest[j]); // only rest is ever commanded
                fastest = std::max(fastest, std::abs(h.sim.physical(uint8_t(j)) - prev[j]) / 10.0 / 0.020);
                prev[j] = h.sim.physical(uint8_t(j));
            }
            QVERIFY(h.sim.power() >= lastPower); // the power only rises
            lastPower = h.sim.power();
        }
        QVERIFY(h.events.contains("ready"));
        QVERIFY2(h.sim.now() >= 4000, "the soft start is slow");
        for (int j = 0; j < 6; ++j)
            QVERIFY(std::abs(h.sim.physical(uint8_t(j)) - rest[j]) < 5);
        QVERIFY2(fastest < 200, qPrintable(QString("%1 deg/s").arg(fastest)));
        QCOMPARE(h.command("$G mouth").error(), 0); // usable afterwards
    }
    void rule7_commandsWaitForSoftStart()
    {
        Harness h;
        h.run(500);
        QCOMPARE(h.sim.robot().state(), proto::State::Starting);
        QCOMPARE(h.command("*rice#").error(), 10);
        QCOMPARE(h.command("$J 1 5").error(), 10);
        QCOMPARE(h.command("$G mouth").error(), 10);
        // What the robot keeps answers the same "not ready", not "busy, stop first": no stop
        // would make it editable sooner.
        QCOMPARE(h.command("$speed=90").error(), 10);
        QCOMPARE(h.command("$P b1.dip 90 90 90 90 90 73").error(), 10);
        QCOMPARE(h.command("$P mouth here").error(), 10);
        QCOMPARE(h.command("$food2=pasta").error(), 10);
        QCOMPARE(h.command("$L").error(), 10);
        QCOMPARE(h.command("$D").error(), 10);
        QCOMPARE(h.command("$speed").data, QString("$speed=120")); // nothing changed
        QVERIFY(h.command("$V").ok()); // the protocol runs meanwhile
    }
    void rule7_watchdogResetMidMove()
    {
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("*rice#").ok());
        QVERIFY(reach(h, proto::State::Carrying));
        h.run(300);
        h.sim.hang(1500); // the logic stops running
        h.run(1600);
        QCOMPARE(h.sim.resets(), 2u);
        QVERIFY(h.events.contains("boot watchdog"));
        QCOMPARE(h.sim.robot().state(), proto::State::Starting);
        QVERIFY(h.events.contains("cycle 1 abort")); // the reset ended the cycle, and says so
        // The SRAM kept the last commanded pose: the restart holds the arm there, no jump to
        // rest and no move at all, and it does not carry on with the cycle on its own.
        std::array<double, 6> before;
        for (int j = 0; j < 6; ++j)
            before[j] = h.sim.physical(uint8_t(j));
        QVERIFY(h.waitEvent("ready", 8000));
        for (int j = 0; j < 6; ++j)
            QVERIFY2(std::abs(h.sim.physical(uint8_t(j)) - before[j]) < 5, qPrintable(QString::number(j)));
        QCOMPARE(h.sim.robot().state(), proto::State::Idle);
    }

    // Rule 8: bad EEPROM content means defaults and a reported fault, never motion to garbage.
    void rule8_corruptStore_data()
    {
        QTest::addColumn<int>("offset");
        QTest::addColumn<QString>("event");
        QTest::newRow("magic") << 0 << "store header";
        QTest::newRow("version") << 2 << "store header";
        QTest::newRow("payload") << 40 << "store checksum";
        QTest::newRow("last payload byte") << -1 << "store checksum";
    }
    void rule8_corruptStore()
    {
        QFETCH(int, offset);
        QFETCH(QString, event);
        QTemporaryDir dir;
        QString path = dir.filePath("eeprom.bin");
        {
            sim::Options o;
            o.eepromPath = path.toStdString();
            Harness h(o);
            QVERIFY(h.boot());
            QVERIFY(h.events.contains("store blank"));
            QVERIFY(h.command("$P rest 100 60 170 170 90 73").ok());
            QVERIFY(h.command("$W").ok());
        }
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadWrite));
        QByteArray bytes = f.readAll();
        int at = offset >= 0 ? offset : int(storeBytes()) - 1;
        bytes[at] = char(bytes[at] ^ 0x5A);
        f.seek(0);
        f.write(bytes);
        f.close();
        sim::Options o;
        o.eepromPath = path.toStdString();
        Harness h(o);
        QVERIFY(h.boot());
        QVERIFY2(h.events.contains(event), qPrintable(h.events.join('|')));
        Settings defaults;
        loadDefaults(defaults);
        for (int j = 0; j < 6; ++j)
            QCOMPARE(h.sim.pulse(uint8_t(j)), defaults.pose(proto::kSlotRest)[j]);
        QVERIFY(h.command("$S").data.contains(
            QString("flags=%1").arg(proto::kFlagZxOk | proto::kFlagStoreFault)));
    }
};

QTEST_APPLESS_MAIN(TestSafety)
#include "tst_safety.moc"
