// modulesetupbox.cpp - see modulesetupbox.h.
#include "modulesetupbox.h"

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSettings>

#include "connectpanel.h"
#include "hc06setup.h"
#include "messagelabel.h"
#include "seriallink.h"

namespace spoonful::ui {

ModuleSetupBox::ModuleSetupBox(QWidget *parent) : QGroupBox(parent)
{
    setObjectName(QStringLiteral("hc06Setup"));
    warning_ = new QLabel(this);
    warning_->setObjectName(QStringLiteral("hc06.warning"));
    warning_->setWordWrap(true);
    QFont bold = font();
    bold.setBold(true);
    warning_->setFont(bold);
    portLabel_ = new QLabel(this);
    port_ = new QLineEdit(this);
    port_->setObjectName(QStringLiteral("hc06.port"));
    port_->setPlaceholderText(QStringLiteral("/dev/ttyUSB0"));
    portLabel_->setBuddy(port_);
    detect_ = new QPushButton(this);
    detect_->setObjectName(QStringLiteral("hc06.detect"));
    nameLabel_ = new QLabel(this);
    name_ = new QLineEdit(this);
    name_->setObjectName(QStringLiteral("hc06.name"));
    name_->setMaxLength(20);
    nameLabel_->setBuddy(name_);
    rename_ = new QPushButton(this);
    rename_->setObjectName(QStringLiteral("hc06.rename"));
    pinLabel_ = new QLabel(this);
    pin_ = new QLineEdit(this);
    pin_->setObjectName(QStringLiteral("hc06.pin"));
    pin_->setValidator(new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[0-9]{0,4}")), pin_));
    pinLabel_->setBuddy(pin_);
    setPin_ = new QPushButton(this);
    setPin_->setObjectName(QStringLiteral("hc06.setPin"));
    baudLabel_ = new QLabel(this);
    baud_ = new QComboBox(this);
    baud_->setObjectName(QStringLiteral("hc06.baud"));
    for (qint32 b : Hc06Setup::baudRates())
        baud_->addItem(QString::number(b), b);
    baudLabel_->setBuddy(baud_);
    setBaud_ = new QPushButton(this);
    setBaud_->setObjectName(QStringLiteral("hc06.setBaud"));
    status_ = new MessageLabel(this);
    status_->setObjectName(QStringLiteral("hc06.status"));
    status_->setTextFormat(Qt::PlainText);

    // Two settings a row (port and name, PIN and speed): the box spans the Connect view's
    // width, and four rows of it made the view scroll at 125 % text.
    auto *g = new QGridLayout(this);
    g->addWidget(warning_, 0, 0, 1, 6);
    g->addWidget(portLabel_, 1, 0);
    g->addWidget(port_, 1, 1);
    g->addWidget(detect_, 1, 2);
    g->addWidget(nameLabel_, 1, 3);
    g->addWidget(name_, 1, 4);
    g->addWidget(rename_, 1, 5);
    g->addWidget(pinLabel_, 2, 0);
    g->addWidget(pin_, 2, 1);
    g->addWidget(setPin_, 2, 2);
    g->addWidget(baudLabel_, 2, 3);
    g->addWidget(baud_, 2, 4);
    g->addWidget(setBaud_, 2, 5);
    g->addWidget(status_, 3, 0, 1, 6);
    g->setColumnStretch(1, 1);
    g->setColumnStretch(4, 1);

    connect(detect_, &QPushButton::clicked, this, [this] {
        if (Hc06Setup *s = setup())
            started(s->detect());
    });
    connect(rename_, &QPushButton::clicked, this, [this] {
        const QString n = name_->text().trimmed();
        if (!Hc06Setup::validName(n)) {
            setStatus([] {
                return ConnectPanel::tr("A module name is 1 to 20 letters, digits or signs, without spaces or accents.");
            });
            return;
        }
        if (Hc06Setup *s = setup())
            started(s->rename(n));
    });
    connect(setPin_, &QPushButton::clicked, this, [this] {
        if (!Hc06Setup::validPin(pin_->text())) {
            setStatus([] { return ConnectPanel::tr("A PIN is 4 digits."); });
            return;
        }
        if (Hc06Setup *s = setup())
            started(s->setPin(pin_->text()));
    });
    connect(setBaud_, &QPushButton::clicked, this, [this] {
        if (Hc06Setup *s = setup())
            started(s->setBaud(baud_->currentData().toInt()));
    });
    connect(port_, &QLineEdit::textChanged, this, &ModuleSetupBox::refreshEnabled);
    retranslate();
    refreshEnabled();
}

ModuleSetupBox::~ModuleSetupBox() = default;

QString ModuleSetupBox::message() const { return status_->text(); }

void ModuleSetupBox::setStatus(const Words &words)
{
    hint_ = false;
    status_->say(words);
}
bool ModuleSetupBox::busy() const { return setup_ && setup_->busy(); }

Hc06Setup *ModuleSetupBox::setup()
{
    const QString port = port_->text().trimmed();
    if (port.isEmpty()) {
        setStatus([] { return ConnectPanel::tr("Type the USB-serial adapter's port first, e.g. /dev/ttyUSB0."); });
        return nullptr;
    }
    if (busy())
        return nullptr;
    if (!setup_ || port != setupPort_) {
        setupPort_ = port;
        setup_ = std::make_unique<Hc06Setup>(
            [port](qint32 baud) { return std::make_unique<SerialLink>(port, baud); });
        connect(setup_.get(), &Hc06Setup::done, this,
                [this](Hc06Setup::Operation op, bool ok, const QString &message, const QString &) {
                    setStatus(asSaid(message)); // core's words, said once
                    if (ok && op == Hc06Setup::Operation::SetPin) {
                        QSettings().setValue(QLatin1String(kPinChangedKey), true);
                        showWarning();
                    }
                    if (ok && op == Hc06Setup::Operation::Detect)
                        setup_->readVersion(); // and say what it is
                    refreshEnabled();
                });
    }
    return setup_.get();
}

void ModuleSetupBox::started(bool ok)
{
    if (ok)
        setStatus([] {
            return ConnectPanel::tr("Talking to the module (it answers after a pause of about a second per command)...");
        });
    refreshEnabled();
}

void ModuleSetupBox::refreshEnabled()
{
    const bool idle = !busy();
    for (QWidget *w : {static_cast<QWidget *>(detect_), static_cast<QWidget *>(rename_),
                       static_cast<QWidget *>(setPin_), static_cast<QWidget *>(setBaud_)})
        w->setEnabled(idle);
}

void ModuleSetupBox::showWarning()
{
    const bool changed = QSettings().value(QLatin1String(kPinChangedKey), false).toBool();
    warning_->setVisible(!changed);
}

void ModuleSetupBox::changeEvent(QEvent *event)
{
    QGroupBox::changeEvent(event);
    if (event->type() == QEvent::LanguageChange)
        retranslate();
}

void ModuleSetupBox::retranslate()
{
    setTitle(ConnectPanel::tr("Set up the Bluetooth module (HC-06, over a USB-serial adapter)"));
    warning_->setText(ConnectPanel::tr("The module still has its factory PIN 1234: any phone nearby can "
                                       "pair with the robot and command the arm. Give it a PIN of its "
                                       "own here (docs/hc06.md has the wiring)."));
    portLabel_->setText(ConnectPanel::tr("Adap&ter:"));
    port_->setAccessibleName(ConnectPanel::tr("The USB-serial adapter's port"));
    detect_->setText(ConnectPanel::tr("Find modu&le"));
    detect_->setAccessibleName(ConnectPanel::tr("Find the module's baud rate and commands"));
    nameLabel_->setText(ConnectPanel::tr("Na&me:"));
    name_->setAccessibleName(ConnectPanel::tr("New module name"));
    rename_->setText(ConnectPanel::tr("Rename"));
    rename_->setAccessibleName(ConnectPanel::tr("Rename the module"));
    pinLabel_->setText(ConnectPanel::tr("Ne&w PIN:"));
    pin_->setAccessibleName(ConnectPanel::tr("New module PIN"));
    setPin_->setText(ConnectPanel::tr("Set PIN"));
    setPin_->setAccessibleName(ConnectPanel::tr("Set the module's PIN"));
    baudLabel_->setText(ConnectPanel::tr("Ba&ud:"));
    baud_->setAccessibleName(ConnectPanel::tr("The module's new baud rate"));
    setBaud_->setText(ConnectPanel::tr("Set baud"));
    setBaud_->setAccessibleName(ConnectPanel::tr("Set the module's baud rate"));
    status_->setAccessibleName(ConnectPanel::tr("Module set-up status"));
    if (hint_)
        status_->setText(ConnectPanel::tr("Take the module off the robot's D0/D1 and wire it to a "
                                          "USB-serial adapter; nothing may be connected to it over "
                                          "Bluetooth (its light blinks)."));
    showWarning();
}

} // namespace spoonful::ui
