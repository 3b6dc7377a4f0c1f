// spoonjogbox.cpp - see spoonjogbox.h. Its words are the teach panel's (TeachPanel::tr).
#include "spoonjogbox.h"

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSettings>

#include "consolemodel.h"
#include "jogrepeater.h"
#include "profile.h"
#include "robotclient.h"
#include "teachpanel.h"

namespace spoonful::ui {

namespace {
// The steps in the console's length unit (profile.h), about 5, 10 and 20 mm in either: round
// numbers in the unit the caregiver reads.
constexpr int kSteps = 3;
const double kStepsInches[kSteps] = {0.2, 0.4, 0.8};
const double kStepsMm[kSteps] = {5, 10, 20};

double stepShown(int i) { return lengthUnit() == LengthUnit::Millimetres ? kStepsMm[i] : kStepsInches[i]; }
} // namespace

SpoonJogBox::SpoonJogBox(ConsoleModel *model, JogRepeater *jog, QWidget *parent)
    : QGroupBox(parent), model_(model), jog_(jog)
{
    setObjectName(QStringLiteral("teach.cartesian"));
    auto *cg = new QGridLayout(this);
    stepLabel_ = new QLabel;
    step_ = new QComboBox;
    step_->setObjectName(QStringLiteral("teach.cartStep"));
    for (int i = 0; i < kSteps; ++i)
        step_->addItem(QString());
    stepLabel_->setBuddy(step_);
    up_ = new QPushButton;
    down_ = new QPushButton;
    toward_ = new QPushButton;
    away_ = new QPushButton;
    left_ = new QPushButton;
    right_ = new QPushButton;
    level_ = new QPushButton;
    const struct {
        QPushButton *button;
        const char *name;
        Move how;
    } moves[] = {{up_, "teach.up", Move::Up},         {down_, "teach.down", Move::Down},
                 {toward_, "teach.toward", Move::Toward}, {away_, "teach.away", Move::Away},
                 {left_, "teach.left", Move::Left},   {right_, "teach.right", Move::Right},
                 {level_, "teach.level", Move::Level}};
    for (const auto &m : moves) {
        m.button->setObjectName(QLatin1String(m.name));
        const Move how = m.how;
        connect(m.button, &QPushButton::clicked, this, [this, how] { move(how); });
    }
    cg->addWidget(stepLabel_, 0, 0);
    cg->addWidget(step_, 0, 1);
    cg->addWidget(up_, 1, 1);
    cg->addWidget(left_, 2, 0);
    cg->addWidget(level_, 2, 1);
    cg->addWidget(right_, 2, 2);
    cg->addWidget(down_, 3, 1);
    // Toward and away under the cross rather than beside it: the box then fits a third of the
    // Teach view's width at 125 % text (docs/console.md, "Fitting a 1280 x 800 screen").
    auto *depth = new QHBoxLayout;
    depth->addWidget(toward_);
    depth->addWidget(away_);
    cg->addLayout(depth, 4, 0, 1, 3);
    tip_ = new QLabel;
    tip_->setObjectName(QStringLiteral("teach.tip"));
    tip_->setWordWrap(true);
    cg->addWidget(tip_, 5, 0, 1, 3);

    connect(step_, &QComboBox::currentIndexChanged, this,
            [](int i) { QSettings().setValue(QStringLiteral("teach/cartStep"), i); });
    step_->setCurrentIndex(qBound(0, QSettings().value(QStringLiteral("teach/cartStep"), 1).toInt(), kSteps - 1));
    retranslate();
}

void SpoonJogBox::retranslate()
{
    setTitle(TeachPanel::tr("Move the spoon (kept at its angle)"));
    stepLabel_->setText(TeachPanel::tr("S&tep:"));
    // Said again when the unit changes too (MainWindow tells it as a language change).
    for (int i = 0; i < kSteps; ++i)
        step_->setItemText(i, QLocale().toString(stepShown(i)) + lengthSuffix());
    step_->setAccessibleName(TeachPanel::tr("Spoon step size"));
    up_->setText(TeachPanel::tr("&Up"));
    down_->setText(TeachPanel::tr("&Down"));
    toward_->setText(TeachPanel::tr("Towards the &mouth"));
    away_->setText(TeachPanel::tr("&Away from the mouth"));
    left_->setText(TeachPanel::tr("&Left"));
    right_->setText(TeachPanel::tr("&Right"));
    level_->setText(TeachPanel::tr("Le&vel the spoon"));
    up_->setAccessibleName(TeachPanel::tr("Spoon up"));
    down_->setAccessibleName(TeachPanel::tr("Spoon down"));
    toward_->setAccessibleName(TeachPanel::tr("Spoon towards the mouth"));
    away_->setAccessibleName(TeachPanel::tr("Spoon away from the mouth"));
    left_->setAccessibleName(TeachPanel::tr("Spoon to the robot's left"));
    right_->setAccessibleName(TeachPanel::tr("Spoon to the robot's right"));
    level_->setAccessibleName(TeachPanel::tr("Level the spoon"));
    left_->setToolTip(TeachPanel::tr("To the robot's left, looking from the robot towards the mouth"));
    right_->setToolTip(TeachPanel::tr("To the robot's right, looking from the robot towards the mouth"));
    level_->setToolTip(TeachPanel::tr("Turn the spoon level without moving its tip"));
    tip_->setAccessibleName(TeachPanel::tr("Spoon position"));
    if (model_ && model_->client()->hasTelemetry())
        showTelemetry(model_->client()->telemetry());
}

void SpoonJogBox::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QGroupBox::changeEvent(event);
}

