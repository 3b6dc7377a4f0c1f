// jointjogbox.cpp - see jointjogbox.h. Its words are the teach panel's (TeachPanel::tr).
#include "jointjogbox.h"

#include <QButtonGroup>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSlider>

#include "arm.h"
#include "consolemodel.h"
#include "jogrepeater.h"
#include "profile.h"
#include "robotclient.h"
#include "teachpanel.h"

namespace spoonful::ui {

JointJogBox::JointJogBox(ConsoleModel *model, JogRepeater *jog, QWidget *parent)
    : QGroupBox(parent), model_(model), jog_(jog)
{
    setObjectName(QStringLiteral("teach.joints"));
    auto *grid = new QGridLayout(this);
    for (int j = 0; j < proto::kJoints; ++j) {
        const int joint = j + 1;
        name_[j] = new QLabel;
        minus_[j] = new QPushButton;
        plus_[j] = new QPushButton;
        slider_[j] = new QSlider(Qt::Horizontal);
        value_[j] = new QLabel;
        minus_[j]->setObjectName(QStringLiteral("teach.jogMinus.%1").arg(joint));
        plus_[j]->setObjectName(QStringLiteral("teach.jogPlus.%1").arg(joint));
        slider_[j]->setObjectName(QStringLiteral("teach.slider.%1").arg(joint));
        value_[j]->setObjectName(QStringLiteral("teach.value.%1").arg(joint));
        slider_[j]->setRange(arm::jointMin(uint8_t(j)), arm::jointMax(uint8_t(j)));
        slider_[j]->setSingleStep(10 * kFineDegrees);
        slider_[j]->setPageStep(10 * kCoarseDegrees);
        slider_[j]->setFocusPolicy(Qt::StrongFocus);
        name_[j]->setBuddy(slider_[j]);
        // The value column is as wide as its widest text, whatever the font and scale.
        value_[j]->setMinimumWidth(value_[j]->fontMetrics().horizontalAdvance(QStringLiteral("-180.0°")));
        value_[j]->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        grid->addWidget(name_[j], j, 0);
        grid->addWidget(minus_[j], j, 1);
        grid->addWidget(slider_[j], j, 2);
        grid->addWidget(plus_[j], j, 3);
        grid->addWidget(value_[j], j, 4);
        connect(minus_[j], &QPushButton::pressed, this, [this, joint] { startJog(joint, -1, coarse()); });
        connect(plus_[j], &QPushButton::pressed, this, [this, joint] { startJog(joint, +1, coarse()); });
        connect(minus_[j], &QPushButton::released, this, &JointJogBox::stopJog);
        connect(plus_[j], &QPushButton::released, this, &JointJogBox::stopJog);
        connect(slider_[j], &QSlider::valueChanged, this, [this, joint](int value) { onSlider(joint, value); });
        connect(slider_[j], &QSlider::sliderPressed, this, [this, joint] {
            if (!TeachPanel::canTeach(model_))
                return;
            emit jogTaken();
            selectJoint(joint);
            jog_->holdTarget(joint);
        });
        connect(slider_[j], &QSlider::sliderReleased, this, [this] {
            if (jog_)
                jog_->release();
        });
    }
    grid->setColumnStretch(2, 1);
    auto *steps = new QHBoxLayout;
    stepLabel_ = new QLabel;
    fine_ = new QRadioButton;
    coarse_ = new QRadioButton;
    fine_->setObjectName(QStringLiteral("teach.stepFine"));
    coarse_->setObjectName(QStringLiteral("teach.stepCoarse"));
    auto *stepGroup = new QButtonGroup(this);
    stepGroup->addButton(fine_);
    stepGroup->addButton(coarse_);
    connect(coarse_, &QRadioButton::toggled, this, [](bool on) {
        QSettings().setValue(QStringLiteral("teach/step"), on ? QStringLiteral("coarse") : QStringLiteral("fine"));
    });
    steps->addWidget(stepLabel_);
    steps->addWidget(fine_);
    steps->addWidget(coarse_);
    steps->addStretch(1);
    grid->addLayout(steps, proto::kJoints, 0, 1, 5);
    keysHint_ = new QLabel;
    keysHint_->setWordWrap(true);
    grid->addWidget(keysHint_, proto::kJoints + 1, 0, 1, 5);
    setTabOrder(slider_[proto::kJoints - 1], fine_);

    QSettings prefs;
    selectJoint(qBound(1, prefs.value(QStringLiteral("teach/joint"), 1).toInt(), int(proto::kJoints)));
    (prefs.value(QStringLiteral("teach/step")).toString() == QLatin1String("coarse") ? coarse_ : fine_)
        ->setChecked(true);
    retranslate();
}

bool JointJogBox::coarse() const { return coarse_->isChecked(); }

int JointJogBox::jointOf(const QObject *slider) const
{
    for (int j = 0; j < proto::kJoints; ++j)
        if (slider == slider_[j])
            return j + 1;
    return 0;
}

void JointJogBox::retranslate()
{
    const QString names[proto::kJoints] = {TeachPanel::tr("Base"),        TeachPanel::tr("Shoulder"),
                                           TeachPanel::tr("Elbow"),       TeachPanel::tr("Wrist pitch"),
                                           TeachPanel::tr("Wrist roll"),  TeachPanel::tr("Gripper")};
    setTitle(TeachPanel::tr("Joints"));
    for (int j = 0; j < proto::kJoints; ++j) {
        name_[j]->setText(TeachPanel::tr("&%1 %2").arg(j + 1).arg(names[j]));
        minus_[j]->setText(TeachPanel::tr("−"));
        plus_[j]->setText(TeachPanel::tr("+"));
        minus_[j]->setAccessibleName(TeachPanel::tr("Move %1 down").arg(names[j]));
        plus_[j]->setAccessibleName(TeachPanel::tr("Move %1 up").arg(names[j]));
        minus_[j]->setToolTip(TeachPanel::tr("Hold to keep moving %1; let go to stop").arg(names[j]));
        plus_[j]->setToolTip(minus_[j]->toolTip());
        slider_[j]->setAccessibleName(TeachPanel::tr("%1 angle").arg(names[j]));
        slider_[j]->setToolTip(TeachPanel::tr("Drag to move %1; it stops when you let go").arg(names[j]));
        value_[j]->setAccessibleName(TeachPanel::tr("%1 angle now").arg(names[j]));
    }
    stepLabel_->setText(TeachPanel::tr("Step:"));
    fine_->setText(TeachPanel::tr("&Fine (%1°)").arg(kFineDegrees));
    coarse_->setText(TeachPanel::tr("&Coarse (%1°)").arg(kCoarseDegrees));
    fine_->setAccessibleName(TeachPanel::tr("Fine steps of %1 degree").arg(kFineDegrees));
    coarse_->setAccessibleName(TeachPanel::tr("Coarse steps of %1 degrees").arg(kCoarseDegrees));
    keysHint_->setText(TeachPanel::tr("Keys: 1-6 choose a joint; Left/Right or -/+ move it (Shift with the arrows: "
                                      "coarse steps). Holding a button or key keeps the joint moving; letting go "
                                      "stops it."));
    if (model_ && model_->client()->hasTelemetry())
        showTelemetry(model_->client()->telemetry());
}

void JointJogBox::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QGroupBox::changeEvent(event);
}

