// settingspanel.cpp - see settingspanel.h. Views and flow only: the profile, its files, the
// comparison with the robot and the upload are ConsoleModel's (core/consolemodel.h).
#include "settingspanel.h"

#include <QApplication>
#include <QEvent>
#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QTabWidget>
#include <QVBoxLayout>

#include "connection.h"
#include "consolemodel.h"
#include "differencebanner.h"
#include "firmwarebox.h"
#include "profilebox.h"
#include "robotclient.h"
#include "settinggroupbox.h"
#include "messagelabel.h"
#include "unlockbox.h"

namespace spoonful::ui {

SettingsPanel::SettingsPanel(Connection *connection, QWidget *parent)
    : QWidget(parent), connection_(connection), model_(ConsoleModel::of(connection))
{
    setObjectName(QStringLiteral("settings"));
    build();
    retranslate();
    if (model_) {
        const QString error = model_->ensureProfile();
        if (!error.isEmpty())
            showMessage([error] { return tr("No profile could be opened or made: %1").arg(error); });
        unlock_->setProfile(model_->profileId());
        connect(model_, &ConsoleModel::profileChanged, this, [this] {
            refreshValues();
            refreshProfiles();
            unlock_->setProfile(model_->profileId());
        });
        connect(model_, &ConsoleModel::listingChanged, this, &SettingsPanel::refreshProfiles);
        connect(model_, &ConsoleModel::differencesChanged, this, [this] {
            refreshDifferences();
            refreshRobotLine();
        });
        connect(model_, &ConsoleModel::uploadProgress, this, [this](int sent, int total) {
            if (model_->uploading())
                showMessage([sent, total] { return tr("Uploading: %1 of %2 changes sent…").arg(sent).arg(total); });
        });
        connect(model_->client(), &RobotClient::telemetryReceived, this, [this](const proto::Telemetry &t) {
            if (t.flags != lastFlags_) { // "unsaved" and "store fault" come with the flags
                lastFlags_ = t.flags;
                refreshRobotLine();
            }
        });
    }
    refreshProfiles();
    refreshValues();
    refreshDifferences();
    refreshRobotLine();
}

SettingsPanel::~SettingsPanel()
{
    disconnect(focusWatch_);
}

void SettingsPanel::build()
{
    auto *outer = new QVBoxLayout(this);

    robotLine_ = new QLabel(this);
    robotLine_->setObjectName(QStringLiteral("settings.robot"));
    robotLine_->setWordWrap(true);
    outer->addWidget(robotLine_);

    // The difference banner: only there while the profile and the robot differ.
    banner_ = new DifferenceBanner(model_, this);
    outer->addWidget(banner_);
    connect(banner_, &DifferenceBanner::message, this, &SettingsPanel::showMessage);

    // Three pages, each a few boxes side by side, so that every page fits a 1280 x 800 window
    // at 125 % text with no scroll bar (docs/console.md, "Fitting a 1280 x 800 screen"): what
    // a feed does (motion, the mouth, the bowls), choosing without speech and the calibration,
    // then the profile and the robot's own things (lock, firmware). Each page reads left to
    // right, and the keyboard walks it in that order.
    pages_ = new QTabWidget(this);
    pages_->setObjectName(QStringLiteral("settings.pages"));
    pages_->setDocumentMode(true);
    outer->addWidget(pages_, 1);
    // Each page in a scroll area of its own, for a smaller screen or still larger text: the
    // page scrolls there, and the upload stays in sight.
    auto page = [this](const char *name) {
        auto *p = new QWidget;
        p->setObjectName(QLatin1String(name));
        auto *columns = new QHBoxLayout(p);
        auto *scroll = new QScrollArea;
        scroll->setWidgetResizable(true);
        scroll->setFrameShape(QFrame::NoFrame);
        scroll->setFocusPolicy(Qt::NoFocus);
        scroll->setWidget(p);
        pages_->addTab(scroll, QString());
        return columns;
    };
    // A column of boxes, at the top of the page.
    auto column = [](QHBoxLayout *columns, std::initializer_list<QWidget *> boxes) {
        auto *c = new QVBoxLayout;
        for (QWidget *b : boxes)
            c->addWidget(b);
        c->addStretch(1);
        columns->addLayout(c, 1);
    };
    for (int g = 0; g < SettingGroupBox::kGroups; ++g) {
        groups_[g] = new SettingGroupBox(model_, SettingGroupBox::Group(g));
        connect(groups_[g], &SettingGroupBox::message, this, &SettingsPanel::showMessage);
        connect(groups_[g], &SettingGroupBox::refused, this, &SettingsPanel::refreshValues);
    }
    using Group = SettingGroupBox::Group;
    auto group = [this](Group g) -> QWidget * { return groups_[size_t(g)]; };
    QHBoxLayout *feedingColumns = page("settings.page.feeding");
    for (Group g : {Group::Motion, Group::Mouth, Group::BowlsAndTable})
        column(feedingColumns, {group(g)});
    QHBoxLayout *choosingColumns = page("settings.page.choosing");
    column(choosingColumns, {group(Group::Inputs)});
    column(choosingColumns, {group(Group::Calibration)});
    QHBoxLayout *robotColumns = page("settings.page.profile");
    profile_ = new ProfileBox(model_);
    connect(profile_, &ProfileBox::message, this, &SettingsPanel::showMessage);
    connect(profile_, &ProfileBox::refused, this, &SettingsPanel::refreshValues);
    unlock_ = new UnlockBox(connection_->client());
    column(robotColumns, {profile_});
    column(robotColumns, {unlock_, new FirmwareBox(connection_)});
    // A field given the focus on a page not shown (a shortcut, a difference looked for) shows
    // its page. Disconnected in ~SettingsPanel: deleting the focused child moves the focus.
    focusWatch_ = connect(qApp, &QApplication::focusChanged, this, [this](QWidget *, QWidget *now) {
        if (now && isAncestorOf(now))
            showPageOf(now);
    });

    auto *actions = new QHBoxLayout;
    message_ = new MessageLabel(this);
    message_->setObjectName(QStringLiteral("settings.message"));
    upload_ = new QPushButton(this);
    upload_->setObjectName(QStringLiteral("settings.upload"));
    actions->addWidget(message_, 1);
    actions->addWidget(upload_);
    outer->addLayout(actions);
    connect(upload_, &QPushButton::clicked, this, &SettingsPanel::upload);
}

void SettingsPanel::retranslate()
{
    pages_->setTabText(0, tr("Feeding"));
    pages_->setTabText(1, tr("Choosing and calibration"));
    pages_->setTabText(2, tr("Profile, lock and firmware"));
    upload_->setText(tr("&Upload to robot"));
    upload_->setAccessibleName(tr("Upload this profile to the robot and save it there"));
    upload_->setToolTip(tr("Sends every value and pose that differs, then saves them in the robot's memory"));
    refreshDifferences();
    refreshRobotLine();
}

void SettingsPanel::showPageOf(const QWidget *w)
{
    for (int i = 0; i < pages_->count(); ++i)
        if (pages_->widget(i)->isAncestorOf(w))
            pages_->setCurrentIndex(i);
}

void SettingsPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QWidget::changeEvent(event);
}

