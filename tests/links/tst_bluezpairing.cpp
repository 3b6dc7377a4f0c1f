// tst_bluezpairing - the console's own BlueZ pairing agent against a mock BlueZ.
//
// A private D-Bus daemon (dbus-daemon --session, so nothing touches this machine's buses) runs
// python-dbusmock's bluez5 template as org.bluez. Its Device1.Pair is replaced by what BlueZ
// does for a legacy (PIN) module such as the HC-06: it calls back the agent that the pairing
// client registered, asks for the PIN, and pairs only if the PIN is the module's. So every
// D-Bus call the console makes (GetManagedObjects, RegisterAgent, Pair, Trusted, Unregister)
// and every answer its agent gives goes over a real bus.
#include <QtTest>

#include <QDBusConnection>
#include <QDBusConnectionInterface>
#include <QDBusInterface>
#include <QDBusReply>
#include <QProcess>

#include "bluezpairing.h"

using namespace spoonful;

namespace {
const QString kAddress = QStringLiteral("98:D3:31:F5:1A:2B");
const QString kDevicePath = QStringLiteral("/org/bluez/hci0/dev_98_D3_31_F5_1A_2B");
const QString kPython = QStringLiteral("/usr/bin/python3"); // Debian's, with python3-dbusmock
} // namespace

class TestBluezPairing : public QObject {
    Q_OBJECT

    QProcess daemon_;
    QProcess mock_;
    QString address_;
    QDBusConnection bus_{QString()};

