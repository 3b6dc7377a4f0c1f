// tst_inputevents.cpp - the Live panel's input events and the tries of each mode, through the
// real SimLink running the firmware's logic (8x), offscreen; nobody at the sensor but the hand
// the try controls put there.
//
// The list shows a switch press and the bounce the robot filtered; each mode, tried from the
// panel's own controls, reaches a serve (two switches: step, then serve; one switch: the scan
// offers, a press serves; gestures: a swipe, then a hover); a switch button held past $hold
// stops a move; the rows and the try box say themselves again in a new language; on a link
// that is not the simulator the controls are hidden and a line says why.
#include <QtTest>

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QTreeWidget>

#include "connection.h"
#include "inputeventsview.h"
#include "inputtrybox.h"
#include "livepanel.h"
#include "robotclient.h"
#include "robotevent.h"
#include "robotwait.h"
#include "simlink.h"
#include "testconfig.h"

using namespace spoonful;
using namespace spoonful::ui;

namespace {

constexpr int kLong = 60000; // ms: generous, for a loaded two-core machine

} // namespace

class TestInputEvents : public QObject {
    Q_OBJECT

    std::unique_ptr<Connection> conn_;
    std::unique_ptr<LivePanel> panel_;
    QStringList events_; // every event line since init()

    RobotClient *client() { return conn_->client(); }
    InputEventsView *view() { return panel_->inputEvents(); }
    template <class T> T *find(const char *name)
    {
        T *t = panel_->findChild<T *>(QLatin1String(name));
        if (!t)
            qWarning("no %s named %s", T::staticMetaObject.className(), name);
        return t;
    }
    bool rowsHave(const QString &text) const
    {
        const QStringList rows = panel_->inputEvents()->rows();
        return std::any_of(rows.cbegin(), rows.cend(), [&](const QString &row) { return row.contains(text); });
    }
    bool seen(const QString &line) { return QTest::qWaitFor([&] { return events_.contains(line); }, kLong); }
    int lastIndexOf(const QRegularExpression &re) const
    {
        for (int i = events_.size() - 1; i >= 0; --i)
            if (re.match(events_.at(i)).hasMatch())
                return i;
        return -1;
    }
    void click(const char *button) { QTest::mouseClick(find<QPushButton>(button), Qt::LeftButton); }
    // The mode as a caregiver picks it: the combo with the keyboard (Home, then Down).
    bool chooseMode(int index)
    {
        auto *mode = find<QComboBox>("live.tryMode");
        mode->setFocus();
        QTest::keyClick(mode, Qt::Key_Home);
        for (int i = 0; i < index; ++i)
            QTest::keyClick(mode, Qt::Key_Down);
        const InputTryBox::Mode m = InputTryBox::kModes[size_t(index)];
        return QTest::qWaitFor([&] {
            return client()->pendingRequests() == 0 &&
                   client()->state().value(proto::Setting::Switches) == m.switches &&
                   client()->state().value(proto::Setting::Gestures) == m.gestures;
        }, kLong);
    }

private slots:
    void initTestCase() { QVERIFY(!spoonful::testing::ownConfiguration(QStringLiteral("tst_inputevents")).isEmpty()); }

    void init()
    {
        events_.clear();
        conn_ = std::make_unique<Connection>();
        panel_ = std::make_unique<LivePanel>(conn_.get());
        connect(client(), &RobotClient::eventReceived, this, [this](const QString &e) { events_ << e; });
        panel_->resize(1400, 900);
        panel_->show();
        QVERIFY(QTest::qWaitForWindowExposed(panel_.get()));
        SimLink::Options o;
        o.speed = 8;
        o.person = false;
        conn_->connectTo(std::make_unique<SimLink>(o));
        QTRY_VERIFY_WITH_TIMEOUT(client()->status() == RobotClient::Status::Ready && client()->hasTelemetry() &&
                                     client()->telemetry().state == proto::State::Idle,
                                 kLong);
        QTRY_VERIFY_WITH_TIMEOUT(view()->tryBox()->available() && find<QWidget>("live.tryControls")->isEnabled(), kLong);
    }
    void cleanup()
    {
        panel_.reset();
        conn_.reset();
    }

