// tst_motion - the cycle's motion through the shipping firmware logic on the simulated robot, in
// simulated time (cycle_trace.h): quick to the mouth, level, gentle on the food, no stops at the
// via poses, the speed continuous, and the speed settings scaling all of it.
#include <QtTest>

#include "cycle_trace.h"
#include "harness.h"

using namespace spoonful;
using spoonful::test::Harness;

namespace {

sim::Figures orderFigures(Harness &h, uint8_t bowl0)
{
    const Settings &s = h.sim.robot().settings();
    h.run(1000); // idle: the cycles' path checks are done meanwhile
    sim::Trace tr = sim::traceOrder(h.sim, "*" + std::string(s.foods[bowl0]) + "#", proto::State::AtMouth, 60000);
    return sim::measure(s, tr);
}

} // namespace

class TestMotion : public QObject {
    Q_OBJECT

private slots:
    void factoryCycle_data()
    {
        QTest::addColumn<int>("bowl0");
        for (int b = 0; b < 3; ++b)
            QTest::newRow(qPrintable(QString("bowl %1").arg(b + 1))) << b;
    }
    // Factory settings and poses, every default bowl.
    void factoryCycle()
    {
        QFETCH(int, bowl0);
        Harness h;
        QVERIFY(h.boot());
        const sim::Figures f = orderFigures(h, uint8_t(bowl0));
        qInfo("bowl %d: mouth %.2f s, first change %.0f ms, 2 deg %.0f ms, pitch %.2f, tilt %.2f, stops %d, "
              "spread %d, fastest %.0f deg/s, approach %.1f deg/s, line %.2f in",
              bowl0 + 1, f.toMouth, f.firstChange, f.twoDegrees, f.worstPitch, f.worstTilt, f.fullStops,
              f.arrivalSpread, f.fastestJoint, f.approachSpeed, f.lineDeviation);
        // Within 5.5 s, every bowl (docs/figures.md, motion through the whole cycle).
        QVERIFY2(f.toMouth > 0 && f.toMouth <= 5.5, qPrintable(QString::number(f.toMouth)));
        // The order's first step is taken at once, on the wire from the next frame: the first
        // change within one frame of the phrase's last byte (two are asked for).
        QVERIFY2(f.firstChange >= 0 && f.firstChange <= 20, qPrintable(QString::number(f.firstChange)));
        QVERIFY2(f.twoDegrees >= 0 && f.twoDegrees <= 150, qPrintable(QString::number(f.twoDegrees)));
        QVERIFY2(f.worstPitch <= 1.0, qPrintable(QString::number(f.worstPitch)));
        QVERIFY2(f.worstTilt < 5.0, qPrintable(QString::number(f.worstTilt)));
        // Only the dip and the scoop, in the food, are stops; the approach and the lift are passed.
        QCOMPARE(f.fullStops, 2);
        QVERIFY2(f.arrivalSpread <= 1, qPrintable(QString::number(f.arrivalSpread)));
        const int16_t speed = h.sim.robot().settings().value(proto::Setting::Speed);
        const int16_t approach = h.sim.robot().settings().value(proto::Setting::Approach);
        // Spans of 5 frames measure within a tenth of a degree at each end: 1 deg/s.
        QVERIFY2(f.fastestJoint <= speed + 1.0, qPrintable(QString::number(f.fastestJoint)));
        QVERIFY2(f.approachSpeed <= approach + 1.0, qPrintable(QString::number(f.approachSpeed)));
        // The speed is continuous: from one frame to the next no joint's speed changes by more
        // than the hardest acceleration allows in a frame (the first move's, with no food:
        // 1,000 deg/s^2 x 20 ms, with the tenths' rounding), nowhere - not at a via pose, not
        // where the slow approach begins.
        QVERIFY2(f.speedStep <= 24.0, qPrintable(QString::number(f.speedStep)));
        // From in front: within 3 in of the mouth's depth the tip is never more than 0.25 in
        // from the straight line the person faces along (nor beside the face), and never
        // deeper than the mouth pose.
        QVERIFY2(f.lineDeviation <= 0.25, qPrintable(QString::number(f.lineDeviation)));
        QVERIFY2(f.overshoot <= 0.01, qPrintable(QString::number(f.overshoot)));
    }
    // A mouth the arm cannot come to from in front (taught elbow-down, where 3.25 in further
    // back would need the elbow past its range): the cycle still feeds, the slow approach the
    // last `near` percent of the way from the lift, and the food stays on the spoon.
    void aMouthWithoutAFrontPoseStillFeeds()
    {
        Harness h;
        QVERIFY(h.boot());
        const char *mouth = "$P mouth 90 40 120 20 90 73";
        const auto r = h.command(mouth);
        QVERIFY2(r.ok(), qPrintable(r.final));
        int16_t front[proto::kJoints];
        QVERIFY(!frontPose(h.sim.robot().settings(), front));
        const sim::Figures f = orderFigures(h, 0);
        qInfo("no front pose: mouth %.2f s, tilt %.2f, approach %.1f deg/s", f.toMouth, f.worstTilt, f.approachSpeed);
        QCOMPARE(h.sim.robot().state(), proto::State::AtMouth);
        QCOMPARE(h.pulses(), h.slot(proto::kSlotMouth));
        QVERIFY(f.toMouth > 0 && f.toMouth < 8);
        QVERIFY2(f.worstTilt < 5.0, qPrintable(QString::number(f.worstTilt)));
        const int16_t approach = h.sim.robot().settings().value(proto::Setting::Approach);
        QVERIFY2(f.approachSpeed <= approach + 1.0, qPrintable(QString::number(f.approachSpeed)));
        QCOMPARE(f.fullStops, 2);
    }
    // A stop in the turn behind the face, inside the mouth zone's box, and a resume: the way on
    // from there is the same, the tip no deeper than the mouth and on the line for its last 3 in.
    void resumeInTheTurnStillComesFromInFront()
    {
        Harness h;
        QVERIFY(h.boot());
        h.run(1000);
        const Settings &s = h.sim.robot().settings();
        QVERIFY(h.command("*soup#").ok());
        QVERIFY(h.sim.runUntil([&] {
            return h.sim.robot().state() == proto::State::Carrying && nearMouth(s, h.sim.robot().commanded());
        }, 20000));
        h.send(QByteArray(1, char(proto::kRtStop)));
        h.run(500);
        QCOMPARE(h.sim.robot().state(), proto::State::Held);
        const auto held = h.pulses();
        h.run(500);
        QCOMPARE(h.pulses(), held);
        sim::Trace tr = sim::traceOrder(h.sim, "$R\n", proto::State::AtMouth, 20000);
        QCOMPARE(h.sim.robot().state(), proto::State::AtMouth);
        const sim::Figures f = sim::measure(s, tr);
        qInfo("resumed in the turn: line %.2f in, beyond the mouth %.2f in", f.lineDeviation, f.overshoot);
        QVERIFY2(f.lineDeviation <= 0.25, qPrintable(QString::number(f.lineDeviation)));
        QVERIFY2(f.overshoot <= 0.01, qPrintable(QString::number(f.overshoot)));
        const int16_t approach = s.value(proto::Setting::Approach);
        QVERIFY2(f.approachSpeed <= approach + 1.0, qPrintable(QString::number(f.approachSpeed)));
    }
    // Where the carry hands over to the slow approach the arm never stands: the fastest joint
    // keeps moving, and it never speeds up past the approach speed once approaching.
    void noStopWhereTheApproachBegins()
    {
        Harness h;
        QVERIFY(h.boot());
        h.run(1000);
        sim::Trace tr = sim::traceOrder(h.sim, "*rice#", proto::State::AtMouth, 60000);
        const auto &fr = tr.frames;
        size_t begins = 0;
        for (size_t k = 1; k < fr.size(); ++k)
            if (fr[k].state == proto::State::Approaching && fr[k - 1].state == proto::State::Carrying)
                begins = k;
        QVERIFY(begins > 10 && begins + 10 < fr.size());
        for (size_t k = begins - 10; k < begins + 10; ++k)
            QVERIFY2(fr[k + 1].pose != fr[k].pose, qPrintable(QString("standing at frame %1").arg(k)));
    }
    // The settings scale every part: the slowest ones still feed, slower, and stay as gentle.
    void slowestSettingsStayAvailable()
    {
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("$speed=10").ok());
        QVERIFY(h.command("$approach=5").ok());
        const sim::Figures f = orderFigures(h, 0);
        qInfo("slowest: mouth %.1f s, fastest %.1f deg/s, approach %.1f deg/s, tilt %.2f", f.toMouth,
              f.fastestJoint, f.approachSpeed, f.worstTilt);
        QVERIFY(f.toMouth > 20);
        QVERIFY2(f.fastestJoint <= 11.0, qPrintable(QString::number(f.fastestJoint)));
        // As the carry hands over, its last tenth of a degree a frame (5 deg/s: the pulses'
        // resolution) still adds to the approach's start for a few frames.
        QVERIFY2(f.approachSpeed <= 5 + 3.0, qPrintable(QString::number(f.approachSpeed)));
        QVERIFY(f.worstPitch <= 1.0);
        QVERIFY(f.worstTilt < 5.0);
        QCOMPARE(f.fullStops, 2);
    }
    // The slow part is never faster than the rest: below the approach speed, $speed is the
    // speed of the approach too, of a move to the face and of a jog near it.
    void theApproachIsNeverFasterThanTheSpeed()
    {
        Harness h;
        QVERIFY(h.boot());
        QVERIFY(h.command("$speed=20").ok());
        QVERIFY(h.sim.robot().settings().value(proto::Setting::Approach) > 20);
        const sim::Figures f = orderFigures(h, 0);
        qInfo("speed 20: mouth %.1f s, fastest %.1f deg/s, approach %.1f deg/s", f.toMouth, f.fastestJoint,
              f.approachSpeed);
        QVERIFY(f.toMouth > 0);
        QVERIFY2(f.fastestJoint <= 20 + 1.0, qPrintable(QString::number(f.fastestJoint)));
        QVERIFY2(f.approachSpeed <= 20 + 1.0, qPrintable(QString::number(f.approachSpeed)));
        // A move to the face, from rest, and a jog there: at most 20 deg/s, 4 tenths a frame.
        Harness g;
        QVERIFY(g.boot());
        QVERIFY(g.command("$speed=20").ok());
        auto fastestStep = [&g](const char *line, proto::State until) {
            QVERIFY(g.command(line).ok());
            int fastest = 0;
            auto last = g.pulses();
            auto done = [&] { return g.sim.robot().state() == until && !g.sim.robot().motion().moving(); };
            for (int ms = 0; ms < 30000 && !done(); ms += 20) {
                g.run(20);
                const auto now = g.pulses();
                for (uint8_t j = 0; j < proto::kJoints; ++j)
                    fastest = std::max(fastest, std::abs(now[j] - last[j]));
                last = now;
            }
            QVERIFY2(fastest > 0 && fastest <= 4, qPrintable(QString("%1: %2 tenths a frame").arg(line).arg(fastest)));
        };
        fastestStep("$G mouth", proto::State::Idle);
        QCOMPARE(g.pulses(), g.slot(proto::kSlotMouth));
        fastestStep("$J 1 -3", proto::State::Idle);
    }
    void fasterSettingsAreFaster()
    {
        double at[2];
        for (int i = 0; i < 2; ++i) {
            Harness h;
            QVERIFY(h.boot());
            QVERIFY(h.command(i == 0 ? "$speed=60" : "$speed=180").ok());
            at[i] = orderFigures(h, 1).toMouth;
        }
        QVERIFY2(at[1] < at[0], qPrintable(QString("%1 s at 180 deg/s, %2 s at 60").arg(at[1]).arg(at[0])));
    }
};

QTEST_GUILESS_MAIN(TestMotion)
#include "tst_motion.moc"
