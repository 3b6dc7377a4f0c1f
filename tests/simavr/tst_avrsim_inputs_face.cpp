// tst_avrsim_inputs_face.cpp - no gesture or switch moves the spoon toward the face, on the real
// Uno image (docs/inputs.md, docs/safety.md): at the mouth, swipes and hovers are ignored and
// nothing moves; on the way there (a $G move, or a feeding cycle carrying food) gestures and
// presses order nothing and the move goes on as it was; at the mouth a switch may select (no
// nod: the spoon is at the face) and serve, and the cycle then takes the spoon away from the
// face at every sample of the pins. The spoon tip is worked out from the decoded pins with
// the console's model of the arm (core/armgeometry.h) and the default calibration.
#include <QtTest>

#include "armgeometry.h"
#include "avrsim_fixture.h"
#include "avrsim_inputs.h"

using namespace avrsimtest;
using namespace avrsimtest::inputs;
namespace proto = spoonful::proto;

namespace {

// Inches from the spoon tip of pose a to that of pose b.
double tipDistance(const Pose &a, const Pose &b)
{
    spoonful::ServoPose pa{}, pb{};
    for (size_t j = 0; j < pa.size(); ++j) {
        pa[j] = int16_t(a[j]);
        pb[j] = int16_t(b[j]);
    }
    return (spoonful::forwardKinematics(pa).tip - spoonful::forwardKinematics(pb).tip).norm();
}

// $G mouth, and the pins still at its end: the time they settled (-1 if not).
double toTheMouth(AvrSimFixture &f)
{
    const int from = f.eventCount();
    const spoonful::RobotResult r = f.send("$G mouth");
    if (!r.ok || f.waitEvent("move done", kCycleMs, from) < 0)
        return -1;
    return f.settle();
}

} // namespace

class TestAvrSimInputsFace : public QObject {
    Q_OBJECT

private slots:
    void gesturesAtTheMouth()
    {
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        set(f_, "gestures=1");
        set(f_, "nod=10");
        const double t0 = toTheMouth(f_);
        QVERIFY2(t0 >= 0, "$G mouth did not arrive");
        QVERIFY(maxDifference(f_.servos().joints, f_.pose(proto::kSlotMouth)) <= kPinTolerance);
        const int from = f_.eventCount();
        control(f_, "person z 120; swipe right; wait 0.3; swipe left; wait 0.3; swipe right; wait 0.3; hover; wait 2.5; away");
        QVERIFY(waitUntil([&] { return inputEvents(f_, from).size() >= 4; }, kCycleMs, &f_.sim));
        QVERIFY(f_.waitSimulated(1.0));
        QCOMPARE(inputEvents(f_, from), QStringList({"ignored mouth", "ignored mouth", "ignored mouth", "ignored mouth"}));
        QVERIFY2(f_.servos().lastChange < t0, "a pin moved at the mouth");
        QCOMPARE(f_.state(), 'I');
        QCOMPARE(f_.finish(), QString());
    }

    // $G mouth at 15 deg/s (about 5 s): 5 degrees into the move the person swipes twice and hovers, and
    // both switches are pressed while it goes on. Nothing is ordered; the arm ends at the mouth.
    void onTheWayToTheMouth()
    {
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        set(f_, "gestures=1");
        set(f_, "switches=2");
        set(f_, "nod=10");
        set(f_, "speed=15");
        QVERIFY(f_.waitSimulated(0.1));
        control(f_, "person until-moved 5; z 150; swipe right; wait 0.2; swipe left; wait 0.2; hover; wait 1.2; away");
        const int from = f_.eventCount();
        const spoonful::RobotResult r = f_.send("$G mouth");
        QVERIFY2(r.ok, qPrintable(r.message()));
        const double t = ahead(f_, 1.5);
        QVERIFY(t > 0);
        control(f_, at(t, "press 1 100 2"));
        control(f_, at(t + 0.4, "press 2 100 2"));
        QVERIFY(f_.waitEvent("move done", kCycleMs, from) >= 0);
        QVERIFY(f_.settle() >= 0);
        const QStringList e = inputEvents(f_, from);
        QCOMPARE(e.filter("ignored mouth").size(), 3);
        QCOMPARE(e.filter("ignored busy").size(), 2);
        QCOMPARE(e.filter(QRegularExpression("^(select|serve|offer|stop|cycle)")), QStringList());
        QVERIFY2(maxDifference(f_.servos().joints, f_.pose(proto::kSlotMouth)) <= kPinTolerance,
                 qPrintable(poseText(f_.servos().joints)));
        QCOMPARE(f_.state(), 'I');
        QCOMPARE(f_.finish(), QString());
    }

