// bluetoothlink.cpp - the Bluetooth Link: checks, connect, discovery fallback, failures in words.
#include "bluetoothlink.h"

#include <QMetaObject>

#include <utility>

namespace spoonful {

const QBluetoothUuid BluetoothLink::kSerialPortUuid(
    QStringLiteral("00001101-0000-1000-8000-00805F9B34FB"));

namespace {

// BlueZ and Qt put the reason in words only; these are the words that mean "not allowed".
bool soundsLikePermission(const QString &text)
{
    static const char *const words[] = {"NotPermitted", "not permitted", "permission",
                                        "AccessDenied", "access denied", "NotAuthorized"};
    for (const char *w : words)
        if (text.contains(QLatin1String(w), Qt::CaseInsensitive))
            return true;
    return false;
}

bool soundsLikeAuthentication(const QString &text)
{
    return text.contains(QLatin1String("authentication"), Qt::CaseInsensitive) ||
           text.contains(QLatin1String("AuthenticationFailed"), Qt::CaseInsensitive);
}

} // namespace

BluetoothLink::BluetoothLink(const QBluetoothAddress &address, const QString &name, QObject *parent)
    : BluetoothLink(address, name, new QtBluetoothBackend, parent)
{
}

BluetoothLink::BluetoothLink(const QBluetoothAddress &address, const QString &name,
                             BluetoothBackend *backend, QObject *parent)
    : Link(parent), address_(address), deviceName_(name.trimmed()), backend_(backend)
{
    backend_->setParent(this);
    connect(backend_, &BluetoothBackend::servicesDiscovered, this,
            &BluetoothLink::onServicesDiscovered);
    connect(backend_, &BluetoothBackend::discoveryFailed, this, &BluetoothLink::onDiscoveryFailed);
    openTimer_.setSingleShot(true);
    openTimer_.setInterval(kDefaultOpenTimeoutMs);
    connect(&openTimer_, &QTimer::timeout, this, &BluetoothLink::onTimeout);
}

BluetoothLink::~BluetoothLink()
{
    ++generation_;
    backend_->stopDiscovery();
    if (socket_) {
        socket_->disconnect(this);
        delete socket_.data();
    }
}

QString BluetoothLink::name() const
{
    return who();
}

QString BluetoothLink::who() const
{
    const QString address = address_.toString();
    return deviceName_.isEmpty() ? address : deviceName_ + QLatin1Char(' ') + address;
}

void BluetoothLink::setOpenTimeout(int ms)
{
    if (ms > 0)
        openTimer_.setInterval(ms);
}

void BluetoothLink::open()
{
    if (state_ != State::Closed)
        return;
    state_ = State::Opening;
    triedDiscovery_ = false;
    channelOneWhy_.clear();
    const quint64 generation = ++generation_;
    QMetaObject::invokeMethod(this, [this, generation] { start(generation); },
                              Qt::QueuedConnection);
}

void BluetoothLink::start(quint64 generation)
{
    if (generation != generation_ || state_ != State::Opening)
        return;
    if (address_.isNull())
        return fail(Failure::NotFound, tr("No Bluetooth address given: choose the robot's "
                                          "module (an HC-06) from the paired devices."));
    switch (backend_->adapter()) {
    case BluetoothBackend::Adapter::Missing:
        return fail(Failure::NoAdapter,
                    tr("This computer has no Bluetooth adapter (or it is switched off). Plug in "
                       "a Bluetooth adapter or switch Bluetooth on, then try again; a USB cable "
                       "to the robot works too."));
    case BluetoothBackend::Adapter::PoweredOff:
        return fail(Failure::NoAdapter,
                    tr("Bluetooth is switched off on this computer. Switch it on (in the system "
                       "settings, or: bluetoothctl power on), then try again."));
    case BluetoothBackend::Adapter::Ready:
        break;
    }
    if (backend_->pairing(address_) == BluetoothBackend::Pairing::Unpaired)
        return fail(Failure::NotPaired,
                    tr("Pair the HC-06 first (PIN 1234 by default): in the system's Bluetooth "
                       "settings, or with bluetoothctl: scan on, pair %1, trust %1. Then try "
                       "again.").arg(address_.toString()));
    openTimer_.start();
    connectSocket(false, 0);
}

void BluetoothLink::connectSocket(bool toChannel, quint16 channel)
{
    if (!socket_) {
        RfcommSocket *socket = backend_->createSocket(this);
        socket_ = socket;
        // Each handler checks it is still the link's socket: a dropped one may still speak.
        connect(socket, &RfcommSocket::connected, this, [this, socket] {
            if (socket == socket_)
                onConnected();
        });
        connect(socket, &RfcommSocket::disconnected, this, [this, socket] {
            if (socket == socket_)
                onDisconnected();
        });
        connect(socket, &RfcommSocket::readyRead, this, [this, socket] {
            if (socket == socket_)
                onReadyRead();
        });
        connect(socket, &RfcommSocket::errorOccurred, this,
                [this, socket](QBluetoothSocket::SocketError error, const QString &text) {
                    if (socket == socket_)
                        onSocketError(error, text);
                });
    }
    if (toChannel)
        socket_->connectToChannel(address_, channel);
    else
        socket_->connectToService(address_, kSerialPortUuid);
}

void BluetoothLink::onConnected()
{
    if (state_ != State::Opening)
        return;
    openTimer_.stop();
    state_ = State::Open;
    channelOneWhy_.clear();
    emit opened();
}

void BluetoothLink::onDisconnected()
{
    if (state_ == State::Closed)
        return;
    // A socket the other side closed is not worth keeping.
    dropSocket();
    if (state_ == State::Open)
        return fail(Failure::Lost,
                    tr("The Bluetooth link to %1 was lost: out of range, switched off, or the "
                       "robot was reset.").arg(who()));
    fail(Failure::NotFound,
         tr("%1 closed the connection at once: is a phone connected to it? (The HC-06 takes "
            "one connection at a time.)").arg(who()));
}

void BluetoothLink::onReadyRead()
{
    if (state_ != State::Open || !socket_)
        return;
    const QByteArray bytes = socket_->readAll();
    if (!bytes.isEmpty())
        emit received(bytes);
}

void BluetoothLink::onSocketError(QBluetoothSocket::SocketError error, const QString &text)
{
    if (error == QBluetoothSocket::SocketError::NoSocketError)
        return;
    // After an error a Qt socket may refuse to connect again: always start over with a new one.
    dropSocket();
    if (state_ == State::Closed)
        return;
    if (state_ == State::Open)
        return fail(Failure::Lost, tr("The Bluetooth link to %1 was lost (%2): out of range, "
                                      "switched off, or the robot was reset.").arg(who(), text));

    if (!channelOneWhy_.isEmpty()) {
        const QString why = std::exchange(channelOneWhy_, QString());
        return fail(Failure::ServiceNotFound,
                    tr("%1 Channel %2, where the HC-06 serves, did not answer either (%3).")
                        .arg(why).arg(kHc06Channel).arg(text));
    }
    if (error == QBluetoothSocket::SocketError::ServiceNotFoundError && !triedDiscovery_) {
        // The stack could not resolve the SPP UUID by itself (some stacks and some clones):
        // ask the device for its service records and use the channel found there.
        triedDiscovery_ = true;
        discovering_ = true;
        backend_->discoverServices(address_);
        return;
    }
    if (error == QBluetoothSocket::SocketError::MissingPermissionsError ||
        soundsLikePermission(text))
        return fail(Failure::PermissionDenied,
                    tr("Bluetooth refused the connection to %1 (%2). If your user may not use "
                       "Bluetooth, add yourself to the bluetooth group: sudo usermod -aG "
                       "bluetooth $USER, then log in again. If the HC-06 refused the PIN, remove "
                       "it from the paired devices and pair again (PIN 1234 by default).")
                        .arg(who(), text));
    if (soundsLikeAuthentication(text))
        return fail(Failure::NotPaired,
                    tr("%1 refused the pairing (%2): remove it from the paired devices and pair "
                       "again with its PIN (1234 by default).").arg(who(), text));
    switch (error) {
    case QBluetoothSocket::SocketError::HostNotFoundError:
        return fail(Failure::NotFound,
                    tr("No answer from %1: is the robot switched on, within about 10 m, and not "
                       "connected to a phone? (The HC-06 takes one connection at a time.)")
                        .arg(who()));
    case QBluetoothSocket::SocketError::ServiceNotFoundError:
        return fail(Failure::ServiceNotFound,
                    tr("%1 offers no serial port service: is it the robot's Bluetooth module "
                       "(an HC-06)? Switch the robot off and on and try again.").arg(who()));
    default:
        if (text.contains(QLatin1String("NotAvailable"), Qt::CaseInsensitive))
            return fail(Failure::Other,
                        tr("BlueZ says %1 is not available (%2): switch the robot off and on, "
                           "make sure no phone is connected to it, and try again.")
                            .arg(who(), text));
        return fail(Failure::Other, tr("Could not connect to %1: %2.").arg(who(), text));
    }
}

void BluetoothLink::onServicesDiscovered(const QList<RfcommService> &services)
{
    if (!discovering_ || state_ != State::Opening)
        return;
    discovering_ = false;
    int channel = -1;
    for (const RfcommService &s : services) {
        if (s.serialPort && s.channel > 0) {
            channel = s.channel;
            break;
        }
    }
    // A record without the SPP UUID but named like one (seen on some clones).
    if (channel < 0) {
        for (const RfcommService &s : services) {
            if (s.channel > 0 && (s.name.contains(QLatin1String("serial"), Qt::CaseInsensitive) ||
                                  s.name.contains(QLatin1String("spp"), Qt::CaseInsensitive))) {
                channel = s.channel;
                break;
            }
        }
    }
    if (channel < 0 || channel > 30) // RFCOMM channels are 1-30
        return tryChannelOne(tr("%1 offers no serial port service (service discovery found %n "
                                "service(s), none a serial port): is it the robot's Bluetooth "
                                "module (an HC-06)?", nullptr, int(services.size())).arg(who()));
    discoveredChannel_ = channel;
    connectSocket(true, quint16(channel));
}

void BluetoothLink::onDiscoveryFailed(const QString &text)
{
    if (!discovering_ || state_ != State::Opening)
        return;
    discovering_ = false;
    tryChannelOne(tr("Could not find the serial port service of %1 (%2): is the robot switched on "
                     "and within range?").arg(who(), text));
}

// Service discovery failed or found nothing (Qt's BlueZ backend needs its sdpscanner helper for
// it, and some clones answer with no records): the HC-06 serves on RFCOMM channel 1, so that is
// tried once before the open fails with why.
void BluetoothLink::tryChannelOne(const QString &why)
{
    channelOneWhy_ = why;
    discoveredChannel_ = kHc06Channel;
    connectSocket(true, kHc06Channel);
}

void BluetoothLink::onTimeout()
{
    if (state_ != State::Opening)
        return;
    dropSocket();
    fail(Failure::NotFound,
         tr("No answer from %1 within %2 s: is the robot switched on, within about 10 m, and not "
            "connected to a phone?").arg(who()).arg(openTimer_.interval() / 1000));
}

void BluetoothLink::close()
{
    ++generation_;
    if (state_ == State::Closed)
        return;
    const bool wasOpen = state_ == State::Open;
    state_ = State::Closed;
    openTimer_.stop();
    if (discovering_) {
        discovering_ = false;
        backend_->stopDiscovery();
    }
    if (socket_) {
        socket_->disconnectFromService();
        // A socket interrupted while connecting is in an unknown state: start afresh next time.
        if (!wasOpen)
            dropSocket();
    }
    emit closed();
}

qint64 BluetoothLink::write(const QByteArray &bytes)
{
    if (state_ != State::Open || !socket_)
        return -1;
    return socket_->write(bytes);
}

void BluetoothLink::dropSocket()
{
    if (!socket_)
        return;
    RfcommSocket *socket = socket_;
    socket_.clear();
    socket->disconnect(this);
    // Not delete: we may be inside one of its signals.
    socket->deleteLater();
}

void BluetoothLink::fail(Failure why, const QString &message)
{
    openTimer_.stop();
    if (discovering_) {
        discovering_ = false;
        backend_->stopDiscovery();
    }
    state_ = State::Closed;
    ++generation_;
    emit failed(why, message);
}

} // namespace spoonful
