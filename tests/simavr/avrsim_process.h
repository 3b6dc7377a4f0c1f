// avrsim_process.h - spoonful-avrsim for a test: the shared launcher (tests/support/
// pty_program.h) on the path in SPOONFUL_AVRSIM (set by tests/simavr/CMakeLists.txt), with the
// harness's own lines read: the data lines of "servos" and "stats", and its notes ("avrsim: ...").
#ifndef SPOONFUL_TESTS_SIMAVR_AVRSIM_PROCESS_H
#define SPOONFUL_TESTS_SIMAVR_AVRSIM_PROCESS_H

#include <QByteArray>
#include <QList>
#include <QMap>
#include <array>
#include <functional>

#include "pty_program.h"

namespace avrsimtest {

// What the harness decoded from the servo and soft-start pins ("servos").
struct Servos {
    std::array<int, 6> joints{}; // tenths of a degree, -1 for a silent pin
    QByteArray power;            // off, ramp, full
    double duty = 0;
    bool still = false;
    double t = -1;          // simulated seconds when the harness answered
    double lastChange = -1; // simulated seconds of the last confirmed pulse change on any pin
    bool valid = false;
};

class AvrSimProcess : public testsupport::PtyProgram {
public:
    AvrSimProcess() : PtyProgram("SPOONFUL_AVRSIM", 10000) {}

    QByteArray control(const QByteArray &command, int timeoutMs = 10000)
    {
        return PtyProgram::control(command, timeoutMs);
    }
    Servos servos();
    QMap<QByteArray, QByteArray> stats();
    // Waits for a note (without the "avrsim: " prefix) that starts with prefix, after the
    // first `from` notes; returns it, or an empty array. *index gets its position.
    QByteArray waitForNote(const QByteArray &prefix, int timeoutMs, int from = 0, int *index = nullptr);
    QList<QByteArray> notes(); // all so far, without the prefix
    int noteCount() { return notes().size(); }

    bool quit(int timeoutMs = 10000) { return PtyProgram::quit(timeoutMs); }
};

// Runs the event loop (and drains the harness's stderr) until cond() holds or the time is up.
bool waitUntil(const std::function<bool()> &cond, int timeoutMs, AvrSimProcess *sim = nullptr);

} // namespace avrsimtest

#endif
