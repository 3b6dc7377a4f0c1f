// fakebluetooth.h - a Bluetooth backend for tests: the test decides what the adapter says,
// whether the device is paired, what each socket does and what service discovery finds, and
// sees every call BluetoothLink makes (sockets created, connects, bytes written).
#ifndef SPOONFUL_TESTS_LINKS_FAKEBLUETOOTH_H
#define SPOONFUL_TESTS_LINKS_FAKEBLUETOOTH_H

#include <QList>
#include <QPointer>

#include "bluetoothbackend.h"

class FakeRfcommSocket : public spoonful::RfcommSocket {
    Q_OBJECT
public:
    struct Connect {
        QBluetoothAddress address;
        QBluetoothUuid uuid; // connectToService
        int channel = -1;    // connectToChannel
    };

    explicit FakeRfcommSocket(QObject *parent) : RfcommSocket(parent) {}

    void connectToService(const QBluetoothAddress &address, const QBluetoothUuid &uuid) override
    {
        connects.append({address, uuid, -1});
    }
    void connectToChannel(const QBluetoothAddress &address, quint16 channel) override
    {
        connects.append({address, QBluetoothUuid(), int(channel)});
    }
    void disconnectFromService() override
    {
        ++disconnects;
        if (up) {
            up = false;
            emit disconnected();
        }
    }
    qint64 write(const QByteArray &bytes) override
    {
        written += bytes;
        return bytes.size();
    }
    QByteArray readAll() override
    {
        QByteArray out = inbox;
        inbox.clear();
        return out;
    }

    // What the remote side does.
    void accept()
    {
        up = true;
        emit connected();
    }
    void refuse(QBluetoothSocket::SocketError error, const QString &text)
    {
        up = false;
        emit errorOccurred(error, text);
    }
    void send(const QByteArray &bytes)
    {
        inbox += bytes;
        emit readyRead();
    }
    void hangUp()
    {
        up = false;
        emit errorOccurred(QBluetoothSocket::SocketError::RemoteHostClosedError,
                           QStringLiteral("Remote host closed connection"));
        emit disconnected();
    }

    QList<Connect> connects;
    QByteArray written;
    QByteArray inbox;
    int disconnects = 0;
    bool up = false;
};

class FakeBluetoothBackend : public spoonful::BluetoothBackend {
    Q_OBJECT
public:
    Adapter adapterState = Adapter::Ready;
    Pairing pairingState = Pairing::Paired;

    Adapter adapter() override
    {
        ++adapterQueries;
        return adapterState;
    }
    Pairing pairing(const QBluetoothAddress &address) override
    {
        pairingAsked = address;
        return pairingState;
    }
    spoonful::RfcommSocket *createSocket(QObject *parent) override
    {
        auto *socket = new FakeRfcommSocket(parent);
        sockets.append(socket);
        return socket;
    }
    void discoverServices(const QBluetoothAddress &address) override
    {
        discoveries.append(address);
    }
    void stopDiscovery() override { ++discoveryStops; }

    // What service discovery finds.
    void answerDiscovery(const QList<spoonful::RfcommService> &found) { emit servicesDiscovered(found); }
    void failDiscovery(const QString &text) { emit discoveryFailed(text); }

    FakeRfcommSocket *lastSocket() const { return sockets.isEmpty() ? nullptr : sockets.last().data(); }
    int socketsCreated() const { return int(sockets.size()); }

    QList<QPointer<FakeRfcommSocket>> sockets;
    QList<QBluetoothAddress> discoveries;
    QBluetoothAddress pairingAsked;
    int adapterQueries = 0;
    int discoveryStops = 0;
};

#endif
