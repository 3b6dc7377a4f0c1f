// fuzz_profile - the console's profile loader (JSON, schema 1 and 2) on arbitrary bytes.
//
// Input: the bytes of a profile file.
// Asserts: parseProfile never crashes and gives either a profile or problems (never both, never
// neither); a profile it gives validates (problems() empty), has robot settings the firmware
// accepts (toSettings, validSettings), and written with toJson reads back equal, as schema 2,
// and writes the same text again. The same bytes as a file in a ProfileStore load exactly when
// they parse, to the same profile; a loaded profile saves (keeping the old file as .bak) and
// loads back equal.
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <cstddef>
#include <cstdint>

#include "check.h"
#include "profile.h"
#include "profilestore.h"

using namespace spoonful;

namespace {
QTemporaryDir *dir = nullptr;
}

extern "C" int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    static QCoreApplication app(*argc, *argv);
    dir = new QTemporaryDir(QDir::tempPath() + QStringLiteral("/spoonful-fuzz-profile-XXXXXX"));
    return dir->isValid() ? 0 : 1;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > size_t(kProfileMaxBytes) + 16)
        return 0;
    const QByteArray bytes(reinterpret_cast<const char *>(data), int(size));
    ParsedProfile parsed = parseProfile(bytes);
    FUZZ_CHECK(parsed.profile.has_value() != !parsed.problems.isEmpty(), "a profile and %d problems",
               int(parsed.problems.size()));
    if (parsed.profile) {
        const Profile &p = *parsed.profile;
        FUZZ_CHECK(p.problems().isEmpty(), "parsed profile has problems: %s", qPrintable(p.problems().join("; ")));
        std::optional<Settings> s = p.toSettings();
        FUZZ_CHECK(s.has_value() && validSettings(*s), "a valid profile the firmware would refuse");
        FUZZ_CHECK(Profile::fromSettings(*s).poses == p.poses && Profile::fromSettings(*s).values == p.values &&
                       Profile::fromSettings(*s).foods == p.foods,
                   "the robot part does not survive toSettings/fromSettings");
        const QByteArray json = toJson(p);
        ParsedProfile again = parseProfile(json);
        FUZZ_CHECK(again.profile.has_value(), "toJson output does not parse: %s\n%s",
                   qPrintable(again.problems.join("; ")), json.constData());
        FUZZ_CHECK(again.schema == kProfileSchema, "toJson wrote schema %d", again.schema);
        FUZZ_CHECK(*again.profile == p, "the profile does not read back equal:\n%s", json.constData());
        FUZZ_CHECK(toJson(*again.profile) == json, "toJson is not stable");
    }

    // The same bytes as a file of the pose library.
    ProfileStore store(dir->path());
    const QString id = QStringLiteral("fuzz");
    for (const QString &name : QDir(dir->path()).entryList(QDir::Files))
        QFile::remove(dir->filePath(name));
    {
        QFile f(store.pathFor(id));
        FUZZ_CHECK(f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size(), "cannot write the file");
    }
    ProfileStore::Loaded loaded = store.load(id);
    FUZZ_CHECK(loaded.profile.has_value() == parsed.profile.has_value(), "the store %s what parseProfile %s",
               loaded.profile ? "loads" : "refuses", parsed.profile ? "accepts" : "refuses");
    store.list();
    if (loaded.profile) {
        FUZZ_CHECK(loaded.profile->id == id, "loaded under another id");
        FUZZ_CHECK(*loaded.profile == *parsed.profile, "the store loads another profile than parseProfile");
        ProfileStore::Result saved = store.save(*loaded.profile);
        FUZZ_CHECK(saved.ok() && saved.id == id, "a loaded profile does not save: %s", qPrintable(saved.error));
        ProfileStore::Loaded back = store.load(id);
        FUZZ_CHECK(back.profile && *back.profile == *loaded.profile, "a saved profile does not load back equal");
    }
    return 0;
}
