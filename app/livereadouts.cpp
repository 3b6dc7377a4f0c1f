// livereadouts.cpp - see livereadouts.h. Their words are the live panel's (LivePanel::tr).
#include "livereadouts.h"

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>

#include <algorithm>

#include "arm.h"
#include "livepanel.h"

namespace spoonful::ui {

QLabel *liveDisplay(QWidget *parent, const char *name)
{
    auto *l = new QLabel(parent);
    l->setObjectName(QLatin1String(name));
    l->setWordWrap(true);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return l;
}

void setLiveText(QLabel *label, const QString &text)
{
    if (label->text() != text)
        label->setText(text);
}

// --- CycleReadout --------------------------------------------------------------------------

CycleReadout::CycleReadout(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("liveStatus"));
    auto *status = new QGridLayout(this);
    status->setContentsMargins(0, 0, 0, 0);
    caption_ = liveDisplay(this, "liveStateCaption");
    state_ = liveDisplay(this, "liveState");
    QFont stateFont = state_->font();
    stateFont.setBold(true);
    stateFont.setPointSizeF(stateFont.pointSizeF() * 1.6);
    state_->setFont(stateFont);
    bowl_ = liveDisplay(this, "liveBowl");
    presence_ = liveDisplay(this, "livePresence");
    zxHealth_ = liveDisplay(this, "liveZxHealth");
    unsaved_ = liveDisplay(this, "liveUnsaved");
    storeFault_ = liveDisplay(this, "liveStoreFault");
    status->addWidget(caption_, 0, 0);
    status->addWidget(state_, 1, 0);
    status->addWidget(bowl_, 2, 0);
    status->addWidget(presence_, 0, 1);
    status->addWidget(zxHealth_, 1, 1);
    status->addWidget(unsaved_, 0, 2);
    status->addWidget(storeFault_, 1, 2);
    status->setColumnStretch(0, 2);
    status->setColumnStretch(1, 2);
    status->setColumnStretch(2, 2);
    retranslate();
}

void CycleReadout::addToCorner(QLayout *item)
{
    static_cast<QGridLayout *>(layout())->addLayout(item, 2, 1, 1, 2);
}

void CycleReadout::setReadingsEnabled(bool enabled)
{
    for (QLabel *l : {caption_, state_, bowl_, presence_, zxHealth_, unsaved_, storeFault_})
        l->setEnabled(enabled);
}

void CycleReadout::showSample(const proto::Telemetry *sample, const QString &food, bool cycleSeen)
{
    haveSample_ = sample != nullptr;
    if (sample)
        sample_ = *sample;
    food_ = food;
    cycleSeen_ = cycleSeen;
    render();
}

void CycleReadout::retranslate()
{
    setLiveText(caption_, LivePanel::tr("Feeding cycle"));
    caption_->setAccessibleName(LivePanel::tr("Feeding cycle"));
    state_->setAccessibleName(LivePanel::tr("Cycle state"));
    bowl_->setAccessibleName(LivePanel::tr("Bowl and food"));
    presence_->setAccessibleName(LivePanel::tr("Presence"));
    zxHealth_->setAccessibleName(LivePanel::tr("Distance sensor"));
    unsaved_->setAccessibleName(LivePanel::tr("Unsaved changes"));
    storeFault_->setAccessibleName(LivePanel::tr("Robot memory"));
    render();
}

void CycleReadout::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange)
        retranslate();
    QWidget::changeEvent(event);
}

void CycleReadout::render()
{
    if (!haveSample_) {
        setLiveText(state_, LivePanel::tr("–"));
        setLiveText(bowl_, LivePanel::tr("No spoonful yet"));
        setLiveText(presence_, LivePanel::tr("Presence: unknown"));
        setLiveText(zxHealth_, LivePanel::tr("Distance sensor: unknown"));
        setLiveText(unsaved_, LivePanel::tr("Settings: unknown"));
        setLiveText(storeFault_, LivePanel::tr("Robot memory: unknown"));
        return;
    }
    const proto::Telemetry &t = sample_;
    setLiveText(state_, proto::isState(uint8_t(t.state)) ? LivePanel::stateText(t.state)
                                                         : LivePanel::tr("Unknown state"));

    const int bowl = (t.flags >> proto::kFlagBowlShift) & 0x3;
    QString bowlText;
    if (LivePanel::inCycle(t.state))
        bowlText = food_.isEmpty() ? LivePanel::tr("Bowl %1").arg(bowl + 1)
                                   : LivePanel::tr("Bowl %1: %2").arg(bowl + 1).arg(food_);
    else if (cycleSeen_)
        bowlText = food_.isEmpty() ? LivePanel::tr("Last spoonful: bowl %1").arg(bowl + 1)
                                   : LivePanel::tr("Last spoonful: bowl %1 (%2)").arg(bowl + 1).arg(food_);
    else
        bowlText = LivePanel::tr("No spoonful yet");
    setLiveText(bowl_, bowlText);

    const bool zxOk = t.flags & proto::kFlagZxOk;
    if (!zxOk)
        setLiveText(presence_, LivePanel::tr("Presence: unknown (no sensor reading)"));
    else
        setLiveText(presence_, (t.flags & proto::kFlagPresent) ? LivePanel::tr("Someone is at the spoon")
                                                               : LivePanel::tr("Nobody at the spoon"));
    setLiveText(zxHealth_, zxOk ? LivePanel::tr("Distance sensor working")
                                : LivePanel::tr("⚠ Distance sensor not answering: the arm will not go to the mouth"));
    setLiveText(unsaved_, (t.flags & proto::kFlagUnsaved)
                              ? LivePanel::tr("⚠ Unsaved changes: not yet stored on the robot")
                              : LivePanel::tr("Settings stored on the robot"));
    setLiveText(storeFault_, (t.flags & proto::kFlagStoreFault)
                                 ? LivePanel::tr("⚠ The robot's memory was bad at start-up: it is using defaults")
                                 : LivePanel::tr("Robot memory good"));
    QFont f = zxHealth_->font();
    f.setBold(!zxOk);
    zxHealth_->setFont(f);
    f.setBold(t.flags & proto::kFlagStoreFault);
    storeFault_->setFont(f);
}

