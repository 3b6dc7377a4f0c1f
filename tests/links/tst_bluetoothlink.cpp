// tst_bluetoothlink.cpp - BluetoothLink: the real Qt backend on a machine without an adapter
// (a clear NoAdapter, fast), and through a fake backend everything an HC-06 can do: connect and
// carry bytes, the ServiceNotFound fallback to service discovery, pairing and permission
// failures, a dropped link, and a new socket after every socket error.
#include <QBluetoothLocalDevice>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QtTest>

#include "bluetoothlink.h"
#include "fakebluetooth.h"

using spoonful::BluetoothBackend;
using spoonful::BluetoothLink;
using spoonful::Link;
using spoonful::RfcommService;

namespace {

const QBluetoothAddress kHc06(QStringLiteral("98:D3:31:FB:12:34"));

struct Rig {
    FakeBluetoothBackend *backend = new FakeBluetoothBackend; // owned by link
    BluetoothLink link{kHc06, QStringLiteral("HC-06"), backend};
    QSignalSpy opened{&link, &Link::opened};
    QSignalSpy failed{&link, &Link::failed};
    QSignalSpy closed{&link, &Link::closed};
    QSignalSpy received{&link, &Link::received};

    Link::Failure why(int i = 0) const { return failed.at(i).at(0).value<Link::Failure>(); }
    QString message(int i = 0) const { return failed.at(i).at(1).toString(); }
};

} // namespace

