// tst_firmwareflasher - the flasher's failures as Debian's avrdude really produces them (no
// fake avrdude): not installed, no such port, no permission, a port held exclusively by
// another program, and nobody answering (no bootloader); the carried image and its version;
// version comparison. The successful flash and the verify mismatch are in tests/simavr
// (tst_flash_unoboot), against optiboot itself.
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <fcntl.h>
#include <cstdio>
#include <cstdlib>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include "firmwareflasher.h"
#include "firmwareimage.h"
#include "silentpty.h"

using spoonful::compareVersions;
using spoonful::FirmwareAge;
using spoonful::firmwareAge;
using spoonful::FirmwareFlasher;
using spoonful::FirmwareImage;
using spoonful::test::SilentPty;

namespace {

struct Outcome {
    bool failed = false, finished = false;
    FirmwareFlasher::Failure failure = FirmwareFlasher::Failure::None;
    QString message;
};

Outcome runFlasher(FirmwareFlasher &f, const QString &port, const QString &hex, SilentPty *pty = nullptr)
{
    Outcome o;
    QObject::connect(&f, &FirmwareFlasher::failed, [&o](FirmwareFlasher::Failure w, const QString &m) {
        o.failed = true;
        o.failure = w;
        o.message = m;
    });
    QObject::connect(&f, &FirmwareFlasher::finished, [&o] { o.finished = true; });
    f.start(port, hex);
    for (int i = 0; i < 3000 && !o.failed && !o.finished; ++i) {
        QTest::qWait(20);
        if (pty)
            pty->drain();
    }
    f.disconnect();
    return o;
}

} // namespace

