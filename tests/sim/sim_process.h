// sim_process.h - runs spoonful-sim for a test: start, pty path, control channel, clean stop.
//
// The simulator's path comes from the SPOONFUL_SIM environment variable (set by
// spoonful_add_test). Its stdin is the control channel; its replies ("ok", "error: ...") and
// anything else it says arrive on stderr and are collected here line by line.
#ifndef SPOONFUL_TESTS_SIM_SIM_PROCESS_H
#define SPOONFUL_TESTS_SIM_SIM_PROCESS_H

#include <QByteArray>
#include <QList>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace simtest {

class SimProcess {
public:
    SimProcess();
    ~SimProcess();

    static QString program();
    // Starts spoonful-sim with args and reads "pty: PATH" from its first stdout line.
    bool start(const QStringList &args, QString *why);
    QString ptyPath() const { return ptyPath_; }
    bool running() const { return process_.state() == QProcess::Running; }

    // Sends a control command and waits for its "ok" / "error: ..." line on stderr.
    QByteArray control(const QByteArray &command, int timeoutMs = 5000);
    // SIGTERM, then waits; true if it exited normally with code 0.
    bool terminate(int timeoutMs = 5000);
    // Waits for the process to end on its own; returns its exit code or -1.
    int waitForExit(int timeoutMs);

    QList<QByteArray> stderrLines();
    QProcess &process() { return process_; }

private:
    QProcess process_;
    QString ptyPath_;
    QByteArray stderrPartial_;
    QList<QByteArray> stderrLines_;
    int repliesSeen_ = 0;
};

} // namespace simtest

#endif
