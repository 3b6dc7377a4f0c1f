// mainwindow.cpp - see mainwindow.h.
#include "mainwindow.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QVBoxLayout>

#include "connection.h"
#include "consolemodel.h"
#include "connectpanel.h"
#include "language.h"
#include "livepanel.h"
#include "settingspanel.h"
#include "stopbar.h"
#include "stopkeys.h"
#include "teachpanel.h"
#include "textsize.h"
#include "trafficview.h"
#include "voicepanel.h"

namespace spoonful::ui {

namespace {
const char kGeometryKey[] = "window/geometry";
const char kStateKey[] = "window/state";
const char kViewKey[] = "window/view";
const char kLengthsKey[] = "console/lengths";

// A panel in a scroll area: at 200% scaling or in a small window nothing is cut off, it
// scrolls instead.
QWidget *scrollable(QWidget *panel, QWidget *parent)
{
    auto *area = new QScrollArea(parent);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    area->setWidget(panel);
    area->setObjectName(panel->objectName() + QStringLiteral("Scroll"));
    return area;
}
} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent), connection_(std::make_unique<Connection>())
{
    setObjectName(QStringLiteral("mainWindow"));
    Connection *c = connection_.get();
    // Before the panels: they show lengths from their first paint.
    spoonful::setLengthUnit(lengthUnitFromKey(QSettings().value(QLatin1String(kLengthsKey)).toString()));

    auto *central = new QWidget(this);
    stopBar_ = new StopBar(c, central);
    tabs_ = new QTabWidget(central);
    tabs_->setObjectName(QStringLiteral("views"));
    tabs_->setDocumentMode(true);
    connectPanel_ = new ConnectPanel(c);
    livePanel_ = new LivePanel(c);
    teachPanel_ = new TeachPanel(c);
    settingsPanel_ = new SettingsPanel(c);
    voicePanel_ = new VoicePanel(c);
    trafficView_ = new TrafficView(c);
    // In View order.
    for (QWidget *p : {static_cast<QWidget *>(connectPanel_), static_cast<QWidget *>(livePanel_),
                       static_cast<QWidget *>(teachPanel_), static_cast<QWidget *>(settingsPanel_),
                       static_cast<QWidget *>(voicePanel_), static_cast<QWidget *>(trafficView_)})
        tabs_->addTab(scrollable(p, tabs_), QString());

    auto *layout = new QVBoxLayout(central);
    layout->addWidget(stopBar_);
    layout->addWidget(tabs_, 1);
    setCentralWidget(central);

    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("connectionStatus"));
    status_->setTextFormat(Qt::PlainText);
    statusBar()->addWidget(status_, 1);
    connect(connectPanel_, &ConnectPanel::summaryChanged, this, [this](const QString &s) {
        status_->setText(s);
        status_->setToolTip(s);
    });
    status_->setText(connectPanel_->summary());
    pinWarning_ = new QPushButton(this);
    pinWarning_->setObjectName(QStringLiteral("pinWarningButton"));
    pinWarning_->setFlat(true);
    pinWarning_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold"));
    pinWarning_->hide();
    statusBar()->addPermanentWidget(pinWarning_);
    connect(pinWarning_, &QPushButton::clicked, this, [this] {
        showView(View::Connect);
        connectPanel_->showModuleSetup();
    });
    connect(connectPanel_, &ConnectPanel::pinWarningChanged, this, [this](const QString &w) {
        pinWarning_->setToolTip(w);
        pinWarning_->setVisible(!w.isEmpty());
    });

    stopKeys_ = new StopKeys(this);
    connect(stopKeys_, &StopKeys::stopPressed, stopBar_, &StopBar::stop);
    connect(stopBar_, &StopBar::stopRequested, this, [this](bool sent) {
        // Without a robot the stop bar says there is none to stop; nothing was sent.
        if (sent)
            tellPassing([] { return tr("Stop sent."); }, 3000);
        else
            statusBar()->clearMessage();
    });
    // What the robot did on its own that the person at the console must know: an approach held
    // short of the face, a cycle abandoned, a restart, a table fault.
    connect(connection_->client(), &RobotClient::eventReceived, this, [this](const QString &text) {
        const RobotEvent e = describeEvent(text);
        const bool tell = e.kind == RobotEvent::Kind::Close || e.kind == RobotEvent::Kind::Boot ||
                          e.kind == RobotEvent::Kind::Fault || e.kind == RobotEvent::Kind::Reset ||
                          e.isCycle(proto::CycleEvent::Close) || e.isCycle(proto::CycleEvent::Abort);
        if (!tell || e.words.isEmpty())
            return;
        // A cycle cut short by a reset or a restart is told with its cause, whichever comes first.
        const Words shown = statusBar()->currentMessage() == toldText_ ? told_ : asSaid(statusBar()->currentMessage());
        const bool cause = e.kind == RobotEvent::Kind::Boot || e.kind == RobotEvent::Kind::Reset;
        const bool abort = e.isCycle(proto::CycleEvent::Abort);
        Words said = [text] { return describeEvent(text).words + QLatin1Char('.'); };
        if (((abort && lastEventWasCause_) || (cause && lastEventWasAbort_)) && shown)
            said = [shown, said] { return shown() + QLatin1Char(' ') + said(); };
        lastEventWasCause_ = cause;
        lastEventWasAbort_ = abort;
        tellPassing(said, 10000);
    });
    connect(stopBar_, &StopBar::resumeAnswered, this, [this](bool ok, const QString &why) {
        tellPassing([ok, why] { return ok ? tr("Resumed.") : tr("Not resumed: %1.").arg(why); }, ok ? 3000 : 10000);
    });
    connect(tabs_, &QTabWidget::currentChanged, this, [this](int index) {
        if (index >= 0 && index < kViews) {
            viewActions_[index]->setChecked(true);
            focusView(View(index));
        }
        QSettings().setValue(QLatin1String(kViewKey), viewKey(currentView()));
    });

    buildMenus();
    setTabOrder(stopBar_->stopButton(), stopBar_->resumeButton());
    setTabOrder(stopBar_->resumeButton(), tabs_);
    restoreSettings();
    retranslate();
}

