// settingspanel.cpp - see settingspanel.h. Views and flow only: the profile, its files, the
// comparison with the robot and the upload are ConsoleModel's (core/consolemodel.h).
#include "settingspanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QFrame>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "connection.h"
#include "consolemodel.h"
#include "foodnamevalidator.h"
#include "profile.h"
#include "robotclient.h"

namespace spoonful::ui {

namespace {

using proto::Setting;

bool tenths(Setting s) { return s == Setting::Table || (s >= Setting::Off1 && s <= Setting::Off4); }
bool direction(Setting s) { return s >= Setting::Dir1 && s <= Setting::Dir4; }

// Which group a setting is shown in: motion, the person, the table and bowls, calibration.
int groupOf(Setting s)
{
    switch (s) {
    case Setting::Speed:
    case Setting::Approach:
    case Setting::Near: return 0;
    case Setting::Presence:
    case Setting::Drawback:
    case Setting::MouthZ:
    case Setting::Wait: return 1;
    case Setting::Bowls:
    case Setting::Table: return 2;
    default: return 3;
    }
}

QString protocolName(Setting s) { return settingName(s); }

} // namespace

SettingsPanel::SettingsPanel(Connection *connection, QWidget *parent)
    : QWidget(parent), connection_(connection), model_(ConsoleModel::of(connection))
{
    setObjectName(QStringLiteral("settings"));
    build();
    retranslate();
    if (model_) {
        const QString error = model_->ensureProfile();
        if (!error.isEmpty())
            showMessage(tr("No profile could be opened or made: %1").arg(error));
        connect(model_, &ConsoleModel::profileChanged, this, [this] {
            refreshValues();
            refreshProfiles();
        });
        connect(model_, &ConsoleModel::listingChanged, this, &SettingsPanel::refreshProfiles);
        connect(model_, &ConsoleModel::differencesChanged, this, [this] {
            refreshDifferences();
            refreshRobotLine();
        });
        connect(model_, &ConsoleModel::uploadProgress, this, [this](int sent, int total) {
            if (model_->uploading())
                showMessage(tr("Uploading: %1 of %2 changes sent…").arg(sent).arg(total));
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

// --- Building ------------------------------------------------------------------------------

void SettingsPanel::build()
{
    auto *outer = new QVBoxLayout(this);

    robotLine_ = new QLabel;
    robotLine_->setObjectName(QStringLiteral("settings.robot"));
    robotLine_->setWordWrap(true);
    outer->addWidget(robotLine_);

    // The difference banner: only there while the profile and the robot differ.
    banner_ = new QFrame;
    banner_->setObjectName(QStringLiteral("settings.banner"));
    banner_->setFrameShape(QFrame::StyledPanel);
    banner_->setAutoFillBackground(true);
    banner_->setBackgroundRole(QPalette::AlternateBase);
    auto *bv = new QVBoxLayout(banner_);
    auto *bh = new QHBoxLayout;
    bannerText_ = new QLabel;
    bannerText_->setObjectName(QStringLiteral("settings.bannerText"));
    bannerText_->setWordWrap(true);
    QFont bold = bannerText_->font();
    bold.setBold(true);
    bannerText_->setFont(bold);
    details_ = new QPushButton;
    details_->setObjectName(QStringLiteral("settings.details"));
    details_->setCheckable(true);
    takeRobot_ = new QPushButton;
    takeRobot_->setObjectName(QStringLiteral("settings.takeRobot"));
    bh->addWidget(bannerText_, 1);
    bh->addWidget(details_);
    bh->addWidget(takeRobot_);
    bv->addLayout(bh);
    differences_ = new QTreeWidget;
    differences_->setObjectName(QStringLiteral("settings.differences"));
    differences_->setColumnCount(3);
    differences_->setRootIsDecorated(false);
    differences_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    differences_->setVisible(QSettings().value(QStringLiteral("settings/details"), false).toBool());
    details_->setChecked(differences_->isVisible());
    bv->addWidget(differences_);
    outer->addWidget(banner_);
    connect(details_, &QPushButton::toggled, this, [this](bool on) {
        differences_->setVisible(on);
        QSettings().setValue(QStringLiteral("settings/details"), on);
    });
    connect(takeRobot_, &QPushButton::clicked, this, &SettingsPanel::takeRobotValues);

    auto *scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    auto *content = new QWidget;
    auto *v = new QVBoxLayout(content);
    scroll->setWidget(content);
    outer->addWidget(scroll, 1);

    // Profiles
    profileBox_ = new QGroupBox;
    profileBox_->setObjectName(QStringLiteral("settings.profiles"));
    auto *pf = new QFormLayout(profileBox_);
    profileLabel_ = new QLabel;
    profile_ = new QComboBox;
    profile_->setObjectName(QStringLiteral("settings.profile"));
    profileLabel_->setBuddy(profile_);
    pf->addRow(profileLabel_, profile_);
    connect(profile_, &QComboBox::activated, this, &SettingsPanel::switchProfile);
    nameLabel_ = new QLabel;
    personLabel_ = new QLabel;
    placeLabel_ = new QLabel;
    notesLabel_ = new QLabel;
    name_ = new QLineEdit;
    person_ = new QLineEdit;
    place_ = new QLineEdit;
    notes_ = new QLineEdit;
    name_->setObjectName(QStringLiteral("settings.name"));
    person_->setObjectName(QStringLiteral("settings.person"));
    place_->setObjectName(QStringLiteral("settings.place"));
    notes_->setObjectName(QStringLiteral("settings.notes"));
    const std::pair<QLabel *, QLineEdit *> fields[] = {
        {nameLabel_, name_}, {personLabel_, person_}, {placeLabel_, place_}, {notesLabel_, notes_}};
    for (const auto &f : fields) {
        f.first->setBuddy(f.second);
        pf->addRow(f.first, f.second);
        connect(f.second, &QLineEdit::editingFinished, this, &SettingsPanel::describeChanged);
    }
    auto *newRow = new QHBoxLayout;
    newName_ = new QLineEdit;
    newName_->setObjectName(QStringLiteral("settings.newName"));
    newFromLabel_ = new QLabel;
    newFrom_ = new QComboBox;
    newFrom_->setObjectName(QStringLiteral("settings.newFrom"));
    newFrom_->addItem(QString(), int(ConsoleModel::Source::Robot));
    newFrom_->addItem(QString(), int(ConsoleModel::Source::Current));
    newFrom_->addItem(QString(), int(ConsoleModel::Source::Defaults));
    newFromLabel_->setBuddy(newFrom_);
    create_ = new QPushButton;
    create_->setObjectName(QStringLiteral("settings.create"));
    newRow->addWidget(newName_, 1);
    newRow->addWidget(newFromLabel_);
    newRow->addWidget(newFrom_);
    newRow->addWidget(create_);
    newNameLabel_ = new QLabel;
    newNameLabel_->setBuddy(newName_);
    pf->addRow(newNameLabel_, newRow);
    connect(create_, &QPushButton::clicked, this, &SettingsPanel::createProfile);
    connect(newName_, &QLineEdit::returnPressed, this, &SettingsPanel::createProfile);
    auto *files = new QHBoxLayout;
    import_ = new QPushButton;
    export_ = new QPushButton;
    import_->setObjectName(QStringLiteral("settings.import"));
    export_->setObjectName(QStringLiteral("settings.export"));
    files->addWidget(import_);
    files->addWidget(export_);
    files->addStretch(1);
    pf->addRow(files);
    connect(import_, &QPushButton::clicked, this, &SettingsPanel::openImportDialog);
    connect(export_, &QPushButton::clicked, this, &SettingsPanel::openExportDialog);
    library_ = new QLabel;
    library_->setObjectName(QStringLiteral("settings.library"));
    library_->setWordWrap(true);
    library_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    pf->addRow(library_);
    v->addWidget(profileBox_);

    // Settings, from the protocol's own list and ranges.
    QFormLayout *forms[4];
    for (int g = 0; g < 4; ++g) {
        groups_[g] = new QGroupBox;
        groups_[g]->setObjectName(QStringLiteral("settings.group.%1").arg(g + 1));
        forms[g] = new QFormLayout(groups_[g]);
        v->addWidget(groups_[g]);
    }
    for (int i = 0; i < proto::kNumericSettings; ++i) {
        const Setting s = Setting(i);
        const proto::SettingRange range = proto::settingRange(s);
        Editor e;
        e.setting = s;
        e.label = new QLabel;
        if (direction(s)) {
            auto *c = new QComboBox;
            c->addItem(QString(), 1);
            c->addItem(QString(), -1);
            connect(c, &QComboBox::activated, this, [this, i] { editorChanged(editors_[i]); });
            e.widget = c;
        } else if (tenths(s)) {
            auto *d = new QDoubleSpinBox;
            d->setDecimals(1);
            d->setRange(range.min / 10.0, range.max / 10.0);
            d->setSingleStep(0.5);
            d->setKeyboardTracking(false);
            connect(d, &QDoubleSpinBox::valueChanged, this, [this, i] { editorChanged(editors_[i]); });
            e.widget = d;
            e.scale = 10;
        } else {
            auto *b = new QSpinBox;
            b->setRange(range.min, range.max);
            if (s == Setting::Drawback)
                b->setSingleStep(100);
            b->setKeyboardTracking(false);
            connect(b, &QSpinBox::valueChanged, this, [this, i] { editorChanged(editors_[i]); });
            e.widget = b;
        }
        e.widget->setObjectName(QStringLiteral("settings.value.") + protocolName(s));
        e.label->setBuddy(e.widget);
        forms[groupOf(s)]->addRow(e.label, e.widget);
        editors_ << e;
    }
    // The bowls' food names, with the table and the bowls: saved in the profile when all four
    // fit together (two bowls may trade names), else the reason beside them.
    for (int b = 0; b < proto::kMaxBowls; ++b) {
        foodLabel_[b] = new QLabel;
        food_[b] = new QLineEdit;
        food_[b]->setObjectName(QStringLiteral("settings.food.%1").arg(b + 1));
        food_[b]->setMaxLength(proto::kFoodNameMax);
        food_[b]->setValidator(new FoodNameValidator(food_[b]));
        foodLabel_[b]->setBuddy(food_[b]);
        connect(food_[b], &QLineEdit::textEdited, this, &SettingsPanel::refreshFoodHint);
        connect(food_[b], &QLineEdit::editingFinished, this, &SettingsPanel::foodsChanged);
        forms[2]->addRow(foodLabel_[b], food_[b]);
    }
    foodHint_ = new QLabel;
    foodHint_->setObjectName(QStringLiteral("settings.foodHint"));
    foodHint_->setWordWrap(true);
    foodHint_->setTextFormat(Qt::PlainText);
    foodHint_->setVisible(false);
    forms[2]->addRow(foodHint_);
    v->addStretch(1);

    auto *actions = new QHBoxLayout;
    message_ = new QLabel;
    message_->setObjectName(QStringLiteral("settings.message"));
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    upload_ = new QPushButton;
    upload_->setObjectName(QStringLiteral("settings.upload"));
    actions->addWidget(message_, 1);
    actions->addWidget(upload_);
    outer->addLayout(actions);
    connect(upload_, &QPushButton::clicked, this, &SettingsPanel::upload);
}

QString SettingsPanel::settingLabel(Setting s) const
{
    switch (s) {
    case Setting::Speed: return tr("Servo &speed:");
    case Setting::Approach: return tr("Slower &approach near the mouth:");
    case Setting::Near: return tr("Part of the way taken slowl&y:");
    case Setting::Presence: return tr("&Presence threshold (ZX distance):");
    case Setting::Drawback: return tr("&Draw-back time:");
    case Setting::MouthZ: return tr("Closest face at the &mouth (ZX distance, 0: off):");
    case Setting::Wait: return tr("&Wait at the mouth (0: for ever):");
    case Setting::Bowls: return tr("&Bowls in use:");
    case Setting::Table: return tr("&Table plane (height in the base frame):");
    case Setting::Off1: return tr("Base offset:");
    case Setting::Off2: return tr("Shoulder offset:");
    case Setting::Off3: return tr("Elbow offset:");
    case Setting::Off4: return tr("Wrist offset:");
    case Setting::Dir1: return tr("Base direction:");
    case Setting::Dir2: return tr("Shoulder direction:");
    case Setting::Dir3: return tr("Elbow direction:");
    case Setting::Dir4: return tr("Wrist direction:");
    default: return protocolName(s);
    }
}

QString SettingsPanel::settingSuffix(Setting s) const
{
    switch (s) {
    case Setting::Speed:
    case Setting::Approach: return tr(" deg/s");
    case Setting::Near: return tr(" %");
    case Setting::Drawback: return tr(" ms");
    case Setting::Wait: return tr(" s");
    case Setting::Table: return tr(" in");
    case Setting::Off1:
    case Setting::Off2:
    case Setting::Off3:
    case Setting::Off4: return tr("°");
    default: return QString();
    }
}

void SettingsPanel::retranslate()
{
    for (int b = 0; b < proto::kMaxBowls; ++b) {
        foodLabel_[b]->setText(tr("Food in bowl %1:").arg(b + 1));
        food_[b]->setAccessibleName(tr("Food in bowl %1").arg(b + 1));
        food_[b]->setToolTip(tr("How the person orders this bowl: up to %1 letters a-z, spaces and hyphens, "
                                "no command word such as \"stop\", not another bowl's name")
                                 .arg(proto::kFoodNameMax));
    }
    refreshFoodHint();
    profileBox_->setTitle(tr("Profile"));
    profileLabel_->setText(tr("Pro&file:"));
    profile_->setAccessibleName(tr("Profile in use"));
    profile_->setToolTip(tr("Switch to another profile (person and setting)"));
    nameLabel_->setText(tr("&Name:"));
    personLabel_->setText(tr("P&erson:"));
    placeLabel_->setText(tr("Settin&g:"));
    notesLabel_->setText(tr("N&otes:"));
    name_->setAccessibleName(tr("Profile name"));
    person_->setAccessibleName(tr("Person"));
    place_->setAccessibleName(tr("Setting, e.g. bed or wheelchair"));
    place_->setPlaceholderText(tr("bed, wheelchair, table…"));
    notes_->setAccessibleName(tr("Notes"));
    newNameLabel_->setText(tr("New p&rofile:"));
    newName_->setAccessibleName(tr("Name of the new profile"));
    newName_->setPlaceholderText(tr("name"));
    newFromLabel_->setText(tr("from"));
    newFrom_->setItemText(0, tr("the robot's values"));
    newFrom_->setItemText(1, tr("a copy of this profile"));
    newFrom_->setItemText(2, tr("factory defaults"));
    newFrom_->setAccessibleName(tr("What the new profile starts from"));
    create_->setText(tr("&Create"));
    create_->setAccessibleName(tr("Create the new profile"));
    import_->setText(tr("&Import…"));
    import_->setAccessibleName(tr("Import a profile file"));
    export_->setText(tr("E&xport…"));
    export_->setAccessibleName(tr("Export this profile to a file"));

    const QString titles[4] = {tr("Motion"), tr("At the mouth"), tr("Bowls and table"), tr("Calibration")};
    for (int g = 0; g < 4; ++g)
        groups_[g]->setTitle(titles[g]);
    groups_[3]->setToolTip(tr("Servo reading at which each joint's model angle is zero, and whether the "
                              "servo turns the model's way (docs/kinematics.md)"));
    for (const Editor &e : editors_) {
        e.label->setText(settingLabel(e.setting));
        QString plain = settingLabel(e.setting).remove(QLatin1Char('&'));
        if (plain.endsWith(QLatin1Char(':')))
            plain.chop(1);
        e.widget->setAccessibleName(plain);
        const proto::SettingRange r = proto::settingRange(e.setting);
        e.widget->setToolTip(tr("Robot setting \"%1\", %2 to %3").arg(protocolName(e.setting)).arg(r.min).arg(r.max));
        if (auto *c = qobject_cast<QComboBox *>(e.widget)) {
            c->setItemText(0, tr("+1 (turns the model's way)"));
            c->setItemText(1, tr("-1 (mounted the other way round)"));
        } else if (auto *d = qobject_cast<QDoubleSpinBox *>(e.widget)) {
            d->setSuffix(settingSuffix(e.setting));
        } else if (auto *b = qobject_cast<QSpinBox *>(e.widget)) {
            b->setSuffix(settingSuffix(e.setting));
        }
    }
    details_->setText(tr("Detai&ls"));
    details_->setAccessibleName(tr("Show the differences"));
    takeRobot_->setText(tr("Ta&ke the robot's values"));
    takeRobot_->setAccessibleName(tr("Take the robot's values into this profile"));
    takeRobot_->setToolTip(tr("The robot is the source of truth: copy what it holds into this profile"));
    differences_->setHeaderLabels({tr("What"), tr("This profile"), tr("The robot")});
    differences_->setAccessibleName(tr("Differences between this profile and the robot"));
    upload_->setText(tr("&Upload to robot"));
    upload_->setAccessibleName(tr("Upload this profile to the robot and save it there"));
    upload_->setToolTip(tr("Sends every value and pose that differs, then saves them in the robot's memory"));
    refreshDifferences();
    refreshRobotLine();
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
    if (!model_)
        return;
    refreshing_ = true;
    const ProfileStore::Listing l = model_->listing();
    profile_->clear();
    for (const ProfileStore::Entry &e : l.profiles) {
        profile_->addItem(e.name.isEmpty() ? e.id : e.name, e.id);
        profile_->setItemData(profile_->count() - 1, e.fileName, Qt::ToolTipRole);
    }
    profile_->setCurrentIndex(profile_->findData(model_->profileId()));
    QStringList problems;
    for (const ProfileStore::Damaged &d : l.damaged)
        problems << d.message();
    QString text;
    if (!l.error.isEmpty())
        text = tr("The profile folder cannot be read: %1").arg(l.error);
    else if (!problems.isEmpty())
        text = tr("These files in %1 could not be read and are left as they are:\n%2")
                   .arg(model_->store().directory(), problems.join(QLatin1Char('\n')));
    library_->setText(text);
    library_->setVisible(!text.isEmpty());
    refreshing_ = false;
}

void SettingsPanel::setEditorValue(const Editor &e, int value)
{
    if (auto *c = qobject_cast<QComboBox *>(e.widget))
        c->setCurrentIndex(c->findData(value));
    else if (auto *d = qobject_cast<QDoubleSpinBox *>(e.widget))
        d->setValue(value / double(e.scale));
    else if (auto *b = qobject_cast<QSpinBox *>(e.widget))
        b->setValue(value);
}

int SettingsPanel::editorValue(const Editor &e) const
{
    if (auto *c = qobject_cast<QComboBox *>(e.widget))
        return c->currentData().toInt();
    if (auto *d = qobject_cast<QDoubleSpinBox *>(e.widget))
        return qRound(d->value() * e.scale);
    if (auto *b = qobject_cast<QSpinBox *>(e.widget))
        return b->value();
    return 0;
}

void SettingsPanel::refreshValues()
{
    if (!model_)
        return;
    refreshing_ = true;
    const bool open = model_->hasProfile();
    const Profile &p = model_->profile();
    for (const Editor &e : editors_) {
        e.widget->setEnabled(open);
        if (open)
            setEditorValue(e, p.value(e.setting));
    }
    for (QLineEdit *f : {name_, person_, place_, notes_})
        f->setEnabled(open);
    for (int b = 0; b < proto::kMaxBowls; ++b) {
        food_[b]->setEnabled(open);
        food_[b]->setText(p.foods[b]);
    }
    refreshFoodHint();
    name_->setText(p.name);
    person_->setText(p.person);
    place_->setText(p.setting);
    notes_->setText(p.notes);
    export_->setEnabled(open);
    refreshing_ = false;
    refreshDifferences();
}

void SettingsPanel::refreshDifferences()
{
    if (!model_ || !banner_)
        return;
    const QList<Difference> list = model_->differences();
    differences_->clear();
    for (const Difference &d : list) {
        auto *item = new QTreeWidgetItem(differences_, {d.what, d.console, d.robot});
        item->setToolTip(0, d.what);
    }
    bannerText_->setText(list.size() == 1 ? tr("1 difference with the robot")
                                          : tr("%1 differences with the robot").arg(list.size()));
    banner_->setAccessibleName(bannerText_->text());
    banner_->setVisible(!list.isEmpty());
    takeRobot_->setEnabled(!list.isEmpty() && model_->robotReady());

    // The settings that differ are marked beside their label, with the robot's value.
    const Profile robot = model_->robotReady() ? Profile::fromSettings(model_->client()->state()) : Profile();
    for (const Editor &e : editors_) {
        const bool differs = model_->robotReady() && model_->hasProfile() &&
                             robot.value(e.setting) != model_->profile().value(e.setting);
        QFont f = e.label->font();
        f.setBold(differs);
        e.label->setFont(f);
        const QString robotValue = e.scale == 1 ? QString::number(robot.value(e.setting))
                                                : QString::number(robot.value(e.setting) / double(e.scale), 'f', 1);
        e.label->setToolTip(differs ? tr("The robot has %1").arg(robotValue) : QString());
    }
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

void SettingsPanel::showMessage(const QString &text)
{
    message_->setText(text);
}

// --- Edits ---------------------------------------------------------------------------------

void SettingsPanel::editorChanged(const Editor &e)
{
    if (refreshing_ || !model_)
        return;
    const QString error = model_->setValue(e.setting, editorValue(e));
    if (!error.isEmpty()) {
        showMessage(tr("Not changed: %1").arg(error));
        refreshValues(); // back to the profile's value
        return;
    }
    showMessage(QString());
}

FoodNames SettingsPanel::typedFoods() const
{
    FoodNames names;
    for (int b = 0; b < proto::kMaxBowls; ++b)
        names[b] = checkFoodName(food_[b]->text()).name;
    return names;
}

void SettingsPanel::refreshFoodHint()
{
    const FoodNames names = typedFoods();
    QString hint;
    for (int b = 0; b < proto::kMaxBowls && hint.isEmpty(); ++b) {
        const FoodNameCheck c = checkFoodName(food_[b]->text(), uint8_t(b), names);
        if (c.verdict != FoodNameCheck::Verdict::Acceptable)
            hint = tr("Bowl %1: %2.").arg(b + 1).arg(c.reason);
    }
    foodHint_->setText(hint);
    foodHint_->setVisible(!hint.isEmpty());
}

void SettingsPanel::foodsChanged()
{
    if (refreshing_ || !model_ || !model_->hasProfile())
        return;
    const FoodNames names = typedFoods();
    if (names == model_->profile().foods)
        return;
    // A name that does not fit yet stays in its field with the reason beside it (the other
    // half of a swap may still be typed); the profile keeps its names meanwhile.
    const QString error = model_->setFoods(names);
    showMessage(error.isEmpty() ? QString() : tr("Not changed yet: %1").arg(error));
    refreshFoodHint();
}

void SettingsPanel::describeChanged()
{
    if (refreshing_ || !model_ || !model_->hasProfile())
        return;
    const QString error = model_->describeProfile(name_->text(), person_->text(), place_->text(), notes_->text());
    if (!error.isEmpty()) {
        showMessage(tr("Not changed: %1").arg(error));
        refreshValues();
    }
}

void SettingsPanel::createProfile()
{
    if (!model_)
        return;
    const auto from = ConsoleModel::Source(newFrom_->currentData().toInt());
    const ProfileStore::Result r = model_->createProfile(newName_->text(), QString(), QString(), from);
    if (!r.ok()) {
        showMessage(r.error);
        return;
    }
    newName_->clear();
    showMessage(tr("Profile \"%1\" created and opened.").arg(model_->profile().name));
}

void SettingsPanel::switchProfile(int index)
{
    if (refreshing_ || !model_ || index < 0)
        return;
    const QString id = profile_->itemData(index).toString();
    if (id == model_->profileId())
        return;
    const QString error = model_->openProfile(id);
    if (!error.isEmpty()) {
        showMessage(tr("Not opened: %1").arg(error));
        refreshProfiles();
        return;
    }
    showMessage(tr("Profile \"%1\" opened.").arg(model_->profile().name));
}

void SettingsPanel::openImportDialog()
{
    if (dialog_)
        dialog_->close();
    auto *d = new QFileDialog(this, tr("Import a profile"),
                              QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation),
                              tr("Spoonful profiles (*.json);;All files (*)"));
    d->setObjectName(QStringLiteral("settings.importDialog"));
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->setOption(QFileDialog::DontUseNativeDialog);
    d->setAcceptMode(QFileDialog::AcceptOpen);
    d->setFileMode(QFileDialog::ExistingFile);
    connect(d, &QFileDialog::fileSelected, this, &SettingsPanel::importFrom);
    dialog_ = d;
    d->open();
}

void SettingsPanel::openExportDialog()
{
    if (!model_ || !model_->hasProfile())
        return;
    if (dialog_)
        dialog_->close();
    auto *d = new QFileDialog(this, tr("Export this profile"),
                              QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation) +
                                  QLatin1Char('/') + model_->profileId() + QStringLiteral(".json"),
                              tr("Spoonful profiles (*.json)"));
    d->setObjectName(QStringLiteral("settings.exportDialog"));
    d->setAttribute(Qt::WA_DeleteOnClose);
    d->setOption(QFileDialog::DontUseNativeDialog);
    d->setAcceptMode(QFileDialog::AcceptSave);
    d->setDefaultSuffix(QStringLiteral("json"));
    connect(d, &QFileDialog::fileSelected, this, &SettingsPanel::exportTo);
    dialog_ = d;
    d->open();
}

void SettingsPanel::importFrom(const QString &path)
{
    if (!model_ || path.isEmpty())
        return;
    const ProfileStore::Result r = model_->importFile(path);
    if (!r.ok()) {
        showMessage(tr("Not imported: %1").arg(r.error));
        return;
    }
    QString text = tr("Imported as \"%1\" and opened.").arg(model_->profile().name);
    if (!r.warning.isEmpty())
        text += QLatin1Char(' ') + r.warning;
    showMessage(text);
}

void SettingsPanel::exportTo(const QString &path)
{
    if (!model_ || path.isEmpty())
        return;
    const QString error = model_->exportTo(path);
    showMessage(error.isEmpty() ? tr("Exported to %1.").arg(path) : tr("Not exported: %1").arg(error));
}

void SettingsPanel::upload()
{
    if (!model_)
        return;
    upload_->setEnabled(false);
    showMessage(tr("Uploading…"));
    QPointer<SettingsPanel> self(this);
    model_->upload([self](bool ok, const QString &message) {
        if (!self)
            return;
        self->showMessage(ok ? tr("Uploaded: %1.").arg(message) : tr("Not uploaded: %1").arg(message));
        self->refreshDifferences();
    });
}

void SettingsPanel::takeRobotValues()
{
    if (!model_)
        return;
    const QString error = model_->takeRobotValues();
    showMessage(error.isEmpty() ? tr("This profile now holds the robot's values.")
                                : tr("Not taken: %1").arg(error));
}

} // namespace spoonful::ui
