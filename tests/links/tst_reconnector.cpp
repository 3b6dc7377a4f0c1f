// tst_reconnector.cpp - the reconnect policy: capped exponential back-off, reset after a good
// open, silence after the user's close; and for real: a SerialLink on a symlink whose pty goes
// away comes back once the symlink points at a new pty.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include "ptypair.h"
#include "reconnector.h"
#include "seriallink.h"

using spoonful::Link;
using spoonful::Reconnector;
using spoonful::SerialLink;

namespace {

// A link whose opens fail or succeed as the test says, and which can be "unplugged".
class FakeLink : public Link {
    Q_OBJECT
public:
    using Link::Link;

    void open() override
    {
        if (state_ != State::Closed)
            return;
        ++opens;
        openTimes.append(clock.elapsed());
        state_ = State::Opening;
        QTimer::singleShot(0, this, [this] {
            if (state_ != State::Opening)
                return;
            if (succeed) {
                state_ = State::Open;
                emit opened();
            } else {
                state_ = State::Closed;
                emit failed(Failure::NotFound, QStringLiteral("fake: nothing there"));
            }
        });
    }
    void close() override
    {
        if (state_ == State::Closed)
            return;
        state_ = State::Closed;
        emit closed();
    }
    qint64 write(const QByteArray &bytes) override
    {
        return state_ == State::Open ? bytes.size() : -1;
    }
    State state() const override { return state_; }
    QString name() const override { return QStringLiteral("fake"); }

    void lose()
    {
        state_ = State::Closed;
        emit failed(Failure::Lost, QStringLiteral("fake: unplugged"));
    }

    bool succeed = false;
    int opens = 0;
    QList<qint64> openTimes;
    QElapsedTimer clock;

private:
    State state_ = State::Closed;
};

QList<int> column(const QSignalSpy &spy, int i)
{
    QList<int> out;
    for (const QList<QVariant> &args : spy)
        out.append(args.at(i).toInt());
    return out;
}

// Points path at target, replacing what was there in one step (as udev or socat would).
bool repoint(const QString &path, const QString &target)
{
    const QString tmp = path + QStringLiteral(".new");
    QFile::remove(tmp);
    if (!QFile::link(target, tmp))
        return false;
    return ::rename(QFile::encodeName(tmp).constData(), QFile::encodeName(path).constData()) == 0;
}

} // namespace

