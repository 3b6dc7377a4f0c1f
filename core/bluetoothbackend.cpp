// bluetoothbackend.cpp - the real Bluetooth backend: Qt Bluetooth (BlueZ on Linux).
#include "bluetoothbackend.h"

#include <QBluetoothLocalDevice>
#include <QBluetoothServiceInfo>

namespace spoonful {

namespace {

class QtRfcommSocket : public RfcommSocket {
public:
    explicit QtRfcommSocket(QObject *parent)
        : RfcommSocket(parent),
          socket_(new QBluetoothSocket(QBluetoothServiceInfo::RfcommProtocol, this))
    {
        connect(socket_, &QBluetoothSocket::connected, this, &RfcommSocket::connected);
        connect(socket_, &QBluetoothSocket::disconnected, this, &RfcommSocket::disconnected);
        connect(socket_, &QBluetoothSocket::readyRead, this, &RfcommSocket::readyRead);
        connect(socket_, &QBluetoothSocket::errorOccurred, this,
                [this](QBluetoothSocket::SocketError error) {
                    emit errorOccurred(error, socket_->errorString());
                });
    }

    void connectToService(const QBluetoothAddress &address, const QBluetoothUuid &uuid) override
    {
        socket_->connectToService(address, uuid);
    }
    void connectToChannel(const QBluetoothAddress &address, quint16 channel) override
    {
        socket_->connectToService(address, channel);
    }
    void disconnectFromService() override
    {
        // abort(): no lingering for unsent bytes, the user asked to go.
        socket_->abort();
    }
    qint64 write(const QByteArray &bytes) override { return socket_->write(bytes); }
    QByteArray readAll() override { return socket_->readAll(); }

private:
    QBluetoothSocket *socket_; // a child: owned by this object
};

} // namespace

QtBluetoothBackend::QtBluetoothBackend(QObject *parent) : BluetoothBackend(parent) {}

QtBluetoothBackend::~QtBluetoothBackend() = default;

BluetoothBackend::Adapter QtBluetoothBackend::adapter()
{
    // A new QBluetoothLocalDevice each time: an adapter plugged in or switched on since the last
    // look must count.
    QBluetoothLocalDevice local;
    if (!local.isValid())
        return Adapter::Missing;
    if (local.hostMode() == QBluetoothLocalDevice::HostPoweredOff)
        return Adapter::PoweredOff;
    return Adapter::Ready;
}

BluetoothBackend::Pairing QtBluetoothBackend::pairing(const QBluetoothAddress &address)
{
    QBluetoothLocalDevice local;
    if (!local.isValid() || address.isNull())
        return Pairing::Unknown;
    switch (local.pairingStatus(address)) {
    case QBluetoothLocalDevice::Unpaired:
        return Pairing::Unpaired;
    case QBluetoothLocalDevice::Paired:
    case QBluetoothLocalDevice::AuthorizedPaired:
        return Pairing::Paired;
    }
    return Pairing::Unknown;
}

RfcommSocket *QtBluetoothBackend::createSocket(QObject *parent)
{
    return new QtRfcommSocket(parent);
}

void QtBluetoothBackend::discoverServices(const QBluetoothAddress &address)
{
    stopDiscovery();
    auto *agent = new QBluetoothServiceDiscoveryAgent(this);
    agent_ = agent;
    if (!agent->setRemoteAddress(address)) {
        agent->deleteLater();
        agent_.clear();
        // Asynchronous like every other answer.
        QMetaObject::invokeMethod(this, [this] {
            emit discoveryFailed(tr("the Bluetooth adapter cannot look up that device's services"));
        }, Qt::QueuedConnection);
        return;
    }
    connect(agent, &QBluetoothServiceDiscoveryAgent::finished, this, [this, agent] {
        QList<RfcommService> found;
        const QBluetoothUuid spp(QBluetoothUuid::ServiceClassUuid::SerialPort);
        for (const QBluetoothServiceInfo &info : agent->discoveredServices()) {
            if (info.socketProtocol() != QBluetoothServiceInfo::RfcommProtocol)
                continue;
            RfcommService s;
            s.name = info.serviceName();
            s.channel = info.serverChannel();
            s.serialPort = info.serviceClassUuids().contains(spp);
            found.append(s);
        }
        agent->deleteLater();
        if (agent_ == agent)
            agent_.clear();
        emit servicesDiscovered(found);
    });
    connect(agent, &QBluetoothServiceDiscoveryAgent::errorOccurred, this, [this, agent] {
        const QString message = agent->errorString();
        agent->disconnect(this);
        agent->deleteLater();
        if (agent_ == agent)
            agent_.clear();
        emit discoveryFailed(message);
    });
    // Full discovery asks the device itself (SDP) for its records, channels included; the
    // minimal one only repeats the UUIDs BlueZ has cached.
    agent->start(QBluetoothServiceDiscoveryAgent::FullDiscovery);
}

void QtBluetoothBackend::stopDiscovery()
{
    if (!agent_)
        return;
    QBluetoothServiceDiscoveryAgent *agent = agent_;
    agent_.clear();
    agent->disconnect(this);
    agent->stop();
    agent->deleteLater();
}

} // namespace spoonful
