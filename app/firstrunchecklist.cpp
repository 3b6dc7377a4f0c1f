// firstrunchecklist.cpp - see firstrunchecklist.h. Its words are the connect panel's.
#include "firstrunchecklist.h"

#include <QEvent>
#include <QLabel>
#include <QSettings>
#include <QVBoxLayout>

#include <algorithm>
#include <cstring>

#include "connection.h"
#include "connectpanel.h"
#include "modulesetupbox.h"
#include "settings.h"

namespace spoonful::ui {

namespace {

const Settings &factory()
{
    static const Settings s = [] {
        Settings d{};
        loadDefaults(d);
        return d;
    }();
    return s;
}

bool samePose(const Settings &a, const Settings &b, uint8_t slot)
{
    return std::equal(a.pose(slot), a.pose(slot) + proto::kJoints, b.pose(slot));
}

int activeBowls(const Settings &s)
{
    return std::clamp(int(s.value(proto::Setting::Bowls)), 1, int(proto::kMaxBowls));
}

} // namespace

FirstRunChecklist::FirstRunChecklist(Connection *connection, QWidget *parent)
    : QGroupBox(parent), connection_(connection)
{
    setObjectName(QStringLiteral("firstRunChecklist"));
    auto *layout = new QVBoxLayout(this);
    // The steps close together, a list: with the style's spacing its eight steps, wrapped in
    // Spanish and French, made Connect too tall for 1280 x 800 at 125 % text.
    layout->setSpacing(fontMetrics().lineSpacing() / 6);
    for (int i = 0; i < kSteps; ++i) {
        auto *label = new QLabel(this);
        label->setObjectName(QStringLiteral("firstRunStep%1").arg(i));
        label->setWordWrap(true);
        label->setTextFormat(Qt::PlainText);
        layout->addWidget(label);
        labels_ << label;
    }
    RobotClient *client = connection_->client();
    connect(client, &RobotClient::statusChanged, this, &FirstRunChecklist::refresh);
    connect(client, &RobotClient::stateChanged, this, &FirstRunChecklist::refresh);
    connect(client, &RobotClient::synced, this, &FirstRunChecklist::refresh);
    connect(client, &RobotClient::telemetryReceived, this, &FirstRunChecklist::onTelemetry);
    connect(client, &RobotClient::lockChanged, this, &FirstRunChecklist::refresh);
    refresh();
}

void FirstRunChecklist::onTelemetry(const proto::Telemetry &t)
{
    const bool changed = !haveFlags_ || ((flags_ ^ t.flags) & proto::kFlagUnsaved);
    haveFlags_ = true;
    flags_ = t.flags;
    // A cycle watched to its end: back at rest from the mouth, with a taught mouth.
    if (returning_ && t.state == proto::State::Idle && mark(Step::TeachMouth) == Mark::Done &&
        !QSettings().value(QLatin1String(kCycleTriedKey), false).toBool()) {
        QSettings().setValue(QLatin1String(kCycleTriedKey), true);
        returning_ = false;
        return refresh();
    }
    returning_ = t.state == proto::State::Returning || (returning_ && t.state != proto::State::Idle);
    if (changed)
        refresh();
}

int FirstRunChecklist::done() const
{
    return int(std::count(std::begin(marks_), std::end(marks_), Mark::Done));
}

void FirstRunChecklist::refresh()
{
    const RobotClient *client = connection_->client();
    const bool ready = client->status() == RobotClient::Status::Ready;
    const Settings &s = client->state();
    const Settings &f = factory();
    QSettings prefs;
    auto set = [this](Step step, bool done) { marks_[int(step)] = done ? Mark::Done : Mark::ToDo; };
    // Without a robot its steps keep their marks: they say what was seen last.
    if (ready) {
        set(Step::Connect, true);
        bool named = false;
        for (int b = 0; b < activeBowls(s); ++b)
            named |= std::strcmp(s.foods[b], f.foods[b]) != 0;
        set(Step::NameBowls, named);
        set(Step::TeachMouth, !samePose(s, f, proto::kSlotMouth));
        bool bowls = true;
        for (int b = 0; b < activeBowls(s); ++b) {
            bool taught = false;
            for (uint8_t phase = 0; phase < proto::kPhases; ++phase)
                taught |= !samePose(s, f, proto::bowlSlot(uint8_t(b), phase));
            bowls &= taught;
        }
        set(Step::TeachBowls, bowls);
        set(Step::Save, haveFlags_ && !(flags_ & proto::kFlagUnsaved) && mark(Step::TeachMouth) == Mark::Done);
    } else if (marks_[int(Step::Connect)] == Mark::Done) {
        set(Step::Connect, false);
    }
    set(Step::TryCycle, prefs.value(QLatin1String(kCycleTriedKey), false).toBool());
    // The setup lock: done once the robot has a caregiver code (locked or unlocked now);
    // before the robot has told, the step keeps its mark.
    const RobotClient::Lock lock = client->lockState();
    if (lock == RobotClient::Lock::Locked || lock == RobotClient::Lock::Open)
        set(Step::CaregiverCode, true);
    else if (lock != RobotClient::Lock::Unknown)
        set(Step::CaregiverCode, false);
    set(Step::ModulePin, prefs.value(QLatin1String(ModuleSetupBox::kPinChangedKey), false).toBool());

    setTitle(ConnectPanel::tr("First steps with a new robot (%1 of %2 done)").arg(done()).arg(kSteps));
    for (int i = 0; i < kSteps; ++i) {
        const QString t = text(Step(i));
        if (labels_[i]->text() != t)
            labels_[i]->setText(t);
        QFont font = labels_[i]->font();
        font.setBold(marks_[i] == Mark::ToDo);
        labels_[i]->setFont(font);
    }
}

QString FirstRunChecklist::text(Step step) const
{
    // Marks that need no colour to read: a tick, an open box.
    const bool done = mark(step) == Mark::Done;
    const QString sign = done ? QStringLiteral("\u2714") : QStringLiteral("\u2610");
    const QString state = done ? ConnectPanel::tr("done") : ConnectPanel::tr("to do");
    return QStringLiteral("%1 %2 (%3)").arg(sign, words(step), state);
}

QString FirstRunChecklist::words(Step step) const
{
    switch (step) {
    case Step::Connect: return ConnectPanel::tr("Connect to the robot (below)");
    case Step::NameBowls: return ConnectPanel::tr("Name the bowls' foods (Teach)");
    case Step::TeachMouth: return ConnectPanel::tr("Teach the mouth pose (Teach)");
    case Step::TeachBowls: return ConnectPanel::tr("Teach each bowl's poses (Teach)");
    case Step::TryCycle: return ConnectPanel::tr("Try a whole cycle slowly (Teach)");
    case Step::Save: return ConnectPanel::tr("Keep it on the robot (save to its memory)");
    case Step::CaregiverCode:
        return ConnectPanel::tr("Set the caregiver code (Settings, Setup lock), so only you can change the robot");
    case Step::ModulePin: return ConnectPanel::tr("Give the Bluetooth module its own PIN (HC-06 set-up, below)");
    }
    return QString();
}

void FirstRunChecklist::changeEvent(QEvent *event)
{
    QGroupBox::changeEvent(event);
    if (event->type() == QEvent::LanguageChange)
        refresh();
}

} // namespace spoonful::ui
