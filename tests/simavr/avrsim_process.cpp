// avrsim_process.cpp - see avrsim_process.h.
#include "avrsim_process.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

namespace avrsimtest {

namespace {
const QByteArray kNotePrefix = "avrsim: ";
constexpr int kDataMs = 10000;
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

Servos AvrSimProcess::servos()
{
    // "servos j=90.0,157.0,...,73.0 us=1472,... power=full duty=1.000 still=yes"
    Servos s;
    const QByteArray line = dataThenReply("servos", "servos ", kDataMs);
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
    const QByteArray line = dataThenReply("stats", "stats ", kDataMs);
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

} // namespace avrsimtest
