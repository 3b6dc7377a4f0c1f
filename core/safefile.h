// safefile.h - the file steps of the pose library's atomic save (profilestore.cpp).
//
// QSaveFile alone is not enough: Qt 6.4's commit() returns true and renames a truncated file into
// place when a write failed with EFBIG or ENOSPC (a buffered write fails inside flush(), which
// commit() does not check; an unbuffered one comes back short, which is no error to Qt). So the
// text is written unbuffered in a loop until every byte is in or a write fails with a reason,
// and flushed to the disk (fsync) before commit() may rename anything. Each step says why it
// failed in the system's words (strerror or the QFile error string).
#ifndef SPOONFUL_CORE_SAFEFILE_H
#define SPOONFUL_CORE_SAFEFILE_H

#include <QByteArray>
#include <QFileDevice>
#include <QString>

namespace spoonful::safefile {

// The last system error (errno) in words.
QString systemError();
// Writes every byte to a file opened Unbuffered and syncs it to the disk; false with a reason
// ("File too large", "No space left on device") otherwise.
bool writeFully(QFileDevice &f, const QByteArray &bytes, QString &why);
// Writes bytes into a new file at path; nothing is left there on failure.
bool copyInto(const QString &path, const QByteArray &bytes, QString &why);
// dst becomes a second name of src (a hard link; where that cannot be, a copy of bytes).
bool keepPrevious(const QString &src, const QString &dst, const QByteArray &bytes, QString &why);
// Renames src over dst, replacing dst in one step where the system allows it.
bool replaceFile(const QString &src, const QString &dst, QString &why);

} // namespace spoonful::safefile

#endif
