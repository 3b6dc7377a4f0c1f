// posesavebox.cpp - see posesavebox.h. Its words are the teach panel's (TeachPanel::tr).
#include "posesavebox.h"

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QPointer>
#include <QPushButton>

#include "consolemodel.h"
#include "profile.h"
#include "robotclient.h"
#include "teachpanel.h"

namespace spoonful::ui {

PoseSaveBox::PoseSaveBox(ConsoleModel *model, QWidget *parent) : QGroupBox(parent), model_(model)
{
    setObjectName(QStringLiteral("teach.saveBox"));
    auto *sg = new QGridLayout(this);
    slotLabel_ = new QLabel;
    slot_ = new QComboBox;
    slot_->setObjectName(QStringLiteral("teach.slot"));
    for (int s = 0; s < proto::kSlots; ++s)
        slot_->addItem(QString(), s);
    slotLabel_->setBuddy(slot_);
    save_ = new QPushButton;
    save_->setObjectName(QStringLiteral("teach.save"));
    slotPose_ = new QLabel;
    slotPose_->setObjectName(QStringLiteral("teach.slotPose"));
    slotPose_->setWordWrap(true); // six angles and the words before them, longer in Spanish and French
    hint_ = new QLabel;
    hint_->setWordWrap(true);
    connect(slot_, &QComboBox::currentIndexChanged, this, &PoseSaveBox::refreshSlotPose);
    connect(save_, &QPushButton::clicked, this, &PoseSaveBox::save);
    // Save under the pose it saves, not beside it: the three in a row made Teach's middle column
    // too wide for 1280 x 800 in Spanish with larger text.
    sg->addWidget(slotLabel_, 0, 0);
    sg->addWidget(slot_, 0, 1);
    sg->addWidget(save_, 1, 0, 1, 2, Qt::AlignLeft);
    sg->addWidget(slotPose_, 2, 0, 1, 2);
    sg->addWidget(hint_, 3, 0, 1, 2);
    sg->setColumnStretch(1, 1);
    retranslate();
}

int PoseSaveBox::slot() const { return slot_->currentData().toInt(); }

void PoseSaveBox::retranslate()
{
    setTitle(TeachPanel::tr("Save the present pose"));
    slotLabel_->setText(TeachPanel::tr("&Pose:"));
    for (int s = 0; s < proto::kSlots; ++s)
        slot_->setItemText(s, poseLabel(uint8_t(s))); // core's words, as the difference table's
    slot_->setAccessibleName(TeachPanel::tr("Pose to save or try"));
    save_->setText(TeachPanel::tr("&Save pose"));
    save_->setAccessibleName(TeachPanel::tr("Save the arm's present pose to the chosen pose"));
    save_->setToolTip(TeachPanel::tr("The feeding cycles that use this pose are checked first: reachable, within "
                                     "the joint limits, above the table, spoon level while carrying food"));
    hint_->setText(TeachPanel::tr("A saved pose goes to the robot's working memory and to this console's "
                                  "profile. \"Keep on the robot\" stores everything in the robot's memory."));
    refreshSlotPose();
}

void PoseSaveBox::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QGroupBox::changeEvent(event);
}

void PoseSaveBox::refreshSlotPose()
{
    if (!model_ || !model_->robotReady()) {
        slotPose_->clear();
        return;
    }
    const Profile robot = Profile::fromSettings(model_->client()->state());
    slotPose_->setText(TeachPanel::tr("The robot holds: %1").arg(formatPose(robot.poses[slot()])));
}

void PoseSaveBox::save()
{
    // Not by disabling the button: a disabled button hands the focus on (to the food names
    // below), and the next jog key would type into a name.
    if (saving_ || !TeachPanel::canTeach(model_))
        return;
    const int chosen = slot();
    saving_ = true;
    QPointer<PoseSaveBox> self(this);
    model_->teach(uint8_t(chosen), [self, chosen](bool ok, const QString &message) {
        if (!self)
            return;
        self->saving_ = false;
        if (!ok) {
            emit self->message([message] { return TeachPanel::tr("Not saved: %1").arg(message); });
            return;
        }
        emit self->message([chosen, message] {
            QString text = TeachPanel::tr("Saved the present pose as \"%1\" on the robot.").arg(poseLabel(uint8_t(chosen)));
            if (!message.isEmpty())
                text += QLatin1Char(' ') + message;
            return text;
        });
        self->refreshSlotPose();
    });
}

} // namespace spoonful::ui
