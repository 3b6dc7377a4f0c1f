// firmwarebox.cpp - see firmwarebox.h.
#include "firmwarebox.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include "connection.h"
#include "messagelabel.h"

using spoonful::FirmwareAge;
using spoonful::FirmwareFlasher;
using spoonful::RobotClient;
using spoonful::ui::asSaid;

FirmwareBox::FirmwareBox(spoonful::Connection *connection, QWidget *parent)
    : QGroupBox(parent), connection_(connection)
{
    setObjectName(QStringLiteral("firmware"));
    // No image found is said as such: reading a file with no name would only warn on the
    // console's output (QFile) and say less.
    if (const QString carried = spoonful::FirmwareImage::carriedPath(); !carried.isEmpty())
        image_ = spoonful::FirmwareImage::load(carried);
    else
        image_.error = tr("none was built or installed with it"); // said again in words by retranslate()

    auto *v = new QVBoxLayout(this);
    carriedLine_ = new QLabel(this);
    carriedLine_->setObjectName(QStringLiteral("firmware.carried"));
    carriedLine_->setWordWrap(true);
    robotLine_ = new QLabel(this);
    robotLine_->setObjectName(QStringLiteral("firmware.robot"));
    robotLine_->setWordWrap(true);
    v->addWidget(carriedLine_);
    v->addWidget(robotLine_);

    auto *row = new QHBoxLayout;
    portLabel_ = new QLabel(this);
    port_ = new QLineEdit(QStringLiteral("/dev/ttyACM0"), this); // the Uno's USB port on Linux
    port_->setObjectName(QStringLiteral("firmware.port"));
    portLabel_->setBuddy(port_);
    flash_ = new QPushButton(this);
    flash_->setObjectName(QStringLiteral("firmware.flash"));
    row->addWidget(portLabel_);
    row->addWidget(port_, 1);
    row->addWidget(flash_);
    v->addLayout(row);

    // The step before flashing: what to unplug, then "Flash now" or "Cancel".
    confirm_ = new QWidget(this);
    confirm_->setObjectName(QStringLiteral("firmware.confirm"));
    auto *c = new QHBoxLayout(confirm_);
    c->setContentsMargins(0, 0, 0, 0);
    warning_ = new QLabel(confirm_);
    warning_->setObjectName(QStringLiteral("firmware.warning"));
    warning_->setWordWrap(true);
    flashNow_ = new QPushButton(confirm_);
    flashNow_->setObjectName(QStringLiteral("firmware.flashNow"));
    cancel_ = new QPushButton(confirm_);
    cancel_->setObjectName(QStringLiteral("firmware.cancel"));
    c->addWidget(warning_, 1);
    c->addWidget(flashNow_);
    c->addWidget(cancel_);
    confirm_->hide();
    v->addWidget(confirm_);

    progress_ = new QProgressBar(this);
    progress_->setObjectName(QStringLiteral("firmware.progress"));
    progress_->setRange(0, 100);
    progress_->hide();
    status_ = new spoonful::ui::MessageLabel(this);
    status_->setObjectName(QStringLiteral("firmware.status"));
    v->addWidget(progress_);
    v->addWidget(status_);

    connect(flash_, &QPushButton::clicked, this, &FirmwareBox::askToFlash);
    connect(flashNow_, &QPushButton::clicked, this, &FirmwareBox::flashNow);
    connect(cancel_, &QPushButton::clicked, this, [this] {
        if (flasher_.running())
            flasher_.cancel();
        confirm_->hide();
        refresh();
    });
    connect(&flasher_, &FirmwareFlasher::progressChanged, this, &FirmwareBox::onProgress);
    connect(&flasher_, &FirmwareFlasher::finished, this, &FirmwareBox::onFinished);
    connect(&flasher_, &FirmwareFlasher::failed, this, &FirmwareBox::onFailed);
    if (connection_)
        connect(connection_->client(), &RobotClient::statusChanged, this, &FirmwareBox::refresh);
    retranslate();
}

void FirmwareBox::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslate();
    QGroupBox::changeEvent(event);
}

