// cmd_profile.cpp - spoonful-cli commands that keep a robot's setup in profile files:
// download, diff, upload. Profiles go through core's Profile format (docs/profiles.md); what is
// uploaded passes the path check and the food-name rule first.
#include <QDate>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <algorithm>

#include "robotcommands.h"
#include "describe.h"
#include "foodnames.h"
#include "profile.h"

namespace spoonful {
namespace cli {

namespace {

// Reads and validates a profile file; prints every problem as "FILE: problem".
std::optional<Profile> readProfile(Context &c, const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        fail(c, Usage, QStringLiteral("%1: %2").arg(path, f.errorString()));
        return std::nullopt;
    }
    if (f.size() > kProfileMaxBytes) {
        fail(c, Usage, QStringLiteral("%1: larger than %2 bytes, not a profile").arg(path).arg(kProfileMaxBytes));
        return std::nullopt;
    }
    const ParsedProfile parsed = parseProfile(f.readAll());
    if (parsed.profile)
        return parsed.profile;
    for (const QString &problem : parsed.problems)
        fail(c, Usage, QStringLiteral("%1: %2").arg(path, problem));
    if (parsed.problems.isEmpty())
        fail(c, Usage, QStringLiteral("%1: not a profile").arg(path));
    return std::nullopt;
}

QString slotText(int slot) { return QString::fromLatin1(wire::slotName(uint8_t(slot))); }
QString settingText(int id) { return QString::fromLatin1(wire::settingName(proto::Setting(id))); }

} // namespace

// --- download ------------------------------------------------------------------------------

int runDownload(Context &c)
{
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("The profile file to write (replaced); - for stdout."));
    p.addOption({QStringLiteral("name"), QStringLiteral("The profile's display name."), QStringLiteral("text")});
    p.addOption({QStringLiteral("person"), QStringLiteral("Who it is for."), QStringLiteral("text")});
    p.addOption({QStringLiteral("setting"), QStringLiteral("Where: wheelchair, bed, ..."), QStringLiteral("text")});
    LinkOptions lo;
    int r = begin(c, p, QStringLiteral("Writes the robot's whole state (18 poses, every setting, the food names)\n"
                                       "as a profile file (schema 2, docs/profiles.md), atomically."),
                  lo);
    if (r >= 0)
        return r;
    const QStringList args = positionals(p);
    if (args.size() != 1)
        return fail(c, Usage, QStringLiteral("give one FILE"));
    const QString path = args[0];
    const bool toStdout = path == QLatin1String("-");
    if (!toStdout && !QFileInfo(QFileInfo(path).absolutePath()).isDir())
        return fail(c, Usage, QStringLiteral("%1: no such directory").arg(QFileInfo(path).absolutePath()));

    Session s(c, lo);
    if ((r = s.open()) != Ok)
        return r;
    Profile profile = Profile::fromSettings(s.client().state());
    profile.name = p.isSet(QStringLiteral("name"))
                       ? optionValue(p, QStringLiteral("name"))
                       : QStringLiteral("Robot (firmware %1), %2")
                             .arg(s.client().firmwareVersion(), QDate::currentDate().toString(Qt::ISODate));
    profile.person = optionValue(p, QStringLiteral("person"));
    profile.setting = optionValue(p, QStringLiteral("setting"));
    const QByteArray json = toJson(profile);
    if (toStdout) {
        c.out << json;
        return Ok;
    }
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(json) != json.size() || !out.commit())
        return fail(c, Usage, QStringLiteral("%1: %2").arg(path, out.errorString()));
    if (c.json)
        printJson(c, QJsonObject{{"file", path}, {"name", profile.name}});
    else
        c.out << "wrote " << path << " (" << profile.name << ")\n";
    return Ok;
}

// --- diff ----------------------------------------------------------------------------------

int runDiff(Context &c)
{
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("A profile file."));
    LinkOptions lo;
    int r = begin(c, p, QStringLiteral("Prints each pose, setting and food name in which the profile file and\n"
                                       "the robot differ (exit 1), or \"no differences\" (exit 0). A file that\n"
                                       "does not parse is reported (exit 2)."),
                  lo);
    if (r >= 0)
        return r;
    const QStringList args = positionals(p);
    if (args.size() != 1)
        return fail(c, Usage, QStringLiteral("give one FILE"));
    const std::optional<Profile> file = readProfile(c, args[0]);
    if (!file)
        return Usage;
    Session s(c, lo);
    if ((r = s.open()) != Ok)
        return r;
    const QList<Difference> d = diff(*file, Profile::fromSettings(s.client().state()));
    for (const Difference &x : d) {
        if (c.json)
            printJson(c, QJsonObject{{"what", x.what}, {"file", x.console}, {"robot", x.robot}});
        else
            c.out << x.what << ": file " << x.console << ", robot " << x.robot << '\n';
    }
    if (d.isEmpty()) {
        if (c.json)
            printJson(c, QJsonObject{{"differences", 0}});
        else
            c.out << "no differences\n";
    }
    return d.isEmpty() ? Ok : No;
}

