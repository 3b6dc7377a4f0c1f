// profilestore.h - the pose library on disk: one JSON file per profile in one directory.
//
// Files are <id>.json (id: a-z, 0-9 and '-'), written atomically with QSaveFile; before a file is
// replaced, the version it held (which parsed and validated, or it would not be replaced) is kept
// as <id>.json.bak. A file that does not parse or validate is reported with its name and the
// problem and is never renamed, rewritten or deleted by the store. docs/profiles.md has the rules.
#ifndef SPOONFUL_CORE_PROFILESTORE_H
#define SPOONFUL_CORE_PROFILESTORE_H

#include <QList>
#include <QString>

#include <optional>

#include <QCoreApplication>

#include "profile.h"

namespace spoonful {

class ProfileStore {
    Q_DECLARE_TR_FUNCTIONS(spoonful::ProfileStore)
public:
    // QStandardPaths::AppDataLocation + "/profiles".
    static QString defaultDirectory();

    explicit ProfileStore(const QString &directory = defaultDirectory());
    QString directory() const { return m_dir; }

    struct Entry {
        QString id;       // "ana-wheelchair"
        QString fileName; // "ana-wheelchair.json"
        QString name, person, setting;
        int schema = 0;   // 1: an old file, migrated when read (saving writes schema 2)
    };
    struct Damaged {
        QString fileName;  // "ana-bed.json"
        QStringList problems;
        QString message() const; // "ana-bed.json: not valid JSON at line 3, column 5 ..."
    };
    struct Listing {
        QList<Entry> profiles; // the good ones, by id
        QList<Damaged> damaged;// the others, left as they are
        QString error;         // the directory could not be read (a missing one is just empty)
    };
    Listing list() const;

    struct Loaded {
        std::optional<Profile> profile; // with its id set
        int schema = 0;                 // what the file said; 1 means it was migrated
        QString error;                  // file name and problem when there is no profile
    };
    Loaded load(const QString &id) const;

    struct Result {
        QString id;      // the profile's id after a save or an import
        QString error;   // empty on success
        QString warning; // success, but something to tell (e.g. the .bak could not be kept)
        bool ok() const { return error.isEmpty(); }
    };
    // Saves under p.id, replacing that profile (its previous version becomes the .bak); with an
    // empty id, under a new id from the name that no file holds yet. An invalid profile, a bad
    // id, or a damaged file under that id are refused and nothing changes.
    Result save(const Profile &p);
    // The profile file becomes <id>.json.bak (so it can be got back by hand). Damaged files are
    // not touched. Returns an error message, empty on success.
    QString remove(const QString &id);
    // Reads any file (schema 1 or 2), validates it, and stores it as schema 2 under a new id:
    // never over an existing profile. The source is only read.
    Result importFile(const QString &path);
    // Writes the profile (schema 2) to path, atomically. Returns an error message or empty.
    QString exportTo(const QString &id, const QString &path) const;

    static bool isValidId(const QString &id);
    // "Ana", "wheelchair" -> "ana-wheelchair"; the display name when person or setting is empty.
    static QString slugFor(const Profile &p);
    // base, or base-2, base-3 ... whichever has no file yet.
    QString freeId(const QString &base) const;
    QString pathFor(const QString &id) const;

private:
    struct Read {
        bool exists = false;
        QByteArray bytes;
        ParsedProfile parsed;
        QString error; // could not be read at all
    };
    Read readFile(const QString &path) const;
    Result write(const QString &id, const Profile &p);

    QString m_dir;
};

} // namespace spoonful

#endif
