// avrsim_inputs.h - what the real-image tests of the switches, the gestures and the nod share
// (tst_avrsim_inputs*.cpp): settings and harness commands, commands put at moments of the chip's
// time (the harness's "at", docs/simavr.md), the inputs' events, and a stop judged by the
// decoded pins noted at those moments.
#ifndef SPOONFUL_TESTS_AVRSIM_INPUTS_H
#define SPOONFUL_TESTS_AVRSIM_INPUTS_H

#include <QRegularExpression>
#include <QtTest>

#include "avrsim_fixture.h"

namespace avrsimtest::inputs {

constexpr double kFrame = 0.020;
// A stop is taken within a main-loop pass; the width latched for the next frame may still go
// out, and a change is dated by its first pulse (up to 2.5 ms wide).
constexpr double kWithinAFrame = kFrame + 0.005;
// How far ahead of the chip's clock a test puts its "at" commands: room for the control
// channel's round trips, each of which can take a tenth of a simulated second on a loaded machine.
constexpr double kAhead = 1.5;

inline void set(AvrSimFixture &f, const QByteArray &assign)
{
    const spoonful::RobotResult r = f.send("$" + assign);
    QVERIFY2(r.ok, qPrintable(assign + ": " + r.message()));
}

inline void control(AvrSimFixture &f, const QByteArray &command)
{
    QCOMPARE(f.sim.control(command), QByteArray("ok"));
}

inline double ahead(AvrSimFixture &f, double dt)
{
    const double now = f.simulatedTime();
    return now < 0 ? -1 : QByteArray::number(now + dt, 'f', 3).toDouble();
}

inline QByteArray at(double t, const QByteArray &command)
{
    return "at " + QByteArray::number(t, 'f', 3) + " " + command;
}

// The inputs' events (and the cycle's start) from index `from` on; with the filtered bounces
// too where a test counts them.
inline QStringList inputEvents(const AvrSimFixture &f, int from, bool withBounces = false)
{
    static const QRegularExpression kInputs("^(switch|select|offer|serve|scan end|ignored|input error|stop|cycle \\d start)");
    static const QRegularExpression kWithBounces("^(switch|bounce|select|offer|serve|scan end|ignored|input error|stop|cycle \\d start)");
    const QRegularExpression &wanted = withBounces ? kWithBounces : kInputs;
    QStringList out;
    for (int i = from; i < f.eventCount(); ++i)
        if (wanted.match(f.events()[i].text).hasMatch())
            out << f.events()[i].text;
    return out;
}

// "key=+N cycles" (or "key=N") of a harness note or stats line, in seconds (0: none).
inline double cyclesOf(const QByteArray &note, const QByteArray &key)
{
    const int at = note.indexOf(key + "=");
    if (at < 0)
        return 0;
    QByteArray v = note.mid(at + key.size() + 1).split(' ').value(0);
    if (v.startsWith('+'))
        v = v.mid(1);
    return v.toDouble() / 16e6;
}

// A stop is seen by the main loop's next pass: a pass that is long then (a cycle's planning
// between phases, a command's) makes it later by as much. "stats clear" before the stop and
// "stats" after it, each at a moment of the chip's time, give the longest pass in between.
inline void clearPassesAt(AvrSimFixture &f, double t)
{
    control(f, at(t, "stats clear"));
}
// The decoded pins at simulated moment t, from the harness's note of "at t servos" (asked for
// with askPins before t). The pins' own record, not the time of their last change: the
// harness's "last-change=" can move with pulse jitter that it takes back (servo_probe.cpp),
// while the pins stay within a tenth.
inline void askPins(AvrSimFixture &f, double t)
{
    control(f, at(t, "servos"));
}
inline Pose pinsAt(AvrSimFixture &f, double t, int notes)
{
    Pose p{-1, -1, -1, -1, -1, -1};
    const QByteArray line = f.sim.waitForNote(at(t, "servos: servos "), kCycleMs, notes);
    const QList<QByteArray> parts = line.mid(line.indexOf("j=") + 2).split(' ').value(0).split(',');
    for (int j = 0; j < 6 && parts.size() == 6; ++j)
        p[j] = qRound(parts[j].toDouble() * 10);
    return p;
}

// The stop at stopAt holds the arm: the pins moved in the 0.1 s before it, and those of
// kInFlight after it (the frame in flight and the pulse that confirms it) are the ones held
// 0.5 s later, to twice the decoder's dead band (4 us, 0.4 degree: a slow joint's steps below it
// show late, servo_probe.cpp). At 20 deg/s a frame moves a joint 0.4 degree at most, so this
// bounds what follows the stop's frame to one frame more. notes: the count before askStop().
inline void askStop(AvrSimFixture &f, double stopAt)
{
    askPins(f, stopAt - 0.1);
    askPins(f, stopAt + AvrSimFixture::kInFlight);
    askPins(f, stopAt + 0.5);
}
inline void checkStop(AvrSimFixture &f, double stopAt, int notes)
{
    const Pose before = pinsAt(f, stopAt - 0.1, notes);
    const Pose after = pinsAt(f, stopAt + AvrSimFixture::kInFlight, notes);
    const Pose later = pinsAt(f, stopAt + 0.5, notes);
    qInfo("pins 0.1 s before the stop %s, a frame after %s, 0.5 s after %s", qPrintable(poseText(before)),
          qPrintable(poseText(after)), qPrintable(poseText(later)));
    QVERIFY2(before[0] >= 0 && after[0] >= 0 && later[0] >= 0, "the harness did not note the pins");
    QVERIFY2(maxDifference(before, after) > 10, "the arm was not moving up to the stop");
    QVERIFY2(maxDifference(after, later) <= 2 * kPinTolerance, "the arm moved on after the stop's frame");
}
inline double longestPassUntil(AvrSimFixture &f, double t)
{
    const int notes = f.sim.noteCount();
    control(f, at(t, "stats"));
    const QByteArray line = f.sim.waitForNote(at(t, "stats: stats "), kCycleMs, notes);
    return line.isEmpty() ? -1 : cyclesOf(line, "loop_max_cycles");
}

} // namespace avrsimtest::inputs

#endif
