// bluetoothbackend.h - the seam between BluetoothLink and Qt Bluetooth.
//
// BluetoothLink decides what to do (check the adapter and the pairing, connect, fall back to
// service discovery, recreate the socket after an error, explain failures); the backend only
// carries it out. QtBluetoothBackend is the real one; tests drive a fake, since no machine
// running the tests has an HC-06 (nor, usually, a Bluetooth adapter).
#ifndef SPOONFUL_CORE_BLUETOOTHBACKEND_H
#define SPOONFUL_CORE_BLUETOOTHBACKEND_H

#include <QBluetoothAddress>
#include <QBluetoothServiceDiscoveryAgent>
#include <QBluetoothSocket>
#include <QBluetoothUuid>
#include <QByteArray>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QString>

namespace spoonful {

// One RFCOMM connection (Qt's QBluetoothSocket behind it).
class RfcommSocket : public QObject {
    Q_OBJECT
public:
    explicit RfcommSocket(QObject *parent = nullptr) : QObject(parent) {}

    // Connects to the service with this UUID (the stack looks up its RFCOMM channel).
    virtual void connectToService(const QBluetoothAddress &address, const QBluetoothUuid &uuid) = 0;
    // Connects straight to an RFCOMM channel, as found by service discovery.
    virtual void connectToChannel(const QBluetoothAddress &address, quint16 channel) = 0;
    virtual void disconnectFromService() = 0;
    virtual qint64 write(const QByteArray &bytes) = 0;
    virtual QByteArray readAll() = 0;

signals:
    void connected();
    void disconnected();
    void readyRead();
    // message: the stack's own words (BlueZ's "NotPermitted", "Host is down", ...)
    void errorOccurred(QBluetoothSocket::SocketError error, const QString &message);
};

// A service that service discovery found on the remote device.
struct RfcommService {
    QString name;        // "Dev B" on an HC-06, "SPP" or "Serial Port" on others
    int channel = -1;    // RFCOMM channel; -1 if it has none
    bool serialPort = false; // lists the Serial Port Profile UUID (0x1101)
};

class BluetoothBackend : public QObject {
    Q_OBJECT
public:
    enum class Adapter { Missing, PoweredOff, Ready };
    enum class Pairing { Unknown, Unpaired, Paired };

    explicit BluetoothBackend(QObject *parent = nullptr) : QObject(parent) {}

    virtual Adapter adapter() = 0;
    // Unknown when the adapter cannot tell (then the link just tries to connect).
    virtual Pairing pairing(const QBluetoothAddress &address) = 0;
    // A fresh socket, owned by parent.
    virtual RfcommSocket *createSocket(QObject *parent) = 0;
    // Looks up the services of one device; answers with servicesDiscovered or discoveryFailed.
    // A new call or stopDiscovery() cancels the previous one.
    virtual void discoverServices(const QBluetoothAddress &address) = 0;
    virtual void stopDiscovery() = 0;

signals:
    void servicesDiscovered(const QList<spoonful::RfcommService> &services);
    void discoveryFailed(const QString &message);
};

class QtBluetoothBackend : public BluetoothBackend {
    Q_OBJECT
public:
    explicit QtBluetoothBackend(QObject *parent = nullptr);
    ~QtBluetoothBackend() override;

    Adapter adapter() override;
    Pairing pairing(const QBluetoothAddress &address) override;
    RfcommSocket *createSocket(QObject *parent) override;
    void discoverServices(const QBluetoothAddress &address) override;
    void stopDiscovery() override;

private:
    QPointer<QBluetoothServiceDiscoveryAgent> agent_; // a child while a discovery runs
};

} // namespace spoonful

#endif
