// tst_avrsim_inputs_scan.cpp - one switch with scanning on the real Uno image (docs/inputs.md):
// a press wakes the scan, which offers each bowl in turn at the caregiver's pace ($scan), and a
// press serves the bowl offered when it went down; nobody pressing, the scan ends after three
// rounds. The harness pulls PC0 low with contact bounce ("press"), at moments of the chip's time
// ("at"), so that the second press falls inside the second offer whatever the machine's load.
#include <QtTest>

#include "avrsim_fixture.h"
#include "avrsim_inputs.h"

using namespace avrsimtest;
using namespace avrsimtest::inputs;

class TestAvrSimInputsScan : public QObject {
    Q_OBJECT

private slots:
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
        QCOMPARE(inputEvents(f_, from, true), QStringList());
        // Offers from about t+0.12 (the release settled): bowl 1, bowl 2 from t+0.92, bowl 3
        // from t+1.72. The second press is down from t+1.5 to t+1.9, across bowl 3's moment.
        const double t = ahead(f_, 1.5);
        QVERIFY(t > 0);
        control(f_, at(t, "press 1 100 2"));
        control(f_, at(t + 1.5, "press 1 400 2"));
        QVERIFY2(f_.waitEvent("cycle 2 start", kCycleMs, from) >= 0, qPrintable(inputEvents(f_, from, true).join(", ")));
        QCOMPARE(inputEvents(f_, from, true).filter(QRegularExpression("^(switch|offer|serve|cycle|scan)")),
                 QStringList({"switch 1 press", "offer 1 rice", "offer 2 soup", "switch 1 press", "serve 2 soup",
                              "cycle 2 start"}));
        // The scan sleeps after a serve: nothing more is offered.
        from = f_.eventCount();
        QVERIFY(f_.waitSimulated(3.0));
        QCOMPARE(inputEvents(f_, from, true).filter(QRegularExpression("^(offer|serve|select)")), QStringList());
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
        QCOMPARE(inputEvents(f_, from, true).filter(QRegularExpression("^(offer|scan|serve|select)")),
                 QStringList({"offer 1 rice", "offer 2 soup", "offer 1 rice", "offer 2 soup", "offer 1 rice",
                              "offer 2 soup", "scan end"}));
        QVERIFY2(ended >= t0 + 3.0, qPrintable(QString("six offers of 0.5 s ended %1 s after the press").arg(ended - t0)));
        QCOMPARE(f_.state(), 'I');
        QVERIFY2(f_.servos().lastChange < t0, "a pin moved (no nod was asked for)");
        QCOMPARE(f_.finish(), QString());
    }

};

QTEST_GUILESS_MAIN(TestAvrSimInputsScan)
#include "tst_avrsim_inputs_scan.moc"
