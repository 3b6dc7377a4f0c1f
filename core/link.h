// link.h - one byte pipe to a robot, whatever carries it.
//
// The console talks to a robot through a Link: a serial port (a USB cable, /dev/rfcomm0, a
// pseudo-terminal), a Bluetooth RFCOMM socket to an HC-06, or the simulated robot in-process.
// The protocol client (robotclient.h) sees only this interface; tests use the same seam.
#ifndef SPOONFUL_CORE_LINK_H
#define SPOONFUL_CORE_LINK_H

#include <QByteArray>
#include <QObject>
#include <QString>

namespace spoonful {

class Link : public QObject {
    Q_OBJECT
public:
    enum class State { Closed, Opening, Open };
    Q_ENUM(State)
    // Why a link failed, so the console can say what to do about it.
    enum class Failure {
        NotFound,         // no such port / device
        PermissionDenied, // e.g. not in the dialout group
        Busy,             // another program holds the port (ModemManager, a serial monitor)
        NoAdapter,        // no Bluetooth adapter on this computer
        NotPaired,        // the HC-06 is not paired (or its PIN was refused)
        ServiceNotFound,  // the device offers no serial port service
        Lost,             // it was open and went away (unplugged, out of range, reset)
        Other,
    };
    Q_ENUM(Failure)

    explicit Link(QObject *parent = nullptr) : QObject(parent) {}

    virtual void open() = 0;              // asynchronous: opened() or failed() follows
    virtual void close() = 0;             // asked for by the user: no failed(), closed() follows
    virtual qint64 write(const QByteArray &bytes) = 0;
    virtual State state() const = 0;
    virtual QString name() const = 0;     // for people: "/dev/ttyACM0", "HC-06 98:D3:...", ...

signals:
    void opened();
    void closed();
    void received(const QByteArray &bytes);
    void failed(spoonful::Link::Failure why, const QString &message);
};

} // namespace spoonful

#endif