// --- JointReadout --------------------------------------------------------------------------

JointReadout::JointReadout(QWidget *parent) : QWidget(parent)
{
    setObjectName(QStringLiteral("liveJoints"));
    auto *jointGrid = new QGridLayout(this);
    jointGrid->setContentsMargins(fontMetrics().averageCharWidth(), 0, 0, 0);
    jointGrid->setVerticalSpacing(fontMetrics().height() / 4);
    title_ = liveDisplay(this, "liveJointsTitle");
    QFont bold = title_->font();
    bold.setBold(true);
    title_->setFont(bold);
    jointGrid->addWidget(title_, 0, 0, 1, 3);
    const int valueWidth = fontMetrics().horizontalAdvance(QStringLiteral("-180.0°")) +
                           fontMetrics().averageCharWidth();
    for (int j = 0; j < proto::kJoints; ++j) {
        names_[j] = liveDisplay(this, "");
        names_[j]->setObjectName(QStringLiteral("liveJointName%1").arg(j));
        values_[j] = liveDisplay(this, "");
        values_[j]->setObjectName(QStringLiteral("liveJointValue%1").arg(j));
        values_[j]->setWordWrap(false);
        values_[j]->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        values_[j]->setMinimumWidth(valueWidth);
        gauges_[j] = new QProgressBar(this);
        gauges_[j]->setObjectName(QStringLiteral("liveJointGauge%1").arg(j));
        gauges_[j]->setRange(arm::jointMin(uint8_t(j)), arm::jointMax(uint8_t(j)));
        gauges_[j]->setValue(gauges_[j]->minimum());
        gauges_[j]->setTextVisible(false);
        // A gauge needs no room for the text it does not show (a progress bar's own minimum
        // does): the arm row then fits 1280 x 800 in French with larger text.
        gauges_[j]->setMinimumWidth(fontMetrics().averageCharWidth() * 6);
        names_[j]->setBuddy(gauges_[j]);
        jointGrid->addWidget(names_[j], j + 1, 0);
        jointGrid->addWidget(values_[j], j + 1, 1);
        jointGrid->addWidget(gauges_[j], j + 1, 2);
    }
    jointGrid->setColumnStretch(2, 1);
    jointGrid->setRowStretch(proto::kJoints + 1, 1);
    retranslate();
}

void JointReadout::showSample(const proto::Telemetry *sample)
{
    haveSample_ = sample != nullptr;
    if (sample) {
        sample_ = *sample;
        for (int j = 0; j < proto::kJoints; ++j)
            gauges_[j]->setValue(std::clamp(int(sample_.joints[j]), gauges_[j]->minimum(), gauges_[j]->maximum()));
    }
    render();
}

void JointReadout::render()
{
    const QLocale loc = locale();
    for (int j = 0; j < proto::kJoints; ++j)
        setLiveText(values_[j], haveSample_ ? LivePanel::tr("%1°").arg(loc.toString(sample_.joints[j] / 10.0, 'f', 1))
                                            : LivePanel::tr("–"));
}

void JointReadout::retranslate()
{
    setLiveText(title_, LivePanel::tr("Joints"));
    title_->setAccessibleName(LivePanel::tr("Joints"));
    const QString names[proto::kJoints] = {LivePanel::tr("Base"),        LivePanel::tr("Shoulder"),
                                           LivePanel::tr("Elbow"),       LivePanel::tr("Wrist pitch"),
                                           LivePanel::tr("Wrist roll"),  LivePanel::tr("Gripper")};
    const QLocale loc = locale();
    for (int j = 0; j < proto::kJoints; ++j) {
        setLiveText(names_[j], names[j]);
        names_[j]->setAccessibleName(LivePanel::tr("%1 joint").arg(names[j]));
        values_[j]->setAccessibleName(LivePanel::tr("%1 angle").arg(names[j]));
        gauges_[j]->setAccessibleName(LivePanel::tr("%1 angle gauge").arg(names[j]));
        gauges_[j]->setToolTip(LivePanel::tr("%1: %2° to %3°")
                                   .arg(names[j], loc.toString(gauges_[j]->minimum() / 10.0, 'f', 1),
                                        loc.toString(gauges_[j]->maximum() / 10.0, 'f', 1)));
    }
    render();
}

void JointReadout::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange || event->type() == QEvent::LocaleChange)
        retranslate();
    QWidget::changeEvent(event);
}

} // namespace spoonful::ui
