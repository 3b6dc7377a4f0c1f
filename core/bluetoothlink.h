// bluetoothlink.h - a Link to an HC-06 over a Bluetooth RFCOMM socket (Serial Port Profile).
//
// open() checks first what the console can check by itself: is there an adapter, is it on, is
// the module paired (when the adapter can tell)? Then it connects to the SPP UUID; if the stack
// cannot resolve that service it falls back to service discovery on that address and connects
// to the serial-port channel it finds. Qt sockets are not reusable after some errors, so after
// any socket error the socket is dropped and the next open() makes a new one.
//
// Everything Bluetooth goes through a BluetoothBackend: the real one (Qt Bluetooth) by default,
// a fake in tests.
#ifndef SPOONFUL_CORE_BLUETOOTHLINK_H
#define SPOONFUL_CORE_BLUETOOTHLINK_H

#include <QBluetoothAddress>
#include <QPointer>
#include <QTimer>

#include "bluetoothbackend.h"
#include "link.h"

namespace spoonful {

class BluetoothLink : public Link {
    Q_OBJECT
public:
    // The Serial Port Profile's service class UUID (0x1101).
    static const QBluetoothUuid kSerialPortUuid;
    static constexpr int kDefaultOpenTimeoutMs = 30000;

    // name: what people call the module ("HC-06", "linvor", a name they gave it).
    BluetoothLink(const QBluetoothAddress &address, const QString &name, QObject *parent = nullptr);
    // The same with another backend; the link takes ownership of it (it becomes a child).
    BluetoothLink(const QBluetoothAddress &address, const QString &name,
                  BluetoothBackend *backend, QObject *parent = nullptr);
    ~BluetoothLink() override;

    void open() override;
    void close() override;
    qint64 write(const QByteArray &bytes) override;
    State state() const override { return state_; }
    QString name() const override;

    QBluetoothAddress address() const { return address_; }
    // The whole open() (connect, discovery, connect again) gives up after this long.
    void setOpenTimeout(int ms);
    // The RFCOMM channel found by the last service discovery, -1 if none ran.
    int discoveredChannel() const { return discoveredChannel_; }
    static constexpr quint16 kHc06Channel = 1; // where the HC-06 serves its serial port

private:
    void start(quint64 generation);
    void connectSocket(bool toChannel, quint16 channel);
    void onConnected();
    void onDisconnected();
    void onReadyRead();
    void onSocketError(QBluetoothSocket::SocketError error, const QString &text);
    void onServicesDiscovered(const QList<RfcommService> &services);
    void onDiscoveryFailed(const QString &text);
    void tryChannelOne(const QString &why);
    void onTimeout();
    void dropSocket();
    void fail(Failure why, const QString &message);
    QString who() const;

    QBluetoothAddress address_;
    QString deviceName_;
    BluetoothBackend *backend_;      // a child: owned by this object
    QPointer<RfcommSocket> socket_;  // a child while usable; dropped after an error
    QTimer openTimer_;
    State state_ = State::Closed;
    quint64 generation_ = 0;         // bumped by open() and close(): stale work is dropped
    bool discovering_ = false;
    bool triedDiscovery_ = false;    // one fallback per open()
    QString channelOneWhy_;          // set while the last resort, channel 1, is being tried
    int discoveredChannel_ = -1;
};

} // namespace spoonful

#endif
