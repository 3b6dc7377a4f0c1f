// seriallink.h - a Link over a serial device: a USB cable, /dev/rfcomm0, a pseudo-terminal.
//
// Any path works, symlinks to ptys included (QSerialPortInfo does not list ptys, so the console
// takes a free-text port name). The line is 8N1 without flow control at the given baud rate.
// Modem lines (DTR/RTS) are set when the device has them; ptys refuse them and that is fine.
// Open errors become a Link::Failure with a message that says what to do; an error after the
// port was open (unplugged cable, closed pty) is Lost and leaves the link Closed.
#ifndef SPOONFUL_CORE_SERIALLINK_H
#define SPOONFUL_CORE_SERIALLINK_H

#include <QSerialPort>

#include "link.h"

namespace spoonful {

class SerialLink : public Link {
    Q_OBJECT
public:
    explicit SerialLink(const QString &path, qint32 baud = 9600, QObject *parent = nullptr);
    ~SerialLink() override;

    void open() override;
    void close() override;
    qint64 write(const QByteArray &bytes) override;
    State state() const override { return state_; }
    QString name() const override { return path_; }

    QString path() const { return path_; }
    qint32 baud() const { return baud_; }

    // How an open error of QSerialPort reads to a person. Public so tests can check the wording
    // of cases a test machine cannot produce (a port held by ModemManager, say).
    struct Diagnosis {
        Failure why;
        QString message;
    };
    static Diagnosis diagnoseOpenError(const QString &path, QSerialPort::SerialPortError error,
                                       const QString &systemText, bool accessible);

private:
    void openNow(quint64 generation);
    void onError(QSerialPort::SerialPortError error);
    void onReadyRead();
    void fail(Failure why, const QString &message);

    QString path_;
    qint32 baud_;
    QSerialPort *port_; // a child: owned by this object
    State state_ = State::Closed;
    quint64 generation_ = 0; // bumped by every open() and close(): stale queued work is dropped
    bool configuring_ = false; // modem-line errors while setting up the port are not fatal
};

} // namespace spoonful

#endif
