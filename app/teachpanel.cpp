// teachpanel.cpp - see teachpanel.h. Views and flow only: the path check, the Cartesian jogs,
// food-name rules and what events mean all come from core (consolemodel.h, kinematics.h).
#include "teachpanel.h"

#include <QAbstractButton>
#include <QApplication>
#include <QButtonGroup>
#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QValidator>
#include <QVBoxLayout>

#include "arm.h"
#include "connection.h"
#include "consolemodel.h"
#include "foodnamevalidator.h"
#include "jogrepeater.h"
#include "profile.h"
#include "robotclient.h"
#include "robotwords.h"
#include "slowtry.h"

namespace spoonful::ui {

namespace {

constexpr int kFineDegrees = 1;
constexpr int kCoarseDegrees = 5;
constexpr int kDefaultTrySpeed = 20;
const double kCartesianStepsCm[] = {0.5, 1.0, 2.0};
constexpr double kCmPerInch = 2.54;

QString foodOf(const Settings &s, int bowl0)
{
    return QString::fromLatin1(s.foods[bowl0], int(qstrnlen(s.foods[bowl0], proto::kFoodNameMax + 1)));
}

} // namespace

TeachPanel::TeachPanel(Connection *connection, QWidget *parent)
    : QWidget(parent), connection_(connection), model_(ConsoleModel::of(connection))
{
    setObjectName(QStringLiteral("teach"));
    setFocusPolicy(Qt::StrongFocus);
    if (model_) {
        jog_ = new JogRepeater(model_->client(), this);
        try_ = new SlowTry(model_->client(), this);
        connect(jog_, &JogRepeater::refused, this, [this](int joint, int error, const QString &message) {
            keyDirection_ = 0;
            if (joint == 0) // a Cartesian step (JogRepeater::follow)
                showMessage(tr("The robot refused the move: %1").arg(message));
            else
                showMessage(error == int(proto::Error::OutOfRange) ? tr("Joint %1 is at its limit.").arg(joint)
                                                                   : tr("The robot refused the jog: %1").arg(message));
        });
        connect(try_, &SlowTry::message, this, &TeachPanel::showMessage);
    }
    build();
    // A held key whose release goes elsewhere must not keep the arm going. Disconnected in
    // ~TeachPanel: ~QWidget deletes the children after this class is gone, and the focused
    // one's deletion moves the focus (the context object alone would disconnect too late).
    focusWatch_ = connect(qApp, &QApplication::focusChanged, this, [this] {
        if (keyDirection_)
            stopJog();
    });
    QSettings prefs;
    selectJoint(qBound(1, prefs.value(QStringLiteral("teach/joint"), 1).toInt(), int(proto::kJoints)));
    (prefs.value(QStringLiteral("teach/step")).toString() == QLatin1String("coarse") ? coarse_ : fine_)
        ->setChecked(true);
    cartStep_->setCurrentIndex(qBound(0, prefs.value(QStringLiteral("teach/cartStep"), 1).toInt(), 2));
    trySpeed_->setValue(prefs.value(QStringLiteral("teach/trySpeed"), kDefaultTrySpeed).toInt());
    retranslate();

    if (model_) {
        model_->ensureProfile();
        RobotClient *c = model_->client();
        connect(c, &RobotClient::statusChanged, this, [this] {
            refreshEnabled();
            refreshStatus();
        });
        connect(c, &RobotClient::synced, this, [this] {
            refreshFoods(true);
            refreshSlotPose();
        });
        connect(c, &RobotClient::stateChanged, this, [this] {
            refreshFoods(false);
            refreshSlotPose();
        });
        connect(c, &RobotClient::telemetryReceived, this, &TeachPanel::onTelemetry);
        connect(c, &RobotClient::eventReceived, this, &TeachPanel::onEvent);
        if (c->status() == RobotClient::Status::Ready) {
            refreshFoods(true);
            refreshSlotPose();
        }
    }
    refreshEnabled();
    refreshStatus();
}

TeachPanel::~TeachPanel()
{
    disconnect(focusWatch_);
    stopJog(); // a key held as the panel goes: the jog ends here, not at the dead-man timeout
}

bool TeachPanel::ready() const
{
    return model_ && model_->robotReady() && model_->client()->hasTelemetry();
}

bool TeachPanel::coarse() const { return coarse_->isChecked(); }
bool TeachPanel::stepping() const { return jog_ && jog_->following(); }

// --- Building ------------------------------------------------------------------------------

void TeachPanel::build()
{
    auto *outer = new QVBoxLayout(this);
    status_ = new QLabel;
    status_->setObjectName(QStringLiteral("teach.status"));
    status_->setWordWrap(true);
    outer->addWidget(status_);

    auto *scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setFocusPolicy(Qt::NoFocus);
    auto *content = new QWidget;
    auto *v = new QVBoxLayout(content);
    scroll->setWidget(content);
    outer->addWidget(scroll, 1);

    message_ = new QLabel;
    message_->setObjectName(QStringLiteral("teach.message"));
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    outer->addWidget(message_);

    // Joints
    jointsBox_ = new QGroupBox;
    jointsBox_->setObjectName(QStringLiteral("teach.joints"));
    auto *grid = new QGridLayout(jointsBox_);
    for (int j = 0; j < proto::kJoints; ++j) {
        const int joint = j + 1;
        jointName_[j] = new QLabel;
        minus_[j] = new QPushButton;
        plus_[j] = new QPushButton;
        slider_[j] = new QSlider(Qt::Horizontal);
        jointValue_[j] = new QLabel;
        minus_[j]->setObjectName(QStringLiteral("teach.jogMinus.%1").arg(joint));
        plus_[j]->setObjectName(QStringLiteral("teach.jogPlus.%1").arg(joint));
        slider_[j]->setObjectName(QStringLiteral("teach.slider.%1").arg(joint));
        jointValue_[j]->setObjectName(QStringLiteral("teach.value.%1").arg(joint));
        slider_[j]->setRange(arm::jointMin(uint8_t(j)), arm::jointMax(uint8_t(j)));
        slider_[j]->setSingleStep(10 * kFineDegrees);
        slider_[j]->setPageStep(10 * kCoarseDegrees);
        slider_[j]->setFocusPolicy(Qt::StrongFocus);
        jointName_[j]->setBuddy(slider_[j]);
        // The value column is as wide as its widest text, whatever the font and scale.
        jointValue_[j]->setMinimumWidth(jointValue_[j]->fontMetrics().horizontalAdvance(QStringLiteral("-180.0°")));
        jointValue_[j]->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        grid->addWidget(jointName_[j], j, 0);
        grid->addWidget(minus_[j], j, 1);
        grid->addWidget(slider_[j], j, 2);
        grid->addWidget(plus_[j], j, 3);
        grid->addWidget(jointValue_[j], j, 4);
        connect(minus_[j], &QPushButton::pressed, this, [this, joint] { startJog(joint, -1, coarse()); });
        connect(plus_[j], &QPushButton::pressed, this, [this, joint] { startJog(joint, +1, coarse()); });
        connect(minus_[j], &QPushButton::released, this, &TeachPanel::stopJog);
        connect(plus_[j], &QPushButton::released, this, &TeachPanel::stopJog);
        connect(slider_[j], &QSlider::valueChanged, this, [this, joint](int value) { onSlider(joint, value); });
        connect(slider_[j], &QSlider::sliderPressed, this, [this, joint] {
            if (!ready())
                return;
            keyDirection_ = 0;
            selectJoint(joint);
            jog_->holdTarget(joint);
        });
        connect(slider_[j], &QSlider::sliderReleased, this, [this] { jog_->release(); });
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
    v->addWidget(jointsBox_);

    // Cartesian
    cartBox_ = new QGroupBox;
    cartBox_->setObjectName(QStringLiteral("teach.cartesian"));
    auto *cg = new QGridLayout(cartBox_);
    cartStepLabel_ = new QLabel;
    cartStep_ = new QComboBox;
    cartStep_->setObjectName(QStringLiteral("teach.cartStep"));
    for (double cm : kCartesianStepsCm)
        cartStep_->addItem(QString(), cm);
    cartStepLabel_->setBuddy(cartStep_);
    connect(cartStep_, &QComboBox::currentIndexChanged, this,
            [](int i) { QSettings().setValue(QStringLiteral("teach/cartStep"), i); });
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
        Cartesian how;
    } moves[] = {{up_, "teach.up", Cartesian::Up},         {down_, "teach.down", Cartesian::Down},
                 {toward_, "teach.toward", Cartesian::Toward}, {away_, "teach.away", Cartesian::Away},
                 {left_, "teach.left", Cartesian::Left},   {right_, "teach.right", Cartesian::Right},
                 {level_, "teach.level", Cartesian::Level}};
    for (const auto &m : moves) {
        m.button->setObjectName(QLatin1String(m.name));
        const Cartesian how = m.how;
        connect(m.button, &QPushButton::clicked, this, [this, how] { moveSpoon(how); });
    }
    cg->addWidget(cartStepLabel_, 0, 0);
    cg->addWidget(cartStep_, 0, 1);
    cg->addWidget(up_, 1, 1);
    cg->addWidget(left_, 2, 0);
    cg->addWidget(level_, 2, 1);
    cg->addWidget(right_, 2, 2);
    cg->addWidget(down_, 3, 1);
    cg->addWidget(toward_, 1, 3);
    cg->addWidget(away_, 3, 3);
    tip_ = new QLabel;
    tip_->setObjectName(QStringLiteral("teach.tip"));
    tip_->setWordWrap(true);
    cg->addWidget(tip_, 4, 0, 1, 4);
    v->addWidget(cartBox_);

    // Saving a pose
    saveBox_ = new QGroupBox;
    saveBox_->setObjectName(QStringLiteral("teach.saveBox"));
    auto *sg = new QGridLayout(saveBox_);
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
    saveHint_ = new QLabel;
    saveHint_->setWordWrap(true);
    connect(slot_, &QComboBox::currentIndexChanged, this, &TeachPanel::refreshSlotPose);
    connect(save_, &QPushButton::clicked, this, &TeachPanel::saveSlot);
    sg->addWidget(slotLabel_, 0, 0);
    sg->addWidget(slot_, 0, 1);
    sg->addWidget(save_, 0, 2);
    sg->addWidget(slotPose_, 1, 0, 1, 3);
    sg->addWidget(saveHint_, 2, 0, 1, 3);
    sg->setColumnStretch(1, 1);
    v->addWidget(saveBox_);

    // Food names
    foodBox_ = new QGroupBox;
    foodBox_->setObjectName(QStringLiteral("teach.foods"));
    auto *fg = new QGridLayout(foodBox_);
    for (int b = 0; b < proto::kMaxBowls; ++b) {
        foodLabel_[b] = new QLabel;
        food_[b] = new QLineEdit;
        food_[b]->setObjectName(QStringLiteral("teach.food.%1").arg(b + 1));
        food_[b]->setMaxLength(proto::kFoodNameMax);
        food_[b]->setValidator(new FoodNameValidator(food_[b]));
        foodLabel_[b]->setBuddy(food_[b]);
        connect(food_[b], &QLineEdit::returnPressed, this, &TeachPanel::sendFoods);
        connect(food_[b], &QLineEdit::textEdited, this, &TeachPanel::refreshFoodHint);
        fg->addWidget(foodLabel_[b], b, 0);
        fg->addWidget(food_[b], b, 1);
    }
    foodHint_ = new QLabel;
    foodHint_->setObjectName(QStringLiteral("teach.foodHint"));
    foodHint_->setWordWrap(true);
    foodHint_->setTextFormat(Qt::PlainText);
    fg->addWidget(foodHint_, proto::kMaxBowls, 0, 1, 2);
    sendFoods_ = new QPushButton;
    sendFoods_->setObjectName(QStringLiteral("teach.sendFoods"));
    connect(sendFoods_, &QPushButton::clicked, this, &TeachPanel::sendFoods);
    fg->addWidget(sendFoods_, proto::kMaxBowls + 1, 1, Qt::AlignLeft);
    fg->setColumnStretch(1, 1);
    v->addWidget(foodBox_);

    // Trying
    tryBox_ = new QGroupBox;
    tryBox_->setObjectName(QStringLiteral("teach.try"));
    auto *tg = new QGridLayout(tryBox_);
    trySpeedLabel_ = new QLabel;
    trySpeed_ = new QSpinBox;
    trySpeed_->setObjectName(QStringLiteral("teach.trySpeed"));
    const proto::SettingRange speed = proto::settingRange(proto::Setting::Speed);
    trySpeed_->setRange(speed.min, speed.max);
    trySpeedLabel_->setBuddy(trySpeed_);
    connect(trySpeed_, &QSpinBox::valueChanged, this,
            [](int value) { QSettings().setValue(QStringLiteral("teach/trySpeed"), value); });
    tryPose_ = new QPushButton;
    tryPose_->setObjectName(QStringLiteral("teach.tryPose"));
    tryBowlLabel_ = new QLabel;
    tryBowl_ = new QComboBox;
    tryBowl_->setObjectName(QStringLiteral("teach.tryBowl"));
    for (int b = 0; b < proto::kMaxBowls; ++b)
        tryBowl_->addItem(QString(), b);
    tryBowlLabel_->setBuddy(tryBowl_);
    tryCycle_ = new QPushButton;
    tryCycle_->setObjectName(QStringLiteral("teach.tryCycle"));
    store_ = new QPushButton;
    store_->setObjectName(QStringLiteral("teach.store"));
    tryHint_ = new QLabel;
    tryHint_->setWordWrap(true);
    connect(tryPose_, &QPushButton::clicked, this, &TeachPanel::tryPose);
    connect(tryCycle_, &QPushButton::clicked, this, &TeachPanel::tryCycle);
    connect(store_, &QPushButton::clicked, this, &TeachPanel::keepOnRobot);
    tg->addWidget(trySpeedLabel_, 0, 0);
    tg->addWidget(trySpeed_, 0, 1);
    tg->addWidget(tryPose_, 0, 2);
    tg->addWidget(tryBowlLabel_, 1, 0);
    tg->addWidget(tryBowl_, 1, 1);
    tg->addWidget(tryCycle_, 1, 2);
    tg->addWidget(tryHint_, 2, 0, 1, 3);
    tg->addWidget(store_, 3, 0, 1, 3, Qt::AlignLeft);
    tg->setColumnStretch(1, 1);
    v->addWidget(tryBox_);
    v->addStretch(1);

    // The jog keys work wherever the focus is in the panel, except where typing is expected.
    for (QWidget *w : findChildren<QWidget *>())
        if (qobject_cast<QAbstractButton *>(w) || qobject_cast<QSlider *>(w))
            w->installEventFilter(this);

    setTabOrder(slider_[proto::kJoints - 1], fine_);
}

void TeachPanel::retranslate()
{
    const QString names[proto::kJoints] = {tr("Base"),        tr("Shoulder"),   tr("Elbow"),
                                           tr("Wrist pitch"), tr("Wrist roll"), tr("Gripper")};
    jointsBox_->setTitle(tr("Joints"));
    for (int j = 0; j < proto::kJoints; ++j) {
        jointName_[j]->setText(tr("&%1 %2").arg(j + 1).arg(names[j]));
        minus_[j]->setText(tr("−"));
        plus_[j]->setText(tr("+"));
        minus_[j]->setAccessibleName(tr("Move %1 down").arg(names[j]));
        plus_[j]->setAccessibleName(tr("Move %1 up").arg(names[j]));
        minus_[j]->setToolTip(tr("Hold to keep moving %1; let go to stop").arg(names[j]));
        plus_[j]->setToolTip(minus_[j]->toolTip());
        slider_[j]->setAccessibleName(tr("%1 angle").arg(names[j]));
        slider_[j]->setToolTip(tr("Drag to move %1; it stops when you let go").arg(names[j]));
        jointValue_[j]->setAccessibleName(tr("%1 angle now").arg(names[j]));
    }
    stepLabel_->setText(tr("Step:"));
    fine_->setText(tr("&Fine (%1°)").arg(kFineDegrees));
    coarse_->setText(tr("&Coarse (%1°)").arg(kCoarseDegrees));
    fine_->setAccessibleName(tr("Fine steps of %1 degree").arg(kFineDegrees));
    coarse_->setAccessibleName(tr("Coarse steps of %1 degrees").arg(kCoarseDegrees));
    keysHint_->setText(tr("Keys: 1-6 choose a joint; Left/Right or -/+ move it (Shift with the arrows: "
                          "coarse steps). Holding a button or key keeps the joint moving; letting go "
                          "stops it."));

    cartBox_->setTitle(tr("Move the spoon (kept at its angle)"));
    cartStepLabel_->setText(tr("S&tep:"));
    for (int i = 0; i < cartStep_->count(); ++i)
        cartStep_->setItemText(i, tr("%1 cm").arg(QLocale().toString(kCartesianStepsCm[i])));
    cartStep_->setAccessibleName(tr("Spoon step size"));
    up_->setText(tr("&Up"));
    down_->setText(tr("&Down"));
    toward_->setText(tr("Towards the &mouth"));
    away_->setText(tr("&Away from the mouth"));
    left_->setText(tr("&Left"));
    right_->setText(tr("&Right"));
    level_->setText(tr("Le&vel the spoon"));
    up_->setAccessibleName(tr("Spoon up"));
    down_->setAccessibleName(tr("Spoon down"));
    toward_->setAccessibleName(tr("Spoon towards the mouth"));
    away_->setAccessibleName(tr("Spoon away from the mouth"));
    left_->setAccessibleName(tr("Spoon to the robot's left"));
    right_->setAccessibleName(tr("Spoon to the robot's right"));
    level_->setAccessibleName(tr("Level the spoon"));
    left_->setToolTip(tr("To the robot's left, looking from the robot towards the mouth"));
    right_->setToolTip(tr("To the robot's right, looking from the robot towards the mouth"));
    level_->setToolTip(tr("Turn the spoon level without moving its tip"));
    tip_->setAccessibleName(tr("Spoon position"));

    saveBox_->setTitle(tr("Save the present pose"));
    slotLabel_->setText(tr("&Pose:"));
    const QString phases[proto::kPhases] = {tr("approach"), tr("dip"), tr("scoop"), tr("lift")};
    for (int s = 0; s < proto::kSlots; ++s) {
        QString text = s == proto::kSlotRest    ? tr("Rest")
                       : s == proto::kSlotMouth ? tr("Mouth")
                                                : tr("Bowl %1: %2").arg((s - 2) / proto::kPhases + 1).arg(phases[(s - 2) % proto::kPhases]);
        slot_->setItemText(s, text);
    }
    slot_->setAccessibleName(tr("Pose to save or try"));
    save_->setText(tr("&Save pose"));
    save_->setAccessibleName(tr("Save the arm's present pose to the chosen pose"));
    save_->setToolTip(tr("The feeding cycles that use this pose are checked first: reachable, within "
                         "the joint limits, above the table, spoon level while carrying food"));
    saveHint_->setText(tr("A saved pose goes to the robot's working memory and to this console's "
                          "profile. \"Keep on the robot\" stores everything in the robot's memory."));

    foodBox_->setTitle(tr("Food names"));
    for (int b = 0; b < proto::kMaxBowls; ++b) {
        foodLabel_[b]->setText(tr("Bowl %1:").arg(b + 1));
        food_[b]->setAccessibleName(tr("Food in bowl %1").arg(b + 1));
        food_[b]->setToolTip(tr("Up to %1 letters a-z, spaces and hyphens; not a command word such as "
                                "\"stop\", and not another bowl's name. Enter sends the changed names")
                                 .arg(proto::kFoodNameMax));
    }
    refreshFoodHint();
    sendFoods_->setText(tr("Send &names"));
    sendFoods_->setAccessibleName(tr("Send the changed food names to the robot"));

    tryBox_->setTitle(tr("Try it"));
    trySpeedLabel_->setText(tr("Tr&y speed:"));
    trySpeed_->setSuffix(tr(" deg/s"));
    trySpeed_->setAccessibleName(tr("Speed for trying"));
    tryPose_->setText(tr("&Go to the chosen pose"));
    tryPose_->setAccessibleName(tr("Go slowly to the chosen pose"));
    tryBowlLabel_->setText(tr("&Bowl:"));
    refreshTryBowls();
    tryBowl_->setAccessibleName(tr("Bowl to try"));
    tryCycle_->setText(tr("Try a &whole cycle"));
    tryCycle_->setAccessibleName(tr("Try a whole feeding cycle slowly"));
    store_->setText(tr("&Keep on the robot"));
    store_->setAccessibleName(tr("Store everything the robot holds now in its memory"));
    tryHint_->setText(tr("A try lowers the robot's speed to the try speed, runs the pose or the cycle, "
                         "and puts the speed back when it is over (the cycle is done, the move arrived, "
                         "or the arm is idle again). Stop works as always."));
    refreshStatus();
    refreshSlotPose();
    if (model_ && model_->client()->hasTelemetry())
        onTelemetry(model_->client()->telemetry());
}

void TeachPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    else if (event->type() == QEvent::ActivationChange && !isActiveWindow())
        stopJog(); // a key released in another window never comes here
    else if (event->type() == QEvent::EnabledChange && !isEnabled())
        stopJog();
    QWidget::changeEvent(event);
}

