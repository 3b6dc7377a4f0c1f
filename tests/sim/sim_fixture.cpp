// sim_fixture.cpp - see sim_fixture.h.
#include "sim_fixture.h"

#include <QElapsedTimer>

namespace simtest {

namespace proto = spoonful::proto;

Pose jointsOf(const Item *t)
{
    Pose p{};
    for (int j = 0; j < proto::kJoints; ++j)
        p[j] = t->t.joints[j];
    return p;
}

QString poseText(const Pose &p)
{
    QStringList parts;
    for (int v : p)
        parts << QString::number(v / 10.0, 'f', 1);
    return parts.join(' ');
}

bool parsePoseData(const QByteArray &data, const QByteArray &slot, Pose &out)
{
    const QList<QByteArray> w = data.split(' ');
    if (w.size() != 2 + proto::kJoints || w[0] != "$P" || w[1] != slot)
        return false;
    for (int j = 0; j < proto::kJoints; ++j) {
        bool ok = false;
        const double v = w[2 + j].toDouble(&ok);
        if (!ok)
            return false;
        out[j] = qRound(v * 10);
    }
    return true;
}

int maxDifference(const Pose &a, const Pose &b)
{
    int d = 0;
    for (int j = 0; j < proto::kJoints; ++j)
        d = std::max(d, std::abs(a[j] - b[j]));
    return d;
}

QByteArray stateRuns(const QVector<const Item *> &t)
{
    QByteArray s;
    for (const Item *i : t)
        if (s.isEmpty() || s.back() != i->state())
            s.append(i->state());
    return s;
}

QString movedWhileStill(const QVector<const Item *> &t)
{
    for (int i = 1; i < t.size(); ++i) {
        const bool still = QByteArray("IH").contains(t[i - 1]->state()) &&
                           QByteArray("IH").contains(t[i]->state());
        if (still && jointsOf(t[i - 1]) != jointsOf(t[i]))
            return QString("joints moved while %1->%2: %3 -> %4")
                .arg(t[i - 1]->state()).arg(t[i]->state())
                .arg(poseText(jointsOf(t[i - 1])), poseText(jointsOf(t[i])));
    }
    return QString();
}

QByteArray printable(const QByteArray &b)
{
    QByteArray out;
    for (char c : b) {
        const uint8_t u = static_cast<uint8_t>(c);
        if (u >= 0x20 && u < 0x7F)
            out += c;
        else
            out += "\\x" + QByteArray::number(u, 16).rightJustified(2, '0');
    }
    return out.size() > 40 ? out.left(37) + "..." : out;
}

bool SimFixture::start(QString &why, const QStringList &extra, qint32 baud)
{
    QStringList args{"--pty", "--speed", "20"};
    if (!extra.contains("--eeprom"))
        args << "--eeprom" << dir_.filePath(QString("eeprom-%1.bin").arg(++runs_));
    args << extra;
    client.reset();
    sim.reset(new SimProcess);
    if (!sim->start(args, &why))
        return false;
    client.reset(new LineClient);
    if (!client->open(sim->ptyPath(), baud, &why)) {
        why = "cannot open " + sim->ptyPath() + ": " + why;
        return false;
    }
    // The soft start (state B) takes a few simulated seconds; $S answers throughout.
    QElapsedTimer timer;
    timer.start();
    bool idle = false;
    while (!idle && timer.elapsed() < kStartMs) {
        const Reply r = client->command("$S", 1000);
        idle = r.ok && r.data.startsWith("$S state=I ");
        if (!idle)
            client->pump(20);
    }
    if (!idle) {
        why = "the robot did not become idle";
        return false;
    }
    const int mark = client->size();
    const Reply t = client->command("$T 20");
    if (!t.ok || !client->waitForTelemetry(mark, 2, kReplyMs)) {
        why = "no telemetry after $T 20: " + t.text();
        return false;
    }
    return true;
}

QString SimFixture::finish()
{
    QString problems;
    if (client) {
        const QStringList v = client->violations();
        client->close();
        client.reset();
        if (!v.isEmpty())
            problems += "protocol violations:\n" + v.join('\n') + "\n";
    }
    if (sim) {
        const bool clean = sim->terminate();
        sim.reset();
        if (!clean)
            problems += "spoonful-sim did not exit cleanly on SIGTERM\n";
    }
    return problems;
}

bool SimFixture::readPose(const QByteArray &slot, Pose &out)
{
    const Reply r = client->command("$P " + slot);
    return r.ok && parsePoseData(r.data, slot, out);
}

Pose SimFixture::idleJoints()
{
    client->waitForTelemetry(client->size(), 2, kReplyMs);
    const Item *t = client->lastTelemetry();
    return t ? jointsOf(t) : Pose{};
}

} // namespace simtest
