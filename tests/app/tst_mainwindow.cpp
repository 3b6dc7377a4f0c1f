// tst_mainwindow.cpp - the whole console, driven like a caregiver would: it starts on the
// simulated robot and reaches Ready; Stop by button, Esc and Space halts a feed, Resume ("$R")
// goes on and its answer is said; the language switches at run time and back; the layout persists; the traffic view
// records, filters, pauses, copies and stays bounded. How the views fit a screen is tst_fitscreen's.
#include <QtTest>

#include <functional>

#include <QAction>
#include <QComboBox>
#include <QSpinBox>
#include <QTreeWidget>
#include <QApplication>
#include <QClipboard>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStatusBar>
#include <QStyle>
#include <QTabBar>
#include <QTabWidget>

#include "connection.h"
#include "consolewindow.h"
#include "connectpanel.h"
#include "language.h"
#include "mainwindow.h"
#include "simlink.h"
#include "stopbar.h"
#include "stopkeys.h"
#include "trafficview.h"
#include "testconfig.h"

using namespace spoonful;
using namespace spoonful::ui;

class TestMainWindow : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> w_;

    RobotClient *client() { return w_->connection()->client(); }
    proto::State state() { return client()->hasTelemetry() ? client()->telemetry().state : proto::State::Starting; }
    template <class T>
    T *find(const char *name)
    {
        T *t = w_->findChild<T *>(QLatin1String(name));
        if (!t)
            qWarning("no %s named %s", T::staticMetaObject.className(), name);
        return t;
    }
    QAction *action(const char *name) { return find<QAction>(name); }

    void openWindow() { QVERIFY(testing::openConsoleWindow(w_)); }
    bool waitReadyIdle() { return testing::consoleReadyAndIdle(*w_); }
    // Starts a spoonful from bowl 1 and waits until the arm is on its way.
    bool feedUnderWay()
    {
        bool ok = false;
        return waitScooping([&] { client()->feed(0, [&](const RobotResult &r) { ok = r.ok; }); },
                            [&] { return ok; });
    }
    // Does what starts a cycle, and waits until a telemetry sample has shown the arm scooping.
    // Every sample is looked at, not only the latest: on a loaded machine one pass of the event
    // loop can take in several samples, and the short scoop at 8x may pass between two looks.
    bool waitScooping(const std::function<void()> &start, const std::function<bool()> &also = [] { return true; })
    {
        bool scooped = false;
        const auto watch = connect(client(), &RobotClient::telemetryReceived, this,
                                   [&](const proto::Telemetry &t) { scooped = scooped || t.state == proto::State::Scooping; });
        start();
        const bool seen = QTest::qWaitFor([&] { return scooped && also(); }, 10000);
        disconnect(watch);
        return seen;
    }
    bool waitHeld() { return QTest::qWaitFor([&] { return state() == proto::State::Held; }, 1000); }
    // Back to rest for the next feed.
    bool home()
    {
        bool ok = false;
        client()->home([&](const RobotResult &r) { ok = r.ok; });
        return QTest::qWaitFor([&] { return ok && state() == proto::State::Idle; }, 20000);
    }
    bool jointsStandStill()
    {
        const proto::Telemetry before = client()->telemetry();
        QTest::qWait(300);
        const proto::Telemetry after = client()->telemetry();
        return std::equal(before.joints, before.joints + proto::kJoints, after.joints);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(!spoonful::testing::ownConfiguration(QStringLiteral("tst_mainwindow")).isEmpty());
        Language::apply(QStringLiteral("en"));
        openWindow();
    }
    void cleanupTestCase() { w_.reset(); }

    void startsOnTheSimulatedRobotAndReachesReady()
    {
        QVERIFY(qobject_cast<SimLink *>(w_->connection()->link()));
        QVERIFY(waitReadyIdle());
        QTRY_VERIFY(w_->statusText().startsWith(QStringLiteral("Ready")));
        QCOMPARE(find<QLabel>("connectionState")->text(), QStringLiteral("Ready"));
        QTRY_COMPARE(w_->stopBar()->stateText(), QStringLiteral("Ready, at rest"));
        // The Stop bar is visible whatever view is shown.
        for (int i = 0; i < MainWindow::kViews; ++i) {
            w_->showView(MainWindow::View(i));
            QVERIFY(w_->stopBar()->stopButton()->isVisible());
        }
    }

    void stopButtonStopsAFeed()
    {
        QVERIFY(waitReadyIdle());
        QVERIFY(feedUnderWay());
        QTest::mouseClick(w_->stopBar()->stopButton(), Qt::LeftButton);
        QCOMPARE(w_->statusBar()->currentMessage(), QStringLiteral("Stop sent."));
        QVERIFY(waitHeld());
        QVERIFY(jointsStandStill());
        QTRY_VERIFY(w_->stopBar()->stateText().startsWith(QStringLiteral("Stopped")));
        QVERIFY(w_->stopBar()->resumeButton()->isEnabled());
    }

    void resumeContinuesTheFeed()
    {
        QCOMPARE(state(), proto::State::Held);
        QTRY_VERIFY(w_->stopBar()->resumeButton()->isEnabled());
        w_->trafficView()->clear();
        QTest::mouseClick(w_->stopBar()->resumeButton(), Qt::LeftButton);
        // Resume is the line "$R" (no single byte sets the arm going), shown as a line, and
        // the robot's answer is said.
        QTRY_COMPARE_WITH_TIMEOUT(w_->statusBar()->currentMessage(), QStringLiteral("Resumed."), 3000);
        w_->trafficView()->flush();
        const QStringList traffic = w_->trafficView()->shownText().split(QLatin1Char('\n'));
        QVERIFY2(std::any_of(traffic.begin(), traffic.end(),
                             [](const QString &l) { return l.endsWith(QString::fromUtf8("\u2192 $R")); }),
                 qPrintable(traffic.join('\n')));
        QVERIFY(!w_->trafficView()->shownText().contains("\\x12"));
        // The same spoonful goes on to the mouth (a new one would start with Scooping again).
        QVERIFY(QTest::qWaitFor([&] { return state() == proto::State::Carrying || state() == proto::State::Approaching ||
                                             state() == proto::State::AtMouth; }, 20000));
        // Stop again, resume from the keyboard: Ctrl+R.
        QTest::mouseClick(w_->stopBar()->stopButton(), Qt::LeftButton);
        QVERIFY(waitHeld());
        QTest::keyClick(w_->tabs(), Qt::Key_R, Qt::ControlModifier);
        QVERIFY(QTest::qWaitFor([&] { return state() != proto::State::Held; }, 2000));
        QVERIFY(home());
        // Nothing held: Ctrl+R asks all the same, and the refusal is said in words.
        QTest::keyClick(w_->tabs(), Qt::Key_R, Qt::ControlModifier);
        QTRY_COMPARE_WITH_TIMEOUT(w_->statusBar()->currentMessage(),
                                  QStringLiteral("Not resumed: There is nothing to resume."), 3000);
    }

    void escStopsEvenWhileTyping()
    {
        w_->showView(MainWindow::View::Connect);
        auto *path = find<QLineEdit>("serialPath");
        path->setFocus();
        QTRY_VERIFY(path->hasFocus());
        QVERIFY(feedUnderWay());
        QTest::keyClick(path, Qt::Key_Escape);
        QVERIFY(waitHeld());
        QVERIFY(jointsStandStill());
        QVERIFY(home());
    }

    void spaceStopsButTypesInTextFields()
    {
        w_->showView(MainWindow::View::Connect);
        auto *path = find<QLineEdit>("serialPath");
        path->clear();
        path->setFocus();
        QVERIFY(feedUnderWay());
        // In a text field Space is a space.
        QTest::keyClicks(path, QStringLiteral("a b"));
        QCOMPARE(path->text(), QStringLiteral("a b"));
        QTest::qWait(100);
        QVERIFY(state() != proto::State::Held);
        // On a button it is Stop, and it does not press the button.
        w_->showView(MainWindow::View::Traffic);
        auto *clear = find<QPushButton>("clearTraffic");
        clear->setFocus();
        QTRY_VERIFY(clear->hasFocus());
        QTRY_VERIFY(w_->trafficView()->recordedLines() > 0);
        const int lines = w_->trafficView()->recordedLines();
        QTest::keyClick(clear, Qt::Key_Space);
        QVERIFY(waitHeld());
        QVERIFY(w_->trafficView()->recordedLines() >= lines);
        // Enter presses the focused button instead.
        QTest::keyClick(clear, Qt::Key_Return);
        QTRY_COMPARE(w_->trafficView()->recordedLines() < lines, true);
        QVERIFY(home());
        path->clear();
    }

    void viewsFromTheKeyboard()
    {
        for (int i = 0; i < MainWindow::kViews; ++i) {
            QTest::keyClick(w_->tabs(), Qt::Key(Qt::Key_1 + i), Qt::ControlModifier);
            QCOMPARE(int(w_->currentView()), i);
        }
    }

    void languageSwitchesAtRunTime()
    {
        QPushButton *stop = w_->stopBar()->stopButton();
        QCOMPARE(stop->text(), QStringLiteral("STOP"));
        action("language_es")->trigger();
        QTRY_COMPARE(stop->text(), QStringLiteral("PARAR"));
        QCOMPARE(Language::current(), QStringLiteral("es"));
        QCOMPARE(QSettings().value("console/language").toString(), QStringLiteral("es"));
        QCOMPARE(w_->tabs()->tabText(0), QStringLiteral("Conectar"));
        QCOMPARE(find<QLabel>("connectionState")->text(), QStringLiteral("Listo"));
        QTRY_VERIFY(w_->statusText().startsWith(QStringLiteral("Listo")));
        QCOMPARE(w_->stopBar()->stateText(), QStringLiteral("Listo, en reposo"));

        action("language_fr")->trigger();
        QTRY_COMPARE(stop->text(), QString::fromUtf8("ARRÊTER"));
        QCOMPARE(w_->tabs()->tabText(0), QStringLiteral("Connexion"));
        QCOMPARE(find<QLabel>("connectionState")->text(), QStringLiteral("Prêt"));

        action("language_en")->trigger();
        QTRY_COMPARE(stop->text(), QStringLiteral("STOP"));
        QCOMPARE(w_->tabs()->tabText(0), QStringLiteral("Connect"));
        QCOMPARE(find<QLabel>("connectionState")->text(), QStringLiteral("Ready"));
        QCOMPARE(QSettings().value("console/language").toString(), QStringLiteral("en"));
        QVERIFY(action("language_en")->isChecked());

        // "System" follows the system locale (C or English on a test machine).
        action("language_system")->trigger();
        QCOMPARE(QSettings().value("console/language").toString(), QString());
        QVERIFY(action("language_system")->isChecked());
        Language::apply(QStringLiteral("en"));
        QTRY_COMPARE(stop->text(), QStringLiteral("STOP"));
    }

    void trafficViewRecordsFiltersPausesCopies()
    {
        TrafficView *t = w_->trafficView();
        w_->showView(MainWindow::View::Traffic);
        t->clear();
        QVERIFY(t->telemetryHidden());
        bool ok = false;
        client()->send("$V", [&](const RobotResult &r) { ok = r.ok; });
        QTRY_VERIFY(ok);
        t->flush();
        QString shown = t->shownText();
        QVERIFY2(shown.contains(QString::fromUtf8("\u2192 $V")), qPrintable(shown));
        QVERIFY(shown.contains(QString::fromUtf8("\u2190 $V spoonful proto=1")));
        QVERIFY(shown.contains(QString::fromUtf8("\u2190 ok")));
        QVERIFY(!shown.contains(QString::fromUtf8("\u2190 <")));          // telemetry hidden
        QVERIFY(QRegularExpression(QStringLiteral("^\\d\\d:\\d\\d:\\d\\d\\.\\d\\d\\d ")).match(shown).hasMatch());

        // Show telemetry: the status lines are there too, recorded all along.
        QTest::mouseClick(find<QWidget>("hideTelemetry"), Qt::LeftButton);
        QVERIFY(!t->telemetryHidden());
        QTRY_VERIFY(t->shownText().contains(QString::fromUtf8("\u2190 <")));

        // Pause: the view stands still while lines are still recorded.
        QTest::mouseClick(find<QPushButton>("pauseTraffic"), Qt::LeftButton);
        QVERIFY(t->paused());
        const QString frozen = t->shownText();
        const int recorded = t->recordedLines();
        QTRY_VERIFY(t->recordedLines() > recorded + 5);
        t->flush();
        QCOMPARE(t->shownText(), frozen);
        QVERIFY(find<QLabel>("trafficCount")->text().startsWith(QStringLiteral("Paused")));
        QTest::mouseClick(find<QPushButton>("pauseTraffic"), Qt::LeftButton);
        QVERIFY(!t->paused());
        QVERIFY(t->shownText().size() > frozen.size());

        // Copy: everything shown when nothing is selected, else the selection.
        QTest::mouseClick(find<QWidget>("hideTelemetry"), Qt::LeftButton);
        QTest::mouseClick(find<QPushButton>("copyTraffic"), Qt::LeftButton);
        QCOMPARE(QApplication::clipboard()->text(), t->shownText());
        auto *log = find<QPlainTextEdit>("trafficLog");
        QTextCursor c = log->textCursor();
        c.movePosition(QTextCursor::Start);
        c.movePosition(QTextCursor::EndOfLine, QTextCursor::KeepAnchor);
        log->setTextCursor(c);
        const QString firstLine = c.selectedText();
        QVERIFY(!firstLine.isEmpty());
        QTest::mouseClick(find<QPushButton>("copyTraffic"), Qt::LeftButton);
        QCOMPARE(QApplication::clipboard()->text(), firstLine);

        // Clear.
        QTest::mouseClick(find<QPushButton>("clearTraffic"), Qt::LeftButton);
        QCOMPARE(t->shownText(), QString());

        // Bounded: the last kMaxLines lines only, oldest dropped.
        for (int i = 0; i < TrafficView::kMaxLines + 1000; ++i)
            emit client()->lineReceived("[line " + QByteArray::number(i) + "]");
        t->flush();
        QVERIFY(t->recordedLines() <= TrafficView::kMaxLines);
        QVERIFY(log->document()->blockCount() <= TrafficView::kMaxLines);
        QVERIFY(!t->shownText().contains(QStringLiteral("[line 999]")));
        QVERIFY(t->shownText().contains(QStringLiteral("[line 5999]")));
        t->clear();
    }

    void stopWithoutARobotSaysSo()
    {
        w_->connectPanel()->disconnectRobot();
        QTest::mouseClick(w_->stopBar()->stopButton(), Qt::LeftButton);
        QCOMPARE(w_->stopBar()->stateText(), QStringLiteral("Not connected: there is no robot to stop."));
        QCOMPARE(w_->statusBar()->currentMessage(), QString()); // not "Stop sent."
        QTest::keyClick(w_->tabs(), Qt::Key_Escape); // nothing to stop, nothing breaks
        QCOMPARE(w_->statusBar()->currentMessage(), QString());
        QVERIFY(!w_->stopBar()->resumeButton()->isEnabled());
        w_->connectPanel()->connectSimulated();
        QVERIFY(waitReadyIdle());
    }

    void stopStandsOutInLightAndDarkPalettes()
    {
        QPalette light = QApplication::style()->standardPalette();
        QPalette dark = light;
        dark.setColor(QPalette::Window, QColor(0x30, 0x30, 0x30));
        dark.setColor(QPalette::WindowText, QColor(0xee, 0xee, 0xee));
        dark.setColor(QPalette::Button, QColor(0x3a, 0x3a, 0x3a));
        dark.setColor(QPalette::ButtonText, QColor(0xee, 0xee, 0xee));
        dark.setColor(QPalette::Highlight, QColor(0x5a, 0x9b, 0xe0));
        dark.setColor(QPalette::HighlightedText, QColor(0x10, 0x10, 0x10));
        for (const QPalette &p : {light, dark}) {
            const StopBar::Colours c = StopBar::stopColours(p);
            QVERIFY2(StopBar::contrast(c.background, c.text) >= 4.5,
                     qPrintable(c.background.name() + " on " + c.text.name()));
            QVERIFY(c.background.hue() <= 10 || c.background.hue() >= 350); // red
        }
        // The bar follows a palette change.
        w_->stopBar()->setPalette(dark);
        QVERIFY(w_->stopBar()->stopButton()->styleSheet().contains(StopBar::stopColours(dark).background.name()));
        w_->stopBar()->setPalette(QPalette());
    }

    void myControlsHaveAccessibleNames()
    {
        for (QWidget *root : {static_cast<QWidget *>(w_->stopBar()), static_cast<QWidget *>(w_->trafficView())}) {
            for (QWidget *wdg : root->findChildren<QWidget *>()) {
                if (qobject_cast<QAbstractButton *>(wdg) || qobject_cast<QPlainTextEdit *>(wdg))
                    QVERIFY2(!wdg->accessibleName().isEmpty(), qPrintable(wdg->objectName()));
            }
        }
        QVERIFY(!w_->tabs()->accessibleName().isEmpty());
    }

    // The issue's flow, through the widgets only: connect, jog, save a pose, upload, forward a
    // phrase, stop, resume, switch language.
    void caregiverSessionEndToEnd()
    {
        // Connect: the Connect view, the simulated robot.
        QTest::keyClick(w_->tabs(), Qt::Key_1, Qt::ControlModifier);
        QTest::mouseClick(find<QPushButton>("disconnectButton"), Qt::LeftButton);
        QCOMPARE(w_->connection()->link(), nullptr);
        QTRY_VERIFY(w_->statusText().startsWith(QStringLiteral("Disconnected")));
        QTest::mouseClick(find<QPushButton>("simulatedButton"), Qt::LeftButton);
        QVERIFY(waitReadyIdle());
        QTRY_VERIFY(w_->statusText().startsWith(QStringLiteral("Ready")));

        // Jog: hold the base's "+" on the Teach view, let go, the arm stands.
        QTest::keyClick(w_->tabs(), Qt::Key_3, Qt::ControlModifier);
        QCOMPARE(w_->currentView(), MainWindow::View::Teach);
        auto *plus = find<QPushButton>("teach.jogPlus.1");
        QTRY_VERIFY(plus->isEnabled());
        const int16_t baseBefore = client()->telemetry().joints[0];
        QTest::mousePress(plus, Qt::LeftButton);
        QTest::qWait(800);
        QTest::mouseRelease(plus, Qt::LeftButton);
        // Idle in a status line is not yet the end: on a loaded machine a repeat sent before the
        // release may still be on its way, and the status line before its motion says Idle. So:
        // nothing left to answer, then two status lines from after that, then Idle.
        QVERIFY(QTest::qWaitFor([&] { return client()->pendingRequests() == 0; }, 5000));
        {
            QSignalSpy fresh(client(), &RobotClient::telemetryReceived);
            QVERIFY(QTest::qWaitFor([&] { return fresh.count() >= 2; }, 5000));
        }
        QVERIFY(QTest::qWaitFor([&] { return state() == proto::State::Idle; }, 3000));
        QVERIFY(jointsStandStill());
        const int16_t baseAfter = client()->telemetry().joints[0];
        QVERIFY2(baseAfter > baseBefore + 10, qPrintable(QStringLiteral("%1 -> %2").arg(baseBefore).arg(baseAfter)));

        // Save that pose as rest: checked by core, then held by the robot.
        auto *slot = find<QComboBox>("teach.slot");
        slot->setFocus();
        slot->setCurrentIndex(slot->count() - 1);
        while (slot->currentData().toInt() != proto::kSlotRest && slot->currentIndex() > 0)
            QTest::keyClick(slot, Qt::Key_Up);
        QCOMPARE(slot->currentData().toInt(), int(proto::kSlotRest));
        QTest::mouseClick(find<QPushButton>("teach.save"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(find<QLabel>("teach.message")->text().startsWith(QStringLiteral("Saved")), 5000);
        QCOMPARE(client()->state().poses[proto::kSlotRest][0], baseAfter);

        // Upload: a slower servo speed in the profile, then to the robot's EEPROM.
        QTest::keyClick(w_->tabs(), Qt::Key_4, Qt::ControlModifier);
        auto *speed = find<QSpinBox>("settings.value.speed");
        const int newSpeed = speed->value() == 45 ? 50 : 45;
        speed->setFocus();
        speed->selectAll();
        QTest::keyClicks(speed, QString::number(newSpeed));
        QTest::keyClick(speed, Qt::Key_Return);
        QCOMPARE(client()->state().value(proto::Setting::Speed) == newSpeed, false); // nothing sent by itself
        auto *upload = find<QPushButton>("settings.upload");
        QTRY_VERIFY(upload->isEnabled());
        QTest::mouseClick(upload, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(find<QLabel>("settings.message")->text().startsWith(QStringLiteral("Uploaded")), 10000);
        QCOMPARE(int(client()->state().value(proto::Setting::Speed)), newSpeed);
        QTRY_VERIFY(!(client()->telemetry().flags & proto::kFlagUnsaved)); // saved ($W)

        // Forward a phrase: "rice" on the Voice view, its match shown first, Enter sends.
        // Ctrl+5 from a button: the phrase field has the focus, so a space types a space.
        find<QPushButton>("settings.upload")->setFocus();
        QTest::keyClick(w_->tabs(), Qt::Key_5, Qt::ControlModifier);
        auto *phrase = find<QLineEdit>("voice.input");
        QTRY_COMPARE(QApplication::focusWidget(), phrase);
        QTest::keyClicks(QApplication::focusWidget(), QStringLiteral("rice please"));
        QCOMPARE(phrase->text(), QStringLiteral("rice please"));
        QTRY_COMPARE(find<QLabel>("voice.preview")->text(), QStringLiteral("bowl 1: rice"));
        QVERIFY(waitScooping([&] { QTest::keyClick(phrase, Qt::Key_Return); }));
        QTRY_VERIFY(find<QTreeWidget>("voice.history")->topLevelItemCount() > 0);

        // Stop: Esc, with the focus still in the phrase field.
        QVERIFY(phrase->hasFocus());
        QTest::keyClick(phrase, Qt::Key_Escape);
        QVERIFY(waitHeld());
        QVERIFY(jointsStandStill());

        // Resume: Ctrl+R, the same spoonful goes on to the mouth.
        QTest::keyClick(phrase, Qt::Key_R, Qt::ControlModifier);
        QVERIFY(QTest::qWaitFor([&] { return state() == proto::State::Carrying || state() == proto::State::Approaching ||
                                             state() == proto::State::AtMouth || state() == proto::State::Eating; }, 20000));

        // Switch language from the menu bar's Language menu, and back.
        action("language_fr")->trigger();
        QTRY_COMPARE(w_->stopBar()->stopButton()->text(), QString::fromUtf8("ARRÊTER"));
        QCOMPARE(w_->tabs()->tabText(int(MainWindow::View::Voice)), QStringLiteral("Voix"));
        QVERIFY(w_->statusText().startsWith(QString::fromUtf8("Prêt")));
        action("language_en")->trigger();
        QTRY_COMPARE(w_->stopBar()->stopButton()->text(), QStringLiteral("STOP"));
        QCOMPARE(w_->tabs()->tabText(int(MainWindow::View::Voice)), QStringLiteral("Voice"));
        QVERIFY(home());
    }

    void layoutAndViewPersist()
    {
        w_->showView(MainWindow::View::Traffic);
        w_->resize(900, 640);
        QTRY_COMPARE(w_->size(), QSize(900, 640));
        w_.reset(); // saves on the way out
        QCOMPARE(QSettings().value("window/view").toString(), QStringLiteral("traffic"));
        openWindow();
        QCOMPARE(w_->currentView(), MainWindow::View::Traffic);
        QCOMPARE(w_->size(), QSize(900, 640));
        QVERIFY(waitReadyIdle());
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