    QDBusMessage mockCall(const QString &path, const QString &iface, const QString &method,
                          const QVariantList &args = {})
    {
        auto m = QDBusMessage::createMethodCall(QStringLiteral("org.bluez"), path, iface, method);
        m.setArguments(args);
        return bus_.call(m, QDBus::Block, 5000);
    }
    bool startMock()
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("DBUS_SYSTEM_BUS_ADDRESS"), address_);
        mock_.setProcessEnvironment(env);
        mock_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        mock_.start(kPython, {QStringLiteral("-m"), QStringLiteral("dbusmock"), QStringLiteral("--system"),
                              QStringLiteral("--template"), QStringLiteral("bluez5")});
        if (!mock_.waitForStarted(10000))
            return false;
        return QTest::qWaitFor([&] {
            return bus_.interface()->isServiceRegistered(QStringLiteral("org.bluez")).value();
        }, 20000);
    }
    void stopMock()
    {
        mock_.terminate();
        if (!mock_.waitForFinished(5000))
            mock_.kill();
        mock_.waitForFinished(5000);
    }
    // The HC-06: a legacy module whose PIN is pin. Pair asks the registered agent for the PIN
    // (and, first, asks it about a stranger's device, which must be rejected).
    void addRobot(const QString &pin, bool powered = true)
    {
        const QDBusMessage a = mockCall(QStringLiteral("/"), QStringLiteral("org.bluez.Mock"),
                                        QStringLiteral("AddAdapter"),
                                        {QStringLiteral("hci0"), QStringLiteral("spoonful-test")});
        QVERIFY2(a.type() == QDBusMessage::ReplyMessage, qPrintable(a.errorMessage()));
        const QDBusMessage d = mockCall(QStringLiteral("/"), QStringLiteral("org.bluez.Mock"),
                                        QStringLiteral("AddDevice"),
                                        {QStringLiteral("hci0"), kAddress, QStringLiteral("HC-06")});
        QVERIFY2(d.type() == QDBusMessage::ReplyMessage, qPrintable(d.errorMessage()));
        const QString code = QStringLiteral(
            "import dbus\n"
            "agent = self.connection.get_object('%1', '/org/spoonful/pairing_agent')\n"
            "try:\n"
            "    agent.RequestPinCode(dbus.ObjectPath('/org/bluez/hci0/dev_11_22_33_44_55_66'),"
            " dbus_interface='org.bluez.Agent1')\n"
            "    self.stranger = 'answered'\n"
            "except dbus.exceptions.DBusException as e:\n"
            "    self.stranger = e.get_dbus_name()\n"
            "pin = agent.RequestPinCode(dbus.ObjectPath('%2'), dbus_interface='org.bluez.Agent1')\n"
            "if pin != '%3':\n"
            "    raise dbus.exceptions.DBusException('PIN', name='org.bluez.Error.AuthenticationFailed')\n"
            "self.PairDevice('hci0', '%4', 5898764)\n")
            .arg(bus_.baseService(), kDevicePath, pin, kAddress);
        const QDBusMessage m = mockCall(kDevicePath, QStringLiteral("org.freedesktop.DBus.Mock"),
                                        QStringLiteral("AddMethod"),
                                        {QStringLiteral("org.bluez.Device1"), QStringLiteral("Pair"),
                                         QString(), QString(), code});
        QVERIFY2(m.type() == QDBusMessage::ReplyMessage, qPrintable(m.errorMessage()));
        const QDBusMessage s = mockCall(kDevicePath, QStringLiteral("org.freedesktop.DBus.Mock"),
                                        QStringLiteral("AddMethod"),
                                        {QStringLiteral("org.bluez.Device1"), QStringLiteral("Stranger"),
                                         QString(), QStringLiteral("s"),
                                         QStringLiteral("ret = getattr(self, 'stranger', '')")});
        QVERIFY2(s.type() == QDBusMessage::ReplyMessage, qPrintable(s.errorMessage()));
        if (!powered)
            setPowered(false);
    }
    void setPowered(bool on)
    {
        const QDBusMessage m = mockCall(QStringLiteral("/org/bluez/hci0"),
                                        QStringLiteral("org.freedesktop.DBus.Properties"),
                                        QStringLiteral("Set"),
                                        {QStringLiteral("org.bluez.Adapter1"), QStringLiteral("Powered"),
                                         QVariant::fromValue(QDBusVariant(on))});
        QVERIFY2(m.type() == QDBusMessage::ReplyMessage, qPrintable(m.errorMessage()));
    }
    bool deviceFlag(const char *name)
    {
        const QDBusMessage m = mockCall(kDevicePath, QStringLiteral("org.freedesktop.DBus.Properties"),
                                        QStringLiteral("Get"),
                                        {QStringLiteral("org.bluez.Device1"), QString::fromLatin1(name)});
        return m.type() == QDBusMessage::ReplyMessage &&
               qvariant_cast<QDBusVariant>(m.arguments().value(0)).variant().toBool();
    }
    QStringList agentCalls()
    {
        const QDBusMessage m = mockCall(QStringLiteral("/org/bluez"),
                                        QStringLiteral("org.freedesktop.DBus.Mock"),
                                        QStringLiteral("GetCalls"));
        QStringList names;
        const QDBusArgument arg = m.arguments().value(0).value<QDBusArgument>();
        arg.beginArray();
        while (!arg.atEnd()) {
            quint64 when = 0;
            QString name;
            arg.beginStructure();
            arg >> when >> name;
            QVariant args;
            arg >> args;
            arg.endStructure();
            names << name;
        }
        arg.endArray();
        return names;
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
        QVERIFY2(QFile::exists(kPython), "Debian's python3 is needed (apt-get install python3-dbusmock)");
        QProcess probe;
        probe.start(kPython, {QStringLiteral("-c"), QStringLiteral("import dbusmock")});
        QVERIFY(probe.waitForFinished(20000));
        QVERIFY2(probe.exitCode() == 0, "python3-dbusmock is needed (apt-get install python3-dbusmock)");
        daemon_.start(QStringLiteral("dbus-daemon"),
                      {QStringLiteral("--session"), QStringLiteral("--nofork"), QStringLiteral("--print-address=1")});
        QVERIFY2(daemon_.waitForStarted(10000), "dbus-daemon is needed (apt-get install dbus-daemon)");
        QVERIFY(QTest::qWaitFor([&] { return daemon_.canReadLine(); }, 10000));
        address_ = QString::fromLatin1(daemon_.readLine()).trimmed();
        bus_ = QDBusConnection::connectToBus(address_, QStringLiteral("spoonful-pairing-test"));
        QVERIFY2(bus_.isConnected(), qPrintable(bus_.lastError().message()));
    }
    void init() { QVERIFY(startMock()); }
    void cleanup() { stopMock(); }
    void cleanupTestCase()
    {
        QDBusConnection::disconnectFromBus(QStringLiteral("spoonful-pairing-test"));
        daemon_.terminate();
        daemon_.waitForFinished(5000);
    }

    void pairsWithTheFactoryPinAndTrusts()
    {
        addRobot(QStringLiteral("1234"));
        BluezPairing p(bus_);
        bool ok = false;
        const QString message = pairAndWait(p, QString(), &ok);
        QVERIFY2(ok, qPrintable(message));
        QCOMPARE(p.pinRequests(), 1);
        QVERIFY(deviceFlag("Paired"));
        QVERIFY(deviceFlag("Trusted")); // reconnects later without questions
        // The agent was there for this pairing only, and it refused the stranger.
        const QStringList calls = agentCalls();
        QVERIFY2(calls.contains("RegisterAgent") && calls.contains("UnregisterAgent"),
                 qPrintable(calls.join(',')));
        QVERIFY(calls.indexOf("RegisterAgent") < calls.indexOf("UnregisterAgent"));
        const QDBusMessage s = mockCall(kDevicePath, QStringLiteral("org.bluez.Device1"),
                                        QStringLiteral("Stranger"));
        QCOMPARE(s.arguments().value(0).toString(), QStringLiteral("org.bluez.Error.Rejected"));
        QVERIFY(!bus_.objectRegisteredAt(QString::fromLatin1(BluezPairing::kAgentPath)));
    }
    void theTypedPinIsGiven()
    {
        addRobot(QStringLiteral("8642"));
        BluezPairing p(bus_);
        bool ok = false;
        const QString message = pairAndWait(p, QStringLiteral("8642"), &ok);
        QVERIFY2(ok, qPrintable(message));
        QVERIFY(deviceFlag("Paired"));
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
        QVERIFY(!deviceFlag("Paired"));
        QVERIFY(agentCalls().contains("UnregisterAgent"));
        // And a second try with the right PIN works on the same object.
        const QString again = pairAndWait(p, QStringLiteral("8642"), &ok);
        QVERIFY2(ok, qPrintable(again));
    }
    void alreadyPairedIsTrustedOnly()
    {
        addRobot(QStringLiteral("1234"));
        mockCall(QStringLiteral("/"), QStringLiteral("org.bluez.Mock"), QStringLiteral("PairDevice"),
                 {QStringLiteral("hci0"), kAddress, 5898764});
        BluezPairing p(bus_);
        bool ok = false;
        const QString message = pairAndWait(p, QString(), &ok);
        QVERIFY2(ok, qPrintable(message));
        QCOMPARE(p.pinRequests(), 0);
        QVERIFY(deviceFlag("Trusted"));
        QVERIFY(!agentCalls().contains("RegisterAgent"));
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
        setPowered(true);
        QSignalSpy done(&p, &BluezPairing::finished);
        QVERIFY(p.pair(QStringLiteral("00:11:22:33:44:55")));
        QVERIFY(done.wait(20000));
        QVERIFY(!done.at(0).at(0).toBool());
        QVERIFY2(done.at(0).at(1).toString().contains("not in range"), qPrintable(done.at(0).at(1).toString()));
        // BlueZ is not running.
        stopMock();
        message = pairAndWait(p, QString(), &ok);
        QVERIFY(!ok);
        QVERIFY2(message.contains("BlueZ") && message.contains("systemctl start bluetooth"), qPrintable(message));
        QVERIFY(startMock()); // for cleanup()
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