void JointJogBox::showTelemetry(const proto::Telemetry &t)
{
    updatingSliders_ = true;
    for (int j = 0; j < proto::kJoints; ++j) {
        value_[j]->setText(TeachPanel::tr("%1°").arg(formatTenths(t.joints[j])));
        const bool dragging =
            slider_[j]->isSliderDown() || (jog_ && jog_->holdingTarget() && jog_->heldJoint() == j + 1);
        if (!dragging)
            slider_[j]->setValue(t.joints[j]);
    }
    updatingSliders_ = false;
}

void JointJogBox::selectJoint(int joint)
{
    selected_ = qBound(1, joint, int(proto::kJoints));
    for (int j = 0; j < proto::kJoints; ++j) {
        QFont f = name_[j]->font();
        f.setBold(j + 1 == selected_);
        name_[j]->setFont(f);
    }
    QSettings().setValue(QStringLiteral("teach/joint"), selected_);
    emit jointSelected(selected_);
}

void JointJogBox::startJog(int joint, int direction, bool coarseStep)
{
    if (!TeachPanel::canTeach(model_) || joint < 1 || joint > proto::kJoints || (direction != 1 && direction != -1))
        return;
    emit jogTaken();
    selectJoint(joint);
    jog_->holdStep(joint, direction * (coarseStep ? kCoarseDegrees : kFineDegrees));
}

void JointJogBox::stopJog()
{
    emit jogTaken();
    if (jog_)
        jog_->release();
}

void JointJogBox::onSlider(int joint, int value)
{
    if (updatingSliders_ || !TeachPanel::canTeach(model_))
        return;
    selectJoint(joint);
    const proto::Telemetry &t = model_->client()->telemetry();
    JogRepeater::Pose target;
    std::copy(t.joints, t.joints + proto::kJoints, target.begin());
    target[joint - 1] = int16_t(value);
    jog_->setTarget(target);
}

} // namespace spoonful::ui