    // A feeding cycle carrying food to the face (nobody comes: $wait is 0, it would wait there):
    // a swipe and a hover then are ignored, and the cycle goes on as it was.
    void whileCarrying()
    {
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        set(f_, "gestures=1");
        set(f_, "nod=0");
        const int from = f_.eventCount();
        QVERIFY(f_.send("$F 2").ok);
        QVERIFY(f_.waitState('C', kCycleMs));
        const int carrying = f_.eventCount();
        control(f_, "person z 200; swipe right; wait 0.2; hover; wait 0.5; away");
        QVERIFY(waitUntil([&] { return inputEvents(f_, carrying).size() >= 2; }, kCycleMs, &f_.sim));
        QVERIFY(f_.waitSimulated(0.3));
        QCOMPARE(inputEvents(f_, from), QStringList({"cycle 2 start", "ignored mouth", "ignored mouth"}));
        // Still on its way, or waiting at the mouth: the cycle went on as it was.
        QVERIFY2(QByteArray("CAW").contains(f_.state()), qPrintable(QString(QChar(f_.state()))));
        QCOMPARE(f_.finish(), QString());
    }

    // At the mouth a switch selects (no nod there) and serves; the cycle's first move takes the
    // spoon away from the face, never nearer, until it is twice the mouth zone (8 in) away.
    void switchesAtTheMouth()
    {
        AvrSimFixture f_;
        START_AVRSIM(QStringList{"--no-person"});
        set(f_, "switches=2");
        set(f_, "nod=10");
        const double t0 = toTheMouth(f_);
        QVERIFY2(t0 >= 0, "$G mouth did not arrive");
        const Pose mouth = f_.pose(proto::kSlotMouth);
        int from = f_.eventCount();
        control(f_, "press 1 100 2");
        QVERIFY(f_.waitEvent("select 1 rice", kReplyMs, from) >= 0);
        QVERIFY(f_.waitSimulated(2.0)); // a nod would be over by now
        QVERIFY2(f_.servos().lastChange < t0, "the spoon nodded at the face");
        from = f_.eventCount();
        control(f_, "press 2 100 2");
        QVERIFY(f_.waitEvent("cycle 1 start", kCycleMs, from) >= 0);
        QCOMPARE(inputEvents(f_, from), QStringList({"switch 2 press", "serve 1 rice", "cycle 1 start"}));
        // The harness decodes each servo line as its pulse comes, so a sample taken inside a
        // frame can hold that frame's base, shoulder and elbow with the last frame's wrist: a
        // pose the arm never had. Each sample is held against those two frames or more older.
        QVector<QPair<double, double>> seen; // (t, inches from the mouth's tip)
        QString nearer;
        QVERIFY(waitUntil(
            [&] {
                const Servos s = f_.servos();
                if (!s.valid)
                    return false;
                const double d = tipDistance(s.joints, mouth);
                double before = 0;
                for (const auto &p : seen)
                    if (p.first <= s.t - 2 * 0.020)
                        before = std::max(before, p.second);
                if (d < before - 0.05) {
                    nearer = QString("the spoon came nearer the face: %1 in at t=%2 s, %3 in before (%4)")
                                 .arg(d).arg(s.t).arg(before).arg(poseText(s.joints));
                    return true;
                }
                seen.append({s.t, d});
                return d > 8.0;
            },
            kCycleMs, &f_.sim));
        QVERIFY2(nearer.isEmpty(), qPrintable(nearer));
        QVERIFY2(seen.size() >= 5, qPrintable(QString::number(seen.size())));
        QCOMPARE(f_.finish(), QString());
    }
};

QTEST_GUILESS_MAIN(TestAvrSimInputsFace)
#include "tst_avrsim_inputs_face.moc"
