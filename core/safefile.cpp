// safefile.cpp - see safefile.h.
#include "safefile.h"

#include <QCoreApplication>
#include <QFile>

#ifdef Q_OS_UNIX
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>
#endif

namespace spoonful::safefile {

QString systemError()
{
#ifdef Q_OS_UNIX
    return QString::fromLocal8Bit(std::strerror(errno));
#else
    return QCoreApplication::translate("spoonful::SafeFile", "system error");
#endif
}

bool writeFully(QFileDevice &f, const QByteArray &bytes, QString &why)
{
    qint64 done = 0;
    while (done < bytes.size()) {
        const qint64 n = f.write(bytes.constData() + done, bytes.size() - done);
        if (n <= 0) { // a short write comes back as such; the next one says why
            why = f.errorString();
            return false;
        }
        done += n;
    }
#ifdef Q_OS_UNIX
    if (::fsync(f.handle()) != 0) {
        why = systemError();
        return false;
    }
#endif
    return true;
}

bool copyInto(const QString &path, const QByteArray &bytes, QString &why)
{
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly | QIODevice::NewOnly | QIODevice::Unbuffered)) {
        why = out.errorString();
        return false;
    }
    const bool ok = writeFully(out, bytes, why);
    out.close();
    if (!ok)
        QFile::remove(path);
    return ok;
}

bool keepPrevious(const QString &src, const QString &dst, const QByteArray &bytes, QString &why)
{
#ifdef Q_OS_UNIX
    if (::link(QFile::encodeName(src).constData(), QFile::encodeName(dst).constData()) == 0)
        return true;
    if (errno != EPERM && errno != EXDEV && errno != EOPNOTSUPP && errno != EMLINK
        && errno != ENOSYS) {
        why = systemError();
        return false;
    }
#else
    Q_UNUSED(src);
#endif
    return copyInto(dst, bytes, why);
}

bool replaceFile(const QString &src, const QString &dst, QString &why)
{
#ifdef Q_OS_UNIX
    if (std::rename(QFile::encodeName(src).constData(), QFile::encodeName(dst).constData()) == 0)
        return true;
    why = systemError();
    return false;
#else
    QFile::remove(dst);
    QFile f(src);
    if (f.rename(dst))
        return true;
    why = f.errorString();
    return false;
#endif
}

} // namespace spoonful::safefile
