// cmd_cycle.cpp - spoonful-cli commands about feeding cycles and their telemetry: feed, voice
// (a phrase that may start a cycle) and record (telemetry to CSV in core's Recorder format).
#include <QFile>
#include <QJsonArray>
#include <QTextStream>

#include "robotcommands.h"
#include "describe.h"
#include "recorder.h"
#include "robotevent.h"

namespace spoonful {
namespace cli {

namespace {

const QString kWait = QStringLiteral("wait");

// --- waiting for a feeding cycle -----------------------------------------------------------

// Collects the robot's "cycle N ..." events from before the request that starts a cycle (the
// first of them can arrive with its reply), and then waits for that cycle to end.
class CycleWatcher {
public:
    explicit CycleWatcher(Session &s) : s_(s), t0_(s.robotSeconds())
    {
        connection_ = QObject::connect(&s.client(), &RobotClient::eventReceived, [this](const QString &text) {
            const RobotEvent e = describeEvent(text);
            // A reset, a restart or a stop may be why a cycle is abandoned: said with the abort.
            if (e.is(proto::Event::Reset) || e.is(proto::Event::Stop) || e.is(proto::Event::Boot))
                cause_ = e.words;
            if (!e.is(proto::Event::Cycle))
                return;
            events_ << Event{text, e, s_.robotSeconds() - t0_};
            if (bowl_ > 0)
                flush();
        });
    }
    ~CycleWatcher() { QObject::disconnect(connection_); }

    // Prints the events of bowl (1-based) as they come, until "done" (Ok) or "abort" (Refused),
    // or maxMs (Timeout).
    int wait(int bowl, int maxMs)
    {
        bowl_ = bowl;
        flush();
        s_.setStopOnInterrupt(true);
        const Session::Wait w = s_.waitFor([this] { return done_ || aborted_; }, maxMs);
        if (w != Session::Wait::Done)
            return s_.waitCode(w, QStringLiteral("the cycle of bowl %1 had not ended after %2 s").arg(bowl).arg(maxMs / 1000.0));
        if (!aborted_)
            return Ok;
        return fail(s_.context(), Refused,
                    cause_.isEmpty() ? QStringLiteral("the cycle of bowl %1 was abandoned").arg(bowl)
                                     : QStringLiteral("the cycle of bowl %1 was abandoned (%2)").arg(bowl).arg(cause_));
    }

private:
    struct Event {
        QString text; // as the robot sent it
        RobotEvent event;
        double t;
    };
    void flush()
    {
        Context &c = s_.context();
        for (const Event &e : events_) {
            if (e.event.bowl != bowl_)
                continue;
            if (c.json)
                printJson(c, QJsonObject{{"event", e.text}, {"t", e.t}});
            else
                c.out << e.text << '\n' << Qt::flush;
            done_ = done_ || e.event.isCycle(proto::CycleEvent::Done);
            aborted_ = aborted_ || e.event.isCycle(proto::CycleEvent::Abort);
        }
        events_.clear();
    }

