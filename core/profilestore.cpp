// profilestore.cpp - the pose library on disk: listing, loading, atomic saving with a backup.
//
// A save touches the directory in an order that leaves either the old state or the new one:
//   1. the new text goes into a QSaveFile temporary (nothing visible changes; a full disk or a
//      read-only directory fails here),
//   2. the current file is hard-linked to <id>.json.bak.new (no data is written, so this cannot
//      run out of space; a filesystem without hard links gets a copy instead),
//   3. QSaveFile::commit() renames the temporary over <id>.json,
//   4. <id>.json.bak.new is renamed over <id>.json.bak.
// A failure in 1-3 removes what 1-2 made and leaves <id>.json and <id>.json.bak as they were.
//
// The file steps are safefile.h's. Messages are translated (spoonful::ProfileStore).
#include "profilestore.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>

#include <algorithm>

#include "safefile.h"

namespace spoonful {

namespace {

using namespace safefile;

const QString kSuffix = QStringLiteral(".json");
const QString kBak = QStringLiteral(".bak");
const QString kBakNew = QStringLiteral(".bak.new");
constexpr int kIdMax = 48;

QString joined(const QStringList &problems) { return problems.join(QStringLiteral("; ")); }

} // namespace

QString ProfileStore::defaultDirectory()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)
        + QStringLiteral("/profiles");
}

ProfileStore::ProfileStore(const QString &directory) : m_dir(QDir::cleanPath(directory)) {}

QString ProfileStore::Damaged::message() const
{
    return QStringLiteral("%1: %2").arg(fileName, joined(problems));
}

bool ProfileStore::isValidId(const QString &id)
{
    if (id.isEmpty() || id.size() > kIdMax || id.startsWith(QLatin1Char('-')))
        return false;
    for (const QChar c : id)
        if (!((c >= QLatin1Char('a') && c <= QLatin1Char('z'))
              || (c >= QLatin1Char('0') && c <= QLatin1Char('9')) || c == QLatin1Char('-')))
            return false; // no '.', '/' or '\\': an id never leaves the directory
    return true;
}

QString ProfileStore::slugFor(const Profile &p)
{
    QString source = p.person + QLatin1Char(' ') + p.setting;
    if ((p.person.isEmpty() || p.setting.isEmpty()) && !p.name.trimmed().isEmpty())
        source = p.name;
    QString slug;
    // Decomposed, so "José" gives "jose": the accents fall away as non-ASCII marks.
    for (const QChar c : source.normalized(QString::NormalizationForm_KD).toLower()) {
        if ((c >= QLatin1Char('a') && c <= QLatin1Char('z'))
            || (c >= QLatin1Char('0') && c <= QLatin1Char('9')))
            slug += c;
        else if (c.category() != QChar::Mark_NonSpacing && !slug.endsWith(QLatin1Char('-')))
            slug += QLatin1Char('-');
    }
    slug = slug.left(kIdMax - 4); // room for "-999"
    while (slug.startsWith(QLatin1Char('-')))
        slug.remove(0, 1);
    while (slug.endsWith(QLatin1Char('-')))
        slug.chop(1);
    return slug.isEmpty() ? QStringLiteral("profile") : slug;
}

QString ProfileStore::freeId(const QString &base) const
{
    const QString b = isValidId(base) && base.size() <= kIdMax - 4 ? base : slugFor(Profile{});
    if (!QFileInfo::exists(pathFor(b)))
        return b;
    for (int n = 2;; ++n) {
        const QString id = QStringLiteral("%1-%2").arg(b).arg(n);
        if (!QFileInfo::exists(pathFor(id)))
            return id;
    }
}

QString ProfileStore::pathFor(const QString &id) const
{
    return m_dir + QLatin1Char('/') + id + kSuffix;
}