MainWindow::~MainWindow()
{
    saveSettings();
    // Panels first, while the Connection they watch is still whole; then nothing of this
    // window may hear the Connection's last signals.
    QObject::disconnect(connection_->client(), nullptr, this, nullptr);
    QObject::disconnect(connection_.get(), nullptr, this, nullptr);
    delete takeCentralWidget();
    connection_->disconnectFromRobot();
}

void MainWindow::buildMenus()
{
    robotMenu_ = menuBar()->addMenu(QString());
    stopAction_ = robotMenu_->addAction(QString(), stopBar_, &StopBar::stop);
    stopAction_->setObjectName(QStringLiteral("stopAction"));
    // No shortcut on the action: StopKeys handles Esc and Space, text fields included.
    resumeAction_ = robotMenu_->addAction(QString(), stopBar_, &StopBar::resume);
    resumeAction_->setObjectName(QStringLiteral("resumeAction"));
    resumeAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    resumeAction_->setShortcutContext(Qt::WindowShortcut);
    addAction(resumeAction_);
    robotMenu_->addSeparator();
    simulatedAction_ = robotMenu_->addAction(QString(), connectPanel_, &ConnectPanel::connectSimulated);
    disconnectAction_ = robotMenu_->addAction(QString(), connectPanel_, &ConnectPanel::disconnectRobot);
    robotMenu_->addSeparator();
    quitAction_ = robotMenu_->addAction(QString(), this, &QWidget::close);
    quitAction_->setShortcut(QKeySequence::Quit);
    quitAction_->setMenuRole(QAction::QuitRole);

    viewMenu_ = menuBar()->addMenu(QString());
    auto *views = new QActionGroup(this);
    for (int i = 0; i < kViews; ++i) {
        QAction *a = viewMenu_->addAction(QString());
        a->setCheckable(true);
        a->setShortcut(QKeySequence(Qt::CTRL | Qt::Key(Qt::Key_1 + i)));
        a->setObjectName(QStringLiteral("view_") + viewKey(View(i)));
        views->addAction(a);
        addAction(a);
        connect(a, &QAction::triggered, this, [this, i] {
            showView(View(i));
            focusView(View(i)); // also when the view was shown already
        });
        viewActions_[i] = a;
    }

    viewMenu_->addSeparator();
    lengthsMenu_ = viewMenu_->addMenu(QString());
    auto *lengths = new QActionGroup(this);
    inchesAction_ = lengthsMenu_->addAction(QString(), this, [this] { setLengthUnit(LengthUnit::Inches); });
    inchesAction_->setObjectName(QStringLiteral("lengths_in"));
    millimetresAction_ = lengthsMenu_->addAction(QString(), this, [this] { setLengthUnit(LengthUnit::Millimetres); });
    millimetresAction_->setObjectName(QStringLiteral("lengths_mm"));
    for (QAction *a : {inchesAction_, millimetresAction_}) {
        a->setCheckable(true);
        lengths->addAction(a);
    }
    (lengthUnit() == LengthUnit::Millimetres ? millimetresAction_ : inchesAction_)->setChecked(true);
    viewMenu_->addMenu(new TextSizeMenu(this));

    languageMenu_ = menuBar()->addMenu(QString());
    languageGroup_ = new QActionGroup(this);
    systemLanguage_ = languageMenu_->addAction(QString());
    systemLanguage_->setObjectName(QStringLiteral("language_system"));
    systemLanguage_->setCheckable(true);
    languageGroup_->addAction(systemLanguage_);
    connect(systemLanguage_, &QAction::triggered, this, [this] { setLanguage(QString()); });
    languageMenu_->addSeparator();
    for (const Language::Choice &choice : Language::available()) {
        // Each language in its own words, so that someone who cannot read the present one
        // still finds theirs.
        QAction *a = languageMenu_->addAction(choice.nativeName);
        a->setObjectName(QStringLiteral("language_") + choice.code);
        a->setCheckable(true);
        languageGroup_->addAction(a);
        const QString code = choice.code;
        connect(a, &QAction::triggered, this, [this, code] { setLanguage(code); });
        languageActions_ << a;
    }

    helpMenu_ = menuBar()->addMenu(QString());
    keysAction_ = helpMenu_->addAction(QString(), this, [this] {
        QMessageBox::information(
            this, tr("Keyboard"),
            tr("Esc: Stop, from anywhere, even while typing.\n"
               "Space: Stop, except in a text field, where it types a space.\n"
               "Enter: press the focused button (Space is Stop).\n"
               "Ctrl+R: Resume after a stop.\n"
               "Ctrl+1 ... Ctrl+6: Connect, Live, Teach, Settings, Voice, Traffic.\n"
               "Tab, Shift+Tab: move between controls; Alt + underlined letter: that control.") +
                QLatin1Char('\n') + tr("Ctrl++, Ctrl+-, Ctrl+0: larger, smaller, normal text."));
    });
    aboutAction_ = helpMenu_->addAction(QString(), this, [this] {
        QMessageBox::about(this, tr("About Spoonful Console"),
                           tr("Spoonful Console\n\nTeach, watch and relay voice to a Spoonful "
                              "feeding robot, or to the simulated one.\nOpen software."));
    });
    markLanguage();
}