    Session &s_;
    double t0_;
    int bowl_ = 0;
    bool done_ = false, aborted_ = false;
    QString cause_; // the last reset, restart or stop, in words
    QList<Event> events_;
    QMetaObject::Connection connection_;
};

// Telemetry rows as core's Recorder writes them, timed by the session's clock: robot time,
// which on the simulator is simulated time (a run at --speed 50 gives the same CSV as one in
// real time).
class CsvWriter {
public:
    bool open(const QString &path, QString &why)
    {
        file_.setFileName(path);
        if (!file_.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
            why = QStringLiteral("%1: %2").arg(path, file_.errorString());
            return false;
        }
        stream_.setDevice(&file_);
        stream_ << Recorder::header() << '\n';
        return true;
    }
    // Rows from now on; with seconds > 0 none later than that (the simulator delivers telemetry
    // in steps of --speed ms: the last step may run past the end).
    void start(Session &s, double seconds = 0)
    {
        t0_ = s.robotSeconds();
        connection_ = QObject::connect(&s.client(), &RobotClient::telemetryReceived, [this, &s, seconds](const proto::Telemetry &t) {
            if (seconds > 0 && s.robotSeconds() - t0_ > seconds)
                return;
            stream_ << Recorder::row(s.robotSeconds() - t0_, t, s.client().state()) << '\n';
            ++rows_;
        });
    }
    // false with why when the file could not be written completely.
    bool finish(QString &why)
    {
        QObject::disconnect(connection_);
        stream_.flush();
        const bool ok = stream_.status() == QTextStream::Ok && file_.error() == QFileDevice::NoError;
        if (!ok)
            why = QStringLiteral("%1: write failed: %2").arg(file_.fileName(), file_.errorString());
        file_.close();
        return ok;
    }
    qint64 rows() const { return rows_; }
    double elapsed(Session &s) const { return s.robotSeconds() - t0_; }

private:
    QFile file_;
    QTextStream stream_;
    QMetaObject::Connection connection_;
    double t0_ = 0;
    qint64 rows_ = 0;
};

// --- feed, voice ---------------------------------------------------------------------------

void addCycleOptions(QCommandLineParser &p)
{
    p.addOption({kWait, QStringLiteral("Wait for the cycle to end, printing its events; Ctrl-C stops the arm.")});
    p.addOption({QStringLiteral("max"), QStringLiteral("With --wait: give up after this many seconds (default 600)."),
                 QStringLiteral("s")});
    p.addOption({QStringLiteral("record"), QStringLiteral("With --wait: telemetry of the cycle to this CSV file "
                                                          "(as the record command writes it)."),
                 QStringLiteral("file")});
}

struct CycleOptions {
    bool wait = false;
    int maxMs = 600000;
    QString record;
};

int readCycleOptions(Context &c, const QCommandLineParser &p, CycleOptions &o)
{
    o.wait = p.isSet(kWait);
    if (p.isSet(QStringLiteral("max"))) {
        double s = 0;
        if (!toNumber(optionValue(p, QStringLiteral("max")), s) || s <= 0 || s > 86400)
            return fail(c, Usage, QStringLiteral("--max wants seconds above 0"));
        o.maxMs = int(s * 1000);
    }
    o.record = optionValue(p, QStringLiteral("record"));
    if ((p.isSet(QStringLiteral("max")) || p.isSet(QStringLiteral("record"))) && !o.wait)
        return fail(c, Usage, QStringLiteral("--max and --record go with --wait"));
    return -1;
}

} // namespace

int runFeed(Context &c)
{
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("BOWL"), QStringLiteral("Bowl 1-4 (up to the robot's $bowls)."));
    addCycleOptions(p);
    LinkOptions lo;
    int r = begin(c, p, QStringLiteral("Starts a feeding cycle from BOWL ($F). With --wait, prints the cycle's\n"
                                       "events until \"cycle N done\" (exit 0) or \"cycle N abort\" (exit 5)."),
                  lo);
    if (r >= 0)
        return r;
    CycleOptions co;
    if ((r = readCycleOptions(c, p, co)) >= 0)
        return r;
    const QStringList args = positionals(p);
    bool ok = false;
    const int bowl = args.size() == 1 ? args[0].toInt(&ok) : 0;
    if (!ok || bowl < 1 || bowl > proto::kMaxBowls)
        return fail(c, Usage, QStringLiteral("give one bowl, 1-4"));
    CsvWriter csv;
    QString why;
    if (!co.record.isEmpty() && !csv.open(co.record, why))
        return fail(c, Usage, why);

    Session s(c, lo);
    if ((r = s.open()) != Ok || (r = s.waitArm()) != Ok)
        return r;
    if (!co.record.isEmpty())
        csv.start(s);
    CycleWatcher cycle(s);
    const RobotResult rr = s.call([&](RobotClient::Callback cb) { s.client().feed(uint8_t(bowl - 1), cb); });
    if ((r = s.check(rr, QStringLiteral("feed %1").arg(bowl))) != Ok)
        return r;
    if (!co.wait) {
        if (c.json)
            printJson(c, QJsonObject{{"bowl", bowl}, {"started", true}});
        else
            c.out << "feeding from bowl " << bowl << '\n';
        return Ok;
    }
    r = cycle.wait(bowl, co.maxMs);
    if (!co.record.isEmpty() && !csv.finish(why))
        return fail(c, Usage, why);
    return r;
}

int runVoice(Context &c)
{
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("TEXT"), QStringLiteral("What the speech recogniser heard."));
    addCycleOptions(p);
    LinkOptions lo;
    int r = begin(c, p, QStringLiteral("Forwards recognised speech to the robot as a phone would and prints what\n"
                                       "the robot said: its reply, then its [voice ...] event. Exit 0 when\n"
                                       "understood, 1 for no match or ambiguous, 5 for other refusals.\n"
                                       "With --wait and a food, waits for that cycle as feed --wait does."),
                  lo);
    if (r >= 0)
        return r;
    CycleOptions co;
    if ((r = readCycleOptions(c, p, co)) >= 0)
        return r;
    const QStringList args = positionals(p);
    if (args.size() != 1 || args[0].trimmed().isEmpty())
        return fail(c, Usage, QStringLiteral("give the text as one argument (quote it)"));
    CsvWriter csv;
    QString why;
    if (!co.record.isEmpty() && !csv.open(co.record, why))
        return fail(c, Usage, why);

