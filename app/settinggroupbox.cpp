// settinggroupbox.cpp - see settinggroupbox.h. Its words are the settings panel's
// (SettingsPanel::tr); the profile and its checks are ConsoleModel's.
#include "settinggroupbox.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLocale>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>

#include "consolemodel.h"
#include "foodnamefields.h"
#include "profile.h"
#include "robotclient.h"
#include "settingspanel.h"

namespace spoonful::ui {

namespace {

using proto::Setting;

bool tenths(Setting s) { return s == Setting::Table || (s >= Setting::Off1 && s <= Setting::Off4); }
bool direction(Setting s) { return s >= Setting::Dir1 && s <= Setting::Dir4; }
// Settings whose few values each mean a way of working: chosen from a list, not counted.
bool choice(Setting s) { return direction(s) || s == Setting::Switches || s == Setting::Gestures; }

SettingGroupBox::Group groupOf(Setting s)
{
    using Group = SettingGroupBox::Group;
    switch (s) {
    case Setting::Speed:
    case Setting::Approach:
    case Setting::Near: return Group::Motion;
    case Setting::Presence:
    case Setting::Drawback:
    case Setting::MouthZ:
    case Setting::Wait: return Group::Mouth;
    case Setting::Bowls:
    case Setting::Table: return Group::BowlsAndTable;
    case Setting::Switches:
    case Setting::Gestures:
    case Setting::Debounce:
    case Setting::Hold:
    case Setting::Scan:
    case Setting::Dwell:
    case Setting::Nod: return Group::Inputs;
    default: return Group::Calibration;
    }
}

QString protocolName(Setting s) { return settingName(s); }

} // namespace

SettingGroupBox::SettingGroupBox(ConsoleModel *model, Group group, QWidget *parent)
    : QGroupBox(parent), model_(model), group_(group)
{
    setObjectName(QStringLiteral("settings.group.%1").arg(int(group) + 1));
    // A grid rather than a QFormLayout: a form gives a word-wrapped label the height of one
    // line (its field's), so a name wrapped onto two lines was cut in half (French and Spanish,
    // larger text); a grid gives each row the height its label needs at the width it has.
    auto *form = new QGridLayout(this);
    // Room shared between names and fields, so that a long name wraps onto two lines, not three.
    form->setColumnStretch(0, 1);
    form->setColumnStretch(1, 1);
    int rows = 0;
    auto addRow = [form, &rows](QWidget *label, QWidget *field) {
        if (field) {
            form->addWidget(label, rows, 0);
            form->addWidget(field, rows, 1);
        } else {
            form->addWidget(label, rows, 0, 1, 2); // a line of its own across both columns
        }
        ++rows;
    };
    for (int i = 0; i < proto::kNumericSettings; ++i) {
        const Setting s = Setting(i);
        if (groupOf(s) != group)
            continue;
        const proto::SettingRange range = proto::settingRange(s);
        const int at = editors_.size();
        Editor e;
        e.setting = s;
        e.label = new QLabel;
        // A long name wraps rather than widening its column (French and Spanish, larger text).
        e.label->setWordWrap(true);
        if (choice(s)) {
            auto *c = new QComboBox;
            for (const auto &option : settingChoices(s))
                c->addItem(QString(), option.first);
            connect(c, &QComboBox::activated, this, [this, at] { editorChanged(editors_[at]); });
            e.widget = c;
        } else if (tenths(s)) {
            auto *d = new QDoubleSpinBox;
            d->setDecimals(1);
            d->setRange(range.min / 10.0, range.max / 10.0);
            d->setSingleStep(0.5);
            d->setKeyboardTracking(false);
            connect(d, &QDoubleSpinBox::valueChanged, this, [this, at] { editorChanged(editors_[at]); });
            e.widget = d;
            e.scale = 10;
        } else {
            auto *b = new QSpinBox;
            b->setRange(range.min, range.max);
            if (s == Setting::Drawback || s == Setting::Hold || s == Setting::Scan || s == Setting::Dwell)
                b->setSingleStep(100);
            b->setKeyboardTracking(false);
            connect(b, &QSpinBox::valueChanged, this, [this, at] { editorChanged(editors_[at]); });
            e.widget = b;
        }
        e.widget->setObjectName(QStringLiteral("settings.value.") + protocolName(s));
        e.label->setBuddy(e.widget);
        addRow(e.label, e.widget);
        editors_ << e;
    }
    // The bowls' food names, with the table and the bowls: saved in the profile when all four
    // fit together (two bowls may trade names), else the reason beside them.
    if (group == Group::BowlsAndTable) {
        foods_ = new FoodNameFields(QStringLiteral("settings"), FoodNameFields::Wording::Profile, this);
        for (int b = 0; b < proto::kMaxBowls; ++b)
            addRow(foods_->label(b), foods_->field(b));
        addRow(foods_->hint(), nullptr);
        connect(foods_, &FoodNameFields::finished, this, &SettingGroupBox::foodsChanged);
    }
    retranslate();
}

void SettingGroupBox::retranslate()
{
    const QString titles[kGroups] = {SettingsPanel::tr("Motion"), SettingsPanel::tr("At the mouth"),
                                     SettingsPanel::tr("Bowls and table"), SettingsPanel::tr("Choosing without speech"),
                                     SettingsPanel::tr("Calibration")};
    setTitle(titles[int(group_)]);
    if (group_ == Group::Calibration)
        setToolTip(SettingsPanel::tr("Servo reading at which each joint's model angle is zero, and whether the "
                                     "servo turns the model's way (docs/kinematics.md)"));
    for (const Editor &e : editors_) {
        // The words are core's (profile.h), so the difference table says the same.
        e.label->setText(settingFormLabel(e.setting));
        e.widget->setAccessibleName(settingLabel(e.setting));
        const proto::SettingRange r = proto::settingRange(e.setting);
        e.widget->setToolTip(SettingsPanel::tr("Robot setting \"%1\", %2 to %3")
                                 .arg(protocolName(e.setting))
                                 .arg(r.min)
                                 .arg(r.max));
        if (auto *c = qobject_cast<QComboBox *>(e.widget)) {
            const auto options = settingChoices(e.setting);
            for (int i = 0; i < options.size() && i < c->count(); ++i)
                c->setItemText(i, options[i].second);
        } else if (auto *d = qobject_cast<QDoubleSpinBox *>(e.widget)) {
            d->setSuffix(settingSuffix(e.setting));
            if (e.setting == Setting::Table)
                showTableInUnit(e, *d);
        } else if (auto *b = qobject_cast<QSpinBox *>(e.widget)) {
            b->setSuffix(settingSuffix(e.setting));
        }
    }
    refreshDifferences();
}

void SettingGroupBox::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QGroupBox::changeEvent(event);
}