// --- State shown ---------------------------------------------------------------------------

void TeachPanel::refreshEnabled()
{
    const bool on = ready();
    for (QGroupBox *box : {jointsBox_, cartBox_, saveBox_, foodBox_, tryBox_})
        box->setEnabled(on);
    if (!on)
        stopJog();
}

void TeachPanel::refreshStatus()
{
    if (!status_)
        return;
    RobotClient *c = model_ ? model_->client() : nullptr;
    QString text;
    switch (c ? c->status() : RobotClient::Status::Disconnected) {
    case RobotClient::Status::Disconnected:
        text = tr("No robot connected: connect one to teach it.");
        break;
    case RobotClient::Status::Handshaking:
    case RobotClient::Status::Syncing:
        text = tr("Connecting to the robot…");
        break;
    case RobotClient::Status::Incompatible:
        text = tr("This robot's firmware does not speak this console's protocol: see the connection.");
        break;
    case RobotClient::Status::Ready:
        if (!c->hasTelemetry())
            text = tr("Waiting for the robot's status…");
        else if (c->telemetry().state == proto::State::Starting)
            text = tr("The robot is starting up (a slow move to rest); jogging works once it is done.");
        else
            text = tr("Ready. Selected joint: %1.").arg(selected_);
        break;
    }
    status_->setText(text);
}

