// simulatedrobotbox.cpp - see simulatedrobotbox.h. Its words are the connect panel's
// (ConnectPanel::tr).
#include "simulatedrobotbox.h"

#include <QEvent>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "connectpanel.h"

namespace spoonful::ui {

SimulatedRobotBox::SimulatedRobotBox(QWidget *parent) : QGroupBox(parent)
{
    text_ = new QLabel(this);
    text_->setWordWrap(true);
    connect_ = new QPushButton(this);
    connect_->setObjectName(QStringLiteral("simulatedButton"));
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(text_);
    layout->addWidget(connect_);
    layout->addStretch(1);
    connect(connect_, &QPushButton::clicked, this, &SimulatedRobotBox::connectClicked);
    retranslate();
}

QWidget *SimulatedRobotBox::connectButton() const { return connect_; }

void SimulatedRobotBox::retranslate()
{
    setTitle(ConnectPanel::tr("Simulated robot"));
    text_->setText(ConnectPanel::tr("The robot's own firmware running on this computer, with a simulated "
                                    "arm, sensor and person: try everything without hardware."));
    connect_->setText(ConnectPanel::tr("Connect to the &simulated robot"));
    connect_->setAccessibleName(ConnectPanel::tr("Connect to the simulated robot"));
}

void SimulatedRobotBox::changeEvent(QEvent *event)
{
    QGroupBox::changeEvent(event);
    if (event->type() == QEvent::LanguageChange)
        retranslate();
}

} // namespace spoonful::ui
