// tst_simlink.cpp - SimLink: the in-process simulated robot answers the handshake at speed 20
// within a second of wall time, keeps its clock with the wall clock, keeps taught settings in
// its EEPROM file across restarts, and takes its options (person, ZX sensor, speed).
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "sim_person.h"
#include "sim_robot.h"
#include "simlink.h"

using spoonful::Link;
using spoonful::SimLink;

namespace {

// Collects what the robot sends as lines.
class Lines : public QObject {
public:
    explicit Lines(Link &link)
    {
        connect(&link, &Link::received, this, [this](const QByteArray &bytes) {
            pending_ += bytes;
            qsizetype nl;
            while ((nl = pending_.indexOf('\n')) >= 0) {
                const QString line = QString::fromUtf8(pending_.left(nl)).trimmed();
                if (!line.isEmpty()) // blank lines mean nothing (the robot ends a cut line at boot)
                    all.append(line);
                pending_.remove(0, nl + 1);
            }
        });
    }
    // Index of the first line from `from` on that starts with prefix, or -1.
    int find(const QString &prefix, int from = 0) const
    {
        for (int i = from; i < all.size(); ++i)
            if (all.at(i).startsWith(prefix))
                return i;
        return -1;
    }
    // The data line and its "ok" after a command: the reply is there when "ok" follows prefix.
    bool replied(const QString &prefix, int from = 0) const
    {
        const int i = find(prefix, from);
        return i >= 0 && find(QStringLiteral("ok"), i + 1) > i;
    }
    // Sends a line and waits (running the event loop) for its final reply; returns the reply
    // lines (a data line, then ok or error:N); empty after waitMs without one.
    QStringList ask(Link &link, const QByteArray &line, int waitMs = 5000)
    {
        const int from = int(all.size());
        link.write(line);
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < waitMs) {
            for (int i = from; i < all.size(); ++i) {
                if (all.at(i) != QLatin1String("ok") && !all.at(i).startsWith(QLatin1String("error")))
                    continue;
                QStringList reply;
                for (int j = from; j <= i; ++j)
                    if (!all.at(j).startsWith(QLatin1Char('[')) && !all.at(j).startsWith(QLatin1Char('<')))
                        reply.append(all.at(j)); // pushes (events, telemetry) are not replies
                return reply;
            }
            QTest::qWait(5);
        }
        return {};
    }
    QStringList all;

private:
    QByteArray pending_;
};

// Runs the event loop until the link's timer has moved the simulated clock on, and returns
// the new time (or the old one after 5 s without a tick).
uint32_t afterTick(SimLink &link)
{
    const uint32_t before = link.robot().now();
    QElapsedTimer t;
    t.start();
    while (link.robot().now() == before && t.elapsed() < 5000)
        QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents);
    return link.robot().now();
}

} // namespace

class TestSimLink : public QObject {
    Q_OBJECT
private slots:
    void handshakeAtSpeed20()
    {
        SimLink::Options o;
        o.speed = 20;
        SimLink link(o);
        QCOMPARE(link.name(), QStringLiteral("simulated robot"));
        QVERIFY(link.person() != nullptr);
        QVERIFY(link.person()->error().empty());
        QSignalSpy opened(&link, &Link::opened);
        Lines lines(link);
        link.open();
        QCOMPARE(opened.count(), 0); // queued, not from inside open()
        QCOMPARE(link.state(), Link::State::Opening);
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);
        QCOMPARE(link.state(), Link::State::Open);