void SpoonJogBox::showTelemetry(const proto::Telemetry &t)
{
    if (t.state != proto::State::Jogging)
        target_.reset();
    const Settings &s = model_->client()->state();
    const ArmFrames f = forwardKinematics(poseOf(t), calibrationOf(s));
    // QString::arg(double) writes the C locale's point; the language's own decimal sign here.
    const QLocale loc;
    tip_->setText(TeachPanel::tr("Spoon tip: x %1, y %2, z %3%4; pitch %5° (0 is level)")
                      .arg(formatLengthNumber(f.tip.x(), 2), formatLengthNumber(f.tip.y(), 2),
                           formatLengthNumber(f.tip.z(), 2), lengthSuffix(), loc.toString(f.pitch, 'f', 1)));
}

double SpoonJogBox::stepInches() const
{
    return lengthToInches(stepShown(qBound(0, step_->currentIndex(), kSteps - 1)));
}

void SpoonJogBox::move(Move how)
{
    if (!TeachPanel::canTeach(model_))
        return;
    RobotClient *c = model_->client();
    const Settings &s = c->state();
    const ServoPose current = target_ && c->telemetry().state == proto::State::Jogging
                                  ? *target_
                                  : poseOf(c->telemetry());
    const Calibration cal = calibrationOf(s);
    const double table = tableInchesOf(s);
    const ServoPose mouth = poseOf(s, proto::kSlotMouth);
    const double step = stepInches();
    JogResult r;
    switch (how) {
    case Move::Up: r = jogVertical(current, step, JogPitch::Keep, cal, table); break;
    case Move::Down: r = jogVertical(current, -step, JogPitch::Keep, cal, table); break;
    case Move::Toward: r = jogTowardMouth(current, mouth, step, JogPitch::Keep, cal, table); break;
    case Move::Away: r = jogTowardMouth(current, mouth, -step, JogPitch::Keep, cal, table); break;
    case Move::Left: r = jogSideways(current, mouth, step, JogPitch::Keep, cal, table); break;
    case Move::Right: r = jogSideways(current, mouth, -step, JogPitch::Keep, cal, table); break;
    case Move::Level:
        r = spoonful::jogCartesian(current, Eigen::Vector3d::Zero(), JogPitch::Level, cal, table);
        break;
    }
    if (!r.ok) {
        const QString reason = r.reason; // core's words, as said
        emit message([reason] { return TeachPanel::tr("Not moved: %1").arg(reason); });
        return;
    }
    target_ = r.pose;
    // A refusal comes back through JogRepeater::refused.
    jog_->follow(r.pose);
    emit message(Words());
}

} // namespace spoonful::ui
