// hc06model.h - the HC-06's side of the wire for tests, on the master side of a PtyPair.
//
// As hardware.md and docs/hc06.md describe it: the original firmware ends a command by a pause
// of about a second and answers without a line ending; the "3.0-20170609" clones want CR LF. It
// listens only at its own baud rate (read from the pty's termios, which QSerialPort sets as on
// a real adapter): at any other rate it hears noise and says nothing.
#ifndef SPOONFUL_TESTS_SUPPORT_HC06MODEL_H
#define SPOONFUL_TESTS_SUPPORT_HC06MODEL_H

#include <QObject>
#include <QStringList>
#include <QTimer>

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include "ptypair.h"

inline speed_t speedOf(qint32 baud)
{
    switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    default: return B0;
    }
}

class Hc06Module : public QObject {
public:
    Hc06Module(PtyPair &pty, bool crlf, qint32 baud) : pty_(pty), crlf_(crlf), baud_(baud)
    {
        poll_.setInterval(5);
        connect(&poll_, &QTimer::timeout, this, [this] { readSome(); });
        poll_.start();
        pause_.setSingleShot(true);
        pause_.setInterval(1000); // the legacy module's end-of-command pause
        connect(&pause_, &QTimer::timeout, this, [this] { execute(buffer_); buffer_.clear(); });
    }
    QString name = QStringLiteral("HC-06");
    QString pin = QStringLiteral("1234");
    qint32 baud() const { return baud_; }
    QStringList heard;

private:
    void readSome()
    {
        pollfd p{pty_.masterFd(), POLLIN, 0};
        if (::poll(&p, 1, 0) <= 0 || !(p.revents & POLLIN))
            return;
        char buf[256];
        const ssize_t n = ::read(pty_.masterFd(), buf, sizeof buf);
        if (n <= 0)
            return; // EIO: no one has the port open right now
        termios t{};
        if (::tcgetattr(pty_.masterFd(), &t) != 0 || cfgetospeed(&t) != speedOf(baud_))
            return; // at the wrong rate the module hears only noise
        buffer_.append(buf, n);
        if (crlf_) {
            int end;
            while ((end = buffer_.indexOf("\r\n")) >= 0) {
                const QByteArray line = buffer_.left(end);
                buffer_.remove(0, end + 2);
                execute(line);
            }
        } else {
            pause_.start(); // the command ends when the bytes stop
        }
    }
    void answer(const QByteArray &bytes) { pty_.write(bytes); }
    void execute(const QByteArray &cmd)
    {
        heard << QString::fromLatin1(cmd);
        if (crlf_)
            executeCrLf(cmd);
        else
            executeLegacy(cmd);
    }
    void executeLegacy(const QByteArray &cmd)
    {
        if (cmd == "AT") {
            answer("OK");
        } else if (cmd == "AT+VERSION") {
            answer("OKlinvorV1.8");
        } else if (cmd.startsWith("AT+NAME") && cmd.size() > 7) {
            name = QString::fromLatin1(cmd.mid(7));
            answer("OKsetname");
        } else if (cmd.startsWith("AT+PIN") && cmd.size() == 10) {
            pin = QString::fromLatin1(cmd.mid(6));
            answer("OKsetPIN");
        } else if (cmd.startsWith("AT+BAUD") && cmd.size() == 8) {
            static const qint32 rates[] = {1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200};
            const int code = cmd.at(7) - '0';
            if (code < 1 || code > 8)
                return;
            answer("OK" + QByteArray::number(rates[code - 1]));
            baud_ = rates[code - 1];
        } // anything else: the original firmware says nothing
    }
    void executeCrLf(const QByteArray &cmd)
    {
        if (cmd == "AT") {
            answer("OK\r\n");
        } else if (cmd == "AT+VERSION") {
            answer("+VERSION:3.0-20170609\r\nOK\r\n");
        } else if (cmd.startsWith("AT+NAME:")) {
            name = QString::fromLatin1(cmd.mid(8));
            answer("OK\r\n");
        } else if (cmd.startsWith("AT+PSWD:")) {
            pin = QString::fromLatin1(cmd.mid(8));
            answer("OK\r\n");
        } else if (cmd.startsWith("AT+UART=")) {
            const qint32 rate = cmd.mid(8).split(',').value(0).toInt();
            answer("OK\r\n");
            baud_ = rate;
        } else {
            answer("ERROR:(0)\r\n");
        }
    }

    PtyPair &pty_;
    bool crlf_;
    qint32 baud_;
    QByteArray buffer_;
    QTimer poll_;
    QTimer pause_;
};


#endif