    Session s(c, lo);
    if ((r = s.open()) != Ok || (r = s.waitArm()) != Ok)
        return r;
    QString heard;
    RobotEvent understood;
    const auto events = QObject::connect(&s.client(), &RobotClient::eventReceived, [&](const QString &text) {
        const RobotEvent e = describeEvent(text);
        if (heard.isEmpty() && e.kind == RobotEvent::Kind::Voice) {
            heard = text;
            understood = e;
        }
    });
    if (!co.record.isEmpty())
        csv.start(s);
    CycleWatcher cycle(s);
    const RobotResult rr = s.call([&](RobotClient::Callback cb) { s.client().voice(args[0], cb); });
    if (rr.dropped || rr.timedOut)
        return s.check(rr, QStringLiteral("voice"));
    // The event follows the reply at once; half a second of robot time is plenty.
    s.waitFor([&] { return !heard.isEmpty(); }, s.wallMs(500));
    QObject::disconnect(events);
    if (c.json) {
        QJsonObject o{{"ok", rr.ok}, {"reply", replyText(rr)}, {"event", heard}};
        if (!rr.ok)
            o["code"] = rr.error;
        printJson(c, o);
    } else {
        c.out << replyText(rr) << '\n';
        if (!heard.isEmpty())
            c.out << heard << '\n';
        c.out.flush();
    }
    if (!rr.ok)
        return (rr.error == int(proto::Error::NoMatch) || rr.error == int(proto::Error::Ambiguous)) ? No : Refused;
    // A food was understood: a cycle of its bowl has started.
    if (co.wait && understood.is(proto::Event::VoiceFood)) {
        r = cycle.wait(understood.bowl, co.maxMs);
        if (!co.record.isEmpty() && !csv.finish(why))
            return fail(c, Usage, why);
    }
    return r;
}

// --- record --------------------------------------------------------------------------------

int runRecord(Context &c)
{
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("The CSV file to write (replaced)."));
    p.addOption({QStringLiteral("seconds"), QStringLiteral("How long to record, robot time (simulated seconds "
                                                           "with --sim)."),
                 QStringLiteral("n")});
    LinkOptions lo;
    int r = begin(c, p, QStringLiteral("Records telemetry to CSV: t_s (robot time from the start), state, joints\n"
                                       "j1-j6 (servo degrees), the spoon tip x_in, y_in, z_in and pitch_deg by\n"
                                       "forward kinematics under the robot's calibration, zx and present.\n"
                                       "Ctrl-C ends it early (exit 0, the file is complete)."),
                  lo);
    if (r >= 0)
        return r;
    const QStringList args = positionals(p);
    if (args.size() != 1)
        return fail(c, Usage, QStringLiteral("give one FILE"));
    double seconds = 0;
    if (!p.isSet(QStringLiteral("seconds")) || !toNumber(optionValue(p, QStringLiteral("seconds")), seconds)
        || seconds <= 0 || seconds > 86400)
        return fail(c, Usage, QStringLiteral("--seconds wants the duration, above 0"));
    CsvWriter csv;
    QString why;
    if (!csv.open(args[0], why))
        return fail(c, Usage, why);

    Session s(c, lo);
    if ((r = s.open()) != Ok)
        return r;
    csv.start(s, seconds);
    const int wallLimit = s.wallMs(seconds * 1000.0) + s.options().timeoutMs;
    const Session::Wait w = s.waitFor([&] { return csv.elapsed(s) >= seconds; }, wallLimit);
    if (!csv.finish(why))
        return fail(c, Usage, why);
    if (w != Session::Wait::Done && w != Session::Wait::Interrupted)
        return s.waitCode(w, QStringLiteral("the recording did not reach %1 s of robot time").arg(seconds));
    if (c.json)
        printJson(c, QJsonObject{{"file", args[0]}, {"rows", csv.rows()}, {"seconds", csv.elapsed(s)}});
    else
        c.out << "wrote " << csv.rows() << " rows to " << args[0] << '\n';
    return Ok;
}

} // namespace cli
} // namespace spoonful
