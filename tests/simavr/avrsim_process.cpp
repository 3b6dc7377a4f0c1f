// avrsim_process.cpp - see avrsim_process.h.
#include "avrsim_process.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

namespace avrsimtest {

namespace {
const QByteArray kNotePrefix = "avrsim: ";
bool isReply(const QByteArray &l) { return l == "ok" || l.startsWith("error: "); }
} // namespace

bool waitUntil(const std::function<bool()> &cond, int timeoutMs, AvrSimProcess *sim)
{
    QElapsedTimer timer;
    timer.start();
    while (!cond()) {
        if (timer.elapsed() > timeoutMs)
            return cond();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        if (sim)
            sim->stderrLines();
        QThread::msleep(1);
    }
    return true;
}

AvrSimProcess::AvrSimProcess() { process_.setProcessChannelMode(QProcess::SeparateChannels); }

AvrSimProcess::~AvrSimProcess()
{
    if (process_.state() != QProcess::NotRunning) {
        process_.kill();
        process_.waitForFinished(3000);
    }
}

QString AvrSimProcess::program() { return qEnvironmentVariable("SPOONFUL_AVRSIM"); }

bool AvrSimProcess::start(const QStringList &args, QString *why)
{
    if (program().isEmpty()) {
        *why = "SPOONFUL_AVRSIM is not set (run the test through ctest)";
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
    while (!process_.canReadLine() && timer.elapsed() < 10000 && process_.state() == QProcess::Running)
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

QList<QByteArray> AvrSimProcess::stderrLines()
{
    partial_ += process_.readAllStandardError();
    int nl;
    while ((nl = partial_.indexOf('\n')) >= 0) {
        lines_.append(partial_.left(nl));
        partial_.remove(0, nl + 1);
    }
    return lines_;
}

void AvrSimProcess::pump(int ms)
{
    process_.waitForReadyRead(ms);
    QCoreApplication::processEvents(QEventLoop::AllEvents, 2); // keep the serial port drained
}

QByteArray AvrSimProcess::dataThenReply(const QByteArray &command, const QByteArray &dataPrefix, int timeoutMs)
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
            if (isReply(l)) {
                ++consumed_;
                return dataPrefix.isEmpty() ? l : data;
            }
        }
        pump(5);
    }
    return QByteArray();
}

QByteArray AvrSimProcess::control(const QByteArray &command, int timeoutMs)
{
    const QByteArray r = dataThenReply(command, QByteArray(), timeoutMs);
    return r.isEmpty() ? QByteArray("(no reply)") : r;
}

Servos AvrSimProcess::servos()
{
    // "servos j=90.0,157.0,...,73.0 us=1472,... power=full duty=1.000 still=yes"
    Servos s;
    const QByteArray line = dataThenReply("servos", "servos ");
    if (line.isEmpty())
        return s;
    for (const QByteArray &word : line.split(' ')) {
        if (word.startsWith("j=")) {
            const QList<QByteArray> parts = word.mid(2).split(',');
            if (parts.size() != 6)
                return s;
            for (int i = 0; i < 6; ++i) {
                if (parts[i] == "-") {
                    s.joints[i] = -1;
                    continue;
                }
                bool ok = false;
                const double v = parts[i].toDouble(&ok);
                if (!ok)
                    return s;
                s.joints[i] = qRound(v * 10);
            }
        } else if (word.startsWith("power=")) {
            s.power = word.mid(6);
        } else if (word.startsWith("duty=")) {
            s.duty = word.mid(5).toDouble();
        } else if (word.startsWith("still=")) {
            s.still = word.mid(6) == "yes";
        } else if (word.startsWith("t=")) {
            s.t = word.mid(2).toDouble();
        } else if (word.startsWith("last-change=")) {
            s.lastChange = word.mid(12).toDouble();
        }
    }
    s.valid = true;
    return s;
}

QMap<QByteArray, QByteArray> AvrSimProcess::stats()
{
    QMap<QByteArray, QByteArray> out;
    const QByteArray line = dataThenReply("stats", "stats ");
    for (const QByteArray &word : line.split(' ')) {
        const int eq = word.indexOf('=');
        if (eq > 0)
            out.insert(word.left(eq), word.mid(eq + 1));
    }
    return out;
}

QList<QByteArray> AvrSimProcess::notes()
{
    QList<QByteArray> out;
    for (const QByteArray &l : stderrLines())
        if (l.startsWith(kNotePrefix))
            out.append(l.mid(kNotePrefix.size()));
    return out;
}

QByteArray AvrSimProcess::waitForNote(const QByteArray &prefix, int timeoutMs, int from, int *index)
{
    QByteArray found;
    waitUntil(
        [&] {
            const QList<QByteArray> n = notes();
            for (int i = from; i < n.size(); ++i) {
                if (n[i].startsWith(prefix)) {
                    found = n[i];
                    if (index)
                        *index = i;
                    return true;
                }
            }
            return false;
        },
        timeoutMs, this);
    return found;
}

bool AvrSimProcess::quit(int timeoutMs)
{
    if (process_.state() == QProcess::NotRunning)
        return process_.exitStatus() == QProcess::NormalExit && process_.exitCode() == 0;
    process_.write("quit\n");
    if (!process_.waitForFinished(timeoutMs)) {
        process_.kill();
        process_.waitForFinished(3000);
        return false;
    }
    stderrLines();
    return process_.exitStatus() == QProcess::NormalExit && process_.exitCode() == 0;
}

} // namespace avrsimtest
