// harness.h - drives the firmware logic on SimRobot the way a client on the serial line does.
//
// Lines sent go through the simulated 9600-baud line; everything the robot sends is split into
// replies, events and telemetry exactly as docs/protocol.md says a client must.
#ifndef SPOONFUL_TEST_HARNESS_H
#define SPOONFUL_TEST_HARNESS_H

#include <QString>
#include <QStringList>
#include <QVector>

#include "sim_robot.h"

namespace spoonful {
namespace test {

struct Reply {
    QString data;  // the '$' data line, if any
    QString final; // "ok" or "error:N"; empty on timeout
    bool ok() const { return final == QLatin1String("ok"); }
    int error() const { return final.startsWith("error:") ? final.mid(6).toInt() : 0; }
};

struct Sample {
    uint32_t at;
    proto::Telemetry t;
};

class Harness {
public:
    explicit Harness(const sim::Options &o = sim::Options()) : sim(o) {}

    sim::SimRobot sim;
    QStringList events;        // every event line, in order, without brackets
    QVector<Sample> telemetry; // every telemetry line
    QStringList replies;       // every data and final reply line
    QStringList unknown;       // lines that fit no pattern (must stay empty)

    void run(uint32_t ms)
    {
        for (uint32_t i = 0; i < ms; ++i) {
            sim.run(1);
            take();
        }
    }
    // Runs until the robot is ready (soft start over) and clears what was seen.
    bool boot(uint32_t maxMs = 8000)
    {
        bool ok = waitEvent("ready", maxMs);
        return ok;
    }
    void send(const QByteArray &bytes) { sim.receive(reinterpret_cast<const uint8_t *>(bytes.constData()), size_t(bytes.size())); }
    Reply command(const QByteArray &line, uint32_t maxMs = 3000)
    {
        int before = replies.size();
        send(line + "\n");
        Reply r;
        for (uint32_t i = 0; i < maxMs; ++i) {
            sim.run(1);
            take();
            for (int k = before; k < replies.size(); ++k) {
                const QString &l = replies[k];
                if (l.startsWith('$'))
                    r.data = l;
                else {
                    r.final = l;
                    return r;
                }
            }
        }
        return r;
    }
    bool waitEvent(const QString &e, uint32_t maxMs)
    {
        int from = events.size();
        for (uint32_t i = 0; i < maxMs; ++i) {
            for (int k = from; k < events.size(); ++k)
                if (events[k] == e)
                    return true;
            sim.run(1);
            take();
        }
        for (int k = from; k < events.size(); ++k)
            if (events[k] == e)
                return true;
        return false;
    }
    bool waitState(proto::State s, uint32_t maxMs)
    {
        for (uint32_t i = 0; i < maxMs; ++i) {
            if (sim.robot().state() == s)
                return true;
            sim.run(1);
            take();
        }
        return sim.robot().state() == s;
    }
    std::array<int16_t, proto::kJoints> pulses() const
    {
        std::array<int16_t, proto::kJoints> p{};
        for (uint8_t j = 0; j < proto::kJoints; ++j)
            p[j] = sim.pulse(j);
        return p;
    }
    std::array<int16_t, proto::kJoints> slot(uint8_t s)
    {
        std::array<int16_t, proto::kJoints> p{};
        for (uint8_t j = 0; j < proto::kJoints; ++j)
            p[j] = sim.robot().settings().pose(s)[j];
        return p;
    }
    int finalReplies() const
    {
        int n = 0;
        for (const QString &l : replies)
            if (!l.startsWith('$'))
                ++n;
        return n;
    }

private:
    void take()
    {
        buffer_ += QByteArray::fromStdString(sim.takeSent());
        int nl;
        while ((nl = buffer_.indexOf('\n')) >= 0) {
            QByteArray line = buffer_.left(nl);
            buffer_.remove(0, nl + 1);
            proto::Telemetry t;
            if (line.isEmpty())
                continue; // blank lines mean nothing (the robot ends a cut line at boot)
            if (line.startsWith('<') && proto::decodeTelemetry(line.constData(), size_t(line.size()), t))
                telemetry.push_back({sim.now(), t});
            else if (line.startsWith('[') && line.endsWith(']'))
                events << QString::fromLatin1(line.mid(1, line.size() - 2));
            else if (line.startsWith('$') || line == "ok" || line.startsWith("error:"))
                replies << QString::fromLatin1(line);
            else
                unknown << QString::fromLatin1(line);
        }
    }
    QByteArray buffer_;
};

} // namespace test
} // namespace spoonful

#endif
