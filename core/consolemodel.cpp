// consolemodel.cpp - see consolemodel.h.
#include "consolemodel.h"

#include <QSettings>

#include <algorithm>
#include <cmath>

#include "connection.h"
#include "robotclient.h"
#include "robotwords.h"

namespace spoonful {

namespace {

using proto::Setting;

constexpr char kLastProfileKey[] = "settings/lastProfile";

Setting settingAt(int i) { return static_cast<Setting>(i); }
bool movesTheTable(Setting s) { return s >= Setting::Table && s <= Setting::Dir4; }

int bowlsInUse(const Settings &s)
{
    return qBound(1, int(s.value(Setting::Bowls)), int(proto::kMaxBowls));
}

QString slotLabel(uint8_t slot) { return slotName(slot); }

} // namespace

// --- Rules taken from the settings ---------------------------------------------------------

double tableInchesOf(const Settings &s) { return s.value(Setting::Table) / 10.0; }

PathRules pathRulesOf(const Settings &s)
{
    PathRules r;
    r.tableInches = tableInchesOf(s);
    return r;
}

ServoPose poseOf(const Settings &s, uint8_t slot)
{
    ServoPose p{};
    if (slot < proto::kSlots)
        std::copy(s.poses[slot], s.poses[slot] + proto::kJoints, p.begin());
    return p;
}

ServoPose poseOf(const proto::Telemetry &t)
{
    ServoPose p{};
    std::copy(t.joints, t.joints + proto::kJoints, p.begin());
    return p;
}

QVector<PathPoint> taughtCycle(const Settings &s, uint8_t bowl0, int replaceSlot,
                               const ServoPose &replacement)
{
    QVector<PathPoint> points;
    if (bowl0 >= proto::kMaxBowls)
        return points;
    auto add = [&](uint8_t slot, bool carrying) {
        PathPoint p;
        const bool replaced = slot == replaceSlot;
        p.pose = replaced ? replacement : poseOf(s, slot);
        p.name = replaced ? slotLabel(slot) + QStringLiteral(" (new)") : slotLabel(slot);
        p.carrying = carrying;
        points << p;
    };
    add(proto::kSlotRest, false);
    for (uint8_t phase = 0; phase < proto::kPhases; ++phase)
        add(proto::bowlSlot(bowl0, phase), phase == proto::Lift); // lift -> mouth carries food
    add(proto::kSlotMouth, false);
    add(proto::kSlotRest, false);
    return points;
}

QVector<uint8_t> bowlsUsing(const Settings &s, uint8_t slot)
{
    QVector<uint8_t> bowls;
    if (slot == proto::kSlotRest || slot == proto::kSlotMouth) {
        for (int b = 0; b < bowlsInUse(s); ++b)
            bowls << uint8_t(b);
    } else if (slot < proto::kSlots) {
        bowls << uint8_t((slot - 2) / proto::kPhases);
    }
    return bowls;
}

PathCheck checkTaughtPose(const Settings &s, uint8_t slot, const ServoPose &pose)
{
    PathCheck none;
    if (slot >= proto::kSlots) {
        none.ok = false;
        none.reason = QStringLiteral("there is no such pose slot");
        return none;
    }
    for (uint8_t bowl0 : bowlsUsing(s, slot)) {
        PathCheck c = checkPath(taughtCycle(s, bowl0, slot, pose), pathRulesOf(s), calibrationOf(s));
        if (!c.ok) {
            c.reason = QStringLiteral("bowl %1: %2").arg(bowl0 + 1).arg(c.reason);
            return c;
        }
    }
    return none;
}

// --- Voice ---------------------------------------------------------------------------------

QByteArray voicePhrase(const QString &text)
{
    // As RobotClient::voice: the framing characters and control bytes become spaces.
    QByteArray t = text.toUtf8();
    for (char &c : t)
        if (c == '#' || c == '.' || c == '*' || uchar(c) < 0x20 || c == 0x7F)
            c = ' ';
    return t.simplified();
}

VoicePreview previewVoice(const QString &text, const Settings &robot)
{
    VoicePreview v;
    const QByteArray phrase = voicePhrase(text);
    if (phrase.size() > proto::kLineMax) {
        v.tooLong = true;
        v.match.kind = voice::Kind::None;
        return v;
    }
    const char *foods[proto::kMaxBowls];
    const int bowls = bowlsInUse(robot);
    char names[proto::kMaxBowls][proto::kFoodNameMax + 1];
    for (int b = 0; b < proto::kMaxBowls; ++b) {
        // The mirror may hold a name without its NUL only if it is 11 long: copy it bounded.
        qstrncpy(names[b], robot.foods[b], sizeof names[b]);
        foods[b] = b < bowls ? names[b] : "";
    }
    v.match = voice::match(phrase.constData(), uint8_t(phrase.size()), foods, proto::kMaxBowls);
    if (v.match.kind == voice::Kind::Food || v.match.kind == voice::Kind::Ambiguous) {
        v.bowl = v.match.food + 1;
        v.food = QString::fromLatin1(names[v.match.food]);
    }
    if (v.match.kind == voice::Kind::Ambiguous) {
        v.otherBowl = v.match.other + 1;
        v.otherFood = QString::fromLatin1(names[v.match.other]);
    }
    return v;
}

// --- The model -----------------------------------------------------------------------------

ConsoleModel *ConsoleModel::of(Connection *connection)
{
    if (!connection)
        return nullptr;
    auto *model = connection->findChild<ConsoleModel *>(QString(), Qt::FindDirectChildrenOnly);
    return model ? model : new ConsoleModel(connection, connection);
}

ConsoleModel::ConsoleModel(Connection *connection, QObject *parent)
    : QObject(parent), connection_(connection)
{
    if (RobotClient *c = client()) {
        connect(c, &RobotClient::stateChanged, this, &ConsoleModel::differencesChanged);
        connect(c, &RobotClient::statusChanged, this, &ConsoleModel::differencesChanged);
    }
}

Connection *ConsoleModel::connection() const { return connection_; }

RobotClient *ConsoleModel::client() const
{
    return connection_ ? connection_->client() : nullptr;
}

bool ConsoleModel::robotReady() const
{
    return client() && client()->status() == RobotClient::Status::Ready;
}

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
    return createProfile(QStringLiteral("My robot"), QString(), QString(),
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
            r.error = QStringLiteral("not created: no robot is connected to take the values from");
            return r;
        }
        p = Profile::fromSettings(client()->state());
        break;
    case Source::Current:
        if (!open_) {
            r.error = QStringLiteral("not created: no profile is open to copy");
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
        r.error = QStringLiteral("not created: a profile needs a name");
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
        return QStringLiteral("no profile is open");
    if (name.trimmed().isEmpty())
        return QStringLiteral("a profile needs a name");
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
        return QStringLiteral("no profile is open");
    if (int(s) >= proto::kNumericSettings)
        return QStringLiteral("not a numeric setting");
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
        return QStringLiteral("no profile is open");
    if (bowl0 >= proto::kMaxBowls)
        return QStringLiteral("there is no such bowl");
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
        return QStringLiteral("no profile is open");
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
        return QStringLiteral("no profile is open");
    if (slot >= proto::kSlots)
        return QStringLiteral("there is no such pose slot");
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
        return QStringLiteral("no profile is open");
    return store_.exportTo(profile_.id, path);
}

QList<Difference> ConsoleModel::differences() const
{
    if (!open_ || !robotReady())
        return {};
    return diff(profile_, Profile::fromSettings(client()->state()));
}

QString ConsoleModel::takeRobotValues()
{
    if (!robotReady())
        return QStringLiteral("no robot is connected");
    if (!open_)
        return QStringLiteral("no profile is open");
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

// --- Upload --------------------------------------------------------------------------------

namespace {

struct UploadStep {
    enum class Kind { Value, Food, Pose } kind;
    int index;            // setting, bowl or slot
    QByteArray name = {}; // Food: the name to send
    bool temporary = false; // Food: a stand-in while bowls trade names (not counted as a change)
    QString what() const
    {
        switch (kind) {
        case Kind::Value: return QStringLiteral("setting ") + settingName(settingAt(index));
        case Kind::Food:
            return temporary ? QStringLiteral("food %1 (a stand-in name while bowls trade names)").arg(index + 1)
                             : QStringLiteral("food %1").arg(index + 1);
        case Kind::Pose: return QStringLiteral("pose ") + slotName(uint8_t(index));
        }
        return QString();
    }
};

// Everything target holds that robot does not. The table plane and the calibration go last,
// after the poses: the robot refuses a plane that would leave a pose below it, and a pose
// below its present plane, so whichever order fails first is tried again after the other.
QVector<UploadStep> changes(const Profile &target, const Profile &robot)
{
    QVector<UploadStep> steps;
    for (int i = 0; i < proto::kNumericSettings; ++i)
        if (!movesTheTable(settingAt(i)) && target.values[i] != robot.values[i])
            steps.push_back({UploadStep::Kind::Value, i});
    // Renamed in an order the robot takes, by a stand-in name where names trade places.
    for (const FoodRename &r : foodRenames(robot.foods, target.foods))
        steps.push_back({UploadStep::Kind::Food, r.bowl0, r.name, r.temporary});
    for (int slot = 0; slot < proto::kSlots; ++slot)
        if (target.poses[slot] != robot.poses[slot])
            steps.push_back({UploadStep::Kind::Pose, slot});
    for (int i = 0; i < proto::kNumericSettings; ++i)
        if (movesTheTable(settingAt(i)) && target.values[i] != robot.values[i])
            steps.push_back({UploadStep::Kind::Value, i});
    return steps;
}

} // namespace

struct ConsoleModel::UploadRun {
    Settings target{};
    QVector<UploadStep> pending, deferred;
    QString deferredWhy;
    bool progressed = false;
    int sent = 0, total = 0;
    Done done;
};

void ConsoleModel::upload(Done done)
{
    auto fail = [&done](const QString &why) {
        if (done)
            done(false, why);
    };
    if (!robotReady())
        return fail(QStringLiteral("no robot is connected"));
    if (!open_)
        return fail(QStringLiteral("no profile is open"));
    if (uploading_)
        return fail(QStringLiteral("an upload is already under way"));
    const std::optional<Settings> target = profile_.toSettings();
    if (!target)
        return fail(QStringLiteral("the profile is not valid: ") + profile_.problems().join(QStringLiteral("; ")));
    // The robot would refuse such a name (error:16) half-way through: say why before anything goes.
    for (uint8_t b = 0; b < proto::kMaxBowls; ++b) {
        const FoodNameCheck name = checkFoodName(profile_.foods[b], b, profile_.foods);
        if (name.verdict != FoodNameCheck::Verdict::Acceptable || name.name != profile_.foods[b])
            return fail(tr("Food %1: %2").arg(b + 1).arg(name.reason.isEmpty() ? profile_.foods[b] : name.reason));
    }

    auto run = std::make_shared<UploadRun>();
    run->target = *target;
    run->pending = changes(profile_, Profile::fromSettings(client()->state()));
    run->total = int(std::count_if(run->pending.begin(), run->pending.end(),
                                   [](const UploadStep &s) { return !s.temporary; }));
    run->done = std::move(done);
    uploading_ = true;
    emit uploadProgress(0, run->total);
    uploadNext(run);
}

void ConsoleModel::uploadFinish(const std::shared_ptr<UploadRun> &run, bool ok, const QString &message)
{
    uploading_ = false;
    emit differencesChanged();
    if (run->done)
        run->done(ok, message);
}

// One step at a time, each after the previous reply: a failure must stop what follows.
void ConsoleModel::uploadNext(const std::shared_ptr<UploadRun> &run)
{
    RobotClient *c = client();
    if (!c)
        return uploadFinish(run, false, QStringLiteral("the connection is gone"));
    if (run->pending.isEmpty() && !run->deferred.isEmpty()) {
        if (!run->progressed)
            return uploadFinish(run, false, QStringLiteral("not uploaded: %1").arg(run->deferredWhy));
        run->pending = run->deferred;
        run->deferred.clear();
        run->progressed = false;
    }
    QPointer<ConsoleModel> self(this);
    if (run->pending.isEmpty()) {
        c->save([self, run](const RobotResult &r) {
            if (!self)
                return;
            if (r.ok)
                self->uploadFinish(run, true, QStringLiteral("%1 change(s) sent and saved on the robot").arg(run->sent));
            else
                self->uploadFinish(run, false, QStringLiteral("the robot did not save: %1").arg(r.message()));
        });
        return;
    }
    const UploadStep step = run->pending.takeFirst();
    auto reply = [self, run, step](const RobotResult &r) {
        if (!self)
            return;
        if (r.ok && step.temporary) {
            run->progressed = true;
        } else if (r.ok) {
            ++run->sent;
            run->progressed = true;
            emit self->uploadProgress(run->sent, run->total);
        } else if (!r.timedOut && !r.dropped && r.error == int(proto::Error::BelowTable)) {
            run->deferred << step;
            run->deferredWhy = QStringLiteral("%1: %2 (the robot keeps the arm and every pose above its "
                                              "table plane)")
                                   .arg(step.what(), r.message());
        } else {
            return self->uploadFinish(run, false,
                                      QStringLiteral("upload stopped at %1: %2 (%3); what was sent before it is "
                                                     "in the robot's working memory, not saved")
                                          .arg(step.what(), r.message(), resultWords(r)));
        }
        self->uploadNext(run);
    };
    switch (step.kind) {
    case UploadStep::Kind::Value:
        c->setSetting(settingAt(step.index), run->target.values[step.index], reply);
        break;
    case UploadStep::Kind::Food:
        c->setFood(uint8_t(step.index), QString::fromLatin1(step.name), reply);
        break;
    case UploadStep::Kind::Pose:
        c->setPose(uint8_t(step.index), run->target.poses[step.index], reply);
        break;
    }
}

// --- Teaching ------------------------------------------------------------------------------

void ConsoleModel::teach(uint8_t slot, Done done)
{
    auto fail = [&done](const QString &why) {
        if (done)
            done(false, why);
    };
    RobotClient *c = client();
    if (!robotReady() || !c->hasTelemetry())
        return fail(QStringLiteral("no robot is connected"));
    if (slot >= proto::kSlots)
        return fail(QStringLiteral("there is no such pose slot"));
    const proto::State state = c->telemetry().state;
    if (state != proto::State::Idle && state != proto::State::Held)
        return fail(QStringLiteral("the arm is still moving: wait until it holds still"));
    const ServoPose pose = poseOf(c->telemetry());
    const PathCheck check = checkTaughtPose(c->state(), slot, pose);
    if (!check.ok)
        return fail(check.reason);

    const ServoPose before = poseOf(c->state(), slot);
    QPointer<ConsoleModel> self(this);
    c->teach(slot, [self, slot, pose, before, done](const RobotResult &r) {
        auto report = [&done](bool ok, const QString &message) {
            if (done)
                done(ok, message);
        };
        if (!self || !self->client())
            return report(false, QStringLiteral("the connection is gone"));
        RobotClient *robot = self->client();
        if (!r.ok)
            return report(false, QStringLiteral("the robot refused: %1").arg(r.message()));
        const ServoPose taken = poseOf(robot->state(), slot);
        if (taken != pose) {
            // The arm moved between the check and "here": check what the robot took instead.
            const PathCheck again = checkTaughtPose(robot->state(), slot, taken);
            if (!again.ok) {
                robot->setPose(slot, before.data());
                return report(false, again.reason + QStringLiteral(" (the pose was put back)"));
            }
        }
        QString warning;
        self->ensureProfile();
        if (self->open_) {
            Profile p = self->profile_;
            std::copy(taken.begin(), taken.end(), p.poses[slot].begin());
            if (slot == proto::kSlotMouth)
                p.setValue(Setting::MouthZ, robot->state().value(Setting::MouthZ));
            warning = self->saveProfile(p);
        }
        report(true, warning.isEmpty() ? QString()
                                       : QStringLiteral("taught, but the profile was not saved: ") + warning);
    });
}

struct ConsoleModel::FoodRun {
    QVector<FoodRename> steps;
    FoodNames wanted;
    Done done;
};

void ConsoleModel::sendFood(uint8_t bowl0, const QString &name, Done done)
{
    if (bowl0 >= proto::kMaxBowls) {
        if (done)
            done(false, QStringLiteral("there is no such bowl"));
        return;
    }
    if (!robotReady()) {
        if (done)
            done(false, QStringLiteral("no robot is connected"));
        return;
    }
    FoodNames names = foodNamesOf(client()->state());
    names[bowl0] = name;
    sendFoods(names, std::move(done));
}

void ConsoleModel::sendFoods(const FoodNames &names, Done done)
{
    auto fail = [&done](const QString &why) {
        if (done)
            done(false, why);
    };
    if (!robotReady())
        return fail(QStringLiteral("no robot is connected"));
    FoodNames wanted;
    for (int b = 0; b < proto::kMaxBowls; ++b)
        wanted[b] = checkFoodName(names[b]).name;
    for (uint8_t b = 0; b < proto::kMaxBowls; ++b) {
        const FoodNameCheck check = checkFoodName(names[b], b, wanted);
        if (check.verdict != FoodNameCheck::Verdict::Acceptable)
            return fail(tr("Food %1: %2").arg(b + 1).arg(check.reason));
    }
    auto run = std::make_shared<FoodRun>();
    run->steps = foodRenames(foodNamesOf(client()->state()), wanted);
    run->wanted = wanted;
    run->done = std::move(done);
    foodNext(run);
}

// One rename after another, each after the robot's ok: a refusal stops the rest.
void ConsoleModel::foodNext(const std::shared_ptr<FoodRun> &run)
{
    auto report = [&run](bool ok, const QString &message) {
        if (run->done)
            run->done(ok, message);
    };
    RobotClient *c = client();
    if (!c)
        return report(false, QStringLiteral("the connection is gone"));
    if (run->steps.isEmpty()) {
        QString warning;
        ensureProfile();
        if (open_ && profile_.foods != run->wanted) {
            Profile p = profile_;
            p.foods = run->wanted;
            warning = saveProfile(p);
        }
        return report(true, warning);
    }
    const FoodRename step = run->steps.takeFirst();
    QPointer<ConsoleModel> self(this);
    c->setFood(step.bowl0, QString::fromLatin1(step.name), [self, run, step](const RobotResult &r) {
        if (!self) {
            if (run->done)
                run->done(false, QStringLiteral("the connection is gone"));
            return;
        }
        if (r.ok)
            return self->foodNext(run);
        if (run->done)
            run->done(false, step.temporary
                                 ? tr("Food %1: the robot refused a stand-in name on the way to the new names: %2")
                                       .arg(step.bowl0 + 1).arg(resultWords(r))
                                 : tr("Food %1: the robot refused: %2").arg(step.bowl0 + 1).arg(resultWords(r)));
    });
}

} // namespace spoonful
