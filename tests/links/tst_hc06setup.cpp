// tst_hc06setup - setting up the HC-06 through a real QSerialPort (SerialLink) on a
// pseudo-terminal, against a model of the module in each of its two AT dialects.
//
// The model is the module's side of the wire as hardware.md and docs/hc06.md describe it: the
// original firmware ends a command by a pause of about a second and answers without a line
// ending; the "3.0-20170609" clones want CR LF. It listens only at its own baud rate (read from
// the pty's termios, which QSerialPort sets as on a real adapter): at any other rate it hears
// noise and says nothing, so detection must find the rate as it would on the bench.
#include <QtTest>

#include <QSocketNotifier>

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include "hc06setup.h"
#include "ptypair.h"
#include "seriallink.h"

using namespace spoonful;

namespace {

speed_t speedOf(qint32 baud)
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

} // namespace

class TestHc06Setup : public QObject {
    Q_OBJECT

    struct Outcome {
        bool ok = false;
        QString message;
        QString value;
    };
    static Outcome waitDone(Hc06Setup &s, int ms = 30000)
    {
        QSignalSpy done(&s, &Hc06Setup::done);
        if (!done.wait(ms) && done.isEmpty())
            return {false, QStringLiteral("no done()"), {}};
        QTest::qWait(20);
        if (done.count() != 1)
            return {false, QStringLiteral("done() %1 times").arg(done.count()), {}};
        return {done.at(0).at(1).toBool(), done.at(0).at(2).toString(), done.at(0).at(3).toString()};
    }
    static Hc06Setup::LinkFactory onPty(const PtyPair &pty)
    {
        const QString path = pty.slavePath();
        return [path](qint32 baud) { return std::make_unique<SerialLink>(path, baud); };
    }

private slots:
    void dialects_data()
    {
        QTest::addColumn<bool>("crlf");
        QTest::addColumn<int>("baud");
        QTest::addColumn<QString>("version");
        QTest::newRow("original at 9600") << false << 9600 << "linvorV1.8";
        QTest::newRow("clone at 9600") << true << 9600 << "3.0-20170609";
        QTest::newRow("original at 115200") << false << 115200 << "linvorV1.8";
        QTest::newRow("clone at 57600") << true << 57600 << "3.0-20170609";
    }
    void dialects()
    {
        QFETCH(bool, crlf);
        QFETCH(int, baud);
        QFETCH(QString, version);
        PtyPair pty;
        QVERIFY2(pty.open(), qPrintable(pty.error()));
        Hc06Module module(pty, crlf, baud);
        Hc06Setup setup(onPty(pty));

        // Detect: the rate and the dialect, found by trying.
        QVERIFY(setup.detect());
        QVERIFY(!setup.detect()); // one operation at a time
        Outcome o = waitDone(setup);
        QVERIFY2(o.ok, qPrintable(o.message));
        QCOMPARE(setup.baud(), baud);
        QCOMPARE(setup.dialect(), crlf ? Hc06Setup::Dialect::CrLf : Hc06Setup::Dialect::Legacy);

        QVERIFY(setup.readVersion());
        o = waitDone(setup);
        QVERIFY2(o.ok, qPrintable(o.message));
        QCOMPARE(o.value, version);

        QVERIFY(setup.rename(QStringLiteral("Spoonful-Ana")));
        o = waitDone(setup);
        QVERIFY2(o.ok, qPrintable(o.message));
        QCOMPARE(module.name, QStringLiteral("Spoonful-Ana"));

        QVERIFY(setup.setPin(QStringLiteral("8642")));
        o = waitDone(setup);
        QVERIFY2(o.ok, qPrintable(o.message));
        QCOMPARE(module.pin, QStringLiteral("8642"));
        QVERIFY(o.message.contains("forget"));

        // The rate: the module changes, the set-up follows it and checks it answers there.
        const qint32 to = baud == 115200 ? 9600 : 115200;
        QVERIFY(setup.setBaud(to));
        o = waitDone(setup);
        QVERIFY2(o.ok, qPrintable(o.message));
        QCOMPARE(module.baud(), to);
        QCOMPARE(setup.baud(), to);
        QVERIFY(o.message.contains("SPOONFUL_BAUD"));
    }
    void badArgumentsSendNothing()
    {
        PtyPair pty;
        QVERIFY2(pty.open(), qPrintable(pty.error()));
        Hc06Module module(pty, false, 9600);
        Hc06Setup setup(onPty(pty));
        QVERIFY(!setup.rename(QString()));
        QVERIFY(!setup.rename(QStringLiteral("has space")));
        QVERIFY(!setup.rename(QStringLiteral("abcdefghijklmnopqrstu"))); // 21
        QVERIFY(!setup.rename(QString::fromUtf8("pl\xc3\xa1tano")));
        QVERIFY(!setup.setPin(QStringLiteral("123")));
        QVERIFY(!setup.setPin(QStringLiteral("12a4")));
        QVERIFY(!setup.setBaud(12345));
        QVERIFY(!setup.busy());
        QTest::qWait(1300);
        QVERIFY2(module.heard.isEmpty(), qPrintable(module.heard.join('|')));
        QCOMPARE(module.name, QStringLiteral("HC-06"));
    }
    void aSilentModuleIsExplained()
    {
        // Nothing on the other end (a module connected over Bluetooth ignores AT commands).
        PtyPair pty;
        QVERIFY2(pty.open(), qPrintable(pty.error()));
        Hc06Setup::Timing fast;
        fast.pauseMs = 300;
        fast.answerMs = 200;
        Hc06Setup setup(onPty(pty), fast);
        QVERIFY(setup.readVersion());
        const Outcome o = waitDone(setup);
        QVERIFY(!o.ok);
        QVERIFY2(o.message.contains("did not answer at any baud rate") && o.message.contains("blink"),
                 qPrintable(o.message));
    }
    void aMissingPortIsExplained()
    {
        Hc06Setup setup([](qint32 baud) {
            return std::make_unique<SerialLink>(QStringLiteral("/dev/spoonful-no-such-adapter"), baud);
        });
        QVERIFY(setup.detect());
        const Outcome o = waitDone(setup);
        QVERIFY(!o.ok);
        QVERIFY2(!o.message.isEmpty() && o.message.contains("spoonful-no-such-adapter"), qPrintable(o.message));
    }
};

QTEST_GUILESS_MAIN(TestHc06Setup)
#include "tst_hc06setup.moc"