void MainWindow::retranslate()
{
    setWindowTitle(tr("Spoonful Console"));
    const QString titles[kViews] = {tr("Connect"), tr("Live"), tr("Teach"), tr("Settings"),
                                    tr("Voice"), tr("Traffic")};
    for (int i = 0; i < kViews; ++i) {
        tabs_->setTabText(i, titles[i]);
        tabs_->setTabToolTip(i, tr("%1 (Ctrl+%2)").arg(titles[i]).arg(i + 1));
        viewActions_[i]->setText(titles[i]);
    }
    tabs_->setAccessibleName(tr("Views"));
    status_->setAccessibleName(tr("Connection status"));
    pinWarning_->setText(tr("Factory PIN: set the module up"));
    pinWarning_->setAccessibleName(tr("The robot's module may have its factory PIN: go to its set-up"));

    robotMenu_->setTitle(tr("&Robot"));
    stopAction_->setText(tr("&Stop") + QLatin1Char('\t') + tr("Esc, Space"));
    resumeAction_->setText(tr("R&esume"));
    simulatedAction_->setText(tr("Connect to the s&imulated robot"));
    disconnectAction_->setText(tr("&Disconnect"));
    quitAction_->setText(tr("&Quit"));
    viewMenu_->setTitle(tr("&View"));
    lengthsMenu_->setTitle(tr("Len&gths in"));
    inchesAction_->setText(tr("&Inches (as the paper)"));
    millimetresAction_->setText(tr("&Millimetres"));
    languageMenu_->setTitle(tr("&Language"));
    systemLanguage_->setText(tr("&System language"));
    helpMenu_->setTitle(tr("&Help"));
    keysAction_->setText(tr("&Keyboard"));
    aboutAction_->setText(tr("&About"));
    status_->setText(connectPanel_->summary());
}

