// tst_linkconfig.cpp - the one link factory (core/linkconfig.h): each kind of config builds
// its kind of link, and that link really works (the simulated robot answers, a serial port
// on a real pseudo-terminal carries bytes both ways, Bluetooth says at once that this machine
// has no adapter); a config that cannot work is refused with a sentence saying why; the
// last-robot memory goes through QSettings and back.
#include <QBluetoothLocalDevice>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "bluetoothlink.h"
#include "linkconfig.h"
#include "protocol.h"
#include "ptypair.h"
#include "seriallink.h"
#include "simlink.h"

using namespace spoonful;

class TstLinkConfig : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { qRegisterMetaType<spoonful::Link::Failure>(); }

    void simulatedBuildsASimLinkThatAnswers()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        SimLink::Options o;
        o.speed = 20.0;
        o.eepromPath = dir.filePath(QStringLiteral("robot.eeprom"));
        QString error = QStringLiteral("not cleared");
        std::unique_ptr<Link> link = makeLink(LinkConfig::simulated(o), &error);
        QVERIFY(error.isEmpty());
        auto *sim = qobject_cast<SimLink *>(link.get());
        QVERIFY(sim);
        QCOMPARE(sim->speed(), 20.0);
        QCOMPARE(sim->options().eepromPath, o.eepromPath);

        QSignalSpy opened(sim, &Link::opened);
        QByteArray got;
        connect(sim, &Link::received, this, [&got](const QByteArray &b) { got += b; });
        sim->open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
        sim->write(QByteArray(1, char(proto::kRtStatus))); // one telemetry line, at once
        QTRY_VERIFY_WITH_TIMEOUT(got.contains('\n'), 20000);
        sim->close();
    }

    void serialBuildsASerialLinkOnARealPort()
    {
        PtyPair pty;
        QVERIFY2(pty.open(), qPrintable(pty.error()));
        std::unique_ptr<Link> link = makeLink(LinkConfig::serial(pty.slavePath(), 115200));
        auto *serial = qobject_cast<SerialLink *>(link.get());
        QVERIFY(serial);
        QVERIFY2(serial->name().contains(pty.slavePath()), qPrintable(serial->name()));

        QSignalSpy opened(serial, &Link::opened);
        QByteArray got;
        connect(serial, &Link::received, this, [&got](const QByteArray &b) { got += b; });
        serial->open();
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
        QCOMPARE(serial->write("hello\n"), qint64(6));
        QCOMPARE(pty.read(6, 10000), QByteArray("hello\n"));
        QVERIFY(pty.write("ok\n"));
        QTRY_COMPARE_WITH_TIMEOUT(got, QByteArray("ok\n"), 10000);
        serial->close();
    }

    void serialWithoutThePortFailsOnOpen()
    {
        std::unique_ptr<Link> link = makeLink(LinkConfig::serial(QStringLiteral("/dev/no-such-robot")));
        QVERIFY(qobject_cast<SerialLink *>(link.get()));
        QSignalSpy failed(link.get(), &Link::failed);
        link->open();
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 10000);
        QCOMPARE(failed.at(0).at(0).value<Link::Failure>(), Link::Failure::NotFound);
        QVERIFY(!failed.at(0).at(1).toString().isEmpty());
    }

    void bluetoothBuildsABluetoothLinkThatSaysThereIsNoAdapter()
    {
        std::unique_ptr<Link> link = makeLink(LinkConfig::bluetooth(QStringLiteral(" 98:D3:31:FB:12:34 ")));
        auto *bt = qobject_cast<BluetoothLink *>(link.get());
        QVERIFY(bt);
        QCOMPARE(bt->address(), QBluetoothAddress(QStringLiteral("98:D3:31:FB:12:34")));
        QCOMPARE(bt->name(), QStringLiteral("HC-06 98:D3:31:FB:12:34")); // the default name
        QCOMPARE(makeLink(LinkConfig::bluetooth(QStringLiteral("98:D3:31:FB:12:34"),
                                                QStringLiteral("linvor")))->name(),
                 QStringLiteral("linvor 98:D3:31:FB:12:34"));
        if (QBluetoothLocalDevice().isValid())
            QSKIP("this machine has a Bluetooth adapter: the no-adapter failure cannot be shown");
        QSignalSpy failed(bt, &Link::failed);
        QSignalSpy opened(bt, &Link::opened);
        bt->open();
        // At once, not after the open timeout.
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, BluetoothLink::kDefaultOpenTimeoutMs / 3);
        QCOMPARE(failed.at(0).at(0).value<Link::Failure>(), Link::Failure::NoAdapter);
        QVERIFY2(failed.at(0).at(1).toString().contains(QLatin1String("no Bluetooth adapter")),
                 qPrintable(failed.at(0).at(1).toString()));
        QCOMPARE(opened.count(), 0);
    }

    void badConfigsAreRefusedWithAReason_data()
    {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("says");
        QTest::newRow("serial without a port") << 0 << QStringLiteral("No serial port given");
        QTest::newRow("serial at 10 baud") << 1 << QStringLiteral("10 is not a baud rate");
        QTest::newRow("bluetooth, not an address") << 2 << QStringLiteral("\"HC-06\" is not a Bluetooth address");
        QTest::newRow("bluetooth, no address") << 3 << QStringLiteral("is not a Bluetooth address");
        QTest::newRow("simulator at speed 0") << 4 << QStringLiteral("speed must be above 0");
        QTest::newRow("simulator too fast") << 5 << QStringLiteral("at most 1000");
    }

    void badConfigsAreRefusedWithAReason()
    {
        QFETCH(int, which);
        QFETCH(QString, says);
        SimLink::Options still, racing;
        still.speed = 0.0;
        racing.speed = 5000.0;
        const LinkConfig configs[] = {
            LinkConfig::serial(QStringLiteral("  ")), LinkConfig::serial(QStringLiteral("/dev/ttyACM0"), 10),
            LinkConfig::bluetooth(QStringLiteral("HC-06")), LinkConfig::bluetooth(QString()),
            LinkConfig::simulated(still), LinkConfig::simulated(racing)};
        const LinkConfig &c = configs[which];
        QVERIFY2(c.problem().contains(says), qPrintable(c.problem()));
        QString error;
        QVERIFY(!makeLink(c, &error));
        QCOMPARE(error, c.problem());
        QVERIFY(!makeLink(c)); // and without asking why
    }

    void lastRobotKeptInTheSettings()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QSettings s(dir.filePath(QStringLiteral("console.ini")), QSettings::IniFormat);
        QCOMPARE(LinkConfig::load(s), LinkConfig()); // nothing kept: the simulated robot

        const LinkConfig serial = LinkConfig::serial(QStringLiteral("/dev/rfcomm0"), 19200);
        serial.save(s);
        QCOMPARE(s.value(QStringLiteral("connect/lastKind")).toString(), QStringLiteral("serial"));
        QCOMPARE(LinkConfig::load(s), serial);

        const LinkConfig bt = LinkConfig::bluetooth(QStringLiteral("98:D3:31:FB:12:34"), QStringLiteral("HC-06"));
        bt.save(s);
        QCOMPARE(LinkConfig::load(s), bt);
        QCOMPARE(s.value(QStringLiteral("connect/baud")).toInt(), 19200); // the port's rate stays

        LinkConfig::simulated().save(s);
        QCOMPARE(LinkConfig::load(s).kind, LinkConfig::Kind::Simulated);

        // Something unusable kept (a hand-edited file): the simulated robot, not a broken link.
        s.setValue(QStringLiteral("connect/lastKind"), QStringLiteral("bluetooth"));
        s.setValue(QStringLiteral("connect/lastTarget"), QStringLiteral("not an address"));
        QCOMPARE(LinkConfig::load(s).kind, LinkConfig::Kind::Simulated);
    }
};

QTEST_GUILESS_MAIN(TstLinkConfig)
#include "tst_linkconfig.moc"
