// firmwareimage.cpp - the carried Uno image and version comparison (see firmwareimage.h).
#include "firmwareimage.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSet>
#include <QStringList>

namespace spoonful {

namespace {

constexpr int kApplicationBytes = 32256; // 32 KB less optiboot's 512 bytes
constexpr char kImageName[] = "spoonful-uno.hex";

int hexByte(const QByteArray &line, int at)
{
    bool ok = false;
    const int v = line.mid(at, 2).toInt(&ok, 16);
    return ok ? v : -1;
}

// The version is the one string in the image made of three dotted numbers (the firmware keeps
// it as a NUL-terminated string in flash, "0.1.0", and sends it in $V). Several different ones
// would make it ambiguous: then no version is claimed.
QString versionIn(const QByteArray &flash)
{
    static const QRegularExpression re(QStringLiteral("^\\d{1,3}\\.\\d{1,3}\\.\\d{1,3}$"));
    QSet<QString> found;
    int start = 0;
    for (int i = 0; i < flash.size(); ++i) {
        const char c = flash[i];
        const bool part = (c >= '0' && c <= '9') || c == '.';
        if (part)
            continue;
        if (c == '\0' && i > start) {
            const bool bounded = start == 0 || !QChar::isPrint(static_cast<uchar>(flash[start - 1]));
            const QString s = QString::fromLatin1(flash.mid(start, i - start));
            if (bounded && re.match(s).hasMatch())
                found.insert(s);
        }
        start = i + 1;
    }
    return found.size() == 1 ? *found.begin() : QString();
}

} // namespace

FirmwareImage FirmwareImage::load(const QString &path)
{
    FirmwareImage image;
    image.path = path;
    if (path.isEmpty()) { // QFile would try, and warn on stderr that there is no name
        image.error = QCoreApplication::translate("FirmwareImage", "no firmware image was named");
        return image;
    }
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        image.error = QCoreApplication::translate("FirmwareImage", "cannot read %1: %2").arg(path, f.errorString());
        return image;
    }
    QByteArray flash(kApplicationBytes, char(0xFF));
    int used = 0;
    quint32 base = 0;
    int lineNo = 0;
    bool ended = false;
    while (!f.atEnd() && !ended) {
        const QByteArray line = f.readLine().trimmed();
        ++lineNo;
        if (line.isEmpty())
            continue;
        const int count = line.startsWith(':') ? hexByte(line, 1) : -1;
        bool ok = count >= 0 && line.size() == 11 + 2 * count;
        QByteArray rec;
        int sum = 0;
        for (int i = 0; ok && i < count + 5; ++i) {
            const int b = hexByte(line, 1 + 2 * i);
            ok = b >= 0;
            rec.append(char(b));
            sum += b;
        }
        if (!ok || (sum & 0xFF) != 0) {
            image.error = QCoreApplication::translate("FirmwareImage", "%1, line %2: not an Intel HEX record")
                              .arg(path).arg(lineNo);
            return image;
        }
        const int type = uchar(rec[3]);
        const quint32 address = base + (uchar(rec[1]) << 8 | uchar(rec[2]));
        if (type == 0) {
            if (address + count > quint32(kApplicationBytes)) {
                image.error = QCoreApplication::translate("FirmwareImage",
                                                          "%1 is larger than the Uno's 32,256 bytes of flash").arg(path);
                return image;
            }
            flash.replace(int(address), count, rec.mid(4, count));
            used = qMax(used, int(address) + count);
        } else if (type == 1) {
            ended = true;
        } else if (type == 2 || type == 4) {
            base = quint32(uchar(rec[4]) << 8 | uchar(rec[5])) << (type == 2 ? 4 : 16);
        }
    }
    if (!ended || used == 0) {
        image.error = QCoreApplication::translate("FirmwareImage", "%1 holds no complete image").arg(path);
        return image;
    }
    image.flash = flash.left(used);
    image.version = versionIn(image.flash);
    return image;
}

QString FirmwareImage::carriedPath()
{
    const QString env = qEnvironmentVariable("SPOONFUL_FIRMWARE_HEX");
    if (!env.isEmpty())
        return env;
    const QDir bin(QCoreApplication::applicationDirPath());
    QStringList candidates{bin.absoluteFilePath(QStringLiteral("../share/spoonful/firmware/") + kImageName)};
#ifdef SPOONFUL_BUILD_FIRMWARE_HEX
    candidates << QStringLiteral(SPOONFUL_BUILD_FIRMWARE_HEX);
#endif
    for (const QString &c : candidates)
        if (QFileInfo::exists(c))
            return QFileInfo(c).absoluteFilePath();
    return QString();
}

int compareVersions(const QString &a, const QString &b, bool *ok)
{
    const QStringList pa = a.split(QLatin1Char('.')), pb = b.split(QLatin1Char('.'));
    bool good = !a.isEmpty() && !b.isEmpty();
    int result = 0;
    for (int i = 0; good && i < qMax(pa.size(), pb.size()); ++i) {
        bool oa = true, ob = true;
        const int na = i < pa.size() ? pa[i].toInt(&oa) : 0;
        const int nb = i < pb.size() ? pb[i].toInt(&ob) : 0;
        good = oa && ob && na >= 0 && nb >= 0;
        if (good && result == 0 && na != nb)
            result = na < nb ? -1 : 1;
    }
    if (ok)
        *ok = good;
    return good ? result : 0;
}

FirmwareAge firmwareAge(const QString &robot, const QString &carried)
{
    bool ok = false;
    const int c = compareVersions(robot, carried, &ok);
    if (!ok)
        return FirmwareAge::Unknown;
    return c < 0 ? FirmwareAge::Older : c > 0 ? FirmwareAge::Newer : FirmwareAge::Same;
}

} // namespace spoonful