ProfileStore::Read ProfileStore::readFile(const QString &path) const
{
    Read r;
    const QFileInfo info(path);
    r.exists = info.exists();
    if (!r.exists)
        return r;
    if (!info.isFile()) {
        r.error = tr("not a regular file");
        return r;
    }
    if (info.size() > kProfileMaxBytes) { // not read at all: it cannot be a profile
        r.parsed.problems << tr("%1 bytes, too large to be a profile (at most %2)")
                                 .arg(info.size()).arg(kProfileMaxBytes);
        return r;
    }
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        r.error = tr("cannot be read: %1").arg(f.errorString());
        return r;
    }
    r.bytes = f.readAll();
    r.parsed = parseProfile(r.bytes);
    return r;
}

ProfileStore::Listing ProfileStore::list() const
{
    Listing out;
    const QFileInfo dirInfo(m_dir);
    if (!dirInfo.exists())
        return out; // nothing saved yet
    if (!dirInfo.isDir()) {
        out.error = tr("%1 is not a directory").arg(m_dir);
        return out;
    }
    const QDir dir(m_dir);
    const QStringList files =
        dir.entryList({QStringLiteral("*") + kSuffix}, QDir::Files | QDir::NoDotAndDotDot, QDir::Name);
    for (const QString &fileName : files) {
        if (!fileName.endsWith(kSuffix))
            continue; // the name filter ignores case; "X.JSON" is nothing of ours
        const QString id = fileName.chopped(kSuffix.size());
        if (!isValidId(id)) {
            out.damaged << Damaged{fileName, {tr("not a profile file name (a-z, 0-9 and - "
                                                             "before .json)")}};
            continue;
        }
        const Read r = readFile(dir.filePath(fileName));
        if (!r.error.isEmpty()) {
            out.damaged << Damaged{fileName, {r.error}};
        } else if (!r.parsed.profile) {
            out.damaged << Damaged{fileName, r.parsed.problems};
        } else {
            const Profile &p = *r.parsed.profile;
            out.profiles << Entry{id, fileName, p.name, p.person, p.setting, r.parsed.schema};
        }
    }
    // By id: a file name order would put "ana-2.json" before "ana.json".
    std::sort(out.profiles.begin(), out.profiles.end(),
              [](const Entry &a, const Entry &b) { return a.id < b.id; });
    return out;
}

ProfileStore::Loaded ProfileStore::load(const QString &id) const
{
    Loaded out;
    if (!isValidId(id)) {
        out.error = tr("\"%1\" is not a profile id").arg(id);
        return out;
    }
    const QString fileName = id + kSuffix;
    const Read r = readFile(pathFor(id));
    out.schema = r.parsed.schema;
    if (!r.exists)
        out.error = tr("%1: no such profile in %2").arg(fileName, m_dir);
    else if (!r.error.isEmpty())
        out.error = QStringLiteral("%1: %2").arg(fileName, r.error);
    else if (!r.parsed.profile)
        out.error = QStringLiteral("%1: %2").arg(fileName, joined(r.parsed.problems));
    if (!out.error.isEmpty())
        return out;
    out.profile = r.parsed.profile;
    out.profile->id = id;
    return out;
}

ProfileStore::Result ProfileStore::save(const Profile &p)
{
    Result out;
    const QStringList problems = p.problems();
    if (!problems.isEmpty()) {
        out.error = tr("not saved: %1").arg(joined(problems));
        return out;
    }
    if (!p.id.isEmpty() && !isValidId(p.id)) {
        out.error = tr("not saved: \"%1\" is not a profile id").arg(p.id);
        return out;
    }
    return write(p.id.isEmpty() ? freeId(slugFor(p)) : p.id, p);
}