class TestBluetoothLink : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { qRegisterMetaType<spoonful::Link::Failure>(); }

    void realBackendWithoutAdapter()
    {
        if (QBluetoothLocalDevice().isValid())
            QSKIP("this machine has a Bluetooth adapter: the no-adapter case cannot be shown");
        BluetoothLink link(kHc06, QStringLiteral("HC-06"));
        QCOMPARE(link.name(), QStringLiteral("HC-06 98:D3:31:FB:12:34"));
        QSignalSpy failed(&link, &Link::failed);
        QSignalSpy opened(&link, &Link::opened);
        QElapsedTimer t;
        t.start();
        link.open();
        QCOMPARE(link.state(), Link::State::Opening);
        // At once, not after the open timeout (30 s): a third of it leaves room for a loaded
        // machine and still tells the two apart.
        const int bound = BluetoothLink::kDefaultOpenTimeoutMs / 3;
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, bound);
        qInfo("NoAdapter reported after %lld ms", t.elapsed());
        QVERIFY(t.elapsed() < bound);
        QCOMPARE(failed.at(0).at(0).value<Link::Failure>(), Link::Failure::NoAdapter);
        QVERIFY2(failed.at(0).at(1).toString().contains(
                     QLatin1String("This computer has no Bluetooth adapter (or it is switched off)")),
                 qPrintable(failed.at(0).at(1).toString()));
        QCOMPARE(link.state(), Link::State::Closed);
        QCOMPARE(opened.count(), 0);
        QCOMPARE(link.write("x"), qint64(-1));
    }

    void realBackendDiscoveryFailsFast()
    {
        if (QBluetoothLocalDevice().isValid())
            QSKIP("this machine has a Bluetooth adapter: the no-adapter case cannot be shown");
        spoonful::QtBluetoothBackend backend;
        QCOMPARE(backend.adapter(), BluetoothBackend::Adapter::Missing);
        QCOMPARE(backend.pairing(kHc06), BluetoothBackend::Pairing::Unknown);
        QSignalSpy found(&backend, &BluetoothBackend::servicesDiscovered);
        QSignalSpy failed(&backend, &BluetoothBackend::discoveryFailed);
        QElapsedTimer t;
        t.start();
        backend.discoverServices(kHc06);
        QTRY_COMPARE_WITH_TIMEOUT(failed.count() + found.count(), 1, 5000);
        qInfo("discovery without adapter answered after %lld ms: %s", t.elapsed(),
              failed.isEmpty() ? "(found)" : qPrintable(failed.at(0).at(0).toString()));
        QCOMPARE(failed.count(), 1);
    }

    void connectsAndCarriesBytes()
    {
        Rig r;
        r.link.open();
        QCOMPARE(r.backend->socketsCreated(), 0); // nothing happens inside open()
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 1, 5000);
        FakeRfcommSocket *s = r.backend->lastSocket();
        QCOMPARE(s->connects.size(), 1);
        QCOMPARE(s->connects.at(0).address, kHc06);
        QCOMPARE(s->connects.at(0).uuid,
                 QBluetoothUuid(QStringLiteral("00001101-0000-1000-8000-00805F9B34FB")));
        QCOMPARE(r.backend->pairingAsked, kHc06);
        QCOMPARE(r.link.state(), Link::State::Opening);
        QCOMPARE(r.link.write("x"), qint64(-1));

        s->accept();
        QCOMPARE(r.opened.count(), 1);
        QCOMPARE(r.link.state(), Link::State::Open);
        QCOMPARE(r.link.write("$V\n"), qint64(3));
        QCOMPARE(s->written, QByteArray("$V\n"));
        s->send("$V spoonful proto=1\nok\n");
        QCOMPARE(r.received.count(), 1);
        QCOMPARE(r.received.at(0).at(0).toByteArray(), QByteArray("$V spoonful proto=1\nok\n"));

        // The user's close: closed(), no failure; a clean socket is kept for the next open.
        r.link.close();
        QCOMPARE(r.closed.count(), 1);
        QCOMPARE(r.failed.count(), 0);
        QCOMPARE(s->disconnects, 1);
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(s->connects.size(), 2, 5000);
        QCOMPARE(r.backend->socketsCreated(), 1);
        s->accept();
        QCOMPARE(r.opened.count(), 2);
    }

    void serviceNotFoundFallsBackToDiscovery()
    {
        Rig r;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 1, 5000);
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::ServiceNotFoundError,
                                        QStringLiteral("Service cannot be found"));
        QCOMPARE(r.failed.count(), 0);
        QCOMPARE(r.link.state(), Link::State::Opening);
        QCOMPARE(r.backend->discoveries, QList<QBluetoothAddress>{kHc06});

        // The HC-06 answers with its records; the serial one is on channel 1.
        QList<RfcommService> found;
        found.append({QStringLiteral("OBEX Object Push"), 9, false});
        found.append({QStringLiteral("Dev B"), 1, true});
        r.backend->answerDiscovery(found);
        QCOMPARE(r.backend->socketsCreated(), 2); // the refused socket is not reused
        FakeRfcommSocket *s = r.backend->lastSocket();
        QCOMPARE(s->connects.size(), 1);
        QCOMPARE(s->connects.at(0).channel, 1);
        QCOMPARE(s->connects.at(0).address, kHc06);
        QCOMPARE(r.link.discoveredChannel(), 1);
        s->accept();
        QCOMPARE(r.opened.count(), 1);
        QCOMPARE(r.failed.count(), 0);
        r.link.write("ok");
        QCOMPARE(s->written, QByteArray("ok"));
        // The first socket is gone (deleted later, not reused).
        QTRY_VERIFY_WITH_TIMEOUT(r.backend->sockets.at(0).isNull(), 5000);
    }

    void discoveryByNameWhenTheUuidIsMissing()
    {
        Rig r;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 1, 5000);
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::ServiceNotFoundError,
                                        QStringLiteral("Service cannot be found"));
        r.backend->answerDiscovery({{QStringLiteral("SPP slave"), 3, false}});
        QCOMPARE(r.backend->lastSocket()->connects.at(0).channel, 3);
    }

    void discoveryFindsNothingThenChannelOne()
    {
        // No serial record: the HC-06's own channel 1 is the last resort, and it answers.
        Rig r;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 1, 5000);
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::ServiceNotFoundError,
                                        QStringLiteral("Service cannot be found"));
        r.backend->answerDiscovery({{QStringLiteral("Headset"), 2, false}});
        QCOMPARE(r.failed.count(), 0);
        QCOMPARE(r.backend->socketsCreated(), 2);
        FakeRfcommSocket *s = r.backend->lastSocket();
        QCOMPARE(s->connects.size(), 1);
        QCOMPARE(s->connects.at(0).channel, int(BluetoothLink::kHc06Channel));
        s->accept();
        QCOMPARE(r.opened.count(), 1);
        QCOMPARE(r.failed.count(), 0);
    }

    void discoveryFindsNothingAndChannelOneIsSilent()
    {
        Rig r;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 1, 5000);
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::ServiceNotFoundError,
                                        QStringLiteral("Service cannot be found"));
        r.backend->answerDiscovery({{QStringLiteral("Headset"), 2, false}});
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::HostNotFoundError,
                                        QStringLiteral("Host is down"));
        QCOMPARE(r.failed.count(), 1);
        QCOMPARE(r.why(), Link::Failure::ServiceNotFound);
        QVERIFY(r.message().contains(QLatin1String("no serial port service")));
        QVERIFY(r.message().contains(QLatin1String("Channel 1")));
        QVERIFY(r.message().contains(kHc06.toString()));
        QCOMPARE(r.link.state(), Link::State::Closed);

        // The next open tries the UUID again (with a new socket), and may fall back again: a
        // failed discovery (no sdpscanner helper, say) goes to channel 1 as well.
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 3, 5000);
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::ServiceNotFoundError,
                                        QStringLiteral("Service cannot be found"));
        QCOMPARE(r.backend->discoveries.size(), 2);
        r.backend->failDiscovery(QStringLiteral("sdpscanner not found"));
        QCOMPARE(r.backend->socketsCreated(), 4);
        QCOMPARE(r.backend->lastSocket()->connects.at(0).channel, 1);
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::ServiceNotFoundError,
                                        QStringLiteral("Service cannot be found"));
        QCOMPARE(r.failed.count(), 2);
        QCOMPARE(r.why(1), Link::Failure::ServiceNotFound);
        QVERIFY(r.message(1).contains(QLatin1String("sdpscanner not found")));
    }

    void discoveredChannelRefusedToo()
    {
        // One fallback per open: a channel that also reports ServiceNotFound ends the attempt.
        Rig r;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 1, 5000);
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::ServiceNotFoundError,
                                        QStringLiteral("Service cannot be found"));
        r.backend->answerDiscovery({{QStringLiteral("Dev B"), 1, true}});
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::ServiceNotFoundError,
                                        QStringLiteral("Service cannot be found"));
        QCOMPARE(r.failed.count(), 1);
        QCOMPARE(r.why(), Link::Failure::ServiceNotFound);
        QCOMPARE(r.backend->discoveries.size(), 1);
    }

    void socketRecreatedAfterError()
    {
        Rig r;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 1, 5000);
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::HostNotFoundError,
                                        QStringLiteral("Host is down"));
        QCOMPARE(r.failed.count(), 1);
        QCOMPARE(r.why(), Link::Failure::NotFound);
        QVERIFY(r.message().contains(QLatin1String("one connection at a time")));
        QTRY_VERIFY_WITH_TIMEOUT(r.backend->sockets.at(0).isNull(), 5000);

        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 2, 5000);
        QPointer<FakeRfcommSocket> s = r.backend->lastSocket();
        QCOMPARE(s->connects.size(), 1);
        s->accept();
        QCOMPARE(r.opened.count(), 1);

        // A link that drops is Lost; the socket is replaced again for the next open.
        s->hangUp();
        // Bytes from the dropped socket (still there until the event loop runs) reach nobody.
        QVERIFY(s);
        s->send("stale");
        QCOMPARE(r.received.count(), 0);
        QCOMPARE(r.failed.count(), 2);
        QCOMPARE(r.why(1), Link::Failure::Lost);
        QVERIFY(r.message(1).contains(QLatin1String("lost")));
        QCOMPARE(r.link.state(), Link::State::Closed);
        QCOMPARE(r.closed.count(), 0);
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 3, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(s.isNull(), 5000);
    }

    void unpairedIsNotPaired()
    {
        Rig r;
        r.backend->pairingState = BluetoothBackend::Pairing::Unpaired;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.failed.count(), 1, 5000);
        QCOMPARE(r.why(), Link::Failure::NotPaired);
        QVERIFY2(r.message().startsWith(QLatin1String("Pair the HC-06 first (PIN 1234 by default)")),
                 qPrintable(r.message()));
        QCOMPARE(r.backend->socketsCreated(), 0);

        // An adapter that cannot tell does not stop the attempt.
        r.backend->pairingState = BluetoothBackend::Pairing::Unknown;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 1, 5000);
    }

    void adapterMissingOrOff()
    {
        Rig r;
        r.backend->adapterState = BluetoothBackend::Adapter::Missing;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.failed.count(), 1, 5000);
        QCOMPARE(r.why(), Link::Failure::NoAdapter);
        r.backend->adapterState = BluetoothBackend::Adapter::PoweredOff;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.failed.count(), 2, 5000);
        QCOMPARE(r.why(1), Link::Failure::NoAdapter);
        QVERIFY(r.message(1).contains(QLatin1String("switched off")));
        QCOMPARE(r.backend->socketsCreated(), 0);
        // Plugged in meanwhile: the next open sees it.
        r.backend->adapterState = BluetoothBackend::Adapter::Ready;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 1, 5000);
    }

    void permissionErrors()
    {
        Rig r;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 1, 5000);
        // BlueZ says it in words only.
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::UnknownSocketError,
                                        QStringLiteral("org.bluez.Error.NotPermitted"));
        QCOMPARE(r.why(), Link::Failure::PermissionDenied);
        QVERIFY(r.message().contains(QLatin1String("NotPermitted")));
        QVERIFY(r.message().contains(QLatin1String("bluetooth group")));

        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 2, 5000);
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::MissingPermissionsError,
                                        QStringLiteral("Missing permissions"));
        QCOMPARE(r.why(1), Link::Failure::PermissionDenied);

        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 3, 5000);
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::UnknownSocketError,
                                        QStringLiteral("org.bluez.Error.AuthenticationFailed"));
        QCOMPARE(r.why(2), Link::Failure::NotPaired);

        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 4, 5000);
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::NetworkError,
                                        QStringLiteral("Connection reset"));
        QCOMPARE(r.why(3), Link::Failure::Other);
        QVERIFY(r.message(3).contains(QLatin1String("Connection reset")));
        QCOMPARE(r.opened.count(), 0);
    }

    void closeWhileDiscoveringAndTimeout()
    {
        Rig r;
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 1, 5000);
        r.backend->lastSocket()->refuse(QBluetoothSocket::SocketError::ServiceNotFoundError,
                                        QStringLiteral("Service cannot be found"));
        r.link.close();
        QCOMPARE(r.closed.count(), 1);
        QVERIFY(r.backend->discoveryStops >= 1);
        // A late answer changes nothing.
        r.backend->answerDiscovery({{QStringLiteral("Dev B"), 1, true}});
        QCOMPARE(r.backend->socketsCreated(), 1);
        QCOMPARE(r.failed.count(), 0);
        QCOMPARE(r.link.state(), Link::State::Closed);

        // A device that never answers: NotFound after the open timeout.
        r.link.setOpenTimeout(100);
        r.link.open();
        QTRY_COMPARE_WITH_TIMEOUT(r.backend->socketsCreated(), 2, 5000);
        // Its socket is dropped: a late "connected" from it means nothing. (Tried from inside
        // failed(), while the dropped socket still exists.)
        QPointer<FakeRfcommSocket> late = r.backend->lastSocket();
        bool triedLate = false;
        connect(&r.link, &Link::failed, this, [&] {
            if (late) {
                late->accept();
                triedLate = true;
            }
        });
        QTRY_COMPARE_WITH_TIMEOUT(r.failed.count(), 1, 5000);
        QCOMPARE(r.why(), Link::Failure::NotFound);
        QVERIFY(r.message().contains(QLatin1String("No answer")));
        QVERIFY(triedLate);
        QCOMPARE(r.opened.count(), 0);
        QCOMPARE(r.link.state(), Link::State::Closed);
    }

    void invalidAddress()
    {
        auto *backend = new FakeBluetoothBackend;
        BluetoothLink link(QBluetoothAddress(), QString(), backend);
        QSignalSpy failed(&link, &Link::failed);
        link.open();
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 5000);
        QCOMPARE(failed.at(0).at(0).value<Link::Failure>(), Link::Failure::NotFound);
        QCOMPARE(backend->socketsCreated(), 0);
    }
};

QTEST_GUILESS_MAIN(TestBluetoothLink)
#include "tst_bluetoothlink.moc"
