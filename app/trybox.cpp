// trybox.cpp - see trybox.h. Its words are the teach panel's (TeachPanel::tr).
#include "trybox.h"

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>

#include "consolemodel.h"
#include "foodnames.h"
#include "robotclient.h"
#include "robotwords.h"
#include "slowtry.h"
#include "teachpanel.h"

namespace spoonful::ui {

namespace {
constexpr int kDefaultTrySpeed = 20;
}

TryBox::TryBox(ConsoleModel *model, std::function<int()> chosenSlot, QWidget *parent)
    : QGroupBox(parent), model_(model), chosenSlot_(std::move(chosenSlot))
{
    setObjectName(QStringLiteral("teach.try"));
    if (model_) {
        try_ = new SlowTry(model_->client(), this);
        connect(try_, &SlowTry::message, this, &TryBox::message);
        connect(try_, &SlowTry::message, this, &TryBox::refreshTrySpeed); // a try began or ended
        connect(try_, &SlowTry::trySpeedChanged, this, &TryBox::refreshTrySpeed);
    }
    auto *tg = new QGridLayout(this);
    speedLabel_ = new QLabel;
    speed_ = new QSpinBox;
    speed_->setObjectName(QStringLiteral("teach.trySpeed"));
    const proto::SettingRange speed = proto::settingRange(proto::Setting::Speed);
    speed_->setRange(speed.min, speed.max);
    speedLabel_->setBuddy(speed_);
    connect(speed_, &QSpinBox::valueChanged, this,
            [](int value) { QSettings().setValue(QStringLiteral("teach/trySpeed"), value); });
    pose_ = new QPushButton;
    pose_->setObjectName(QStringLiteral("teach.tryPose"));
    bowlLabel_ = new QLabel;
    bowl_ = new QComboBox;
    bowl_->setObjectName(QStringLiteral("teach.tryBowl"));
    for (int b = 0; b < proto::kMaxBowls; ++b)
        bowl_->addItem(QString(), b);
    bowlLabel_->setBuddy(bowl_);
    cycle_ = new QPushButton;
    cycle_->setObjectName(QStringLiteral("teach.tryCycle"));
    store_ = new QPushButton;
    store_->setObjectName(QStringLiteral("teach.store"));
    hint_ = new QLabel;
    hint_->setWordWrap(true);
    trySpeed_ = new QLabel;
    trySpeed_->setObjectName(QStringLiteral("teach.trySpeedLeft"));
    trySpeed_->setWordWrap(true);
    QFont bold = trySpeed_->font();
    bold.setBold(true);
    trySpeed_->setFont(bold);
    trySpeed_->hide();
    connect(pose_, &QPushButton::clicked, this, &TryBox::tryPose);
    connect(cycle_, &QPushButton::clicked, this, &TryBox::tryCycle);
    connect(store_, &QPushButton::clicked, this, &TryBox::keepOnRobot);
    // Each try under the field it goes by, not beside it: a label, its field and a button in a
    // row made Teach's columns too wide for 1280 x 800 in Spanish and French with larger text.
    tg->addWidget(speedLabel_, 0, 0);
    tg->addWidget(speed_, 0, 1);
    tg->addWidget(pose_, 1, 0, 1, 2, Qt::AlignLeft);
    tg->addWidget(bowlLabel_, 2, 0);
    tg->addWidget(bowl_, 2, 1);
    tg->addWidget(cycle_, 3, 0, 1, 2, Qt::AlignLeft);
    tg->addWidget(hint_, 4, 0, 1, 2);
    tg->addWidget(trySpeed_, 5, 0, 1, 2);
    tg->addWidget(store_, 6, 0, 1, 2, Qt::AlignLeft);
    tg->setColumnStretch(1, 1);
    speed_->setValue(QSettings().value(QStringLiteral("teach/trySpeed"), kDefaultTrySpeed).toInt());
    retranslate();
}

void TryBox::retranslate()
{
    setTitle(TeachPanel::tr("Try it"));
    speedLabel_->setText(TeachPanel::tr("Tr&y speed:"));
    speed_->setSuffix(TeachPanel::tr(" deg/s"));
    speed_->setAccessibleName(TeachPanel::tr("Speed for trying"));
    pose_->setText(TeachPanel::tr("&Go to the chosen pose"));
    pose_->setAccessibleName(TeachPanel::tr("Go slowly to the chosen pose"));
    bowlLabel_->setText(TeachPanel::tr("&Bowl:"));
    refreshBowls();
    bowl_->setAccessibleName(TeachPanel::tr("Bowl to try"));
    cycle_->setText(TeachPanel::tr("Try a &whole cycle"));
    cycle_->setAccessibleName(TeachPanel::tr("Try a whole feeding cycle slowly"));
    store_->setText(TeachPanel::tr("&Keep on the robot"));
    store_->setAccessibleName(TeachPanel::tr("Store everything the robot holds now in its memory"));
    hint_->setText(TeachPanel::tr("A try lowers the robot's speed to the try speed, runs the pose or the cycle, "
                                  "and puts the speed back when it is over (the cycle is done, the move arrived, "
                                  "or the arm is idle again). Stop works as always."));
    refreshTrySpeed();
}

void TryBox::refreshTrySpeed()
{
    // During a try the lower speed is the point; after it, until the restore holds, it is a
    // difference between what the robot runs at and what it should.
    const bool left = try_ && try_->holdsTrySpeed() && !try_->running();
    if (left)
        trySpeed_->setText(TeachPanel::tr("The robot still runs at the try speed, %1 deg/s: its own speed, "
                                          "%2 deg/s, goes back as soon as it takes it.")
                               .arg(try_->trySpeed())
                               .arg(try_->normalSpeed()));
    trySpeed_->setVisible(left);
}

void TryBox::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QGroupBox::changeEvent(event);
}