class TestReconnector : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { qRegisterMetaType<spoonful::Link::Failure>(); }

    void defaultBackoff()
    {
        FakeLink link;
        Reconnector r(&link);
        QList<int> delays;
        for (int attempt = 1; attempt <= 8; ++attempt)
            delays.append(r.delayForAttempt(attempt));
        QCOMPARE(delays, QList<int>({500, 1000, 2000, 4000, 8000, 10000, 10000, 10000}));
        QCOMPARE(r.delayForAttempt(100000), 10000); // no overflow however long it keeps trying
        QVERIFY(!r.setDelays(0, 100));
        QVERIFY(!r.setDelays(100, 50));
        QCOMPARE(r.firstDelayMs(), 500);
        QCOMPARE(r.maxDelayMs(), 10000);
    }

    void backoffSequenceCapped()
    {
        FakeLink link;
        link.clock.start();
        Reconnector r(&link);
        QVERIFY(r.setDelays(10, 80));
        QSignalSpy retrying(&r, &Reconnector::retrying);
        r.start();
        QVERIFY(r.active());
        QTRY_VERIFY_WITH_TIMEOUT(retrying.count() >= 7, 5000);
        r.stop();
        QCOMPARE(column(retrying, 0).mid(0, 7), QList<int>({1, 2, 3, 4, 5, 6, 7}));
        QCOMPARE(column(retrying, 1).mid(0, 7), QList<int>({10, 20, 40, 80, 80, 80, 80}));
        // Each retry waited its delay: the reconnector's timer is a coarse one, which Qt may
        // fire up to 5% early, and the clock counts whole milliseconds. That still tells each
        // delay from the one before it (half as long). No upper bound: a loaded machine may
        // run any timer late.
        for (int i = 1; i < 7 && i < link.openTimes.size(); ++i) {
            const qint64 gap = link.openTimes.at(i) - link.openTimes.at(i - 1);
            const int delay = column(retrying, 1).at(i - 1);
            const qint64 least = delay - (delay + 19) / 20 - 1;
            QVERIFY2(gap >= least, qPrintable(QStringLiteral("gap %1 ms < %2 ms (delay %3 ms)")
                                                  .arg(gap).arg(least).arg(delay)));
        }
    }

    void resetAfterSuccess()
    {
        FakeLink link;
        link.clock.start();
        Reconnector r(&link);
        QVERIFY(r.setDelays(10, 80));
        QSignalSpy retrying(&r, &Reconnector::retrying);
        QSignalSpy reconnected(&r, &Reconnector::reconnected);
        QSignalSpy opened(&link, &Link::opened);
        r.start();
        QTRY_COMPARE_WITH_TIMEOUT(retrying.count(), 3, 5000);
        link.succeed = true;
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);
        QCOMPARE(reconnected.count(), 1);
        QCOMPARE(r.attempts(), 0);
        QCOMPARE(retrying.count(), 3);

        // Lost later: the back-off starts over.
        link.lose();
        QCOMPARE(retrying.count(), 4);
        QCOMPARE(retrying.last().at(0).toInt(), 1);
        QCOMPARE(retrying.last().at(1).toInt(), 10);
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 2, 5000);
        QCOMPARE(reconnected.count(), 2);
    }

    void noReconnectAfterUserClose()
    {
        FakeLink link;
        link.clock.start();
        link.succeed = true;
        Reconnector r(&link);
        QVERIFY(r.setDelays(10, 80));
        QSignalSpy retrying(&r, &Reconnector::retrying);
        QSignalSpy opened(&link, &Link::opened);
        r.start();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);

        // The user closes the link itself.
        link.close();
        QVERIFY(!r.active());
        QTest::qWait(150);
        QCOMPARE(link.opens, 1);
        QCOMPARE(retrying.count(), 0);
        // A failure reported afterwards (a stale one) does not bring it back either.
        link.lose();
        QTest::qWait(100);
        QCOMPARE(link.opens, 1);
        QCOMPARE(retrying.count(), 0);

        // stop() while a retry is pending cancels it.
        link.succeed = false;
        r.start();
        QTRY_COMPARE_WITH_TIMEOUT(retrying.count(), 1, 5000);
        QVERIFY(r.retryPending());
        const int opens = link.opens;
        r.stop();
        QVERIFY(!r.retryPending());
        QTest::qWait(150);
        QCOMPARE(link.opens, opens);
        QCOMPARE(retrying.count(), 1);
        QCOMPARE(link.state(), Link::State::Closed);

        // Someone opening the link by hand makes the reconnector keep it open again.
        link.succeed = true;
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 2, 5000);
        QVERIFY(r.active());
        link.lose();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 3, 5000);
    }

    void nullLinkIsHarmless()
    {
        Reconnector r(nullptr);
        r.start();
        r.stop();
        QVERIFY(!r.active());
    }

    void serialPtyLossAndRecreation()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("robot"));
        PtyPair first, second;
        QVERIFY2(first.open(), qPrintable(first.error()));
        QVERIFY2(second.open(), qPrintable(second.error()));
        QVERIFY(first.slavePath() != second.slavePath());
        QVERIFY(repoint(path, first.slavePath()));

        SerialLink link(path);
        Reconnector r(&link);
        QVERIFY(r.setDelays(20, 100));
        QSignalSpy opened(&link, &Link::opened);
        QSignalSpy failed(&link, &Link::failed);
        QSignalSpy retrying(&r, &Reconnector::retrying);
        QSignalSpy reconnected(&r, &Reconnector::reconnected);
        r.start();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);
        link.write("a");
        QCOMPARE(first.read(1, 5000), QByteArray("a"));

        // The cable is pulled: Lost, then retries that find nothing at the path. The path
        // goes with the pty, as a device node goes with its adapter: left pointing at the
        // freed /dev/pts/N, it would reach whatever pty another program opens next with that
        // number (tests running beside this one do).
        first.closeMaster();
        QVERIFY(repoint(path, dir.filePath(QStringLiteral("gone"))));
        QTRY_VERIFY_WITH_TIMEOUT(failed.count() >= 1, 5000);
        QCOMPARE(failed.at(0).at(0).value<Link::Failure>(), Link::Failure::Lost);
        QTRY_VERIFY_WITH_TIMEOUT(retrying.count() >= 3, 5000);
        QCOMPARE(opened.count(), 1);
        for (int i = 1; i < failed.count(); ++i)
            QCOMPARE(failed.at(i).at(0).value<Link::Failure>(), Link::Failure::NotFound);

        // The robot is back on a new pty at the same path.
        QVERIFY(repoint(path, second.slavePath()));
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 2, 5000);
        QCOMPARE(reconnected.count(), 1);
        QSignalSpy received(&link, &Link::received);
        QVERIFY(second.write("ok\n"));
        QTRY_COMPARE_WITH_TIMEOUT(received.count() > 0 ? received.at(0).at(0).toByteArray()
                                                        : QByteArray(),
                                  QByteArray("ok\n"), 5000);
        link.write("b");
        QCOMPARE(second.read(1, 5000), QByteArray("b"));

        // The user's close ends it.
        const int retries = int(retrying.count());
        r.stop();
        second.closeMaster();
        QTest::qWait(200);
        QCOMPARE(retrying.count(), retries);
        QCOMPARE(link.state(), Link::State::Closed);
    }
};

QTEST_GUILESS_MAIN(TestReconnector)
#include "tst_reconnector.moc"