    void switchPressAndFilteredBounceShow()
    {
        QVERIFY(find<QCheckBox>("live.tryBounce")->isChecked()); // contacts bounce as real ones do
        QVERIFY(chooseMode(1));                                  // two switches
        click("live.trySwitch1");
        QVERIFY(seen(QStringLiteral("switch 1 press")));
        QVERIFY(QTest::qWaitFor([&] { return lastIndexOf(QRegularExpression(QStringLiteral("^bounce 1 \\d+$"))) >= 0; },
                                kLong));
        QTRY_VERIFY_WITH_TIMEOUT(rowsHave(QStringLiteral("Switch 1: Switch 1 pressed")), kLong);
        QTRY_VERIFY_WITH_TIMEOUT(rowsHave(QStringLiteral("Switch 1: A bounce on switch 1 was filtered")), kLong);
        QTRY_VERIFY_WITH_TIMEOUT(rowsHave(QStringLiteral("Switch 1: Bowl 1 selected: rice")), kLong);
        // Each row has its time, and the robot's own line as the tooltip.
        const QTreeWidgetItem *top = view()->list()->topLevelItem(0);
        QVERIFY(!top->text(0).isEmpty());
        QVERIFY(top->toolTip(2).startsWith(QLatin1Char('[')));
        // Only input events are listed.
        QVERIFY(!rowsHave(QStringLiteral("ready")));
        QCOMPARE(view()->rows().size(), int(std::count_if(events_.cbegin(), events_.cend(), [](const QString &e) {
                     return describeEvent(e).kind == RobotEvent::Kind::Input;
                 })));
    }

    void twoSwitchesStepThenServe()
    {
        QVERIFY(chooseMode(1));
        click("live.trySwitch1");
        QVERIFY(seen(QStringLiteral("select 1 rice")));
        click("live.trySwitch1");
        QVERIFY(seen(QStringLiteral("select 2 soup")));
        click("live.trySwitch2");
        QVERIFY(seen(QStringLiteral("serve 2 soup")));
        QVERIFY(seen(QStringLiteral("cycle 2 start")));
        QTRY_VERIFY_WITH_TIMEOUT(rowsHave(QStringLiteral("Switch 2: Serving bowl 2: soup")), kLong);
    }

    void oneSwitchScanThenPress()
    {
        // The caregiver's pace at its slowest, so the press lands while the bowl is offered.
        QVERIFY(test::wait([&](auto cb) { client()->setSetting(proto::Setting::Scan, 10000, cb); }).ok);
        QVERIFY(chooseMode(2));
        QVERIFY(find<QLabel>("live.tryHint")->text().contains(QStringLiteral("scan")));
        QVERIFY(!find<QPushButton>("live.trySwitch2")->isEnabled()); // one switch: only switch 1
        click("live.trySwitch1");
        QVERIFY(seen(QStringLiteral("offer 1 rice")));
        QVERIFY(seen(QStringLiteral("offer 2 soup")));
        click("live.trySwitch1");
        const QRegularExpression serve(QStringLiteral("^serve (\\d) "));
        QVERIFY(QTest::qWaitFor([&] { return lastIndexOf(serve) >= 0; }, kLong));
        // The bowl served is the one offered when the press went down (the scan waits while
        // the switch is held): the last offer before the press.
        const int serveAt = lastIndexOf(serve);
        int offerAt = serveAt;
        while (offerAt >= 0 && !events_.at(offerAt).startsWith(QStringLiteral("offer ")))
            --offerAt;
        QVERIFY(offerAt >= 0);
        QCOMPARE(events_.at(serveAt).section(QLatin1Char(' '), 1, 1), events_.at(offerAt).section(QLatin1Char(' '), 1, 1));
        QVERIFY(seen(QStringLiteral("cycle %1 start").arg(events_.at(serveAt).section(QLatin1Char(' '), 1, 1))));
        QTRY_VERIFY_WITH_TIMEOUT(rowsHave(QStringLiteral("Scan: Bowl 2 offered: soup")), kLong);
    }