void TeachPanel::onTelemetry(const proto::Telemetry &t)
{
    const bool wasReady = jointsBox_->isEnabled();
    if (wasReady != ready())
        refreshEnabled();
    updatingSliders_ = true;
    for (int j = 0; j < proto::kJoints; ++j) {
        jointValue_[j]->setText(tr("%1°").arg(formatTenths(t.joints[j])));
        const bool dragging = slider_[j]->isSliderDown() || (jog_->holdingTarget() && jog_->heldJoint() == j + 1);
        if (!dragging)
            slider_[j]->setValue(t.joints[j]);
    }
    updatingSliders_ = false;
    if (t.state != proto::State::Jogging)
        cartesianTarget_.reset();

    const Settings &s = model_->client()->state();
    const ArmFrames f = forwardKinematics(poseOf(t), calibrationOf(s));
    tip_->setText(tr("Spoon tip: x %1, y %2, z %3 in; pitch %4° (0 is level)")
                      .arg(f.tip.x(), 0, 'f', 2)
                      .arg(f.tip.y(), 0, 'f', 2)
                      .arg(f.tip.z(), 0, 'f', 2)
                      .arg(f.pitch, 0, 'f', 1));

    if (t.state != lastState_) {
        lastState_ = t.state;
        refreshStatus();
    }
}