// --- upload --------------------------------------------------------------------------------

namespace {

// One field to change on the robot, and how to put it back.
struct Change {
    QString what, from, to;
    std::function<void(RobotClient &, RobotClient::Callback)> apply, undo;
    int order = 0;      // see orderOf()
    bool quiet = false; // a stand-in name on the way: neither printed nor counted
};

// The firmware refuses a table or calibration value that would leave a taught pose below the
// table, and a pose below the present table: lowering the table goes first, raising it last.
QList<Change> changesFor(const Settings &robot, const Settings &want)
{
    QList<Change> out;
    const int table = int(proto::Setting::Table);
    for (int id = 0; id < proto::kNumericSettings; ++id) {
        const int from = robot.values[id], to = want.values[id];
        if (from == to)
            continue;
        Change ch;
        ch.what = QStringLiteral("setting %1").arg(settingText(id));
        ch.from = QString::number(from);
        ch.to = QString::number(to);
        const proto::Setting s = proto::Setting(id);
        ch.apply = [s, to](RobotClient &c, RobotClient::Callback cb) { c.setSetting(s, to, cb); };
        ch.undo = [s, from](RobotClient &c, RobotClient::Callback cb) { c.setSetting(s, from, cb); };
        ch.order = id == table ? (to < from ? 0 : 5) : id > table ? 3 : 2;
        out << ch;
    }
    // Renames in an order the robot takes, through a stand-in name where bowls trade names; each
    // undoes to the name the bowl had just before it, so undoing in reverse order fits as well.
    const FoodNames before = foodNamesOf(robot);
    FoodNames now = before;
    for (const FoodRename &step : foodRenames(now, foodNamesOf(want))) {
        const uint8_t b = step.bowl0;
        const QString from = now[b], to = QString::fromLatin1(step.name);
        now[b] = to;
        Change ch;
        ch.what = QStringLiteral("food %1").arg(b + 1);
        ch.from = before[b]; // as printed: the stand-in is never shown
        ch.to = to;
        ch.quiet = step.temporary;
        ch.apply = [b, to](RobotClient &c, RobotClient::Callback cb) { c.setFood(b, to, cb); };
        ch.undo = [b, from](RobotClient &c, RobotClient::Callback cb) { c.setFood(b, from, cb); };
        ch.order = 1;
        out << ch;
    }
    for (uint8_t slot = 0; slot < proto::kSlots; ++slot) {
        const ServoPose from = poseOf(robot, slot), to = poseOf(want, slot);
        if (from == to)
            continue;
        Change ch;
        ch.what = QStringLiteral("pose %1").arg(slotText(slot));
        ch.from = degreesList(from.data(), proto::kJoints, ' ');
        ch.to = degreesList(to.data(), proto::kJoints, ' ');
        ch.apply = [slot, to](RobotClient &c, RobotClient::Callback cb) { c.setPose(slot, to.data(), cb); };
        ch.undo = [slot, from](RobotClient &c, RobotClient::Callback cb) { c.setPose(slot, from.data(), cb); };
        ch.order = 4;
        out << ch;
    }
    std::stable_sort(out.begin(), out.end(), [](const Change &a, const Change &b) { return a.order < b.order; });
    return out;
}

} // namespace