void FirmwareBox::retranslate()
{
    setTitle(tr("Firmware"));
    portLabel_->setText(tr("Uno's &USB port:"));
    port_->setToolTip(tr("The Uno's USB serial port (usually /dev/ttyACM0), not the Bluetooth link"));
    port_->setAccessibleName(tr("The Uno's USB port"));
    warning_->setText(tr("Before flashing: unplug the HC-06 from D0/D1 (it shares the Uno's serial line "
                         "and the flash fails while it is there), and connect the Uno with its USB cable. "
                         "The arm goes limp while the Uno restarts: rest it on the table."));
    flashNow_->setText(tr("Flash &now"));
    cancel_->setText(tr("Cancel"));
    if (image_.valid())
        carriedLine_->setText(tr("This console carries firmware %1 (%2 bytes).")
                                  .arg(image_.version.isEmpty() ? tr("of unknown version") : image_.version)
                                  .arg(image_.flash.size()));
    else if (image_.path.isEmpty())
        carriedLine_->setText(tr("This console carries no firmware image: %1.").arg(tr("none was built or installed with it")));
    else
        carriedLine_->setText(tr("This console carries no firmware image: %1").arg(image_.error));
    refresh();
}

void FirmwareBox::refresh()
{
    const RobotClient *c = connection_ ? connection_->client() : nullptr;
    const bool known = c && c->status() != RobotClient::Status::Disconnected &&
                       c->status() != RobotClient::Status::Handshaking && !c->firmwareVersion().isEmpty();
    const QString robot = known ? c->firmwareVersion() : QString();
    age_ = known ? spoonful::firmwareAge(robot, image_.version) : FirmwareAge::Unknown;
    switch (age_) {
    case FirmwareAge::Older:
        robotLine_->setText(tr("The robot runs firmware %1, older than the %2 this console carries. "
                               "Update it: connect the Uno by USB and press \"Update the robot's firmware\".")
                                .arg(robot, image_.version));
        break;
    case FirmwareAge::Same:
        robotLine_->setText(tr("The robot runs firmware %1, the same as this console's.").arg(robot));
        break;
    case FirmwareAge::Newer:
        robotLine_->setText(tr("The robot runs firmware %1, newer than the %2 this console carries: "
                               "update the console, not the robot.").arg(robot, image_.version));
        break;
    case FirmwareAge::Unknown:
        robotLine_->setText(known ? tr("The robot runs firmware %1.").arg(robot)
                                  : tr("Connect to the robot to compare its firmware with this console's."));
        break;
    }
    robotLine_->setStyleSheet(age_ == FirmwareAge::Older ? QStringLiteral("font-weight: bold; color: #a04000;")
                                                         : QString());
    flash_->setText(age_ == FirmwareAge::Older ? tr("&Update the robot's firmware...") : tr("&Flash the Uno..."));
    // A robot with newer firmware is offered nothing: flashing would take it back.
    flash_->setEnabled(image_.valid() && age_ != FirmwareAge::Newer && !flasher_.running());
    port_->setEnabled(!flasher_.running());
    // A screen reader says each button's words, without the accelerator mark.
    for (QPushButton *b : findChildren<QPushButton *>())
        b->setAccessibleName(QString(b->text()).remove(QLatin1Char('&')));
}

void FirmwareBox::askToFlash()
{
    status_->say({});
    confirm_->show();
    flashNow_->setEnabled(true);
    flashNow_->setFocus();
}

void FirmwareBox::flashNow()
{
    // The console would hold the port (and the flash restarts the robot anyway).
    if (connection_ && connection_->link())
        connection_->disconnectFromRobot();
    flashNow_->setEnabled(false);
    progress_->setValue(0);
    progress_->show();
    status_->say([] { return tr("Waiting for the Uno's bootloader..."); });
    if (flasher_.start(port_->text().trimmed(), image_.path))
        refresh();
}

void FirmwareBox::onProgress(FirmwareFlasher::Stage stage, int percent)
{
    progress_->setValue(percent);
    if (stage == FirmwareFlasher::Stage::Writing)
        status_->say([percent] { return tr("Writing the firmware... %1%").arg(percent * 2); });
    else if (stage == FirmwareFlasher::Stage::Verifying)
        status_->say([percent] { return tr("Verifying... %1%").arg((percent - 50) * 2); });
}

void FirmwareBox::onFinished()
{
    confirm_->hide();
    const QString version = image_.version;
    status_->say([version] {
        return tr("Firmware %1 written and verified. Plug the HC-06 back in and connect to the robot.").arg(version);
    });
    refresh();
}

void FirmwareBox::onFailed(FirmwareFlasher::Failure failure, const QString &message)
{
    flashNow_->setEnabled(true);
    if (failure == FirmwareFlasher::Failure::Cancelled)
        confirm_->hide();
    progress_->hide();
    status_->say(asSaid(message)); // the flasher's words (avrdude's among them), said once
    refresh();
}
