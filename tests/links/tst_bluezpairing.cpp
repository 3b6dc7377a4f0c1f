// tst_bluezpairing - the console's own BlueZ pairing agent against a mock BlueZ.
//
// MockBluez (tests/support) runs python-dbusmock's BlueZ on a private D-Bus daemon, with a
// Device1.Pair that does what BlueZ does for a legacy (PIN) module such as the HC-06: it calls
// back the agent the pairing client registered, asks for the PIN, and pairs only if the PIN is
// the module's. So every
// D-Bus call the console makes (GetManagedObjects, RegisterAgent, Pair, Trusted, Unregister)
// and every answer its agent gives goes over a real bus.
#include <QtTest>

#include "bluezpairing.h"
#include "mockbluez.h"

using namespace spoonful;

namespace {
const QString kAddress = MockBluez::kAddress;
} // namespace

class TestBluezPairing : public QObject {
    Q_OBJECT

    MockBluez bluez_;
    QDBusConnection bus_{QString()};

    void addRobot(const QString &pin, bool powered = true)
    {
        QVERIFY(bluez_.addRobot(pin, bus_.baseService(), powered));
    }
    // Pairs and waits for the one finished(); returns its message, ok in *ok.
    QString pairAndWait(BluezPairing &p, const QString &pin, bool *ok)
    {
        QSignalSpy done(&p, &BluezPairing::finished);
        if (!p.pair(kAddress, pin))
            return QStringLiteral("pair() refused");
        if (!done.wait(20000) && done.isEmpty())
            return QStringLiteral("no finished()");
        QTest::qWait(50);
        if (done.count() != 1)
            return QStringLiteral("finished() %1 times").arg(done.count());
        *ok = done.at(0).at(0).toBool();
        return done.at(0).at(1).toString();
    }

private slots:
    void initTestCase()
    {
        const QString missing = bluez_.startDaemon();
        QVERIFY2(missing.isEmpty(), qPrintable(missing));
        bus_ = QDBusConnection::connectToBus(bluez_.address(), QStringLiteral("spoonful-pairing-test"));
        QVERIFY2(bus_.isConnected(), qPrintable(bus_.lastError().message()));
        bluez_.useBus(bus_);
    }
    void init() { QVERIFY(bluez_.start()); }
    void cleanup() { bluez_.stop(); }
    void cleanupTestCase()
    {
        QDBusConnection::disconnectFromBus(QStringLiteral("spoonful-pairing-test"));
        bluez_.stopDaemon();
    }

    void pairsWithTheFactoryPinAndTrusts()
    {
        addRobot(QStringLiteral("1234"));
        BluezPairing p(bus_);
        bool ok = false;
        const QString message = pairAndWait(p, QString(), &ok);
        QVERIFY2(ok, qPrintable(message));
        QCOMPARE(p.pinRequests(), 1);
        QVERIFY(bluez_.deviceFlag("Paired"));
        QVERIFY(bluez_.deviceFlag("Trusted")); // reconnects later without questions
        // The agent was there for this pairing only, and it refused the stranger.
        const QStringList calls = bluez_.agentCalls();
        QVERIFY2(calls.contains("RegisterAgent") && calls.contains("UnregisterAgent"),
                 qPrintable(calls.join(',')));
        QVERIFY(calls.indexOf("RegisterAgent") < calls.indexOf("UnregisterAgent"));
        QCOMPARE(bluez_.stranger(), QStringLiteral("org.bluez.Error.Rejected"));
        QVERIFY(!bus_.objectRegisteredAt(QString::fromLatin1(BluezPairing::kAgentPath)));
    }
    void theTypedPinIsGiven()
    {
        addRobot(QStringLiteral("8642"));
        BluezPairing p(bus_);
        bool ok = false;
        const QString message = pairAndWait(p, QStringLiteral("8642"), &ok);
        QVERIFY2(ok, qPrintable(message));
        QVERIFY(bluez_.deviceFlag("Paired"));
    }
    void aWrongPinIsNamedWithTheFix()
    {
        addRobot(QStringLiteral("8642"));
        BluezPairing p(bus_);
        bool ok = true;
        const QString message = pairAndWait(p, QString(), &ok);
        QVERIFY(!ok);
        QVERIFY2(message.contains("refused the PIN 1234") && message.contains("factory PIN"),
                 qPrintable(message));
        QVERIFY(!bluez_.deviceFlag("Paired"));
        QVERIFY(bluez_.agentCalls().contains("UnregisterAgent"));
        // And a second try with the right PIN works on the same object.
        const QString again = pairAndWait(p, QStringLiteral("8642"), &ok);
        QVERIFY2(ok, qPrintable(again));
    }
    void alreadyPairedIsTrustedOnly()
    {
        addRobot(QStringLiteral("1234"));
        QVERIFY(bluez_.markPaired());
        BluezPairing p(bus_);
        bool ok = false;
        const QString message = pairAndWait(p, QString(), &ok);
        QVERIFY2(ok, qPrintable(message));
        QCOMPARE(p.pinRequests(), 0);
        QVERIFY(bluez_.deviceFlag("Trusted"));
        QVERIFY(!bluez_.agentCalls().contains("RegisterAgent"));
    }
    void failuresNameTheFix()
    {
        BluezPairing p(bus_);
        bool ok = true;
        // No adapter at all.
        QString message = pairAndWait(p, QString(), &ok);
        QVERIFY(!ok);
        QVERIFY2(message.contains("no Bluetooth adapter") && message.contains("rfkill"), qPrintable(message));
        // An adapter, switched off.
        addRobot(QStringLiteral("1234"), false);
        message = pairAndWait(p, QString(), &ok);
        QVERIFY(!ok);
        QVERIFY2(message.contains("switched off"), qPrintable(message));
        // On, but the robot was never found.
        QVERIFY(bluez_.setPowered(true));
        QSignalSpy done(&p, &BluezPairing::finished);
        QVERIFY(p.pair(QStringLiteral("00:11:22:33:44:55")));
        QVERIFY(done.wait(20000));
        QVERIFY(!done.at(0).at(0).toBool());
        QVERIFY2(done.at(0).at(1).toString().contains("not in range"), qPrintable(done.at(0).at(1).toString()));
        // BlueZ is not running.
        bluez_.stop();
        message = pairAndWait(p, QString(), &ok);
        QVERIFY(!ok);
        QVERIFY2(message.contains("BlueZ") && message.contains("systemctl start bluetooth"), qPrintable(message));
        QVERIFY(bluez_.start()); // for cleanup()
    }
    void badPinsAndASecondPairingAreRefused()
    {
        BluezPairing p(bus_);
        QVERIFY(!p.pair(kAddress, QStringLiteral("12345678901234567"))); // 17 characters
        QVERIFY(!p.pair(kAddress, QStringLiteral("12 34")));
        QVERIFY(!p.pair(kAddress, QString::fromUtf8("12\xc3\xa9")));
        QVERIFY(!p.busy());
        addRobot(QStringLiteral("1234"));
        QSignalSpy done(&p, &BluezPairing::finished);
        QVERIFY(p.pair(kAddress));
        QVERIFY(p.busy());
        QVERIFY(!p.pair(kAddress)); // one at a time
        QVERIFY(done.wait(20000));
        QCOMPARE(done.count(), 1);
        QVERIFY(done.at(0).at(0).toBool());
    }
};

QTEST_GUILESS_MAIN(TestBluezPairing)
#include "tst_bluezpairing.moc"
