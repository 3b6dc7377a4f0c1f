// teachpanel.cpp - see teachpanel.h. Views and flow only: the path check, the Cartesian jogs,
// food-name rules and what events mean all come from core (consolemodel.h, armgeometry.h).
#include "teachpanel.h"

#include <QAbstractButton>
#include <QAbstractSpinBox>
#include <QApplication>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QSlider>
#include <QVBoxLayout>

#include "connection.h"
#include "consolemodel.h"
#include "foodnamesbox.h"
#include "jogrepeater.h"
#include "jointjogbox.h"
#include "messagelabel.h"
#include "panelcolumns.h"
#include "posesavebox.h"
#include "robotclient.h"
#include "robotwords.h"
#include "spoonjogbox.h"
#include "trybox.h"

namespace spoonful::ui {

TeachPanel::TeachPanel(Connection *connection, QWidget *parent)
    : QWidget(parent), connection_(connection), model_(ConsoleModel::of(connection))
{
    setObjectName(QStringLiteral("teach"));
    setFocusPolicy(Qt::StrongFocus);
    if (model_) {
        jog_ = new JogRepeater(model_->client(), this);
        connect(jog_, &JogRepeater::refused, this, [this](int joint, int error, const QString &message) {
            keyDirection_ = 0;
            showMessage([joint, error, message] {
                if (joint == 0) // a Cartesian step (JogRepeater::follow)
                    return tr("The robot refused the move: %1").arg(message);
                return error == int(proto::Error::OutOfRange) ? tr("Joint %1 is at its limit.").arg(joint)
                                                              : tr("The robot refused the jog: %1").arg(message);
            });
        });
    }
    build();
    // A held key whose release goes elsewhere must not keep the arm going. Disconnected in
    // ~TeachPanel: ~QWidget deletes the children after this class is gone, and the focused
    // one's deletion moves the focus (the context object alone would disconnect too late).
    focusWatch_ = connect(qApp, &QApplication::focusChanged, this, [this] {
        if (keyDirection_)
            stopJog();
    });
    retranslate();

    if (model_) {
        model_->ensureProfile();
        RobotClient *c = model_->client();
        connect(c, &RobotClient::statusChanged, this, [this] {
            refreshEnabled();
            refreshStatus();
        });
        connect(c, &RobotClient::synced, this, [this] { refreshFromRobot(true); });
        connect(c, &RobotClient::stateChanged, this, [this] { refreshFromRobot(false); });
        connect(c, &RobotClient::telemetryReceived, this, &TeachPanel::onTelemetry);
        connect(c, &RobotClient::eventReceived, this, &TeachPanel::onEvent);
        if (c->status() == RobotClient::Status::Ready)
            refreshFromRobot(true);
    }
    refreshEnabled();
    refreshStatus();
}

TeachPanel::~TeachPanel()
{
    disconnect(focusWatch_);
    stopJog(); // a key held as the panel goes: the jog ends here, not at the dead-man timeout
}

bool TeachPanel::canTeach(const ConsoleModel *model)
{
    return model && model->robotReady() && model->client()->hasTelemetry();
}

int TeachPanel::selectedJoint() const { return joints_->selected(); }
bool TeachPanel::coarse() const { return joints_->coarse(); }
bool TeachPanel::stepping() const { return jog_ && jog_->following(); }

void TeachPanel::build()
{
    auto *outer = new QVBoxLayout(this);
    status_ = new QLabel;
    status_->setObjectName(QStringLiteral("teach.status"));
    status_->setWordWrap(true);
    outer->addWidget(status_);

    // Three columns: the joints; the spoon and keeping what was reached (pose slots); the food
    // names and trying it. Each column fits a third of 1280 px at 125 % text; the tab order is
    // still joints, spoon, poses, food names, trying.
    const PanelColumns panel = panelColumns();
    panel.scroll->setFocusPolicy(Qt::NoFocus);
    const auto &column = panel.column;
    outer->addWidget(panel.scroll, 1);

    message_ = new MessageLabel;
    message_->setObjectName(QStringLiteral("teach.message"));
    outer->addWidget(message_);

    joints_ = new JointJogBox(model_, jog_);
    spoon_ = new SpoonJogBox(model_, jog_);
    poses_ = new PoseSaveBox(model_);
    foods_ = new FoodNamesBox(model_);
    try_ = new TryBox(model_, [this] { return poses_->slot(); });
    column[0]->addWidget(joints_);
    column[1]->addWidget(spoon_);
    column[1]->addWidget(poses_);
    column[2]->addWidget(foods_);
    column[2]->addWidget(try_);
    for (QVBoxLayout *c : column)
        c->addStretch(1);
    connect(joints_, &JointJogBox::jointSelected, this, &TeachPanel::refreshStatus);
    connect(joints_, &JointJogBox::jogTaken, this, [this] { keyDirection_ = 0; });
    connect(spoon_, &SpoonJogBox::message, this, &TeachPanel::showMessage);
    connect(poses_, &PoseSaveBox::message, this, &TeachPanel::showMessage);
    connect(foods_, &FoodNamesBox::message, this, &TeachPanel::showMessage);
    connect(try_, &TryBox::message, this, &TeachPanel::showMessage);

    // The jog keys work wherever the focus is in the panel, except where typing is expected.
    for (QWidget *w : findChildren<QWidget *>())
        if (qobject_cast<QAbstractButton *>(w) || qobject_cast<QSlider *>(w))
            w->installEventFilter(this);
}

void TeachPanel::retranslate()
{
    refreshStatus();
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
    for (QWidget *box : {static_cast<QWidget *>(joints_), static_cast<QWidget *>(spoon_),
                         static_cast<QWidget *>(poses_), static_cast<QWidget *>(foods_),
                         static_cast<QWidget *>(try_)})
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
            text = tr("Ready. Selected joint: %1.").arg(joints_->selected());
        break;
    }
    status_->setText(text);
}