void TeachPanel::onEvent(const QString &text)
{
    const RobotEvent e = describeEvent(text);
    if (e.kind == RobotEvent::Kind::Jog && jog_->heldJoint())
        showMessage(tr("The robot stopped jogging: the jog lines stopped coming in time."));
    else if (e.kind == RobotEvent::Kind::Close)
        showMessage(e.words + QLatin1Char('.')); // a jog or a try towards the mouth held short
}

void TeachPanel::refreshFoods(bool force)
{
    if (!model_ || !model_->robotReady())
        return;
    const Settings &s = model_->client()->state();
    for (int b = 0; b < proto::kMaxBowls; ++b)
        if (force || !food_[b]->isModified())
            food_[b]->setText(foodOf(s, b)); // clears the modified flag
    refreshFoodHint();
    refreshTryBowls();
}

void TeachPanel::refreshTryBowls()
{
    const bool known = model_ && model_->robotReady();
    for (int b = 0; b < proto::kMaxBowls; ++b) {
        const QString name = known ? foodOf(model_->client()->state(), b) : QString();
        tryBowl_->setItemText(b, name.isEmpty() ? tr("Bowl %1").arg(b + 1) : tr("Bowl %1: %2").arg(b + 1).arg(name));
    }
}

void TeachPanel::refreshSlotPose()
{
    if (!slotPose_)
        return;
    if (!model_ || !model_->robotReady()) {
        slotPose_->clear();
        return;
    }
    const int slot = slot_->currentData().toInt();
    const Profile robot = Profile::fromSettings(model_->client()->state());
    slotPose_->setText(tr("The robot holds: %1").arg(formatPose(robot.poses[slot])));
}