void MainWindow::changeEvent(QEvent *event)
{
    QMainWindow::changeEvent(event);
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        // The passing message, if it still shows, in the new language for the rest of its time.
        if (told_ && statusBar()->currentMessage() == toldText_ && !toldUntil_.hasExpired())
            tellPassing(told_, int(qMax<qint64>(1, toldUntil_.remainingTime())));
    }
}

void MainWindow::tellPassing(const Words &words, int ms)
{
    told_ = words;
    toldText_ = words ? words() : QString();
    toldUntil_ = QDeadlineTimer(ms);
    statusBar()->showMessage(toldText_, ms);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    saveSettings();
    QMainWindow::closeEvent(event);
}

QWidget *MainWindow::panel(View view) const
{
    switch (view) {
    case View::Connect:
        return connectPanel_;
    case View::Live:
        return livePanel_;
    case View::Teach:
        return teachPanel_;
    case View::Settings:
        return settingsPanel_;
    case View::Voice:
        return voicePanel_;
    case View::Traffic:
        return trafficView_;
    }
    return nullptr;
}

void MainWindow::showView(View view) { tabs_->setCurrentIndex(int(view)); }

void MainWindow::focusView(View view)
{
    // The Voice view is for typing a phrase: with the focus left on a button, each space
    // typed would be Stop (stopkeys.h) and the words lost.
    if (view == View::Voice)
        voicePanel_->setFocus(Qt::ShortcutFocusReason);
}

MainWindow::View MainWindow::currentView() const
{
    const int i = tabs_->currentIndex();
    return i >= 0 && i < kViews ? View(i) : View::Connect;
}

QString MainWindow::viewKey(View view)
{
    static const char *const keys[kViews] = {"connect", "live", "teach", "settings", "voice", "traffic"};
    return QString::fromLatin1(keys[int(view)]);
}

QString MainWindow::statusText() const { return status_->text(); }

void MainWindow::setLanguage(const QString &code)
{
    Language::setPreferred(code);
    Language::apply(code);
    markLanguage();
}

void MainWindow::setLengthUnit(LengthUnit unit)
{
    QSettings().setValue(QLatin1String(kLengthsKey), lengthUnitKey(unit));
    (unit == LengthUnit::Millimetres ? millimetresAction_ : inchesAction_)->setChecked(true);
    if (unit == lengthUnit())
        return;
    spoonful::setLengthUnit(unit);
    // Every widget says its words again, lengths among them, as after a language switch (a
    // window passes the event on to each of its children).
    QList<QPointer<QWidget>> windows;
    for (QWidget *w : QApplication::topLevelWidgets())
        windows << w;
    for (const QPointer<QWidget> &w : std::as_const(windows))
        if (w) {
            QEvent change(QEvent::LanguageChange);
            QCoreApplication::sendEvent(w, &change);
        }
}

void MainWindow::markLanguage()
{
    const QString preferred = Language::preferred();
    if (preferred.isEmpty()) {
        systemLanguage_->setChecked(true);
        return;
    }
    const QList<Language::Choice> all = Language::available();
    for (int i = 0; i < all.size(); ++i)
        if (all[i].code == preferred)
            languageActions_[i]->setChecked(true);
}

void MainWindow::restoreSettings()
{
    QSettings s;
    if (!restoreGeometry(s.value(QLatin1String(kGeometryKey)).toByteArray())) {
        // A first start: room for the Live view's plots, from the font, within the screen.
        const QFontMetrics fm = fontMetrics();
        QSize size(fm.averageCharWidth() * 150, fm.lineSpacing() * 48);
        if (const QScreen *screen = QGuiApplication::primaryScreen())
            size = size.boundedTo(screen->availableSize() * 0.9);
        resize(size);
    }
    restoreState(s.value(QLatin1String(kStateKey)).toByteArray());
    const QString key = s.value(QLatin1String(kViewKey), viewKey(View::Connect)).toString();
    for (int i = 0; i < kViews; ++i)
        if (viewKey(View(i)) == key)
            showView(View(i));
    viewActions_[tabs_->currentIndex()]->setChecked(true);
}

void MainWindow::saveSettings() const
{
    QSettings s;
    s.setValue(QLatin1String(kGeometryKey), saveGeometry());
    s.setValue(QLatin1String(kStateKey), saveState());
    s.setValue(QLatin1String(kViewKey), viewKey(currentView()));
}

} // namespace spoonful::ui