// --- What is shown -------------------------------------------------------------------------

void SettingsPanel::refreshProfiles()
{
    profile_->refreshProfiles();
}

void SettingsPanel::refreshValues()
{
    if (!model_)
        return;
    for (SettingGroupBox *g : groups_)
        g->refreshValues();
    profile_->refreshValues();
    refreshDifferences();
}

void SettingsPanel::refreshDifferences()
{
    if (!model_)
        return;
    banner_->refresh();
    for (SettingGroupBox *g : groups_)
        g->refreshDifferences();
    upload_->setEnabled(model_->robotReady() && model_->hasProfile() && !model_->uploading());
}

void SettingsPanel::refreshRobotLine()
{
    if (!model_ || !robotLine_)
        return;
    RobotClient *c = model_->client();
    QString text;
    switch (c->status()) {
    case RobotClient::Status::Disconnected:
        text = tr("No robot connected: this profile can be edited here and uploaded later.");
        break;
    case RobotClient::Status::Handshaking:
    case RobotClient::Status::Syncing:
        text = tr("Reading the robot's settings…");
        break;
    case RobotClient::Status::Incompatible:
        text = tr("The robot's firmware does not speak this console's protocol.");
        break;
    case RobotClient::Status::Ready:
        if (model_->differences().isEmpty())
            text = tr("The robot holds this profile.");
        else
            text = tr("The robot holds other values than this profile: upload the profile, or take the "
                      "robot's values.");
        if (c->hasTelemetry() && (c->telemetry().flags & proto::kFlagUnsaved))
            text += QLatin1Char(' ') + tr("The robot has changes that are not yet in its memory (they are "
                                          "lost at power-off until an upload or \"Keep on the robot\").");
        if (c->hasTelemetry() && (c->telemetry().flags & proto::kFlagStoreFault))
            text += QLatin1Char(' ') + tr("The robot's memory held no valid settings at start-up: it runs on factory defaults.");
        break;
    }
    if (robotLine_->text() != text)
        robotLine_->setText(text);
}

void SettingsPanel::showMessage(const Words &words)
{
    message_->say(words);
}

// --- Files and the robot -------------------------------------------------------------------

void SettingsPanel::importFrom(const QString &path)
{
    profile_->importFrom(path);
}

void SettingsPanel::exportTo(const QString &path)
{
    profile_->exportTo(path);
}

void SettingsPanel::upload()
{
    if (!model_)
        return;
    upload_->setEnabled(false);
    showMessage([] { return tr("Uploading…"); });
    QPointer<SettingsPanel> self(this);
    model_->upload([self](bool ok, const QString &message) {
        if (!self)
            return;
        self->showMessage([ok, message] { return ok ? tr("Uploaded: %1.").arg(message) : tr("Not uploaded: %1").arg(message); });
        self->refreshDifferences();
    });
}

} // namespace spoonful::ui
