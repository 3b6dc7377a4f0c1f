// sim_process.cpp - see sim_process.h.
#include "sim_process.h"

#include <QCoreApplication>
#include <QElapsedTimer>

namespace simtest {

SimProcess::SimProcess()
{
    process_.setProcessChannelMode(QProcess::SeparateChannels);
}

SimProcess::~SimProcess()
{
    if (process_.state() != QProcess::NotRunning) {
        process_.kill();
        process_.waitForFinished(2000);
    }
}

QString SimProcess::program()
{
    return qEnvironmentVariable("SPOONFUL_SIM");
}

bool SimProcess::start(const QStringList &args, QString *why)
{
    if (program().isEmpty()) {
        *why = "SPOONFUL_SIM is not set (run the test through ctest)";
        return false;
    }
    process_.setReadChannel(QProcess::StandardOutput);
    process_.start(program(), args);
    if (!process_.waitForStarted(5000)) {
        *why = "cannot start " + program() + ": " + process_.errorString();
        return false;
    }
    QElapsedTimer timer;
    timer.start();
    while (!process_.canReadLine() && timer.elapsed() < 5000 && process_.state() == QProcess::Running)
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

QList<QByteArray> SimProcess::stderrLines()
{
    stderrPartial_ += process_.readAllStandardError();
    int nl;
    while ((nl = stderrPartial_.indexOf('\n')) >= 0) {
        stderrLines_.append(stderrPartial_.left(nl));
        stderrPartial_.remove(0, nl + 1);
    }
    return stderrLines_;
}

QByteArray SimProcess::control(const QByteArray &command, int timeoutMs)
{
    auto isReply = [](const QByteArray &l) { return l == "ok" || l.startsWith("error: "); };
    process_.write(command + "\n");
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < timeoutMs) {
        const QList<QByteArray> lines = stderrLines();
        int seen = 0;
        for (const QByteArray &l : lines) {
            if (!isReply(l))
                continue;
            if (seen++ == repliesSeen_) {
                ++repliesSeen_;
                return l;
            }
        }
        process_.waitForReadyRead(5);
        QCoreApplication::processEvents(); // keep the serial port drained meanwhile
    }
    return "(no reply)";
}

bool SimProcess::terminate(int timeoutMs)
{
    if (process_.state() == QProcess::NotRunning)
        return process_.exitStatus() == QProcess::NormalExit && process_.exitCode() == 0;
    process_.terminate();
    if (!process_.waitForFinished(timeoutMs)) {
        process_.kill();
        process_.waitForFinished(2000);
        return false;
    }
    return process_.exitStatus() == QProcess::NormalExit && process_.exitCode() == 0;
}

int SimProcess::waitForExit(int timeoutMs)
{
    if (process_.state() != QProcess::NotRunning && !process_.waitForFinished(timeoutMs))
        return -1;
    return process_.exitStatus() == QProcess::NormalExit ? process_.exitCode() : -1;
}

} // namespace simtest
