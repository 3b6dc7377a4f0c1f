// tst_avrsim_inputs.cpp - choosing a bowl without speech on the real Uno image (docs/inputs.md):
// the harness pulls PC0/PC1 (A0/A1) low as a pressed switch does, against the pull-ups the
// firmware turns on, with contact bounce at both ends of every press ("press N MS B"), and its
// ZX sensor model reports the person's swipes and hovers. Each mode orders a cycle through the
// robot's own gates: two switches (step, serve), one switch with scanning at the set pace,
// gestures (swipes move the selection, a held hover serves); nothing acts while the inputs are
// off. The scan: tst_avrsim_inputs_scan; the stops, the nod and the face: tst_avrsim_inputs_stop,
// _nod, _face (files of their own, so each runs in under a minute in the sanitized build).
#include <QtTest>

#include "avrsim_fixture.h"
#include "avrsim_inputs.h"

using namespace avrsimtest;
using namespace avrsimtest::inputs;

namespace {

// After a setting is assigned the firmware has one main-loop pass of about 15 ms, 0.45-0.8 s
// later with nothing on the line (measured with "stats"); a contact's 1 ms bounces during it
// are not seen, and so not counted. Presses whose bounces are counted wait for it to pass.
constexpr double kAfterSettings = 1.0;

} // namespace

class TestAvrSimInputs : public QObject {
    Q_OBJECT

private slots:
    // The factory settings: switches and gestures off. Presses and gestures order nothing
    // and move nothing; the sensor's gestures are still reported.
    void offByDefault()
    {
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        QCOMPARE(f_.send("$switches").data, QByteArray("$switches=0"));
        QCOMPARE(f_.send("$gestures").data, QByteArray("$gestures=0"));
        const double t0 = f_.settle();
        QVERIFY(t0 >= 0);
        const int from = f_.eventCount();
        control(f_, "press 1 150 2");
        control(f_, "press 2 150 2");
        control(f_, "person z 120; swipe right; wait 0.3; swipe left; wait 0.3; hover; wait 2; away");
        QVERIFY(f_.waitEvent("gesture left", kReplyMs, from) >= 0);
        QVERIFY(f_.waitSimulated(3.0));
        QVERIFY(f_.waitEvent("gesture right", 1, from) >= 0);
        QCOMPARE(inputEvents(f_, from, true), QStringList());
        QCOMPARE(f_.state(), 'I');
        QVERIFY2(f_.servos().lastChange < t0, "a pin moved");
        QCOMPARE(f_.finish(), QString());
    }

    // Switch 1 steps round the bowls in use, switch 2 serves the selected one; every press
    // bounces 4 times at each end, and every bounce is filtered and counted.
    void twoSwitches()
    {
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        set(f_, "switches=2");
        set(f_, "nod=0");
        QVERIFY(f_.waitSimulated(kAfterSettings));
        int from = f_.eventCount();
        control(f_, "press 2 150 2"); // nothing selected: shows what it would serve
        QVERIFY(f_.waitEvent("select 1 rice", kReplyMs, from) >= 0);
        QCOMPARE(inputEvents(f_, from, true).join(", "), QString("bounce 2 4, bounce 2 4, switch 2 press, select 1 rice"));
        from = f_.eventCount();
        for (const char *next : {"select 2 soup", "select 3 yogurt", "select 1 rice", "select 2 soup"}) {
            const int before = f_.eventCount();
            control(f_, "press 1 150 2");
            QVERIFY2(f_.waitEvent(next, kReplyMs, before) >= 0, next); // round after the last bowl
        }
        QCOMPARE(inputEvents(f_, from, true).filter(QRegularExpression("^select")),
                 QStringList({"select 2 soup", "select 3 yogurt", "select 1 rice", "select 2 soup"}));
        QCOMPARE(inputEvents(f_, from, true).filter("switch 1 press").size(), 4);
        QCOMPARE(inputEvents(f_, from, true).filter("bounce 1 4").size(), 8);
        from = f_.eventCount();
        control(f_, "press 2 150 2");
        QVERIFY2(f_.waitEvent("cycle 2 start", kCycleMs, from) >= 0, "the cycle did not start");
        QCOMPARE(inputEvents(f_, from, true).filter(QRegularExpression("^(switch|serve|cycle)")),
                 QStringList({"switch 2 press", "serve 2 soup", "cycle 2 start"}));
        QVERIFY(f_.waitState('S', kReplyMs));
        // Busy: a short press orders nothing and changes nothing.
        from = f_.eventCount();
        control(f_, "press 1 100 0");
        QVERIFY(f_.waitEvent("ignored busy", kReplyMs, from) >= 0);
        const int second = f_.eventCount();
        control(f_, "press 2 100 0");
        QVERIFY(f_.waitEvent("ignored busy", kReplyMs, second) >= 0);
        QCOMPARE(inputEvents(f_, from, true).filter(QRegularExpression("^(select|serve|stop|offer)")), QStringList());
        QVERIFY2(f_.state() == 'S' || f_.state() == 'C', qPrintable(QString(QChar(f_.state()))));
        QCOMPARE(f_.finish(), QString());
    }

    // Swipes right and left move the selection (round at either end), a swipe up does nothing,
    // and a hover held on the chosen bowl serves it.
    void gestures()
    {
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        set(f_, "gestures=1");
        set(f_, "nod=0");
        const int from = f_.eventCount();
        // A hand beyond $presence (80): in range of the sensor, not at the spoon.
        control(f_, "person z 120; swipe right; wait 0.3; swipe right; wait 0.3; swipe left; wait 0.3; "
                    "swipe left; wait 0.3; swipe up; wait 0.3; hover");
        QVERIFY2(f_.waitEvent("cycle 3 start", kCycleMs, from) >= 0, qPrintable(inputEvents(f_, from, true).join(", ")));
        QCOMPARE(inputEvents(f_, from, true), QStringList({"select 1 rice", "select 2 soup", "select 1 rice", "select 3 yogurt",
                                                     "serve 3 yogurt", "cycle 3 start"}));
        QVERIFY(f_.waitEvent("gesture up", 1, from) >= 0);
        QCOMPARE(f_.finish(), QString());
    }

    // A hover is no order with nothing chosen, nor until it has been held for $dwell: a hand
    // that leaves 0.6 s into the 1 s (its last reading stays fresh 0.2 s more) serves nothing.
    void hoverNotHeld()
    {
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        set(f_, "gestures=1");
        set(f_, "nod=0");
        const int from = f_.eventCount();
        control(f_, "person z 120; hover; wait 2; swipe right; wait 0.3; hover; wait 0.6; away");
        QVERIFY(f_.waitEvent("select 1 rice", kReplyMs, from) >= 0);
        QVERIFY(f_.waitSimulated(4.0));
        QCOMPARE(inputEvents(f_, from, true), QStringList({"select 1 rice"}));
        QCOMPARE(f_.state(), 'I');
        QCOMPARE(f_.finish(), QString());
    }
};

QTEST_GUILESS_MAIN(TestAvrSimInputs)
#include "tst_avrsim_inputs.moc"