void TeachPanel::showMessage(const QString &text)
{
    message_->setText(text);
}

// --- Jogging joints ------------------------------------------------------------------------

void TeachPanel::selectJoint(int joint)
{
    selected_ = qBound(1, joint, int(proto::kJoints));
    for (int j = 0; j < proto::kJoints; ++j) {
        QFont f = jointName_[j]->font();
        f.setBold(j + 1 == selected_);
        jointName_[j]->setFont(f);
    }
    QSettings().setValue(QStringLiteral("teach/joint"), selected_);
    refreshStatus();
}

void TeachPanel::startJog(int joint, int direction, bool coarseStep)
{
    if (!ready() || joint < 1 || joint > proto::kJoints || (direction != 1 && direction != -1))
        return;
    keyDirection_ = 0;
    selectJoint(joint);
    jog_->holdStep(joint, direction * (coarseStep ? kCoarseDegrees : kFineDegrees));
}

void TeachPanel::stopJog()
{
    keyDirection_ = 0;
    if (jog_)
        jog_->release();
}

void TeachPanel::onSlider(int joint, int value)
{
    if (updatingSliders_ || !ready())
        return;
    selectJoint(joint);
    const proto::Telemetry &t = model_->client()->telemetry();
    JogRepeater::Pose target;
    std::copy(t.joints, t.joints + proto::kJoints, target.begin());
    target[joint - 1] = int16_t(value);
    jog_->setTarget(target);
}

