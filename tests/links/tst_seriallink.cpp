// tst_seriallink.cpp - SerialLink on real pseudo-terminals: bytes both ways, refused modem
// lines, the open failures in words (no such port, permission, busy, not a tty), and a pulled
// cable (the pty's master closed) reported as Lost.
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QSerialPort>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTimer>
#include <QtTest>

#include <grp.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ptypair.h"
#include "seriallink.h"

using spoonful::Link;
using spoonful::SerialLink;

namespace {

constexpr uid_t kNobody = 65534;
const char kAsNobody[] = "--open-as-nobody";

// The child half of the permission case when the tests run as root (root ignores file modes):
// drop to nobody, then open the port and print what happened.
int openAsNobody(int argc, char **argv)
{
    if (::setgroups(0, nullptr) != 0 || ::setgid(kNobody) != 0 || ::setuid(kNobody) != 0)
        return 3;
    QCoreApplication app(argc, argv);
    SerialLink link(QString::fromLocal8Bit(argv[2]));
    QTextStream out(stdout);
    QObject::connect(&link, &Link::opened, &app, [&] {
        out << "opened\n";
        app.quit();
    });
    QObject::connect(&link, &Link::failed, &app, [&](Link::Failure why, const QString &message) {
        out << int(why) << '\n' << message << '\n';
        app.quit();
    });
    QTimer::singleShot(5000, &app, [&] {
        out << "timeout\n";
        app.quit();
    });
    link.open();
    return app.exec();
}

} // namespace

