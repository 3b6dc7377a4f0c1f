// inputtrybox.cpp - see inputtrybox.h. The switches and the sensor are the simulator's own
// (SimLink::moveSwitch, and the control words spoonful-sim reads); what the robot makes of
// them comes back as its events, listed by InputEventsView.
#include "inputtrybox.h"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

#include "connection.h"
#include "messagelabel.h"
#include "robotclient.h"
#include "robotwords.h"
#include "sim_robot.h"
#include "simlink.h"

namespace spoonful::ui {

const std::array<InputTryBox::Mode, 6> InputTryBox::kModes = {{{0, 0}, {2, 0}, {1, 0}, {0, 1}, {2, 1}, {1, 1}}};

namespace {
constexpr int kHandBeyondPresence = 40; // a hand in front of the sensor, not a person at the spoon
} // namespace

InputTryBox::InputTryBox(Connection *connection, QWidget *parent) : QWidget(parent), connection_(connection)
{
    setObjectName(QStringLiteral("live.inputTry"));
    build();
    if (connection_) {
        RobotClient *client = connection_->client();
        connect(client, &RobotClient::statusChanged, this, &InputTryBox::refresh);
        connect(client, &RobotClient::stateChanged, this, &InputTryBox::refresh);
        connect(client, &RobotClient::synced, this, &InputTryBox::refresh);
    }
    retranslate();
}

void InputTryBox::build()
{
    auto *outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    explain_ = new QLabel(this);
    explain_->setObjectName(QStringLiteral("live.tryExplain"));
    explain_->setWordWrap(true);
    outer->addWidget(explain_);

    controls_ = new QWidget(this);
    controls_->setObjectName(QStringLiteral("live.tryControls"));
    // A row of its own for each kind, not a grid: a grid's columns add up the widest of each
    // (the gestures' words under the switches'), which made the arm row too wide for a 1280 x 800
    // window in French and Spanish with larger text.
    auto *rows = new QVBoxLayout(controls_);
    rows->setContentsMargins(0, 0, 0, 0);
    auto *modeRow = new QHBoxLayout;
    auto *switchRow = new QHBoxLayout;
    auto *gestureRow = new QHBoxLayout;
    modeLabel_ = new QLabel(controls_);
    mode_ = new QComboBox(controls_);
    mode_->setObjectName(QStringLiteral("live.tryMode"));
    modeLabel_->setBuddy(mode_);
    for (size_t i = 0; i < kModes.size(); ++i)
        mode_->addItem(QString());
    connect(mode_, &QComboBox::activated, this, &InputTryBox::setMode);
    modeRow->addWidget(modeLabel_);
    modeRow->addWidget(mode_, 1);

    for (int i = 0; i < 2; ++i) {
        auto *b = new QPushButton(controls_);
        b->setObjectName(QStringLiteral("live.trySwitch%1").arg(i + 1));
        // Held as long as the button is held, by mouse or by the space bar.
        connect(b, &QPushButton::pressed, this, [this, i] { switchDown(i + 1); });
        connect(b, &QPushButton::released, this, [this, i] { switchUp(i + 1); });
        switches_[size_t(i)] = b;
        switchRow->addWidget(b);
    }
    bounce_ = new QCheckBox(controls_);
    bounce_->setObjectName(QStringLiteral("live.tryBounce"));
    bounce_->setChecked(true);
    switchRow->addWidget(bounce_);
    switchRow->addStretch(1);

    auto gestureButton = [this, gestureRow](QPushButton **b, const char *name, const char *word) {
        *b = new QPushButton(controls_);
        (*b)->setObjectName(QLatin1String(name));
        connect(*b, &QPushButton::clicked, this, [this, word] { gesture(word); });
        gestureRow->addWidget(*b);
    };
    gestureButton(&swipeLeft_, "live.trySwipeLeft", "swipe left");
    gestureButton(&swipeRight_, "live.trySwipeRight", "swipe right");
    gestureButton(&hover_, "live.tryHover", "hover");
    gestureRow->addStretch(1);
    rows->addLayout(modeRow);
    rows->addLayout(switchRow);
    rows->addLayout(gestureRow);

    hint_ = new QLabel(controls_);
    hint_->setObjectName(QStringLiteral("live.tryHint"));
    hint_->setWordWrap(true);
    rows->addWidget(hint_);
    message_ = new MessageLabel(controls_);
    message_->setObjectName(QStringLiteral("live.tryMessage"));
    rows->addWidget(message_);
    outer->addWidget(controls_);
}

SimLink *InputTryBox::sim() const
{
    return connection_ ? qobject_cast<SimLink *>(connection_->link()) : nullptr;
}

bool InputTryBox::available() const
{
    return sim() && connection_->client()->status() == RobotClient::Status::Ready;
}

void InputTryBox::setMode(int index)
{
    if (!available() || index < 0 || index >= int(kModes.size()))
        return;
    RobotClient *client = connection_->client();
    const Mode m = kModes[size_t(index)];
    message_->say({});
    auto refused = [this](const RobotResult &r) {
        if (!r.ok)
            message_->say([r] { return tr("The robot did not take the mode: %1").arg(resultWords(r)); });
        refresh(); // back to what the robot holds
    };
    client->setSetting(proto::Setting::Switches, m.switches, refused);
    client->setSetting(proto::Setting::Gestures, m.gestures, refused);
}

void InputTryBox::switchDown(int which)
{
    SimLink *link = sim();
    if (!link || !available())
        return;
    downAt_[size_t(which - 1)] = link->now();
    link->moveSwitch(which, true, bounce_->isChecked() ? kBounces : 0);
}

void InputTryBox::switchUp(int which)
{
    SimLink *link = sim();
    if (!link)
        return;
    // A quick click still holds the contact as long as a finger would.
    const unsigned held = link->now() - downAt_[size_t(which - 1)];
    link->moveSwitch(which, false, bounce_->isChecked() ? kBounces : 0, held < kClickMs ? kClickMs - held : 0);
}

void InputTryBox::gesture(const char *word)
{
    SimLink *link = sim();
    if (!link || !available())
        return;
    // A gesture needs a hand in front of the sensor: beyond the presence distance, so the
    // robot does not take it for the person at the spoon.
    if (link->robot().zx().distance() < 0) {
        const int presence = connection_->client()->state().value(proto::Setting::Presence);
        link->control(QStringLiteral("z %1").arg(std::min(240, presence + kHandBeyondPresence)));
    }
    const QString reply = link->control(QLatin1String(word));
    if (reply != QLatin1String("ok"))
        message_->say(asSaid(reply));
}

void InputTryBox::refresh()
{
    const bool simulated = sim() != nullptr;
    const bool ready = available();
    controls_->setVisible(simulated);
    controls_->setEnabled(ready);
    explain_->setText(simulated
                          ? tr("Try each way of choosing on the simulated robot: hold a switch button as you "
                               "would hold the switch, or move a hand in front of its sensor.")
                          : tr("Trying the switches and gestures from here needs the simulated robot (Connect "
                               "tab). On this robot, press its switches or move a hand in front of its sensor: "
                               "the events show above."));
    if (!ready)
        return;
    const Settings &s = connection_->client()->state();
    const int switches = s.value(proto::Setting::Switches);
    const int gestures = s.value(proto::Setting::Gestures);
    int index = -1;
    for (size_t i = 0; i < kModes.size(); ++i)
        if (kModes[i].switches == switches && kModes[i].gestures == gestures)
            index = int(i);
    mode_->setCurrentIndex(index);
    QStringList hint;
    if (switches == 2)
        hint << tr("Switch 1 steps to the next bowl, switch 2 serves it.");
    if (switches == 1)
        hint << tr("Press switch 1 to start the scan, and again while it offers the bowl you want.");
    if (gestures)
        hint << tr("Swipe to choose a bowl, then hover to serve it.");
    if (switches == 0 && !gestures)
        hint << tr("The robot takes no switch or gesture now: choose a mode to try.");
    if (switches > 0)
        hint << tr("A click is a short press; holding a switch for %1 s stops the arm, even mid-move.")
                    .arg(locale().toString(s.value(proto::Setting::Hold) / 1000.0, 'g', 3));
    hint_->setText(hint.join(QLatin1Char(' ')));
    switches_[1]->setEnabled(switches == 2);
    swipeLeft_->setEnabled(gestures != 0);
    swipeRight_->setEnabled(gestures != 0);
    hover_->setEnabled(gestures != 0);
}

void InputTryBox::retranslate()
{
    explain_->setAccessibleName(tr("Trying the inputs"));
    modeLabel_->setText(tr("&Mode on the robot:"));
    modeLabel_->setAccessibleName(tr("Mode on the robot"));
    mode_->setAccessibleName(tr("Mode on the robot"));
    hint_->setAccessibleName(tr("How the mode works"));
    message_->setAccessibleName(tr("Trying message"));
    mode_->setToolTip(tr("Set on the simulated robot to try it; Keep on the robot or Settings > Upload keeps it"));
    const QStringList modes = {tr("No switches, no gestures"), tr("Two switches: step and serve"),
                               tr("One switch, scanning"), tr("Gestures"), tr("Two switches and gestures"),
                               tr("One switch scanning, and gestures")};
    for (int i = 0; i < modes.size(); ++i)
        mode_->setItemText(i, modes.at(i));
    for (int i = 0; i < 2; ++i) {
        switches_[size_t(i)]->setText(tr("Switch %1").arg(i + 1));
        switches_[size_t(i)]->setAccessibleName(tr("Press simulated switch %1").arg(i + 1));
    }
    bounce_->setText(tr("Contacts bounce"));
    bounce_->setToolTip(tr("A real switch's contacts bounce for a few milliseconds; the robot filters it"));
    swipeLeft_->setText(tr("Swipe left"));
    swipeRight_->setText(tr("Swipe right"));
    hover_->setText(tr("Hover"));
    hover_->setToolTip(tr("A hand held still in front of the sensor"));
    refresh();
}

void InputTryBox::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

} // namespace spoonful::ui