bool TeachPanel::handleKey(QKeyEvent *event, bool press)
{
    const Qt::KeyboardModifiers mods = event->modifiers() & ~(Qt::KeypadModifier | Qt::ShiftModifier);
    if (mods != Qt::NoModifier)
        return false;
    const int key = event->key();
    if (key >= Qt::Key_1 && key < Qt::Key_1 + proto::kJoints) {
        if (press && !event->isAutoRepeat())
            selectJoint(key - Qt::Key_1 + 1);
        return true;
    }
    int direction = 0;
    bool shiftCoarse = false;
    switch (key) {
    case Qt::Key_Left:
        direction = -1;
        shiftCoarse = true;
        break;
    case Qt::Key_Right:
        direction = 1;
        shiftCoarse = true;
        break;
    case Qt::Key_Minus:
    case Qt::Key_Underscore:
        direction = -1;
        break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        direction = 1;
        break;
    default:
        return false;
    }
    if (event->isAutoRepeat())
        return true; // the panel repeats at its own pace, whatever the keyboard's
    if (press) {
        const bool big = coarse() || (shiftCoarse && (event->modifiers() & Qt::ShiftModifier));
        startJog(selected_, direction, big);
        keyDirection_ = jog_ && jog_->heldJoint() ? direction : 0;
    } else if (keyDirection_ == direction) {
        stopJog();
    }
    return true;
}

