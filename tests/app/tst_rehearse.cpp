// tst_rehearse.cpp - the Live panel's Rehearse box on the built-in simulated robot (SimLink:
// the shipping firmware's logic at 20x), offscreen: each button changes what the firmware does.
//
// The person as the robot starts eats every spoonful; leaning in keeps the spoon at the mouth
// for as long as they stay, drawing back sends it home; a person who eats one spoonful then
// sits back leaves the next one waiting; nobody there and the spoon goes back after $wait;
// the sensor unplugged is the fault event, the fault badge, a spoonful held where it is and
// no new one, and plugged back it is well again; reset restarts the robot ([boot reset]) and abandons the
// spoonful. The box follows a language switch, is hidden off the simulator, and SimLink takes
// the simulator's words for the person and the resets. Waits are on conditions; "stays" is
// measured on the robot's own clock, never the wall's.
#include <QtTest>

#include <QLabel>
#include <QPushButton>

#include "connection.h"
#include "livepanel.h"
#include "rehearsebox.h"
#include "robotclient.h"
#include "robotevent.h"
#include "robotstate.h"
#include "robotwait.h"
#include "robotwords.h"
#include "sim_robot.h"
#include "simlink.h"
#include "testconfig.h"

using namespace spoonful;
using namespace spoonful::ui;

namespace {

constexpr int kLong = 60000; // ms: generous, for a loaded two-core machine

} // namespace

class TestRehearse : public QObject {
    Q_OBJECT

    std::unique_ptr<Connection> conn_;
    std::unique_ptr<LivePanel> panel_;
    QStringList events_;          // every event line since init()
    QList<proto::State> states_;  // every status line's state since init()

    RobotClient *client() { return conn_->client(); }
    SimLink *sim() { return qobject_cast<SimLink *>(conn_->link()); }
    RehearseBox *box() { return panel_->findChild<RehearseBox *>(); }
    proto::State state() { return client()->telemetry().state; }
    template <class T> T *find(const char *name)
    {
        T *t = panel_->findChild<T *>(QLatin1String(name));
        if (!t)
            qWarning("no %s named %s", T::staticMetaObject.className(), name);
        return t;
    }
    void click(const char *button) { QTest::mouseClick(find<QPushButton>(button), Qt::LeftButton); }
    bool seen(const QString &line) { return QTest::qWaitFor([&] { return events_.contains(line); }, kLong); }
    bool reaches(proto::State s) { return QTest::qWaitFor([&] { return state() == s; }, kLong); }
    bool feed(int bowl0) { return test::wait([&](auto cb) { client()->feed(uint8_t(bowl0), cb); }).ok; }
    // Every status line for `ms` of the robot's time is in `s` (the robot's clock, not the wall's).
    bool staysFor(proto::State s, quint32 ms)
    {
        const int from = int(states_.size());
        const quint32 until = sim()->now() + ms;
        if (!QTest::qWaitFor([&] { return sim()->now() >= until; }, kLong))
            return false;
        (void)QTest::qWaitFor([&] { return states_.size() > from + 2; }, kLong); // lines still on the way
        for (int i = from; i < states_.size(); ++i)
            if (states_.at(i) != s) {
                qWarning("left %s for %s", proto::stateText(s), proto::stateText(states_.at(i)));
                return false;
            }
        return states_.size() > from;
    }
    QString message() { return find<QLabel>("live.rehearseMessage")->text(); }

private slots:
    void initTestCase() { QVERIFY(!spoonful::testing::ownConfiguration(QStringLiteral("tst_rehearse")).isEmpty()); }

    void init()
    {
        events_.clear();
        states_.clear();
        conn_ = std::make_unique<Connection>();
        panel_ = std::make_unique<LivePanel>(conn_.get());
        connect(client(), &RobotClient::eventReceived, this, [this](const QString &e) { events_ << e; });
        connect(client(), &RobotClient::telemetryReceived, this,
                [this](const proto::Telemetry &t) { states_ << t.state; });
        panel_->resize(1244, 640);
        panel_->show();
        QVERIFY(QTest::qWaitForWindowExposed(panel_.get()));
        SimLink::Options o;
        o.speed = 20; // the simulator's default person: eats every spoonful
        conn_->connectTo(std::make_unique<SimLink>(o));
        QTRY_VERIFY_WITH_TIMEOUT(client()->status() == RobotClient::Status::Ready && client()->hasTelemetry() &&
                                     state() == proto::State::Idle,
                                 kLong);
        QTRY_VERIFY_WITH_TIMEOUT(box()->available() && find<QWidget>("live.rehearseControls")->isEnabled(), kLong);
    }
    void cleanup()
    {
        panel_.reset();
        conn_.reset();
    }

    void eatsByThemselvesAtFirst()
    {
        QCOMPARE(box()->person(), RehearseBox::Person::Eats);
        QVERIFY(find<QPushButton>("live.rehearseEats")->isChecked());
        QVERIFY(feed(0));
        QVERIFY(seen(QStringLiteral("cycle 1 eating")));
        QVERIFY(seen(QStringLiteral("cycle 1 done")));
    }

