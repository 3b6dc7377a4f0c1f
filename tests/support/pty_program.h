// pty_program.h - a simulator run as a process for a test (spoonful-sim, spoonful-avrsim): start
// it, read the pseudo-terminal from its first stdout line ("pty: PATH"), use its control channel
// on stdin, collect its stderr line by line, stop it.
//
// The program's path comes from an environment variable that CTest sets. Replies to control
// commands are "ok" or "error: ..." lines on stderr; other lines (data, notes) arrive there too
// and stay readable through stderrLines(). Every wait also runs the Qt event loop, so a
// QSerialPort on the pty keeps flowing. Header only: each test links what it includes.
#ifndef SPOONFUL_TESTS_SUPPORT_PTY_PROGRAM_H
#define SPOONFUL_TESTS_SUPPORT_PTY_PROGRAM_H

#include <QByteArray>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QList>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace testsupport {

class PtyProgram {
public:
    // envVar names the program's path; startMs bounds the wait for its "pty:" line.
    PtyProgram(const char *envVar, int startMs) : envVar_(envVar), startMs_(startMs)
    {
        process_.setProcessChannelMode(QProcess::SeparateChannels);
    }
    ~PtyProgram()
    {
        if (process_.state() != QProcess::NotRunning) {
            process_.kill();
            process_.waitForFinished(3000);
        }
    }
    PtyProgram(const PtyProgram &) = delete;
    PtyProgram &operator=(const PtyProgram &) = delete;

    QString path() const { return qEnvironmentVariable(envVar_); }

    bool start(const QStringList &args, QString *why)
    {
        if (path().isEmpty()) {
            *why = QString::fromLatin1(envVar_) + " is not set (run the test through ctest)";
            return false;
        }
        process_.setReadChannel(QProcess::StandardOutput);
        process_.start(path(), args);
        if (!process_.waitForStarted(5000)) {
            *why = "cannot start " + path() + ": " + process_.errorString();
            return false;
        }
        QElapsedTimer timer;
        timer.start();
        while (!process_.canReadLine() && timer.elapsed() < startMs_ && process_.state() == QProcess::Running)
            process_.waitForReadyRead(50);
        const QByteArray first = process_.readLine().trimmed();
        if (!first.startsWith("pty: ")) {
            *why = "first stdout line is not \"pty: PATH\" but \"" + QString::fromLocal8Bit(first) +
                   "\"; stderr: " + QString::fromLocal8Bit(process_.readAllStandardError());
            return false;
        }
        ptyPath_ = QString::fromLocal8Bit(first.mid(5));
        process_.setReadChannel(QProcess::StandardError);
        return true;
    }
    QString ptyPath() const { return ptyPath_; }
    bool running() const { return process_.state() == QProcess::Running; }
    QProcess &process() { return process_; }

    QList<QByteArray> stderrLines()
    {
        partial_ += process_.readAllStandardError();
        int nl;
        while ((nl = partial_.indexOf('\n')) >= 0) {
            lines_.append(partial_.left(nl));
            partial_.remove(0, nl + 1);
        }
        return lines_;
    }

    // Sends a control command and waits for its "ok" / "error: ..." line.
    QByteArray control(const QByteArray &command, int timeoutMs)
    {
        const QByteArray r = dataThenReply(command, QByteArray(), timeoutMs);
        return r.isEmpty() ? QByteArray("(no reply)") : r;
    }
    // Sends a command that prints one line starting with dataPrefix before its reply; returns
    // that line (empty if none came). With an empty prefix, returns the reply itself.
    QByteArray dataThenReply(const QByteArray &command, const QByteArray &dataPrefix, int timeoutMs)
    {
        process_.write(command + "\n");
        QElapsedTimer timer;
        timer.start();
        QByteArray data;
        while (timer.elapsed() < timeoutMs) {
            const QList<QByteArray> lines = stderrLines();
            for (; consumed_ < lines.size(); ++consumed_) {
                const QByteArray &l = lines[consumed_];
                if (!dataPrefix.isEmpty() && l.startsWith(dataPrefix))
                    data = l;
                if (l == "ok" || l.startsWith("error: ")) {
                    ++consumed_;
                    return dataPrefix.isEmpty() ? l : data;
                }
            }
            pump(5);
        }
        return QByteArray();
    }

    // SIGTERM, then waits; true if it exited normally with code 0.
    bool terminate(int timeoutMs) { return end(false, timeoutMs); }
    // "quit" on the control channel, then waits; true if it exited normally with code 0.
    bool quit(int timeoutMs) { return end(true, timeoutMs); }
    // Waits for the process to end on its own; returns its exit code or -1.
    int waitForExit(int timeoutMs)
    {
        if (process_.state() != QProcess::NotRunning && !process_.waitForFinished(timeoutMs))
            return -1;
        return process_.exitStatus() == QProcess::NormalExit ? process_.exitCode() : -1;
    }

protected:
    void pump(int ms)
    {
        process_.waitForReadyRead(ms);
        QCoreApplication::processEvents(QEventLoop::AllEvents, 2); // keep the serial port drained
    }

private:
    bool end(bool byQuit, int timeoutMs)
    {
        if (process_.state() != QProcess::NotRunning) {
            if (byQuit)
                process_.write("quit\n");
            else
                process_.terminate();
            if (!process_.waitForFinished(timeoutMs)) {
                process_.kill();
                process_.waitForFinished(3000);
                return false;
            }
            stderrLines();
        }
        return process_.exitStatus() == QProcess::NormalExit && process_.exitCode() == 0;
    }

    const char *envVar_;
    int startMs_;
    QProcess process_;
    QString ptyPath_;
    QByteArray partial_;
    QList<QByteArray> lines_;
    int consumed_ = 0; // stderr lines already looked at for replies
};

} // namespace testsupport

#endif
