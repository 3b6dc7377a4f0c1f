// seriallink.cpp - the serial-port Link: opening with helpful failures, reading, losing the port.
#include "seriallink.h"

#include <QFile>
#include <QMetaObject>

#include <unistd.h>

namespace spoonful {

SerialLink::SerialLink(const QString &path, qint32 baud, QObject *parent)
    : Link(parent), path_(path), baud_(baud), port_(new QSerialPort(this))
{
    connect(port_, &QSerialPort::readyRead, this, &SerialLink::onReadyRead);
    connect(port_, &QSerialPort::errorOccurred, this, &SerialLink::onError);
}

SerialLink::~SerialLink()
{
    // Silently: nobody listens to a link that is going away.
    ++generation_;
    if (port_->isOpen())
        port_->close();
}

void SerialLink::open()
{
    if (state_ != State::Closed)
        return;
    state_ = State::Opening;
    const quint64 generation = ++generation_;
    // Opening a tty does not block, but the Link contract is asynchronous: the caller connects
    // to opened()/failed() after calling open() and must still hear the answer.
    QMetaObject::invokeMethod(this, [this, generation] { openNow(generation); },
                              Qt::QueuedConnection);
}

void SerialLink::openNow(quint64 generation)
{
    if (generation != generation_ || state_ != State::Opening)
        return; // closed (or reopened) meanwhile
    if (path_.trimmed().isEmpty())
        return fail(Failure::NotFound, tr("No serial port given: type the port's name, "
                                          "e.g. /dev/ttyACM0, /dev/ttyUSB0 or /dev/rfcomm0."));

    port_->setPortName(path_);
    port_->setBaudRate(baud_);
    port_->setDataBits(QSerialPort::Data8);
    port_->setParity(QSerialPort::NoParity);
    port_->setStopBits(QSerialPort::OneStop);
    port_->setFlowControl(QSerialPort::NoFlowControl);

    configuring_ = true;
    const bool ok = port_->open(QIODevice::ReadWrite);
    if (!ok) {
        configuring_ = false;
        const QByteArray local = QFile::encodeName(path_);
        const bool accessible = ::access(local.constData(), R_OK | W_OK) == 0;
        const Diagnosis d = diagnoseOpenError(path_, port_->error(), port_->errorString(),
                                              accessible);
        port_->clearError();
        return fail(d.why, d.message);
    }
    // An Uno resets when DTR rises, which is what a USB cable needs to talk to a fresh sketch;
    // a pty or an rfcomm device has no modem lines and refuses: not an error worth failing for.
    port_->setDataTerminalReady(true);
    port_->setRequestToSend(false);
    port_->clearError();
    configuring_ = false;

    state_ = State::Open;
    emit opened();
    // Bytes that arrived between open() and now were not announced by readyRead yet.
    if (state_ == State::Open && port_->bytesAvailable() > 0)
        onReadyRead();
}

void SerialLink::close()
{
    ++generation_;
    if (state_ == State::Closed)
        return;
    state_ = State::Closed;
    if (port_->isOpen())
        port_->close();
    emit closed();
}

qint64 SerialLink::write(const QByteArray &bytes)
{
    if (state_ != State::Open)
        return -1;
    return port_->write(bytes);
}

void SerialLink::onReadyRead()
{
    if (state_ != State::Open)
        return;
    const QByteArray bytes = port_->readAll();
    if (!bytes.isEmpty())
        emit received(bytes);
}

void SerialLink::onError(QSerialPort::SerialPortError error)
{
    if (error == QSerialPort::NoError || configuring_ || state_ != State::Open)
        return;
    switch (error) {
    // A device that goes away shows as a resource error; a pty whose other side closed shows
    // as read errors (EIO), one per wake-up until the port is closed.
    case QSerialPort::ResourceError:
    case QSerialPort::ReadError:
    case QSerialPort::WriteError:
    case QSerialPort::DeviceNotFoundError:
    case QSerialPort::PermissionError: {
        const QString detail = port_->errorString();
        ++generation_;
        port_->close();
        port_->clearError();
        fail(Failure::Lost,
             tr("The connection on %1 was lost (%2): was the cable unplugged, the robot switched "
                "off, or the Bluetooth link dropped?").arg(path_, detail));
        return;
    }
    default:
        // Timeouts and refused settings do not end the connection.
        port_->clearError();
        return;
    }
}

void SerialLink::fail(Failure why, const QString &message)
{
    state_ = State::Closed;
    emit failed(why, message);
}

SerialLink::Diagnosis SerialLink::diagnoseOpenError(const QString &path,
                                                    QSerialPort::SerialPortError error,
                                                    const QString &systemText, bool accessible)
{
    const QString busy =
        tr("%1 is busy: another program has the port (a serial monitor? ModemManager?). Close "
           "it and try again.").arg(path);
    switch (error) {
    case QSerialPort::DeviceNotFoundError:
        return {Failure::NotFound,
                tr("There is no serial port %1: is the robot plugged in and switched on? (For "
                   "Bluetooth through /dev/rfcomm0, bind it first: see docs/links.md.)").arg(path)};
    case QSerialPort::PermissionError:
        // Qt reports a lock held by another program and an exclusive tty (EBUSY) as permission
        // errors too; only a device we may not read and write is really about permissions.
        if (accessible || systemText.contains(QLatin1String("lock"), Qt::CaseInsensitive))
            return {Failure::Busy, busy};
        return {Failure::PermissionDenied,
                tr("You may not open %1: add yourself to the dialout group: sudo usermod -aG "
                   "dialout $USER, then log in again.").arg(path)};
    case QSerialPort::OpenError:
        return {Failure::Busy, busy};
    case QSerialPort::UnsupportedOperationError:
        // open() applies the line settings; a plain file fails the first terminal ioctl.
        if (systemText.contains(QLatin1String("ioctl"), Qt::CaseInsensitive))
            return {Failure::Other, tr("%1 is not a serial port (%2).").arg(path, systemText)};
        return {Failure::Other, tr("%1 refused the line settings (baud rate, 8N1, no flow "
                                   "control): %2.").arg(path, systemText)};
    default:
        if (systemText.contains(QLatin1String("busy"), Qt::CaseInsensitive))
            return {Failure::Busy, busy};
        return {Failure::Other, tr("Could not open %1: %2.").arg(path, systemText)};
    }
}

} // namespace spoonful
