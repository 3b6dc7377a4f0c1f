// profileupload.cpp - see profileupload.h.
#include "profileupload.h"

#include "foodnames.h"
#include "robotclient.h"
#include "robotwords.h"

#include <algorithm>

namespace spoonful {

namespace {

using proto::Setting;

Setting settingAt(int i) { return static_cast<Setting>(i); }
bool movesTheTable(Setting s) { return s >= Setting::Table && s <= Setting::Dir4; }

} // namespace

QString ProfileUpload::Step::what() const
{
    switch (kind) {
    case Kind::Value: return ProfileUpload::tr("setting %1").arg(settingName(settingAt(index)));
    case Kind::Food:
        return temporary ? ProfileUpload::tr("food %1 (a stand-in name while bowls trade names)")
                               .arg(index + 1)
                         : ProfileUpload::tr("food %1").arg(index + 1);
    case Kind::Pose: return ProfileUpload::tr("pose %1").arg(slotName(uint8_t(index)));
    }
    return QString();
}

// The table plane and the calibration go last, after the poses: the robot refuses a plane that
// would leave a pose below it, and a pose below its present plane, so whichever order fails
// first is tried again after the other.
QVector<ProfileUpload::Step> ProfileUpload::changes(const Profile &target, const Profile &robot)
{
    QVector<Step> steps;
    for (int i = 0; i < proto::kNumericSettings; ++i)
        if (!movesTheTable(settingAt(i)) && target.values[i] != robot.values[i])
            steps.push_back({Step::Kind::Value, i});
    // Renamed in an order the robot takes, by a stand-in name where names trade places.
    for (const FoodRename &r : foodRenames(robot.foods, target.foods))
        steps.push_back({Step::Kind::Food, r.bowl0, r.name, r.temporary});
    for (int slot = 0; slot < proto::kSlots; ++slot)
        if (target.poses[slot] != robot.poses[slot])
            steps.push_back({Step::Kind::Pose, slot});
    for (int i = 0; i < proto::kNumericSettings; ++i)
        if (movesTheTable(settingAt(i)) && target.values[i] != robot.values[i])
            steps.push_back({Step::Kind::Value, i});
    return steps;
}

ProfileUpload::ProfileUpload(RobotClient *client, const Profile &target, QObject *parent)
    : QObject(parent), client_(client)
{
    if (const std::optional<Settings> t = target.toSettings())
        target_ = *t;
    if (client)
        pending_ = changes(target, Profile::fromSettings(client->state()));
    total_ = int(std::count_if(pending_.begin(), pending_.end(),
                               [](const Step &s) { return !s.temporary; }));
}

void ProfileUpload::start(Done done)
{
    done_ = std::move(done);
    emit progress(0, total_);
    next();
}

void ProfileUpload::finish(bool ok, const QString &message)
{
    if (Done done = std::exchange(done_, nullptr))
        done(ok, message);
}

// One step at a time, each after the previous reply: a failure must stop what follows.
void ProfileUpload::next()
{
    RobotClient *c = client_;
    if (!c)
        return finish(false, tr("the connection is gone"));
    if (pending_.isEmpty() && !deferred_.isEmpty()) {
        if (!progressed_)
            return finish(false, tr("not uploaded: %1").arg(deferredWhy_));
        pending_ = deferred_;
        deferred_.clear();
        progressed_ = false;
    }
    QPointer<ProfileUpload> self(this);
    if (pending_.isEmpty()) {
        c->save([self](const RobotResult &r) {
            if (!self)
                return;
            if (r.ok)
                self->finish(true, tr("%1 change(s) sent and saved on the robot").arg(self->sent_));
            else
                self->finish(false, tr("the robot did not save: %1").arg(r.message()));
        });
        return;
    }
    send(pending_.takeFirst());
}

void ProfileUpload::send(const Step &step)
{
    QPointer<ProfileUpload> self(this);
    auto reply = [self, step](const RobotResult &r) {
        if (!self)
            return;
        if (r.ok && step.temporary) {
            self->progressed_ = true;
        } else if (r.ok) {
            ++self->sent_;
            self->progressed_ = true;
            emit self->progress(self->sent_, self->total_);
        } else if (!r.timedOut && !r.dropped && r.error == int(proto::Error::BelowTable)) {
            self->deferred_ << step;
            self->deferredWhy_ = tr("%1: %2 (the robot keeps the arm and every pose above its "
                                    "table plane)")
                                     .arg(step.what(), r.message());
        } else {
            return self->finish(false, tr("upload stopped at %1: %2 (%3); what was sent before it "
                                          "is in the robot's working memory, not saved")
                                           .arg(step.what(), r.message(), resultWords(r)));
        }
        self->next();
    };
    RobotClient *c = client_;
    switch (step.kind) {
    case Step::Kind::Value:
        c->setSetting(settingAt(step.index), target_.values[step.index], reply);
        break;
    case Step::Kind::Food:
        c->setFood(uint8_t(step.index), QString::fromLatin1(step.name), reply);
        break;
    case Step::Kind::Pose:
        c->setPose(uint8_t(step.index), target_.poses[step.index], reply);
        break;
    }
}

} // namespace spoonful
