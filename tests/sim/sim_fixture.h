// sim_fixture.h - what the spoonful-sim tests share: a simulator process with a client on
// its pty, and small helpers for poses, states and telemetry.
#ifndef SPOONFUL_TESTS_SIM_SIM_FIXTURE_H
#define SPOONFUL_TESTS_SIM_SIM_FIXTURE_H

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QtTest>
#include <array>
#include <memory>

#include "line_client.h"
#include "protocol.h"
#include "sim_process.h"

namespace simtest {

// Real-time timeouts, generous: the simulator runs at 20x.
constexpr int kReplyMs = 5000;
constexpr int kCycleMs = 20000;
constexpr int kStartMs = 15000;
constexpr int kTelemetrySimMs = 50; // $T 20
constexpr int kLinesPerSimSecond = 1000 / kTelemetrySimMs;

using Pose = std::array<int, spoonful::proto::kJoints>; // tenths

Pose jointsOf(const Item *t);
QString poseText(const Pose &p);
bool parsePoseData(const QByteArray &data, const QByteArray &slot, Pose &out); // "$P slot a1..a6"
int maxDifference(const Pose &a, const Pose &b);
// The sequence of states, each run of equal states written once.
QByteArray stateRuns(const QVector<const Item *> &t);
// Safety rule 1 as telemetry shows it: between two telemetry lines that are both Idle or
// Held, no joint may change. Returns a description of the first breach, or nothing.
QString movedWhileStill(const QVector<const Item *> &t);
QByteArray printable(const QByteArray &b); // for messages: control bytes as \xNN

class SimFixture {
public:
    // Starts spoonful-sim --pty --speed 20 with a fresh EEPROM file (unless extra names one),
    // opens a client on its pty, waits until the robot is idle and turns telemetry on.
    bool start(QString &why, const QStringList &extra = {}, qint32 baud = 9600);
    // Closes the client and stops the simulator; returns what went wrong, if anything.
    QString finish();

    bool readPose(const QByteArray &slot, Pose &out);
    Pose idleJoints(); // joints of a fresh telemetry line
    QString path(const QString &name) const { return dir_.filePath(name); }

    std::unique_ptr<SimProcess> sim;
    std::unique_ptr<LineClient> client;

private:
    QTemporaryDir dir_;
    int runs_ = 0;
};

} // namespace simtest

namespace QTest {
template <> inline char *toString(const simtest::Pose &p)
{
    return qstrdup(qPrintable(simtest::poseText(p)));
}
} // namespace QTest

// In a test function of a class with a SimFixture f_.
#define START_SIM(...)                                                                 \
    do {                                                                               \
        QString why_;                                                                  \
        QVERIFY2(f_.start(why_, ##__VA_ARGS__), qPrintable(why_));                     \
    } while (0)

#endif
