// tst_avrsim_inputs.cpp - choosing a bowl without speech on the real Uno image (docs/inputs.md):
// the harness pulls PC0/PC1 (A0/A1) low as a pressed switch does, against the pull-ups the
// firmware turns on, with contact bounce at both ends of every press ("press N MS B"), and its
// ZX sensor model reports the person's swipes and hovers. Each mode orders a cycle through the
// robot's own gates: two switches (step, serve), one switch with scanning at the set pace,
// gestures (swipes move the selection, a held hover serves); nothing acts while the inputs are
// off. The stops and the face: tst_avrsim_inputs_stop, tst_avrsim_inputs_face.
#include <QtTest>

#include "avrsim_fixture.h"

using namespace avrsimtest;

namespace {

void set(AvrSimFixture &f, const QByteArray &assign)
{
    const spoonful::RobotResult r = f.send("$" + assign);
    QVERIFY2(r.ok, qPrintable(assign + ": " + r.message()));
}

// After a setting is assigned the firmware has one main-loop pass of about 15 ms, 0.45-0.8 s
// later with nothing on the line (measured with "stats"); a contact's 1 ms bounces during it
// are not seen, and so not counted. Presses whose bounces are counted wait for it to pass.
constexpr double kAfterSettings = 1.0;

void control(AvrSimFixture &f, const QByteArray &command)
{
    QCOMPARE(f.sim.control(command), QByteArray("ok"));
}

// A moment dt simulated seconds ahead, as "at" takes it (-1 if the harness does not answer).
double ahead(AvrSimFixture &f, double dt)
{
    const double now = f.simulatedTime();
    return now < 0 ? -1 : QByteArray::number(now + dt, 'f', 3).toDouble();
}

QByteArray at(double t, const QByteArray &command)
{
    return "at " + QByteArray::number(t, 'f', 3) + " " + command;
}

// The inputs' events (and the cycle's start) from index `from` on.
QStringList inputEvents(const AvrSimFixture &f, int from)
{
    static const QRegularExpression kInputs("^(switch|bounce|select|offer|serve|scan end|ignored|input error|stop|cycle \\d start)");
    QStringList out;
    for (int i = from; i < f.eventCount(); ++i)
        if (kInputs.match(f.events()[i].text).hasMatch())
            out << f.events()[i].text;
    return out;
}

// Waits until `count` events from `from` on are the inputs' (or the time is up).
bool waitInputEvents(AvrSimFixture &f, int from, int count, int timeoutMs = kCycleMs)
{
    return waitUntil([&] { return inputEvents(f, from).size() >= count; }, timeoutMs, &f.sim);
}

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
        QCOMPARE(inputEvents(f_, from), QStringList());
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
        QCOMPARE(inputEvents(f_, from).join(", "), QString("bounce 2 4, bounce 2 4, switch 2 press, select 1 rice"));
        from = f_.eventCount();
        for (const char *next : {"select 2 soup", "select 3 yogurt", "select 1 rice", "select 2 soup"}) {
            const int before = f_.eventCount();
            control(f_, "press 1 150 2");
            QVERIFY2(f_.waitEvent(next, kReplyMs, before) >= 0, next); // round after the last bowl
        }
        QCOMPARE(inputEvents(f_, from).filter(QRegularExpression("^select")),
                 QStringList({"select 2 soup", "select 3 yogurt", "select 1 rice", "select 2 soup"}));
        QCOMPARE(inputEvents(f_, from).filter("switch 1 press").size(), 4);
        QCOMPARE(inputEvents(f_, from).filter("bounce 1 4").size(), 8);
        from = f_.eventCount();
        control(f_, "press 2 150 2");
        QVERIFY2(f_.waitEvent("cycle 2 start", kCycleMs, from) >= 0, "the cycle did not start");
        QCOMPARE(inputEvents(f_, from).filter(QRegularExpression("^(switch|serve|cycle)")),
                 QStringList({"switch 2 press", "serve 2 soup", "cycle 2 start"}));
        QVERIFY(f_.waitState('S', kReplyMs));
        // Busy: a short press orders nothing and changes nothing.
        from = f_.eventCount();
        control(f_, "press 1 100 0");
        QVERIFY(f_.waitEvent("ignored busy", kReplyMs, from) >= 0);
        const int second = f_.eventCount();
        control(f_, "press 2 100 0");
        QVERIFY(f_.waitEvent("ignored busy", kReplyMs, second) >= 0);
        QCOMPARE(inputEvents(f_, from).filter(QRegularExpression("^(select|serve|stop|offer)")), QStringList());
        QVERIFY2(f_.state() == 'S' || f_.state() == 'C', qPrintable(QString(QChar(f_.state()))));
        QCOMPARE(f_.finish(), QString());
    }

    // One switch: a press wakes the scan, which offers each bowl for $scan ms; a press serves the
    // bowl offered when it went down, even when it is held past the next offer's moment.
    void oneSwitchScanning()
    {
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        set(f_, "switches=1");
        set(f_, "scan=800");
        set(f_, "nod=0");
        QVERIFY(f_.waitSimulated(0.1));
        int from = f_.eventCount();
        control(f_, "press 2 150 2"); // switch 2 is not in use with one switch
        QVERIFY(f_.waitSimulated(0.5));
        QCOMPARE(inputEvents(f_, from), QStringList());
        // Offers from about t+0.12 (the release settled): bowl 1, bowl 2 from t+0.92, bowl 3
        // from t+1.72. The second press is down from t+1.5 to t+1.9, across bowl 3's moment.
        const double t = ahead(f_, 1.5);
        QVERIFY(t > 0);
        control(f_, at(t, "press 1 100 2"));
        control(f_, at(t + 1.5, "press 1 400 2"));
        QVERIFY2(f_.waitEvent("cycle 2 start", kCycleMs, from) >= 0, qPrintable(inputEvents(f_, from).join(", ")));
        QCOMPARE(inputEvents(f_, from).filter(QRegularExpression("^(switch|offer|serve|cycle|scan)")),
                 QStringList({"switch 1 press", "offer 1 rice", "offer 2 soup", "switch 1 press", "serve 2 soup",
                              "cycle 2 start"}));
        // The scan sleeps after a serve: nothing more is offered.
        from = f_.eventCount();
        QVERIFY(f_.waitSimulated(3.0));
        QCOMPARE(inputEvents(f_, from).filter(QRegularExpression("^(offer|serve|select)")), QStringList());
        QCOMPARE(f_.finish(), QString());
    }

    // Nobody presses: every bowl in use is offered three times, $scan apart, then the scan ends.
    void scanEndsAfterThreeRounds()
    {
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        set(f_, "switches=1");
        set(f_, "scan=500");
        set(f_, "bowls=2");
        set(f_, "nod=0");
        QVERIFY(f_.waitSimulated(0.1));
        const double t0 = f_.settle();
        QVERIFY(t0 >= 0);
        const int from = f_.eventCount();
        control(f_, "press 1 100 2");
        QVERIFY(f_.waitEvent("scan end", kCycleMs, from) >= 0);
        const double ended = f_.simulatedTime();
        QCOMPARE(inputEvents(f_, from).filter(QRegularExpression("^(offer|scan|serve|select)")),
                 QStringList({"offer 1 rice", "offer 2 soup", "offer 1 rice", "offer 2 soup", "offer 1 rice",
                              "offer 2 soup", "scan end"}));
        QVERIFY2(ended >= t0 + 3.0, qPrintable(QString("six offers of 0.5 s ended %1 s after the press").arg(ended - t0)));
        QCOMPARE(f_.state(), 'I');
        QVERIFY2(f_.servos().lastChange < t0, "a pin moved (no nod was asked for)");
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
        QVERIFY2(f_.waitEvent("cycle 3 start", kCycleMs, from) >= 0, qPrintable(inputEvents(f_, from).join(", ")));
        QCOMPARE(inputEvents(f_, from), QStringList({"select 1 rice", "select 2 soup", "select 1 rice", "select 3 yogurt",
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
        QCOMPARE(inputEvents(f_, from), QStringList({"select 1 rice"}));
        QCOMPARE(f_.state(), 'I');
        QCOMPARE(f_.finish(), QString());
    }
};

QTEST_GUILESS_MAIN(TestAvrSimInputs)
#include "tst_avrsim_inputs.moc"