class TestSerialLink : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        qRegisterMetaType<spoonful::Link::Failure>();
    }

    void bytesBothWays()
    {
        PtyPair pty;
        QVERIFY2(pty.open(), qPrintable(pty.error()));
        SerialLink link(pty.slavePath());
        QCOMPARE(link.name(), pty.slavePath());
        QSignalSpy opened(&link, &Link::opened);
        QSignalSpy failed(&link, &Link::failed);
        QSignalSpy received(&link, &Link::received);
        link.open();
        // Asynchronous: nothing is said from inside open().
        QCOMPARE(link.state(), Link::State::Opening);
        QCOMPARE(opened.count(), 0);
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);
        QCOMPARE(failed.count(), 0);
        QCOMPARE(link.state(), Link::State::Open);

        // Robot to console.
        QVERIFY(pty.write("$V spoonful proto=1\nok\n"));
        QByteArray got;
        QTRY_VERIFY_WITH_TIMEOUT((got = joined(received)).size() >= 23, 5000);
        QCOMPARE(got, QByteArray("$V spoonful proto=1\nok\n"));

        // Console to robot, including every byte value (the real-time bytes among them).
        QByteArray all;
        for (int i = 0; i < 256; ++i)
            all.append(char(i));
        QCOMPARE(link.write("$V\n"), qint64(3));
        QCOMPARE(link.write(all), qint64(all.size()));
        QCOMPARE(pty.read(3 + 256, 5000), QByteArray("$V\n") + all);
        QCOMPARE(failed.count(), 0);
    }

    void refusedModemLinesAreNotFatal()
    {
        PtyPair pty;
        QVERIFY2(pty.open(), qPrintable(pty.error()));
        // The case is real: a pty refuses DTR.
        {
            QSerialPort probe(pty.slavePath());
            QVERIFY(probe.open(QIODevice::ReadWrite));
            QVERIFY(!probe.setDataTerminalReady(true));
            probe.close();
        }
        SerialLink link(pty.slavePath(), 115200);
        QSignalSpy opened(&link, &Link::opened);
        QSignalSpy failed(&link, &Link::failed);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);
        QCOMPARE(failed.count(), 0);
        QCOMPARE(link.baud(), 115200);
        QCOMPARE(link.write("x"), qint64(1));
        QCOMPARE(pty.read(1, 5000), QByteArray("x"));
    }

    void symlinkToPty()
    {
        PtyPair pty;
        QVERIFY2(pty.open(), qPrintable(pty.error()));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("robot"));
        QVERIFY(QFile::link(pty.slavePath(), path));
        SerialLink link(path);
        QSignalSpy opened(&link, &Link::opened);
        QSignalSpy received(&link, &Link::received);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);
        QVERIFY(pty.write("ok\n"));
        QTRY_COMPARE_WITH_TIMEOUT(joined(received), QByteArray("ok\n"), 5000);
        link.write("$S\n");
        QCOMPARE(pty.read(3, 5000), QByteArray("$S\n"));
    }

    void missingPortIsNotFound()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("ttyACM9"));
        SerialLink link(path);
        QSignalSpy failed(&link, &Link::failed);
        QSignalSpy opened(&link, &Link::opened);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
        QCOMPARE(failed.at(0).at(0).value<Link::Failure>(), Link::Failure::NotFound);
        QVERIFY(failed.at(0).at(1).toString().contains(path));
        QCOMPARE(link.state(), Link::State::Closed);
        QCOMPARE(opened.count(), 0);
        QCOMPARE(link.write("x"), qint64(-1));

        // A dangling symlink (a pty that went away) is the same case.
        const QString dangling = dir.filePath(QStringLiteral("gone"));
        QVERIFY(QFile::link(dir.filePath(QStringLiteral("nothing")), dangling));
        SerialLink second(dangling);
        QSignalSpy failed2(&second, &Link::failed);
        second.open();
        QTRY_COMPARE_WITH_TIMEOUT(failed2.count(), 1, 5000);
        QCOMPARE(failed2.at(0).at(0).value<Link::Failure>(), Link::Failure::NotFound);

        // No name at all.
        SerialLink empty(QStringLiteral("  "));
        QSignalSpy failed3(&empty, &Link::failed);
        empty.open();
        QTRY_COMPARE_WITH_TIMEOUT(failed3.count(), 1, 5000);
        QCOMPARE(failed3.at(0).at(0).value<Link::Failure>(), Link::Failure::NotFound);
    }

    void notATerminal()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("plain.txt"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("hello");
        f.close();
        SerialLink link(path);
        QSignalSpy failed(&link, &Link::failed);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
        QCOMPARE(failed.at(0).at(0).value<Link::Failure>(), Link::Failure::Other);
        QVERIFY2(failed.at(0).at(1).toString().contains(QLatin1String("not a serial port")),
                 qPrintable(failed.at(0).at(1).toString()));
    }

    void portWithoutPermission()
    {
        PtyPair pty;
        QVERIFY2(pty.open(), qPrintable(pty.error()));
        QString message;
        Link::Failure why = Link::Failure::Other;
        if (::geteuid() != 0) {
            // Our own pty, with every permission taken away.
            QVERIFY(::chmod(QFile::encodeName(pty.slavePath()).constData(), 0) == 0);
            SerialLink link(pty.slavePath());
            QSignalSpy failed(&link, &Link::failed);
            link.open();
            QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
            why = failed.at(0).at(0).value<Link::Failure>();
            message = failed.at(0).at(1).toString();
        } else {
            // Root ignores file modes: open the pty (root's, mode 0600) as nobody instead,
            // in a child process running this very program.
            QVERIFY(::chmod(QFile::encodeName(pty.slavePath()).constData(), 0600) == 0);
            QProcess child;
            child.start(QCoreApplication::applicationFilePath(),
                        {QString::fromLatin1(kAsNobody), pty.slavePath()});
            QVERIFY(child.waitForFinished(10000));
            if (child.exitCode() == 3)
                QSKIP("running as root without the right to become nobody (setuid refused): "
                      "the permission case cannot be produced here");
            QCOMPARE(child.exitCode(), 0);
            const QStringList lines = QString::fromLocal8Bit(child.readAllStandardOutput())
                                          .split(QLatin1Char('\n'));
            QVERIFY2(lines.size() >= 2, qPrintable(lines.join(QLatin1Char('|'))));
            why = Link::Failure(lines.at(0).toInt());
            message = lines.at(1);
        }
        QCOMPARE(why, Link::Failure::PermissionDenied);
        QVERIFY2(message.contains(QLatin1String("sudo usermod -aG dialout $USER")) &&
                     message.contains(QLatin1String("log in again")),
                 qPrintable(message));
    }

    void portHeldByAnotherProgramIsBusy()
    {
        PtyPair pty;
        QVERIFY2(pty.open(), qPrintable(pty.error()));
        SerialLink first(pty.slavePath());
        QSignalSpy opened(&first, &Link::opened);
        first.open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);

        SerialLink second(pty.slavePath());
        QSignalSpy failed(&second, &Link::failed);
        second.open();
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
        QCOMPARE(failed.at(0).at(0).value<Link::Failure>(), Link::Failure::Busy);
        QVERIFY2(failed.at(0).at(1).toString().contains(
                     QLatin1String("another program has the port (a serial monitor? ModemManager?)")),
                 qPrintable(failed.at(0).at(1).toString()));
        // The first one is untouched.
        QCOMPARE(first.state(), Link::State::Open);
        first.write("z");
        QCOMPARE(pty.read(1, 5000), QByteArray("z"));
    }

    void diagnosisWording()
    {
        // Cases a test machine cannot always produce, checked on the mapping itself.
        const QString p = QStringLiteral("/dev/ttyUSB0");
        auto d = SerialLink::diagnoseOpenError(p, QSerialPort::PermissionError,
                                               QStringLiteral("Permission denied"), false);
        QCOMPARE(d.why, Link::Failure::PermissionDenied);
        QVERIFY(d.message.contains(QLatin1String("dialout")));
        // Readable and writable, yet refused: EBUSY from an exclusive tty (ModemManager).
        d = SerialLink::diagnoseOpenError(p, QSerialPort::PermissionError,
                                          QStringLiteral("Device or resource busy"), true);
        QCOMPARE(d.why, Link::Failure::Busy);
        d = SerialLink::diagnoseOpenError(p, QSerialPort::PermissionError,
                                          QStringLiteral("Permission error while locking the device"),
                                          false);
        QCOMPARE(d.why, Link::Failure::Busy);
        d = SerialLink::diagnoseOpenError(p, QSerialPort::OpenError,
                                          QStringLiteral("Device is already open"), true);
        QCOMPARE(d.why, Link::Failure::Busy);
        d = SerialLink::diagnoseOpenError(p, QSerialPort::DeviceNotFoundError,
                                          QStringLiteral("No such file or directory"), false);
        QCOMPARE(d.why, Link::Failure::NotFound);
        QVERIFY(d.message.contains(p));
        d = SerialLink::diagnoseOpenError(p, QSerialPort::UnknownError,
                                          QStringLiteral("Device or resource busy"), true);
        QCOMPARE(d.why, Link::Failure::Busy);
        d = SerialLink::diagnoseOpenError(p, QSerialPort::UnknownError,
                                          QStringLiteral("Something odd"), true);
        QCOMPARE(d.why, Link::Failure::Other);
        QVERIFY(d.message.contains(QLatin1String("Something odd")));
    }

    void unplugIsLost()
    {
        PtyPair pty;
        QVERIFY2(pty.open(), qPrintable(pty.error()));
        SerialLink link(pty.slavePath());
        QSignalSpy opened(&link, &Link::opened);
        QSignalSpy failed(&link, &Link::failed);
        QSignalSpy closed(&link, &Link::closed);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);

        QElapsedTimer t;
        t.start();
        pty.closeMaster();
        // Reported by itself, without a write to notice it: the wait's bound is only there
        // to fail rather than hang, and is loose for a loaded machine.
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
        qInfo("loss reported %lld ms after the pty's master closed", t.elapsed());
        QCOMPARE(failed.at(0).at(0).value<Link::Failure>(), Link::Failure::Lost);
        QVERIFY(failed.at(0).at(1).toString().contains(pty.slavePath()));
        QCOMPARE(link.state(), Link::State::Closed);
        QCOMPARE(closed.count(), 0);
        QCOMPARE(link.write("x"), qint64(-1));
        // Exactly one report, however many read errors the dead pty raises.
        QTest::qWait(200);
        QCOMPARE(failed.count(), 1);
    }

    void closeIsSilentAndReopenWorks()
    {
        PtyPair pty;
        QVERIFY2(pty.open(), qPrintable(pty.error()));
        SerialLink link(pty.slavePath());
        QSignalSpy opened(&link, &Link::opened);
        QSignalSpy failed(&link, &Link::failed);
        QSignalSpy closed(&link, &Link::closed);
        link.open();
        link.open(); // a second open() while opening changes nothing
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 5000);
        link.close();
        QCOMPARE(closed.count(), 1);
        QCOMPARE(link.state(), Link::State::Closed);
        link.close(); // already closed: nothing more
        QCOMPARE(closed.count(), 1);

        // Closed while still opening: closed(), and the open never completes.
        link.open();
        link.close();
        QCOMPARE(closed.count(), 2);
        QTest::qWait(50);
        QCOMPARE(opened.count(), 1);
        QCOMPARE(link.state(), Link::State::Closed);

        // The same object opens the port again.
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 2, 5000);
        QSignalSpy received(&link, &Link::received);
        QVERIFY(pty.write("ok\n"));
        QTRY_COMPARE_WITH_TIMEOUT(joined(received), QByteArray("ok\n"), 5000);
        QCOMPARE(failed.count(), 0);
    }

private:
    static QByteArray joined(const QSignalSpy &spy)
    {
        QByteArray all;
        for (const QList<QVariant> &args : spy)
            all += args.at(0).toByteArray();
        return all;
    }
};

int main(int argc, char **argv)
{
    if (argc == 3 && qstrcmp(argv[1], kAsNobody) == 0)
        return openAsNobody(argc, argv);
    QCoreApplication app(argc, argv);
    TestSerialLink test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}

#include "tst_seriallink.moc"