bool TeachPanel::eventFilter(QObject *watched, QEvent *event)
{
    switch (event->type()) {
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
        if (handleKey(static_cast<QKeyEvent *>(event), event->type() == QEvent::KeyPress))
            return true;
        break;
    case QEvent::FocusIn:
        for (int j = 0; j < proto::kJoints; ++j)
            if (watched == slider_[j])
                selectJoint(j + 1);
        break;
    default:
        break;
    }
    return QWidget::eventFilter(watched, event);
}

void TeachPanel::keyPressEvent(QKeyEvent *event)
{
    // Keys a text field did not use come up here: they were meant for the field, not the arm.
    QWidget *focus = QApplication::focusWidget();
    const bool typing = qobject_cast<QLineEdit *>(focus) || qobject_cast<QAbstractSpinBox *>(focus) ||
                        qobject_cast<QComboBox *>(focus);
    if (typing || !handleKey(event, true))
        QWidget::keyPressEvent(event);
}

void TeachPanel::keyReleaseEvent(QKeyEvent *event)
{
    if (!handleKey(event, false))
        QWidget::keyReleaseEvent(event);
}

// --- Jogging the spoon ---------------------------------------------------------------------

double TeachPanel::cartesianStepInches() const
{
    return cartStep_->currentData().toDouble() / kCmPerInch;
}

