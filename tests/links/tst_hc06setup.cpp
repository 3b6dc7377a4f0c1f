// tst_hc06setup - setting up the HC-06 through a real QSerialPort (SerialLink) on a
// pseudo-terminal, against a model of the module in each of its two AT dialects.
//
// The model (tests/support/hc06model.h) listens only at its own baud rate, so detection must
// find the rate as it would on the bench.
#include <QtTest>

#include "hc06model.h"
#include "hc06setup.h"
#include "ptypair.h"
#include "seriallink.h"

using namespace spoonful;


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