    // The spoon waits at the mouth for the person, stays while they lean in, and goes home
    // once they have drawn back.
    void leaningInKeepsTheSpoonAtTheMouth()
    {
        click("live.rehearseDrawBack");
        QVERIFY(find<QPushButton>("live.rehearseDrawBack")->isChecked());
        QVERIFY(!find<QPushButton>("live.rehearseEats")->isChecked());
        QVERIFY(feed(0));
        QVERIFY(reaches(proto::State::AtMouth));
        QVERIFY(staysFor(proto::State::AtMouth, 3000)); // $wait 0: it waits for them
        QCOMPARE(panel_->stateBadge()->kind(), RobotState::Kind::AtMouth);

        click("live.rehearseLeanIn");
        QVERIFY(seen(QStringLiteral("cycle 1 eating")));
        QVERIFY(reaches(proto::State::Eating));
        const int drawback = client()->state().value(proto::Setting::Drawback);
        QVERIFY(staysFor(proto::State::Eating, quint32(2 * drawback))); // held while they are there
        QCOMPARE(panel_->stateBadge()->kind(), RobotState::Kind::AtMouth);
        QVERIFY(!events_.contains(QStringLiteral("cycle 1 done")));

        click("live.rehearseDrawBack");
        QVERIFY(seen(QStringLiteral("cycle 1 done")));
        QVERIFY(reaches(proto::State::Idle));
        QVERIFY(states_.contains(proto::State::Returning));
    }

    void eatsOneSpoonfulThenSitsBack()
    {
        click("live.rehearseEatOne");
        QVERIFY(feed(0));
        QVERIFY(seen(QStringLiteral("cycle 1 done")));
        QVERIFY(events_.contains(QStringLiteral("cycle 1 eating")));
        // Seated in front of the sensor, in range but beyond $presence.
        QTRY_COMPARE_WITH_TIMEOUT(int(client()->telemetry().z), box()->seatDistance(), kLong);
        QVERIFY(box()->seatDistance() > client()->state().value(proto::Setting::Presence));
        QVERIFY(reaches(proto::State::Idle));
        QVERIFY(feed(1));
        QVERIFY(reaches(proto::State::AtMouth));
        QVERIFY(staysFor(proto::State::AtMouth, 3000)); // nobody leans in for this one
        click("live.rehearseEats");
        QVERIFY(seen(QStringLiteral("cycle 2 done")));
    }

    void nobodyThereAndTheSpoonGoesBackAfterTheWait()
    {
        QVERIFY(test::wait([&](auto cb) { client()->setSetting(proto::Setting::Wait, 2, cb); }).ok);
        click("live.rehearseAway");
        QTRY_VERIFY_WITH_TIMEOUT(sim()->robot().zx().distance() < 0, kLong);
        QVERIFY(feed(0));
        QVERIFY(seen(QStringLiteral("cycle 1 timeout")));
        QVERIFY(seen(QStringLiteral("cycle 1 done")));
        QVERIFY(!events_.contains(QStringLiteral("cycle 1 eating")));
        QTRY_COMPARE_WITH_TIMEOUT(message(), eventWords(QStringLiteral("cycle 1 timeout")) + QLatin1Char('.'), kLong);
        click("live.rehearseBack");
        QTRY_COMPARE_WITH_TIMEOUT(int(client()->telemetry().z), box()->seatDistance(), kLong);
    }

    void unpluggedSensorIsAFault()
    {
        click("live.rehearseDrawBack");
        QVERIFY(feed(0));
        QVERIFY(reaches(proto::State::AtMouth));
        click("live.rehearseUnplug");
        QVERIFY(find<QPushButton>("live.rehearseUnplug")->isChecked());
        QVERIFY(QTest::qWaitFor([&] {
            return std::any_of(events_.cbegin(), events_.cend(), [](const QString &e) { return describeEvent(e).isZxFault(); });
        }, kLong));
        QTRY_VERIFY_WITH_TIMEOUT(!(client()->telemetry().flags & proto::kFlagZxOk), kLong);
        QVERIFY(reaches(proto::State::Held)); // rule 4: no spoon at the face without the sensor
        QTRY_COMPARE_WITH_TIMEOUT(panel_->stateBadge()->kind(), RobotState::Kind::Fault, kLong);
        QVERIFY(panel_->stateWords().contains(QStringLiteral("distance sensor")));
        QVERIFY(message().contains(QStringLiteral("distance sensor")));

        // No new spoonful while the sensor is out: the cycle would end at the face.
        QVERIFY(test::wait([&](auto cb) { client()->home(cb); }).ok);
        QVERIFY(reaches(proto::State::Idle));
        const RobotResult refused = test::wait([&](auto cb) { client()->feed(1, cb); });
        QVERIFY(!refused.ok);
        QCOMPARE(refused.error, int(proto::Error::SensorFault));

        click("live.rehearseUnplug"); // plugged back in
        QVERIFY(!find<QPushButton>("live.rehearseUnplug")->isChecked());
        QVERIFY(seen(QStringLiteral("zx ok")));
        QTRY_VERIFY_WITH_TIMEOUT(client()->telemetry().flags & proto::kFlagZxOk, kLong);
        QTRY_COMPARE_WITH_TIMEOUT(panel_->stateBadge()->kind(), RobotState::Kind::Ready, kLong);
        QVERIFY(!message().contains(QStringLiteral("lost")));
        QVERIFY(feed(1));
        QVERIFY(seen(QStringLiteral("cycle 2 start")));
    }