// The table plane in the console's unit of length: its range, step and decimals follow the
// unit (the robot keeps tenths of an inch), and the value shown is converted again.
void SettingGroupBox::showTableInUnit(const Editor &e, QDoubleSpinBox &d)
{
    const bool mm = lengthUnit() == LengthUnit::Millimetres;
    const proto::SettingRange r = proto::settingRange(e.setting);
    const bool was = refreshing_;
    refreshing_ = true; // a new range and the value shown again are not the caregiver's edit
    d.setDecimals(1);
    d.setRange(lengthFromInches(r.min / 10.0), lengthFromInches(r.max / 10.0));
    d.setSingleStep(mm ? 5.0 : 0.5);
    if (model_ && model_->hasProfile())
        setEditorValue(e, model_->profile().value(e.setting)); // the profile keeps tenths of an inch
    refreshing_ = was;
}

void SettingGroupBox::setEditorValue(const Editor &e, int value)
{
    if (auto *c = qobject_cast<QComboBox *>(e.widget))
        c->setCurrentIndex(c->findData(value));
    else if (auto *d = qobject_cast<QDoubleSpinBox *>(e.widget); d && e.setting == Setting::Table)
        d->setValue(lengthFromInches(value / 10.0));
    else if (d)
        d->setValue(value / double(e.scale));
    else if (auto *b = qobject_cast<QSpinBox *>(e.widget))
        b->setValue(value);
}

int SettingGroupBox::editorValue(const Editor &e) const
{
    if (auto *c = qobject_cast<QComboBox *>(e.widget))
        return c->currentData().toInt();
    if (auto *d = qobject_cast<QDoubleSpinBox *>(e.widget); d && e.setting == Setting::Table)
        return qRound(lengthToInches(d->value()) * 10.0);
    else if (d)
        return qRound(d->value() * e.scale);
    if (auto *b = qobject_cast<QSpinBox *>(e.widget))
        return b->value();
    return 0;
}

void SettingGroupBox::refreshValues()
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
    if (foods_) {
        foods_->setEnabled(open);
        foods_->setNames(p.foods);
    }
    refreshing_ = false;
}

void SettingGroupBox::refreshDifferences()
{
    if (!model_)
        return;
    const Profile robot = model_->robotReady() ? Profile::fromSettings(model_->client()->state()) : Profile();
    for (const Editor &e : editors_) {
        const bool differs = model_->robotReady() && model_->hasProfile() &&
                             robot.value(e.setting) != model_->profile().value(e.setting);
        QFont f = e.label->font();
        f.setBold(differs);
        e.label->setFont(f);
        const QString robotValue = e.scale == 1 ? QLocale().toString(robot.value(e.setting))
                                                : QLocale().toString(robot.value(e.setting) / double(e.scale), 'f', 1);
        e.label->setToolTip(differs ? SettingsPanel::tr("The robot has %1").arg(robotValue) : QString());
    }
}

void SettingGroupBox::editorChanged(const Editor &e)
{
    if (refreshing_ || !model_)
        return;
    const QString error = model_->setValue(e.setting, editorValue(e));
    if (!error.isEmpty()) {
        emit message([error] { return SettingsPanel::tr("Not changed: %1").arg(error); });
        emit refused(); // back to the profile's value
        return;
    }
    emit message(Words());
}

void SettingGroupBox::foodsChanged()
{
    if (refreshing_ || !model_ || !model_->hasProfile())
        return;
    const FoodNames names = foods_->typed();
    if (names == model_->profile().foods)
        return;
    // A name that does not fit yet stays in its field with the reason beside it (the other
    // half of a swap may still be typed); the profile keeps its names meanwhile.
    const QString error = model_->setFoods(names);
    emit message(error.isEmpty() ? Words() : Words([error] { return SettingsPanel::tr("Not changed yet: %1").arg(error); }));
    foods_->refreshHint();
}

} // namespace spoonful::ui
