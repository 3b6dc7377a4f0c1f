// connectionstatusbox.cpp - see connectionstatusbox.h. Its words are the connect panel's
// (ConnectPanel::tr).
#include "connectionstatusbox.h"

#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QStyle>
#include <QVBoxLayout>

#include "connectpanel.h"

namespace spoonful::ui {

namespace {
QFont scaled(QFont f, double factor, bool bold)
{
    f.setPointSizeF(f.pointSizeF() * factor);
    f.setBold(bold);
    return f;
}
} // namespace

ConnectionStatusBox::ConnectionStatusBox(QWidget *parent) : QGroupBox(parent)
{
    state_ = new QLabel(this);
    state_->setObjectName(QStringLiteral("connectionState"));
    state_->setFont(scaled(font(), 1.6, true));
    detail_ = new QLabel(this);
    detail_->setObjectName(QStringLiteral("connectionDetail"));
    detail_->setWordWrap(true);
    problemIcon_ = new QLabel(this);
    problem_ = new QLabel(this);
    problem_->setObjectName(QStringLiteral("connectionProblem"));
    problem_->setWordWrap(true);
    problem_->setTextFormat(Qt::PlainText);
    problem_->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    problem_->setFont(scaled(font(), 1.15, true));
    hint_ = new QLabel(this);
    hint_->setObjectName(QStringLiteral("connectionHint"));
    hint_->setWordWrap(true);
    disconnect_ = new QPushButton(this);
    disconnect_->setObjectName(QStringLiteral("disconnectButton"));
    startupLabel_ = new QLabel(this);
    startup_ = new QComboBox(this);
    startup_->setObjectName(QStringLiteral("startupChoice"));
    startupLabel_->setBuddy(startup_);

    auto *problemRow = new QHBoxLayout;
    problemRow->addWidget(problemIcon_, 0, Qt::AlignTop);
    auto *problemText = new QVBoxLayout;
    problemText->addWidget(problem_);
    problemText->addWidget(hint_);
    problemRow->addLayout(problemText, 1);

    auto *top = new QHBoxLayout;
    top->addWidget(state_);
    top->addWidget(detail_, 1);
    top->addWidget(disconnect_);
    auto *startupRow = new QHBoxLayout;
    startupRow->addWidget(startupLabel_);
    startupRow->addWidget(startup_);
    startupRow->addStretch(1);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addLayout(problemRow);
    layout->addLayout(startupRow);

    connect(disconnect_, &QPushButton::clicked, this, &ConnectionStatusBox::disconnectClicked);
    connect(startup_, &QComboBox::activated, this, [this] {
        QSettings().setValue(QLatin1String(kStartupKey), startup_->currentData());
    });
    retranslate();
}

QList<QWidget *> ConnectionStatusBox::tabChain() const { return {disconnect_, startup_}; }

void ConnectionStatusBox::display(const QString &state, const QString &detail, const QString &problem,
                                  const QString &hint, bool canDisconnect)
{
    state_->setText(state);
    detail_->setText(detail);
    const bool showProblem = !problem.isEmpty();
    problemIcon_->setVisible(showProblem);
    problem_->setVisible(showProblem);
    hint_->setVisible(showProblem);
    if (showProblem) {
        problem_->setText(problem);
        hint_->setText(hint);
    }
    disconnect_->setEnabled(canDisconnect);
}

void ConnectionStatusBox::retranslate()
{
    setTitle(ConnectPanel::tr("Connection"));
    disconnect_->setText(ConnectPanel::tr("&Disconnect"));
    disconnect_->setAccessibleName(ConnectPanel::tr("Disconnect from the robot"));
    disconnect_->setToolTip(ConnectPanel::tr("Close the connection; the console stops trying to reconnect"));
    problemIcon_->setPixmap(style()->standardIcon(QStyle::SP_MessageBoxWarning).pixmap(fontMetrics().height() * 2));
    problem_->setAccessibleName(ConnectPanel::tr("Connection problem"));
    state_->setAccessibleName(ConnectPanel::tr("Connection state"));
    detail_->setAccessibleName(ConnectPanel::tr("Connection details"));
    startupLabel_->setText(ConnectPanel::tr("At start-up, connect &to:"));
    const QString startup = QSettings().value(QLatin1String(kStartupKey), QStringLiteral("simulated")).toString();
    startup_->clear();
    startup_->addItem(ConnectPanel::tr("the simulated robot"), QStringLiteral("simulated"));
    startup_->addItem(ConnectPanel::tr("the last robot used"), QStringLiteral("last"));
    startup_->addItem(ConnectPanel::tr("nothing"), QStringLiteral("none"));
    startup_->setCurrentIndex(qMax(0, startup_->findData(startup)));
    startup_->setAccessibleName(ConnectPanel::tr("What to connect to at start-up"));
}

void ConnectionStatusBox::changeEvent(QEvent *event)
{
    QGroupBox::changeEvent(event);
    if (event->type() == QEvent::LanguageChange)
        retranslate();
}

} // namespace spoonful::ui
