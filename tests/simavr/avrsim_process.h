// avrsim_process.h - spoonful-avrsim for a test: start it, find its pty, use its control
// channel, read its notes and figures, stop it.
//
// The program's path comes from SPOONFUL_AVRSIM (set by tests/simavr/CMakeLists.txt). Its
// stdin is the control channel; replies ("ok", "error: ..."), the data lines of "servos" and
// "stats", and its notes ("avrsim: ...") arrive on stderr and are collected line by line.
// Every wait here also runs the Qt event loop, so a QSerialPort on the pty keeps flowing.
#ifndef SPOONFUL_TESTS_SIMAVR_AVRSIM_PROCESS_H
#define SPOONFUL_TESTS_SIMAVR_AVRSIM_PROCESS_H

#include <QByteArray>
#include <QList>
#include <QMap>
#include <QProcess>
#include <QString>
#include <QStringList>
#include <array>
#include <functional>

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

class AvrSimProcess {
public:
    AvrSimProcess();
    ~AvrSimProcess();

    static QString program();
    // Starts spoonful-avrsim with args and reads "pty: PATH" from its first stdout line.
    bool start(const QStringList &args, QString *why);
    QString ptyPath() const { return ptyPath_; }
    bool running() const { return process_.state() == QProcess::Running; }

    // Sends a control command; returns its "ok" / "error: ..." line.
    QByteArray control(const QByteArray &command, int timeoutMs = 10000);
    Servos servos();
    QMap<QByteArray, QByteArray> stats();
    // Waits for a note (without the "avrsim: " prefix) that starts with prefix, after the
    // first `from` notes; returns it, or an empty array. *index gets its position.
    QByteArray waitForNote(const QByteArray &prefix, int timeoutMs, int from = 0, int *index = nullptr);
    QList<QByteArray> notes(); // all so far, without the prefix
    int noteCount() { return notes().size(); }

    // "quit", then waits; true if it exited with code 0.
    bool quit(int timeoutMs = 10000);
    QList<QByteArray> stderrLines();

private:
    QByteArray dataThenReply(const QByteArray &command, const QByteArray &dataPrefix, int timeoutMs = 10000);
    void pump(int ms);

    QProcess process_;
    QString ptyPath_;
    QByteArray partial_;
    QList<QByteArray> lines_;
    int consumed_ = 0; // stderr lines already looked at by control()
};

// Runs the event loop (and drains the harness's stderr) until cond() holds or the time is up.
bool waitUntil(const std::function<bool()> &cond, int timeoutMs, AvrSimProcess *sim = nullptr);

} // namespace avrsimtest

#endif