ProfileStore::Result ProfileStore::write(const QString &id, const Profile &p)
{
    Result out;
    const QString fileName = id + kSuffix;
    if (!QDir().mkpath(m_dir)) {
        out.error = tr("not saved: cannot create the directory %1").arg(m_dir);
        return out;
    }
    const QString path = pathFor(id);
    const Read old = readFile(path);
    if (old.exists && !old.error.isEmpty()) {
        out.error = tr("not saved: %1 %2; it is left as it is").arg(fileName, old.error);
        return out;
    }
    if (old.exists && !old.parsed.profile) {
        out.error = tr("not saved: %1 is damaged (%2) and is left untouched; repair or "
                                   "remove it by hand, or save under another name")
                        .arg(fileName, joined(old.parsed.problems));
        return out;
    }
    const QByteArray bytes = toJson(p);
    out.id = id;
    if (old.exists && old.bytes == bytes)
        return out; // already so on disk: the .bak keeps the version before

    QSaveFile f(path); // never writes in place: without a temporary file, open() fails
    if (!f.open(QIODevice::WriteOnly | QIODevice::Unbuffered)) {
        out.error = tr("not saved: cannot write in %1: %2").arg(m_dir, f.errorString());
        return out;
    }
    QString why;
    if (!writeFully(f, bytes, why)) {
        out.error = tr("not saved: writing %1 failed: %2; the previous version is unchanged")
                        .arg(fileName, why);
        f.cancelWriting(); // the temporary goes with f
        return out;
    }
    const QString bakNew = path + kBakNew;
    if (old.exists) {
        QFile::remove(bakNew); // the leftover of an interrupted save, ours to drop
        if (!keepPrevious(path, bakNew, old.bytes, why)) {
            f.cancelWriting();
            out.error = tr("not saved: cannot keep the previous version of %1: %2")
                            .arg(fileName, why);
            return out;
        }
    }
    if (!f.commit()) {
        QFile::remove(bakNew);
        out.error = tr("not saved: writing %1 failed: %2; the previous version is unchanged")
                        .arg(fileName, f.errorString());
        return out;
    }
    if (old.exists && !replaceFile(bakNew, path + kBak, why))
        out.warning = tr("saved, but the previous version could not become %1.bak (%2); "
                                     "it is in %1.bak.new")
                          .arg(fileName, why);
    return out;
}

QString ProfileStore::remove(const QString &id)
{
    if (!isValidId(id))
        return tr("\"%1\" is not a profile id").arg(id);
    const QString fileName = id + kSuffix;
    const QString path = pathFor(id);
    const Read r = readFile(path);
    if (!r.exists)
        return tr("%1: no such profile").arg(fileName);
    if (!r.error.isEmpty() || !r.parsed.profile)
        return tr("%1 is damaged (%2) and is left untouched; repair or remove it by hand")
            .arg(fileName, r.error.isEmpty() ? joined(r.parsed.problems) : r.error);
    QString why;
    if (!replaceFile(path, path + kBak, why))
        return tr("cannot remove %1: %2").arg(fileName, why);
    return {};
}

ProfileStore::Result ProfileStore::importFile(const QString &path)
{
    Result out;
    const QString fileName = QFileInfo(path).fileName();
    const Read r = readFile(path);
    if (!r.exists)
        out.error = tr("not imported: %1: no such file").arg(path);
    else if (!r.error.isEmpty())
        out.error = tr("not imported: %1: %2").arg(fileName, r.error);
    else if (!r.parsed.profile)
        out.error = tr("not imported: %1: %2").arg(fileName, joined(r.parsed.problems));
    if (!out.error.isEmpty())
        return out;

    Profile p = *r.parsed.profile;
    p.id = freeId(slugFor(p));
    if (QFileInfo::exists(pathFor(p.id))) { // cannot happen unless another program wrote it
        out.error = tr("not imported: %1 appeared meanwhile").arg(p.id + kSuffix);
        return out;
    }
    return write(p.id, p);
}

QString ProfileStore::exportTo(const QString &id, const QString &path) const
{
    const Loaded l = load(id);
    if (!l.profile)
        return tr("not exported: %1").arg(l.error);
    const QByteArray bytes = toJson(*l.profile);
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Unbuffered))
        return tr("not exported: cannot write %1: %2").arg(path, f.errorString());
    QString why;
    if (!writeFully(f, bytes, why)) {
        f.cancelWriting();
        return tr("not exported: writing %1 failed: %2").arg(path, why);
    }
    if (!f.commit())
        return tr("not exported: writing %1 failed: %2").arg(path, f.errorString());
    return {};
}

} // namespace spoonful