    void resetRestartsTheRobot()
    {
        click("live.rehearseDrawBack");
        QVERIFY(feed(0));
        QVERIFY(reaches(proto::State::AtMouth));
        click("live.rehearseReset");
        QVERIFY(seen(QStringLiteral("boot reset")));
        QVERIFY(seen(QStringLiteral("ready")));
        // The restart, and the spoonful it cut short, on the box's line.
        QTRY_VERIFY2_WITH_TIMEOUT(message().startsWith(eventWords(QStringLiteral("boot reset"))), qPrintable(message()), kLong);
        QTRY_VERIFY2_WITH_TIMEOUT(message().contains(eventWords(QStringLiteral("cycle 1 abort"))), qPrintable(message()), kLong);
        QVERIFY2(!message().contains(QStringLiteral("distance sensor")), qPrintable(message())); // its start-up "zx ok" is no news
        QVERIFY(sim()->robot().resets() >= 1);
        // It starts afresh: the soft start, then idle, with the console there again.
        QTRY_VERIFY_WITH_TIMEOUT(client()->status() == RobotClient::Status::Ready && state() == proto::State::Idle,
                                 kLong);
        QVERIFY(states_.contains(proto::State::Starting));
        QVERIFY(!events_.contains(QStringLiteral("cycle 1 done")));
        // And the person, seated still, is what the robot sees.
        QTRY_COMPARE_WITH_TIMEOUT(int(client()->telemetry().z), box()->seatDistance(), kLong);
    }

    void followsTheLanguage()
    {
        click("live.rehearseUnplug");
        QTRY_VERIFY_WITH_TIMEOUT(message().contains(QStringLiteral("distance sensor")), kLong);
        test::MarkingTranslator marks{"spoonful::ui::RehearseBox", "spoonful::RobotWords"}; // the box and core's event words
        QVERIFY(QCoreApplication::installTranslator(&marks));
        QTRY_VERIFY(box()->title().startsWith(QStringLiteral("«")));
        QVERIFY(find<QPushButton>("live.rehearseLeanIn")->text().startsWith(QStringLiteral("«")));
        QVERIFY(find<QPushButton>("live.rehearseUnplug")->text().startsWith(QStringLiteral("«")));
        QTRY_VERIFY(message().startsWith(QStringLiteral("«")));
        QVERIFY(QCoreApplication::removeTranslator(&marks));
        QTRY_VERIFY(!message().contains(QStringLiteral("«")));
        QVERIFY(!box()->title().contains(QStringLiteral("«")));
    }

    // SimLink takes the words spoonful-sim reads for the person and the resets.
    void simLinkTakesTheSimulatorsWords()
    {
        QCOMPARE(sim()->control(QStringLiteral("person z 40")), QStringLiteral("ok"));
        QTRY_COMPARE_WITH_TIMEOUT(sim()->robot().zx().distance(), 40, kLong);
        QVERIFY(sim()->control(QStringLiteral("person bogus")).startsWith(QStringLiteral("error: ")));
        QVERIFY(sim()->control(QStringLiteral("person")).startsWith(QStringLiteral("error: ")));
        QVERIFY(sim()->control(QStringLiteral("reset now")).startsWith(QStringLiteral("error: ")));
        QCOMPARE(sim()->control(QStringLiteral("watchdog")), QStringLiteral("ok"));
        QVERIFY(seen(QStringLiteral("boot watchdog")));
    }

    void notOnTheSimulator()
    {
        conn_->disconnectFromRobot();
        Connection none;
        LivePanel panel(&none);
        auto *rehearse = panel.findChild<RehearseBox *>();
        QVERIFY(rehearse);
        auto *explain = panel.findChild<QLabel *>(QStringLiteral("live.rehearseExplain"));
        QVERIFY(explain && !explain->isHidden());
        QVERIFY(explain->text().contains(QStringLiteral("simulated robot")));
        QVERIFY(panel.findChild<QWidget *>(QStringLiteral("live.rehearseControls"))->isHidden());
        QVERIFY(!rehearse->available());
    }
};

QTEST_MAIN(TestRehearse)
#include "tst_rehearse.moc"
