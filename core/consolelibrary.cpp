// consolelibrary.cpp - ConsoleModel's pose-library side (consolemodel.h): the open profile,
// its edits (each checked and saved at once), new, imported and exported profiles.
#include "consolemodel.h"

#include <QSettings>

#include "robotclient.h"

namespace spoonful {

namespace {

constexpr char kLastProfileKey[] = "settings/lastProfile";

} // namespace

void ConsoleModel::setStoreDirectory(const QString &directory)
{
    store_ = ProfileStore(directory);
    open_ = false;
    profile_ = Profile();
    emit listingChanged();
    emit profileChanged();
    emit differencesChanged();
}

void ConsoleModel::setOpen(const Profile &p)
{
    profile_ = p;
    open_ = true;
    rememberLast();
    emit profileChanged();
    emit differencesChanged();
}

void ConsoleModel::rememberLast()
{
    QSettings().setValue(QLatin1String(kLastProfileKey), profile_.id);
}

QString ConsoleModel::openProfile(const QString &id)
{
    const ProfileStore::Loaded loaded = store_.load(id);
    if (!loaded.profile)
        return loaded.error;
    setOpen(*loaded.profile);
    return QString();
}

QString ConsoleModel::ensureProfile(const QString &preferredId)
{
    if (open_)
        return QString();
    QStringList tries;
    tries << preferredId << QSettings().value(QLatin1String(kLastProfileKey)).toString();
    const ProfileStore::Listing l = store_.list();
    if (!l.profiles.isEmpty())
        tries << l.profiles.first().id;
    for (const QString &id : tries)
        if (!id.isEmpty() && openProfile(id).isEmpty())
            return QString();
    // A first start: the robot's values if it is here (so nothing differs), else the factory's.
    return createProfile(tr("My robot"), QString(), QString(),
                         robotReady() ? Source::Robot : Source::Defaults)
        .error;
}

ProfileStore::Result ConsoleModel::createProfile(const QString &name, const QString &person,
                                                 const QString &setting, Source from)
{
    ProfileStore::Result r;
    Profile p;
    switch (from) {
    case Source::Robot:
        if (!robotReady()) {
            r.error = tr("not created: no robot is connected to take the values from");
            return r;
        }
        p = Profile::fromSettings(client()->state());
        break;
    case Source::Current:
        if (!open_) {
            r.error = tr("not created: no profile is open to copy");
            return r;
        }
        p = profile_;
        break;
    case Source::Defaults:
        p = Profile::defaults();
        break;
    }
    p.id.clear();
    p.name = name.trimmed();
    p.person = person.trimmed();
    p.setting = setting.trimmed();
    p.notes.clear();
    if (p.name.isEmpty()) {
        r.error = tr("not created: a profile needs a name");
        return r;
    }
    r = store_.save(p);
    if (!r.ok())
        return r;
    emit listingChanged();
    const QString error = openProfile(r.id);
    if (!error.isEmpty())
        r.error = error;
    return r;
}

QString ConsoleModel::saveProfile(const Profile &p)
{
    const ProfileStore::Result r = store_.save(p);
    if (!r.ok())
        return r.error;
    profile_ = p;
    emit profileChanged();
    emit differencesChanged();
    return QString();
}

QString ConsoleModel::describeProfile(const QString &name, const QString &person,
                                      const QString &setting, const QString &notes)
{
    if (!open_)
        return tr("no profile is open");
    if (name.trimmed().isEmpty())
        return tr("a profile needs a name");
    Profile p = profile_;
    p.name = name.trimmed();
    p.person = person.trimmed();
    p.setting = setting.trimmed();
    p.notes = notes;
    if (p == profile_)
        return QString();
    const QString error = saveProfile(p);
    if (error.isEmpty())
        emit listingChanged();
    return error;
}

QString ConsoleModel::setValue(proto::Setting s, int value)
{
    if (!open_)
        return tr("no profile is open");
    if (int(s) >= proto::kNumericSettings)
        return tr("not a numeric setting");
    if (profile_.value(s) == value)
        return QString();
    Profile p = profile_;
    p.setValue(s, value);
    const QStringList problems = p.problems();
    if (!problems.isEmpty())
        return problems.join(QLatin1Char('\n'));
    return saveProfile(p);
}

QString ConsoleModel::setFood(uint8_t bowl0, const QString &name)
{
    if (!open_)
        return tr("no profile is open");
    if (bowl0 >= proto::kMaxBowls)
        return tr("there is no such bowl");
    const FoodNameCheck c = checkFoodName(name, bowl0, profile_.foods);
    if (c.verdict != FoodNameCheck::Verdict::Acceptable)
        return tr("Food %1: %2").arg(bowl0 + 1).arg(c.reason);
    if (profile_.foods[bowl0] == c.name)
        return QString();
    Profile p = profile_;
    p.foods[bowl0] = c.name;
    return saveProfile(p);
}

QString ConsoleModel::setFoods(const FoodNames &names)
{
    if (!open_)
        return tr("no profile is open");
    FoodNames wanted;
    for (int b = 0; b < proto::kMaxBowls; ++b)
        wanted[b] = checkFoodName(names[b]).name;
    for (uint8_t b = 0; b < proto::kMaxBowls; ++b) {
        const FoodNameCheck c = checkFoodName(names[b], b, wanted);
        if (c.verdict != FoodNameCheck::Verdict::Acceptable)
            return tr("Food %1: %2").arg(b + 1).arg(c.reason);
    }
    if (profile_.foods == wanted)
        return QString();
    Profile p = profile_;
    p.foods = wanted;
    return saveProfile(p);
}

QString ConsoleModel::setPose(uint8_t slot, const Profile::Pose &pose)
{
    if (!open_)
        return tr("no profile is open");
    if (slot >= proto::kSlots)
        return tr("there is no such pose slot");
    if (profile_.poses[slot] == pose)
        return QString();
    Profile p = profile_;
    p.poses[slot] = pose;
    const QStringList problems = p.problems();
    if (!problems.isEmpty())
        return problems.join(QLatin1Char('\n'));
    return saveProfile(p);
}

ProfileStore::Result ConsoleModel::importFile(const QString &path)
{
    ProfileStore::Result r = store_.importFile(path);
    if (!r.ok())
        return r;
    emit listingChanged();
    const QString error = openProfile(r.id);
    if (!error.isEmpty())
        r.error = error;
    return r;
}

QString ConsoleModel::exportTo(const QString &path) const
{
    if (!open_)
        return tr("no profile is open");
    return store_.exportTo(profile_.id, path);
}

QString ConsoleModel::takeRobotValues()
{
    if (!robotReady())
        return tr("no robot is connected");
    if (!open_)
        return tr("no profile is open");
    Profile p = Profile::fromSettings(client()->state());
    p.id = profile_.id;
    p.name = profile_.name;
    p.person = profile_.person;
    p.setting = profile_.setting;
    p.notes = profile_.notes;
    if (p == profile_)
        return QString();
    return saveProfile(p);
}

} // namespace spoonful