void TryBox::refreshBowls()
{
    const bool known = model_ && model_->robotReady();
    const FoodNames foods = known ? foodNamesOf(model_->client()->state()) : FoodNames{};
    for (int b = 0; b < proto::kMaxBowls; ++b) {
        const QString &name = foods[b];
        bowl_->setItemText(b, name.isEmpty() ? TeachPanel::tr("Bowl %1").arg(b + 1)
                                             : TeachPanel::tr("Bowl %1: %2").arg(b + 1).arg(name));
    }
}

void TryBox::tryPose()
{
    if (!TeachPanel::canTeach(model_))
        return;
    const int slot = chosenSlot_();
    RobotClient *c = model_->client();
    try_->start(speed_->value(), [c, slot](std::function<void(bool, const QString &)> done) {
        c->goTo(uint8_t(slot), [done](const RobotResult &r) { done(r.ok, resultWords(r)); });
    });
}

void TryBox::tryCycle()
{
    if (!TeachPanel::canTeach(model_))
        return;
    const int bowl0 = bowl_->currentData().toInt();
    RobotClient *c = model_->client();
    try_->start(speed_->value(), [c, bowl0](std::function<void(bool, const QString &)> done) {
        c->feed(uint8_t(bowl0), [done](const RobotResult &r) { done(r.ok, resultWords(r)); });
    });
}

void TryBox::keepOnRobot()
{
    if (!TeachPanel::canTeach(model_))
        return;
    if (!try_ || !try_->holdsTrySpeed()) {
        store();
        return;
    }
    // The robot keeps what it holds, the try speed with it: ask, and offer the right thing first.
    const int slow = try_->trySpeed(), normal = try_->normalSpeed();
    auto *box = new QMessageBox(QMessageBox::Warning, TeachPanel::tr("Keep on the robot"),
                                TeachPanel::tr("The robot runs at the try speed, %1 deg/s, not its own %2 deg/s. "
                                               "Keeping now would store %1 deg/s as its speed.")
                                    .arg(slow)
                                    .arg(normal),
                                QMessageBox::Cancel, this);
    box->setObjectName(QStringLiteral("teach.keepWarning"));
    QPushButton *back = box->addButton(TeachPanel::tr("Put %1 deg/s back, then keep").arg(normal), QMessageBox::AcceptRole);
    back->setObjectName(QStringLiteral("teach.keepSpeedBack"));
    QPushButton *keepSlow = box->addButton(TeachPanel::tr("Keep %1 deg/s").arg(slow), QMessageBox::DestructiveRole);
    keepSlow->setObjectName(QStringLiteral("teach.keepTrySpeed"));
    box->setDefaultButton(back);
    box->setAttribute(Qt::WA_DeleteOnClose);
    connect(box, &QMessageBox::buttonClicked, this, [this, back, keepSlow](QAbstractButton *b) {
        if (b == back)
            putSpeedBackThenStore();
        else if (b == keepSlow)
            store();
    });
    box->open();
}

void TryBox::putSpeedBackThenStore()
{
    if (!TeachPanel::canTeach(model_) || !try_)
        return;
    QPointer<TryBox> self(this);
    model_->client()->setSetting(proto::Setting::Speed, try_->normalSpeed(), [self](const RobotResult &r) {
        if (!self)
            return;
        if (!r.ok) {
            emit self->message(
                [r] { return TeachPanel::tr("Not stored: the speed could not be put back: %1").arg(resultWords(r)); });
            return;
        }
        self->store();
    });
}

void TryBox::store()
{
    if (!TeachPanel::canTeach(model_))
        return;
    QPointer<TryBox> self(this);
    model_->client()->save([self](const RobotResult &r) {
        if (!self)
            return;
        emit self->message([r] {
            return r.ok ? TeachPanel::tr("Stored: the robot keeps what it holds now after power-off.")
                        : TeachPanel::tr("Not stored: %1").arg(resultWords(r));
        });
    });
}

} // namespace spoonful::ui