int runUpload(Context &c)
{
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("A profile file."));
    p.addOption({QStringLiteral("save"), QStringLiteral("Save to the robot's EEPROM afterwards ($W).")});
    addToleranceOption(p);
    LinkOptions lo;
    int r = begin(c, p, QStringLiteral("Sends every pose, setting and food name in which the profile file\n"
                                       "differs from the robot. The file must parse and validate (else exit 2)\n"
                                       "and its feeding cycles must pass the path check (else exit 1); nothing\n"
                                       "is sent otherwise. If the robot refuses a change, the changes already\n"
                                       "made are put back (exit 5). Prints each change."),
                  lo);
    if (r >= 0)
        return r;
    double tolerance;
    if ((r = readTolerance(c, p, tolerance)) >= 0)
        return r;
    const QStringList args = positionals(p);
    if (args.size() != 1)
        return fail(c, Usage, QStringLiteral("give one FILE"));
    const std::optional<Profile> file = readProfile(c, args[0]);
    if (!file)
        return Usage;
    const std::optional<Settings> want = file->toSettings();
    if (!want)
        return fail(c, Usage, QStringLiteral("%1: not a valid profile").arg(args[0]));
    // The robot keeps every taught pose above its table, used or not: so does the file.
    PathRules rules;
    rules.tableInches = tableInchesOf(*want);
    for (int slot = 0; slot < proto::kSlots; ++slot) {
        PathPoint pt;
        pt.pose = poseOf(*want, uint8_t(slot));
        pt.name = slotText(slot);
        const PathCheck pc = checkPath({pt}, rules, calibrationOf(*want));
        if (!pc.ok)
            return fail(c, No, QStringLiteral("%1: nothing sent: %2").arg(args[0], pc.reason));
    }
    for (int b = 0; b < want->value(proto::Setting::Bowls); ++b) {
        const PathCheck pc = checkCycle(*want, uint8_t(b), tolerance);
        if (!pc.ok)
            return fail(c, No, QStringLiteral("%1: nothing sent: the cycle of bowl %2 fails: %3")
                                   .arg(args[0]).arg(b + 1).arg(pc.reason));
    }
    // The robot refuses a name voice could not order (error:16): the same rule, before sending.
    const FoodNames names = foodNamesOf(*want);
    for (uint8_t b = 0; b < proto::kMaxBowls; ++b) {
        const FoodNameCheck check = checkFoodName(names[b], b, names);
        if (check.verdict != FoodNameCheck::Verdict::Acceptable)
            return fail(c, No, QStringLiteral("%1: nothing sent: food %2 \"%3\": %4")
                                   .arg(args[0]).arg(b + 1).arg(names[b], check.reason));
    }

    Session s(c, lo);
    if ((r = s.open()) != Ok || (r = s.waitArm()) != Ok)
        return r;
    QList<Change> pending = changesFor(s.client().state(), *want);
    QList<Change> done;
    const int total = int(std::count_if(pending.begin(), pending.end(), [](const Change &ch) { return !ch.quiet; }));
    auto report = [&](const Change &ch) {
        if (ch.quiet)
            return;
        if (c.json)
            printJson(c, QJsonObject{{"what", ch.what}, {"robot", ch.from}, {"file", ch.to}});
        else
            c.out << ch.what << ": " << ch.from << " -> " << ch.to << '\n' << Qt::flush;
    };
    // Passes in order; a change refused only because of the table (error 11) may go through
    // once the others are in. Any other refusal ends the upload.
    RobotResult refusal;
    QString refused;
    while (!pending.isEmpty() && refused.isEmpty()) {
        QList<Change> again;
        for (const Change &ch : pending) {
            const RobotResult rr = s.call([&](RobotClient::Callback cb) { ch.apply(s.client(), cb); });
            if (rr.ok) {
                report(ch);
                done << ch;
            } else if (rr.error == int(proto::Error::BelowTable) && !rr.dropped && !rr.timedOut) {
                again << ch;
                refusal = rr;
            } else {
                refusal = rr;
                refused = ch.what;
                break;
            }
        }
        if (refused.isEmpty() && again.size() == pending.size())
            refused = again.first().what; // no progress: the table stands in the way
        pending = again;
    }
    if (!refused.isEmpty()) {
        if (s.interrupted() || s.down() || refusal.timedOut)
            return s.check(refusal, refused);
        int undone = 0;
        for (int i = done.size() - 1; i >= 0; --i) {
            const RobotResult rr = s.call([&](RobotClient::Callback cb) { done[i].undo(s.client(), cb); });
            undone += rr.ok ? 1 : 0;
        }
        QString msg = QStringLiteral("%1: the robot answered %2 (%3)").arg(refused, refusal.message(), resultWords(refusal));
        if (refusal.error == int(proto::Error::BelowTable))
            msg += QStringLiteral(" (the robot checks each change on its own against the table and the "
                                  "calibration in force; these changes only fit together)");
        msg += done.isEmpty() ? QStringLiteral("; nothing was changed")
               : undone == done.size()
                   ? QStringLiteral("; the %1 change(s) already made were put back").arg(done.size())
                   : QStringLiteral("; only %1 of the %2 change(s) already made could be put back")
                         .arg(undone).arg(done.size());
        return fail(c, Refused, msg);
    }
    const bool save = p.isSet(QStringLiteral("save"));
    if (save) {
        const RobotResult rr = s.call([&](RobotClient::Callback cb) { s.client().save(cb); });
        if ((r = s.check(rr, QStringLiteral("save"))) != Ok)
            return r;
    }
    if (c.json)
        printJson(c, QJsonObject{{"changes", total}, {"saved", save}});
    else
        c.out << "uploaded " << total << " change(s)" << (save ? ", saved" : ", not saved (--save keeps them)") << '\n';
    return Ok;
}

} // namespace cli
} // namespace spoonful