    void gesturesSwipeThenHover()
    {
        QVERIFY(chooseMode(3));
        QVERIFY(!find<QPushButton>("live.trySwitch2")->isEnabled());
        click("live.trySwipeRight");
        QVERIFY(seen(QStringLiteral("gesture right")));
        QVERIFY(seen(QStringLiteral("select 1 rice")));
        click("live.trySwipeRight");
        QVERIFY(seen(QStringLiteral("select 2 soup")));
        click("live.trySwipeLeft");
        QVERIFY(seen(QStringLiteral("gesture left")));
        QVERIFY(QTest::qWaitFor([&] { return events_.count(QStringLiteral("select 1 rice")) == 2; }, kLong));
        click("live.tryHover");
        QVERIFY(seen(QStringLiteral("serve 1 rice")));
        QVERIFY(seen(QStringLiteral("cycle 1 start")));
        QTRY_VERIFY_WITH_TIMEOUT(rowsHave(QStringLiteral("Gesture sensor: Swipe right")), kLong);
        QTRY_VERIFY_WITH_TIMEOUT(rowsHave(QStringLiteral("Gesture sensor: Serving bowl 1: rice")), kLong);
    }

    void longPressStopsAMove()
    {
        QVERIFY(chooseMode(1));
        QVERIFY(test::wait([&](auto cb) { client()->feed(2, cb); }).ok);
        QTRY_VERIFY_WITH_TIMEOUT(LivePanel::inCycle(client()->telemetry().state), kLong);
        auto *button = find<QPushButton>("live.trySwitch1");
        QTest::mousePress(button, Qt::LeftButton);
        QVERIFY(seen(QStringLiteral("switch 1 hold")));
        QVERIFY(seen(QStringLiteral("stop")));
        QTRY_COMPARE_WITH_TIMEOUT(client()->telemetry().state, proto::State::Held, kLong);
        QTest::mouseRelease(button, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(rowsHave(QStringLiteral("Switch 1: Switch 1 held: the arm stops")), kLong);
        // Released after the hold, the press orders nothing more.
        QVERIFY(!events_.contains(QStringLiteral("switch 1 press")));
    }

    void rowsAndTriesFollowTheLanguage()
    {
        QVERIFY(chooseMode(1));
        click("live.trySwitch1");
        QTRY_VERIFY_WITH_TIMEOUT(rowsHave(QStringLiteral("Switch 1: Switch 1 pressed")), kLong);
        test::MarkingTranslator marks{"spoonful::RobotWords", "spoonful::ui::InputTryBox", "spoonful::ui::InputEventsView"};
        QVERIFY(QCoreApplication::installTranslator(&marks));
        QTRY_VERIFY(rowsHave(QStringLiteral("«Switch %1»: «Switch %1 pressed»").arg(1)));
        QVERIFY(view()->title().startsWith(QStringLiteral("«")));
        QVERIFY(find<QLabel>("live.tryHint")->text().startsWith(QStringLiteral("«")));
        QVERIFY(find<QPushButton>("live.trySwitch2")->text().startsWith(QStringLiteral("«")));
        QVERIFY(QCoreApplication::removeTranslator(&marks));
        QTRY_VERIFY(rowsHave(QStringLiteral("Switch 1: Switch 1 pressed")));
        QVERIFY(!find<QLabel>("live.tryHint")->text().contains(QStringLiteral("«")));
    }

    void notOnTheSimulator()
    {
        conn_->disconnectFromRobot();
        Connection none;
        LivePanel panel(&none);
        auto *explain = panel.findChild<QLabel *>(QStringLiteral("live.tryExplain"));
        QVERIFY(explain);
        QVERIFY(explain->text().contains(QStringLiteral("simulated robot")));
        QVERIFY(panel.findChild<QWidget *>(QStringLiteral("live.tryControls"))->isHidden());
        QVERIFY(!panel.inputEvents()->tryBox()->available());
    }
};

QTEST_MAIN(TestInputEvents)
#include "tst_inputevents.moc"