void TeachPanel::moveSpoon(Cartesian how)
{
    if (!ready())
        return;
    RobotClient *c = model_->client();
    const Settings &s = c->state();
    // Steps clicked faster than the arm moves go on from the last target, not from half way.
    const ServoPose current = cartesianTarget_ && c->telemetry().state == proto::State::Jogging
                                  ? *cartesianTarget_
                                  : poseOf(c->telemetry());
    const Calibration cal = calibrationOf(s);
    const double table = tableInchesOf(s);
    const ServoPose mouth = poseOf(s, proto::kSlotMouth);
    const double step = cartesianStepInches();
    JogResult r;
    switch (how) {
    case Cartesian::Up: r = jogVertical(current, step, JogPitch::Keep, cal, table); break;
    case Cartesian::Down: r = jogVertical(current, -step, JogPitch::Keep, cal, table); break;
    case Cartesian::Toward: r = jogTowardMouth(current, mouth, step, JogPitch::Keep, cal, table); break;
    case Cartesian::Away: r = jogTowardMouth(current, mouth, -step, JogPitch::Keep, cal, table); break;
    case Cartesian::Left: r = jogSideways(current, mouth, step, JogPitch::Keep, cal, table); break;
    case Cartesian::Right: r = jogSideways(current, mouth, -step, JogPitch::Keep, cal, table); break;
    case Cartesian::Level:
        r = spoonful::jogCartesian(current, Eigen::Vector3d::Zero(), JogPitch::Level, cal, table);
        break;
    }
    if (!r.ok) {
        showMessage(tr("Not moved: %1").arg(r.reason));
        return;
    }
    cartesianTarget_ = r.pose;
    // Followed to the end: near the mouth the robot takes a jog slowly, longer than one jog
    // line keeps it going. A refusal comes back through JogRepeater::refused.
    jog_->follow(r.pose);
    showMessage(QString());
}

// --- Saving poses and names ----------------------------------------------------------------

void TeachPanel::saveSlot()
{
    if (!ready())
        return;
    const int slot = slot_->currentData().toInt();
    const QString name = slot_->currentText();
    save_->setEnabled(false);
    QPointer<TeachPanel> self(this);
    model_->teach(uint8_t(slot), [self, name](bool ok, const QString &message) {
        if (!self)
            return;
        self->save_->setEnabled(true);
        if (!ok) {
            self->showMessage(tr("Not saved: %1").arg(message));
            return;
        }
        QString text = tr("Saved the present pose as \"%1\" on the robot.").arg(name);
        if (!message.isEmpty())
            text += QLatin1Char(' ') + message;
        self->showMessage(text);
        self->refreshSlotPose();
    });
}

FoodNames TeachPanel::typedFoods() const
{
    FoodNames names;
    for (int b = 0; b < proto::kMaxBowls; ++b)
        names[b] = checkFoodName(food_[b]->text()).name;
    return names;
}

void TeachPanel::refreshFoodHint()
{
    // The first field whose name the robot would refuse, beside the names the fields hold now
    // (so a swap typed in two fields is fine once both are typed).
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

void TeachPanel::sendFoods()
{
    if (!ready())
        return;
    const FoodNames names = typedFoods();
    if (names == foodNamesOf(model_->client()->state())) {
        showMessage(tr("The robot has these names already."));
        return;
    }
    QPointer<TeachPanel> self(this);
    model_->sendFoods(names, [self, names](bool ok, const QString &message) {
        if (!self)
            return;
        if (!ok) {
            self->showMessage(tr("Food names not sent: %1").arg(message));
            return;
        }
        for (QLineEdit *f : self->food_)
            f->setModified(false);
        QStringList list;
        for (int b = 0; b < proto::kMaxBowls; ++b)
            list << tr("bowl %1 \"%2\"").arg(b + 1).arg(names[b]);
        QString text = tr("The robot has the food names: %1.").arg(list.join(QStringLiteral(", ")));
        if (!message.isEmpty())
            text += QLatin1Char(' ') + message;
        self->showMessage(text);
    });
}

void TeachPanel::keepOnRobot()
{
    if (!ready())
        return;
    QPointer<TeachPanel> self(this);
    model_->client()->save([self](const RobotResult &r) {
        if (!self)
            return;
        self->showMessage(r.ok ? tr("Stored: the robot keeps what it holds now after power-off.")
                               : tr("Not stored: %1").arg(resultWords(r)));
    });
}

// --- Trying --------------------------------------------------------------------------------

void TeachPanel::tryPose()
{
    if (!ready())
        return;
    const int slot = slot_->currentData().toInt();
    RobotClient *c = model_->client();
    try_->start(trySpeed_->value(), [c, slot](std::function<void(bool, const QString &)> done) {
        c->goTo(uint8_t(slot), [done](const RobotResult &r) { done(r.ok, resultWords(r)); });
    });
}

void TeachPanel::tryCycle()
{
    if (!ready())
        return;
    const int bowl0 = tryBowl_->currentData().toInt();
    RobotClient *c = model_->client();
    try_->start(trySpeed_->value(), [c, bowl0](std::function<void(bool, const QString &)> done) {
        c->feed(uint8_t(bowl0), [done](const RobotResult &r) { done(r.ok, resultWords(r)); });
    });
}

} // namespace spoonful::ui