// The robot's names and poses as they are now; force: also over the food names being typed.
void TeachPanel::refreshFromRobot(bool force)
{
    foods_->refresh(force);
    try_->refreshBowls();
    poses_->refreshSlotPose();
}

void TeachPanel::onTelemetry(const proto::Telemetry &t)
{
    if (joints_->isEnabled() != ready())
        refreshEnabled();
    joints_->showTelemetry(t);
    spoon_->showTelemetry(t);
    if (t.state != lastState_) {
        lastState_ = t.state;
        refreshStatus();
    }
}

void TeachPanel::onEvent(const QString &text)
{
    const RobotEvent e = describeEvent(text);
    if (e.kind == RobotEvent::Kind::Jog && jog_->heldJoint())
        showMessage([] { return tr("The robot stopped jogging: the jog lines stopped coming in time."); });
    else if (e.kind == RobotEvent::Kind::Close) // a jog or a try towards the mouth held short
        showMessage([text] { return describeEvent(text).words + QLatin1Char('.'); });
}

void TeachPanel::showMessage(const Words &words)
{
    message_->say(words);
}

// --- Jogging from the keyboard -------------------------------------------------------------

void TeachPanel::startJog(int joint, int direction, bool coarseStep)
{
    keyDirection_ = 0;
    joints_->startJog(joint, direction, coarseStep);
}

void TeachPanel::stopJog()
{
    keyDirection_ = 0;
    if (joints_)
        joints_->stopJog();
    else if (jog_)
        jog_->release();
}

bool TeachPanel::handleKey(QKeyEvent *event, bool press)
{
    const Qt::KeyboardModifiers mods = event->modifiers() & ~(Qt::KeypadModifier | Qt::ShiftModifier);
    if (mods != Qt::NoModifier)
        return false;
    const int key = event->key();
    if (key >= Qt::Key_1 && key < Qt::Key_1 + proto::kJoints) {
        if (press && !event->isAutoRepeat())
            joints_->selectJoint(key - Qt::Key_1 + 1);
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
        startJog(joints_->selected(), direction, big);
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
        if (const int joint = joints_->jointOf(watched))
            joints_->selectJoint(joint);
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

} // namespace spoonful::ui