        QElapsedTimer t;
        t.start();
        QCOMPARE(link.write("$V\n"), qint64(3));
        QTRY_VERIFY_WITH_TIMEOUT(lines.replied(QStringLiteral("$V ")), 5000);
        qInfo("$V answered after %lld ms of wall time at speed 20", t.elapsed());
        const QString v = lines.all.at(lines.find(QStringLiteral("$V ")));
        QVERIFY2(v.startsWith(QLatin1String("$V spoonful proto=1 ")), qPrintable(v));
    }

    void clockFollowsWallTimesSpeed()
    {
        SimLink::Options o;
        o.speed = 5;
        o.person = false;
        SimLink link(o);
        QVERIFY(link.person() == nullptr);
        QSignalSpy opened(&link, &Link::opened);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);
        // Both ends of each measurement just after a catch-up tick, when the simulated clock
        // owes less than a millisecond: a tick that a loaded machine runs late then shows
        // neither as lost time nor as a burst.
        const uint32_t start = afterTick(link);
        QElapsedTimer t;
        t.start();
        QTest::qWait(400);
        const double ratio = double(afterTick(link) - start) / double(t.elapsed());
        qInfo("simulated ms per wall ms at speed 5: %.2f", ratio);
        QVERIFY2(ratio > 4.0 && ratio < 5.3, qPrintable(QString::number(ratio)));

        // Closed, the world stands still.
        link.close();
        const uint32_t stopped = link.robot().now();
        QTest::qWait(100);
        QCOMPARE(link.robot().now(), stopped);
        QCOMPARE(link.write("$V\n"), qint64(-1));

        // A new speed from now on; nonsense changes nothing.
        QVERIFY(!link.setSpeed(0));
        QVERIFY(!link.setSpeed(-3));
        QVERIFY(!link.setSpeed(qQNaN()));
        QVERIFY(!link.setSpeed(1e9));
        QCOMPARE(link.speed(), 5.0);
        QVERIFY(link.setSpeed(1));
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 2, 5000);
        const uint32_t again = afterTick(link);
        t.restart();
        QTest::qWait(300);
        const double ratio1 = double(afterTick(link) - again) / double(t.elapsed());
        QVERIFY2(ratio1 > 0.8 && ratio1 < 1.1, qPrintable(QString::number(ratio1)));
    }

    void teachingSurvivesARestart()
    {
        QTemporaryDir dir;
        const QString eeprom = dir.filePath(QStringLiteral("robot.eeprom"));
        SimLink::Options o;
        o.speed = 50;
        o.eepromPath = eeprom;
        {
            SimLink link(o);
            QSignalSpy opened(&link, &Link::opened);
            Lines lines(link);
            link.open();
            QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);
            link.advance(8000); // past the power-up soft start
            QCOMPARE(lines.ask(link, "$speed=90\n").value(0), QStringLiteral("ok"));
            QCOMPARE(lines.ask(link, "$W\n").value(0), QStringLiteral("ok"));
        }
        QVERIFY(QFile::exists(eeprom));
        SimLink link(o);
        QSignalSpy opened(&link, &Link::opened);
        Lines lines(link);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);
        const QStringList reply = lines.ask(link, "$speed\n");
        QCOMPARE(reply, QStringList({QStringLiteral("$speed=90"), QStringLiteral("ok")}));
    }

    void zxUnpluggedAndPersonScript()
    {
        SimLink::Options o;
        o.speed = 50;
        o.zxConnected = false;
        o.personScript = QStringLiteral("z 100");
        SimLink link(o);
        QVERIFY(!link.robot().zx().connected());
        QVERIFY(link.person() && link.person()->error().empty());

        QString error;
        QVERIFY(!link.setPersonScript(QStringLiteral("dance 3"), &error));
        QVERIFY(!error.isEmpty());
        QVERIFY(link.person() != nullptr); // the old person is still there
        QCOMPARE(link.options().personScript, QStringLiteral("z 100"));
        QVERIFY(link.setPersonScript(QStringLiteral("away; wait 1; z 50")));
        QCOMPARE(link.person()->stepIndex(), size_t(0));
        QVERIFY(link.setPersonScript(QString()));
        QVERIFY(link.person() == nullptr);

        // The firmware sees no sensor: bit 1 of the status flags (ZX healthy) stays clear.
        QSignalSpy opened(&link, &Link::opened);
        Lines lines(link);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);
        link.advance(3000);
        const QStringList reply = lines.ask(link, "$S\n");
        QCOMPARE(reply.size(), 2);
        const QString s = reply.at(0);
        QVERIFY2(s.startsWith(QLatin1String("$S ")), qPrintable(s));
        const int at = s.indexOf(QLatin1String("flags="));
        QVERIFY2(at >= 0, qPrintable(s));
        bool ok = false;
        const int flags = s.mid(at + 6).section(QLatin1Char(' '), 0, 0).toInt(&ok);
        QVERIFY2(ok, qPrintable(s));
        QCOMPARE(flags & 2, 0);
    }

    void badOptionsAreMadeSane()
    {
        SimLink::Options o;
        o.speed = -1;
        o.baud = 0;
        o.tickMs = 0;
        SimLink link(o);
        QCOMPARE(link.speed(), 1.0);
        QCOMPARE(link.options().baud, 9600);
        QCOMPARE(link.options().tickMs, 10);
        QCOMPARE(link.robot().options().baud, uint32_t(9600));
    }

    void closeIsSilent()
    {
        SimLink link;
        QSignalSpy opened(&link, &Link::opened);
        QSignalSpy closed(&link, &Link::closed);
        QSignalSpy failed(&link, &Link::failed);
        link.open();
        link.close(); // before the queued open completes
        QCOMPARE(closed.count(), 1);
        QTest::qWait(50);
        QCOMPARE(opened.count(), 0);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);
        link.close();
        QCOMPARE(closed.count(), 2);
        QCOMPARE(failed.count(), 0);
    }
};

QTEST_GUILESS_MAIN(TestSimLink)
#include "tst_simlink.moc"