class TstFirmwareFlasher : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString hex_;
    QString avrdude_; // the program, wrapped to drop root where the test needs permissions to hold

    // Root opens any device whatever its mode or lock: run avrdude as nobody then.
    QString unprivilegedAvrdude()
    {
        if (geteuid() != 0)
            return QStringLiteral("avrdude");
        const QString path = dir_.filePath("avrdude-as-nobody");
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly))
            return QString();
        f.write("#!/bin/sh\nexec setpriv --reuid=65534 --regid=65534 --clear-groups avrdude \"$@\"\n");
        f.close();
        f.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner | QFile::ExeOther | QFile::ReadOther);
        QFile::setPermissions(dir_.path(), QFile::permissions(dir_.path()) | QFile::ExeOther | QFile::ReadOther);
        return path;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        hex_ = qEnvironmentVariable("SPOONFUL_FIRMWARE_HEX");
        QVERIFY2(QFile::exists(hex_), qPrintable("no image at " + hex_));
        avrdude_ = unprivilegedAvrdude();
        QVERIFY(!avrdude_.isEmpty());
    }

    void versions()
    {
        QVERIFY(compareVersions("0.1.0", "0.1.0") == 0);
        QVERIFY(compareVersions("0.9.3", "0.10.0") < 0); // numbers, not text
        QVERIFY(compareVersions("1.0", "0.99.99") > 0);
        QVERIFY(compareVersions("0.1", "0.1.0") == 0);
        bool ok = true;
        compareVersions("0.1.x", "0.1.0", &ok);
        QVERIFY(!ok);
        QCOMPARE(firmwareAge("0.0.9", "0.1.0"), FirmwareAge::Older);
        QCOMPARE(firmwareAge("0.1.0", "0.1.0"), FirmwareAge::Same);
        QCOMPARE(firmwareAge("0.2.0", "0.1.0"), FirmwareAge::Newer);
        QCOMPARE(firmwareAge("", "0.1.0"), FirmwareAge::Unknown);
    }

    void theCarriedImageAndItsVersion()
    {
        const FirmwareImage image = FirmwareImage::load(hex_);
        QVERIFY2(image.valid(), qPrintable(image.error));
        QVERIFY(image.flash.size() > 10000 && image.flash.size() <= 32256);
        // The version the firmware's source gives its $V.
        QFile src(QStringLiteral(SPOONFUL_SOURCE_DIR "/firmware/spoonful/src/commands.cpp"));
        QVERIFY(src.open(QIODevice::ReadOnly));
        const QRegularExpression re(QStringLiteral("kFirmwareVersion\\[\\][^=]*= \"([0-9.]+)\""));
        const QRegularExpressionMatch m = re.match(QString::fromLatin1(src.readAll()));
        QVERIFY(m.hasMatch());
        QCOMPARE(image.version, m.captured(1));

        QFile bad(dir_.filePath("bad.hex"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(":10000000FFFF\n");
        bad.close();
        QVERIFY(FirmwareImage::load(bad.fileName()).error.contains("line 1"));
        QVERIFY(!FirmwareImage::load(dir_.filePath("none.hex")).valid());
        // No name: an error of its own, and no QFile warning on stderr.
        QTest::failOnWarning(QRegularExpression(".*"));
        const FirmwareImage unnamed = FirmwareImage::load(QString());
        QVERIFY(!unnamed.valid());
        QVERIFY(unnamed.error.contains("no firmware image"));
    }

    void avrdudeMissing()
    {
        FirmwareFlasher f;
        f.setProgram(dir_.filePath("no-such-avrdude"));
        const Outcome o = runFlasher(f, "/dev/ttyACM0", hex_);
        QCOMPARE(o.failure, FirmwareFlasher::Failure::AvrdudeMissing);
        QVERIFY2(o.message.contains("sudo apt-get install avrdude"), qPrintable(o.message));
    }

    void imageMissing()
    {
        FirmwareFlasher f;
        const Outcome o = runFlasher(f, "/dev/ttyACM0", dir_.filePath("none.hex"));
        QCOMPARE(o.failure, FirmwareFlasher::Failure::ImageMissing);
    }

    void noSuchPort()
    {
        FirmwareFlasher f;
        const QString port = dir_.filePath("ttyACM9");
        const Outcome o = runFlasher(f, port, hex_);
        QCOMPARE(o.failure, FirmwareFlasher::Failure::PortMissing);
        QVERIFY2(o.message.contains(port) && o.message.contains("USB"), qPrintable(o.message));
    }

    void noPermission()
    {
        SilentPty pty;
        QVERIFY(!pty.path.isEmpty());
        QVERIFY(::chmod(pty.path.toLocal8Bit().constData(), 0600) == 0 || geteuid() != 0);
        if (geteuid() != 0)
            QVERIFY(::chmod(pty.path.toLocal8Bit().constData(), 0) == 0);
        FirmwareFlasher f;
        f.setProgram(avrdude_);
        const Outcome o = runFlasher(f, pty.path, hex_, &pty);
        QVERIFY2(o.failure == FirmwareFlasher::Failure::NoPermission, qPrintable(f.output()));
        QVERIFY2(o.message.contains("dialout") && o.message.contains("usermod -aG dialout"), qPrintable(o.message));
    }

    void portHeldByAnotherProgram()
    {
        // QSerialPort, the Arduino IDE and screen take the port with TIOCEXCL.
        SilentPty pty;
        QVERIFY(::chmod(pty.path.toLocal8Bit().constData(), 0666) == 0);
        QVERIFY(::ioctl(pty.slave, TIOCEXCL) == 0);
        FirmwareFlasher f;
        f.setProgram(avrdude_);
        const Outcome o = runFlasher(f, pty.path, hex_, &pty);
        QVERIFY2(o.failure == FirmwareFlasher::Failure::PortBusy, qPrintable(f.output()));
        QVERIFY2(o.message.contains("in use"), qPrintable(o.message));
    }

    void noBootloaderAnswers()
    {
        // What the HC-06 link or a sketch without a bootloader looks like to avrdude: silence.
        SilentPty pty;
        FirmwareFlasher f;
        const Outcome o = runFlasher(f, pty.path, hex_, &pty);
        QVERIFY2(o.failure == FirmwareFlasher::Failure::NoBootloader, qPrintable(f.output()));
        QVERIFY2(o.message.contains("HC-06") && o.message.contains("D0/D1"), qPrintable(o.message));
        QCOMPARE(f.stage(), FirmwareFlasher::Stage::Failed);
        QCOMPARE(f.percent(), 0);
    }
};

QTEST_GUILESS_MAIN(TstFirmwareFlasher)
#include "tst_firmwareflasher.moc"
