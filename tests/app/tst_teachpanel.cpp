// tst_teachpanel.cpp - the Teach panel's real widgets (QTest clicks and keys) against the
// in-process simulated robot (SimLink, 20x), offscreen.
//
// Jogging a joint by button and by key moves it by exactly the step, a held button or key
// repeats, and letting go stops it (nothing moves for a second after). The spoon goes up with
// its pitch kept (forward kinematics of the telemetry), a try goes slowly to a pose and puts the
// speed back, a save teaches the robot, a save whose cycle would go below the table is refused
// with the reason and sends nothing, food names are checked as typed and sent (a name the robot
// would refuse is refused with the reason, a swap goes through), a refusal at the spoon is said
// in words, a whole cycle is tried slowly, and a panel destroyed with a jog key held leaves no
// handler behind. Then: no robot, accessible names, a runtime language change, a render.
#include <QtTest>

#include <QApplication>
#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTranslator>
#include <QVBoxLayout>

#include "connection.h"
#include "consolemodel.h"
#include "robotclient.h"
#include "robotwait.h"
#include "simlink.h"
#include "teachpanel.h"
#include "simrobot.h"
#include "testconfig.h"

using namespace spoonful;
using spoonful::ui::TeachPanel;

namespace {

// Above the table, but the bowl-1 cycle with it as the approach would take the spoon below it
// (see tst_consolemodel: the console's fine path check catches what the firmware's cannot).
const ServoPose kNearTableApproach{1500, 180, 70, 1550, 900, 730};

} // namespace

class TestTeachPanel : public QObject {
    Q_OBJECT

    QTemporaryDir store_;
    std::unique_ptr<Connection> conn_;
    std::unique_ptr<TeachPanel> panel_;

    RobotClient &c() { return *conn_->client(); }
    template <typename T> T *find(const QString &name)
    {
        T *w = panel_->findChild<T *>(name);
        if (!w)
            qWarning() << "no widget" << name;
        return w;
    }
    int16_t joint(int j) { return c().telemetry().joints[j - 1]; }
    bool idle() { return c().telemetry().state == proto::State::Idle; }
    bool jointBecomes(int j, int value, int ms = 5000)
    {
        return QTest::qWaitFor([&] { return idle() && joint(j) == value; }, ms);
    }
    // Nothing moves for a whole second (20 s of robot time).
    bool holdsStill(int ms = 1000)
    {
        const ServoPose at = poseOf(c().telemetry());
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < ms) {
            QTest::qWait(20);
            if (poseOf(c().telemetry()) != at)
                return false;
        }
        return true;
    }
    bool armAt(const ServoPose &p)
    {
        return QTest::qWaitFor([&] { return idle() && poseOf(c().telemetry()) == p; }, 10000);
    }
    void chooseSlot(int slot)
    {
        auto *combo = find<QComboBox>("teach.slot");
        combo->setFocus();
        combo->setCurrentIndex(0);
        for (int i = 0; i < slot; ++i)
            QTest::keyClick(combo, Qt::Key_Down);
        QCOMPARE(combo->currentData().toInt(), slot);
    }

private slots:
    void initTestCase()
    {
        QVERIFY(!spoonful::testing::ownConfiguration(QStringLiteral("tst_teachpanel")).isEmpty());
        QVERIFY(store_.isValid());
    }
    void init()
    {
        QSettings().clear();
        conn_ = spoonful::testing::newConnection(store_.path());
        spoonful::testing::connectSimulated(conn_.get());
        panel_.reset(new TeachPanel(conn_.get()));
        panel_->resize(900, 1000);
        panel_->show();
        QVERIFY(QTest::qWaitForWindowExposed(panel_.get()));
        // Ready after the soft start: the controls come alive by themselves.
        QVERIFY(spoonful::testing::readyAndIdle(conn_.get()));
        QTRY_VERIFY_WITH_TIMEOUT(find<QGroupBox>("teach.joints")->isEnabled(), 2000);
    }
    void cleanup()
    {
        panel_.reset();
        conn_.reset();
    }

    void jogByButton()
    {
        const int start = joint(1);
        QTest::mouseClick(find<QPushButton>("teach.jogPlus.1"), Qt::LeftButton);
        QVERIFY(jointBecomes(1, start + 10)); // one fine step: 1 degree
        QVERIFY(holdsStill());

        QTest::mouseClick(find<QRadioButton>("teach.stepCoarse"), Qt::LeftButton);
        QVERIFY(panel_->coarse());
        QCOMPARE(QSettings().value("teach/step").toString(), QStringLiteral("coarse"));
        QTest::mouseClick(find<QPushButton>("teach.jogMinus.1"), Qt::LeftButton);
        QVERIFY(jointBecomes(1, start + 10 - 50));
        QVERIFY(holdsStill());

        // Held: the jog repeats every 150 ms; let go and it stops.
        QTest::mouseClick(find<QRadioButton>("teach.stepFine"), Qt::LeftButton);
        const int before = joint(1);
        QTest::mousePress(find<QPushButton>("teach.jogPlus.1"), Qt::LeftButton);
        QTest::qWait(900);
        QTest::mouseRelease(find<QPushButton>("teach.jogPlus.1"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(idle(), 2000);
        const int after = joint(1);
        QVERIFY2(after - before >= 30, qPrintable(QString::number(after - before))); // several steps
        QVERIFY(holdsStill());
        QCOMPARE(int(joint(1)), after);
    }

    void jogByKey()
    {
        panel_->activateWindow();
        panel_->setFocus();
        QVERIFY(QTest::qWaitForWindowActive(panel_.get()));
        QTest::keyClick(panel_.get(), Qt::Key_3);
        QCOMPARE(panel_->selectedJoint(), 3);
        const int start = joint(3);
        QTest::keyClick(panel_.get(), Qt::Key_Right);
        QVERIFY(jointBecomes(3, start + 10));
        QVERIFY(holdsStill());
        QTest::keyClick(panel_.get(), Qt::Key_Right, Qt::ShiftModifier); // coarse
        QVERIFY(jointBecomes(3, start + 60));
        QTest::keyClick(panel_.get(), Qt::Key_Minus);
        QVERIFY(jointBecomes(3, start + 50));

        // Through a focused button too: the arrows jog rather than move the focus.
        auto *plus = find<QPushButton>("teach.jogPlus.2");
        plus->setFocus();
        QTest::keyClick(plus, Qt::Key_Left);
        QVERIFY(jointBecomes(3, start + 40));

        // Held key: repeats; released: stops, and stays stopped.
        const int before = joint(3);
        QTest::keyPress(panel_.get(), Qt::Key_Right);
        QTest::qWait(900);
        QTest::keyRelease(panel_.get(), Qt::Key_Right);
        QTRY_VERIFY_WITH_TIMEOUT(idle(), 2000);
        const int after = joint(3);
        QVERIFY2(after - before >= 30, qPrintable(QString::number(after - before)));
        QVERIFY(holdsStill());
        QCOMPARE(int(joint(3)), after);

        // Keys typed into a text field are text, not jogs.
        auto *food = find<QLineEdit>("teach.food.1");
        food->setFocus();
        QTest::keyClick(food, Qt::Key_End);
        QTest::keyClick(food, Qt::Key_Minus);
        QVERIFY(holdsStill(300));
        QCOMPARE(food->text(), QStringLiteral("rice-"));
    }

    // Save pose keeps the focus: the next jog key jogs, it does not type into a food name.
    void afterSavePoseTheJogKeysStillJog()
    {
        panel_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(panel_.get()));
        chooseSlot(proto::kSlotRest);
        auto *save = find<QPushButton>("teach.save");
        QTest::mouseClick(save, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(find<QLabel>("teach.message")->text().startsWith(QStringLiteral("Saved")), 5000);
        QCOMPARE(QApplication::focusWidget(), save);
        QTest::keyClick(panel_.get(), Qt::Key_1);
        const int start = joint(1);
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Minus);
        QVERIFY(jointBecomes(1, start - 10));
        for (int b = 1; b <= proto::kMaxBowls; ++b)
            QVERIFY(!find<QLineEdit>(QStringLiteral("teach.food.%1").arg(b))->text().contains(QLatin1Char('-')));
    }

    void sliderJogs()
    {
        auto *slider = find<QSlider>("teach.slider.4");
        QCOMPARE(slider->minimum(), 0);
        QCOMPARE(slider->maximum(), 1800);
        QCOMPARE(find<QSlider>("teach.slider.2")->minimum(), 150); // arm.h's shoulder limit
        const int start = joint(4);
        slider->setFocus();
        QCOMPARE(panel_->selectedJoint(), 4);
        QTest::keyClick(slider, Qt::Key_PageUp); // the slider's own step: 5 degrees
        QVERIFY(jointBecomes(4, start + 50));
        QTRY_COMPARE(slider->value(), start + 50);
    }

    void tryAPoseThenSpoonUpKeepsPitchAndSave()
    {
        // Nobody at the sensor: with a person at the spoon the robot moves nothing (error:15,
        // atTheSpoonTheTryIsRefusedInWords), and this test jogs at the mouth.
        QVERIFY(static_cast<SimLink *>(conn_->link())->setPersonScript("away"));
        // Try the mouth pose: slowly, then the robot's speed is back.
        chooseSlot(proto::kSlotMouth);
        QSignalSpy sent(&c(), &RobotClient::lineSent);
        QTest::mouseClick(find<QPushButton>("teach.tryPose"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(c().state().value(proto::Setting::Speed), int16_t(20), 3000);
        const ServoPose mouth = poseOf(c().state(), proto::kSlotMouth);
        QVERIFY(armAt(mouth));
        QTRY_COMPARE_WITH_TIMEOUT(c().state().value(proto::Setting::Speed), int16_t(120), 3000);
        QStringList lines;
        for (const auto &args : sent)
            lines << args.at(0).toString();
        QVERIFY2(lines.contains("$speed=20") && lines.contains("$G mouth") && lines.contains("$speed=120"),
                 qPrintable(lines.join(", ")));

        // Up 1 cm: the tip rises 0.39 in, the spoon's pitch and the horizontal place are kept.
        const Calibration cal = calibrationOf(c().state());
        const ArmFrames before = forwardKinematics(poseOf(c().telemetry()), cal);
        auto *step = find<QComboBox>("teach.cartStep");
        QCOMPARE(step->currentIndex(), 1);
        // Near the mouth the robot jogs at its approach speed, here 20 deg/s whatever the factory
        // value, and this step takes more than the 500 ms one jog line lasts: the panel repeats
        // it until the arm is there. In real time, as the repeats are paced for it.
        QVERIFY(test::wait([&](auto cb) { c().send("$approach=20", cb); }).ok);
        auto *sim = static_cast<SimLink *>(conn_->link());
        QVERIFY(sim->setSpeed(1));
        QSignalSpy jogs(&c(), &RobotClient::lineSent);
        QTest::mouseClick(find<QPushButton>("teach.up"), Qt::LeftButton);
        QVERIFY(panel_->stepping());
        // Done when the panel stops repeating (a repeat a loaded machine sent too late for the
        // dead-man is sent again, so the step still ends where it was going).
        QTRY_VERIFY_WITH_TIMEOUT(!panel_->stepping() && idle(), 15000);
        QVERIFY(sim->setSpeed(20));
        QVERIFY2(jogs.count() > 3, qPrintable(QString::number(jogs.count()))); // repeated
        QVERIFY(holdsStill(300));
        const ArmFrames after = forwardKinematics(poseOf(c().telemetry()), cal);
        QVERIFY2(std::abs(after.tip.z() - before.tip.z() - 1.0 / 2.54) < 0.06,
                 qPrintable(QString::number(after.tip.z() - before.tip.z())));
        QVERIFY2(std::abs(after.pitch - before.pitch) < 0.3,
                 qPrintable(QStringLiteral("pitch %1 -> %2").arg(before.pitch).arg(after.pitch)));
        QVERIFY((after.tip - before.tip).head<2>().norm() < 0.06);

        // Towards the mouth from the mouth itself: refused, with core's reason shown.
        QTest::mouseClick(find<QPushButton>("teach.toward"), Qt::LeftButton);
        QTRY_VERIFY(find<QLabel>("teach.message")->text().contains("Not moved"));
        QVERIFY(find<QLabel>("teach.message")->text().contains("straight above"));

        // Save it as the mouth: checked, taught, and the robot holds it.
        const ServoPose here = poseOf(c().telemetry());
        QTest::mouseClick(find<QPushButton>("teach.save"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(find<QLabel>("teach.message")->text().startsWith("Saved"), 3000);
        QCOMPARE(poseOf(c().state(), proto::kSlotMouth), here);
        QVERIFY(test::wait([&](auto cb) { c().resync(cb); }).ok);
        QCOMPARE(poseOf(c().state(), proto::kSlotMouth), here);
        QVERIFY(find<QLabel>("teach.slotPose")->text().contains(formatTenths(here[1])));
        // ... and so does the console's profile.
        QCOMPARE(ConsoleModel::of(conn_.get())->profile().poses[proto::kSlotMouth][1], int(here[1]));

        // Kept on the robot: $W.
        QTest::mouseClick(find<QPushButton>("teach.store"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(find<QLabel>("teach.message")->text().startsWith("Stored"), 5000);
        QTRY_VERIFY(!(c().telemetry().flags & proto::kFlagUnsaved));
    }

    void aStepALateConsoleLetTimeOutStillEndsWhereItWasGoing()
    {
        // A loaded machine: the console sends its next repeat later than the 500 ms dead-man
        // while a spoon step is followed (here the simulated robot runs 600 ms at once, with no
        // line from the console in between), so the robot's jog times out. Nobody stopped it:
        // the panel sends it again, and the step still ends 1 cm up with the pitch kept.
        auto *sim = static_cast<SimLink *>(conn_->link());
        QVERIFY(sim->setPersonScript("away"));
        // At the slowest speed the step outlasts the 600 ms stall (at the factory 120 it does not).
        QVERIFY(test::wait([&](auto cb) { c().send("$speed=10", cb); }).ok);
        QVERIFY(test::wait([&](auto cb) { c().send("$approach=5", cb); }).ok); // at the mouth, jogs go at $approach
        c().goTo(proto::kSlotMouth);
        const ServoPose mouth = poseOf(c().state(), proto::kSlotMouth);
        QVERIFY(armAt(mouth));
        const Calibration cal = calibrationOf(c().state());
        const ArmFrames before = forwardKinematics(poseOf(c().telemetry()), cal);
        QVERIFY(sim->setSpeed(1));
        QSignalSpy events(&c(), &RobotClient::eventReceived);
        QTest::mouseClick(find<QPushButton>("teach.up"), Qt::LeftButton);
        QSignalSpy sent(&c(), &RobotClient::lineSent);
        QTRY_VERIFY_WITH_TIMEOUT(c().telemetry().state == proto::State::Jogging, 3000);
        // A repeat sent after this saw the robot jogging: the follow knows the jog is under way.
        const qsizetype seen = sent.count();
        QTRY_VERIFY_WITH_TIMEOUT(sent.count() > seen, 3000);
        QCOMPARE(c().telemetry().state, proto::State::Jogging);
        sim->advance(600);
        QTRY_VERIFY_WITH_TIMEOUT(!panel_->stepping() && idle(), 15000);
        QVERIFY(sim->setSpeed(20));
        bool timedOut = false;
        for (const auto &args : events)
            timedOut |= args.at(0).toString() == QLatin1String("jog timeout");
        QVERIFY2(timedOut, "the stall did not let the dead-man end the jog");
        const ArmFrames after = forwardKinematics(poseOf(c().telemetry()), cal);
        QVERIFY2(std::abs(after.tip.z() - before.tip.z() - 1.0 / 2.54) < 0.06,
                 qPrintable(QString::number(after.tip.z() - before.tip.z())));
        QVERIFY(std::abs(after.pitch - before.pitch) < 0.3);
        QVERIFY(holdsStill(300));
    }

    void saveBelowTheTableIsRefused()
    {
        const uint8_t spare = proto::bowlSlot(3, proto::Approach);
        QVERIFY(test::wait([&](auto cb) { c().setPose(spare, kNearTableApproach.data(), cb); }).ok);
        QVERIFY(test::wait([&](auto cb) { c().goTo(spare, cb); }).ok);
        QVERIFY(armAt(kNearTableApproach));

        const uint8_t b1 = proto::bowlSlot(0, proto::Approach);
        const ServoPose before = poseOf(c().state(), b1);
        chooseSlot(b1);
        QSignalSpy sent(&c(), &RobotClient::lineSent);
        QTest::mouseClick(find<QPushButton>("teach.save"), Qt::LeftButton);
        const QString message = find<QLabel>("teach.message")->text();
        QVERIFY2(message.startsWith("Not saved") && message.contains("below the table") && message.contains("bowl 1"),
                 qPrintable(message));
        QTest::qWait(200);
        QCOMPARE(sent.count(), 0); // nothing went to the robot
        QVERIFY(test::wait([&](auto cb) { c().resync(cb); }).ok);
        QCOMPARE(poseOf(c().state(), b1), before);
    }

    void foodNames()
    {
        auto *food = find<QLineEdit>("teach.food.2");
        QCOMPARE(food->text(), QStringLiteral("soup"));
        food->setFocus();
        food->selectAll();
        QTest::keyClicks(food, "Pea Soup!2"); // upper case folded, '!' and '2' refused
        QCOMPARE(food->text(), QStringLiteral("pea soup"));
        QVERIFY(food->hasAcceptableInput());
        // Neither unsaid, nor a name cut at its longest.
        auto *foodHint = find<QLabel>("teach.foodHint");
        QVERIFY2(foodHint->isVisible() && foodHint->text().contains("Bowl 2: kept as the robot hears it, \"pea soup\"") &&
                     foodHint->text().contains("Bowl 2: not taken: \"2\" cannot be in a food name"),
                 qPrintable(foodHint->text()));
        auto *longest = find<QLineEdit>("teach.food.3");
        longest->setFocus();
        longest->selectAll();
        QTest::keyClicks(longest, "strawberry yogurt"); // 17 letters: the 17th is refused
        QCOMPARE(longest->text(), QStringLiteral("strawberry yogur"));
        QCOMPARE(longest->text().size(), int(proto::kFoodNameMax));
        QVERIFY2(foodHint->text().contains(QStringLiteral("Bowl 3: not taken: A food name has at most %1 characters")
                                               .arg(proto::kFoodNameMax)),
                 qPrintable(foodHint->text()));
        longest->selectAll();
        QTest::keyClicks(longest, "yogurt"); // as it was
        auto *other = find<QLineEdit>("teach.food.4");
        other->setFocus();
        other->selectAll();
        QTest::keyClicks(other, "toast");
        QTest::mouseClick(find<QPushButton>("teach.sendFoods"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(QByteArray(c().state().foods[1]), QByteArray("pea soup"), 3000);
        QTRY_COMPARE_WITH_TIMEOUT(QByteArray(c().state().foods[3]), QByteArray("toast"), 3000);
        QCOMPARE(ConsoleModel::of(conn_.get())->profile().foods[1], QStringLiteral("pea soup"));

        // Enter sends one field; a trailing space is not a name yet.
        auto *third = find<QLineEdit>("teach.food.3");
        third->setFocus();
        third->selectAll();
        QTest::keyClicks(third, "jam ");
        QVERIFY(!third->hasAcceptableInput());
        QTest::keyClick(third, Qt::Key_Return);
        QTest::qWait(200);
        QCOMPARE(QByteArray(c().state().foods[2]), QByteArray("yogurt"));
        QTest::keyClick(third, Qt::Key_Backspace);
        QTest::keyClick(third, Qt::Key_Return);
        QTRY_COMPARE_WITH_TIMEOUT(QByteArray(c().state().foods[2]), QByteArray("jam"), 3000);

        // A name the robot would refuse: the reason beside the fields as it is typed, and on
        // sending the reason again and nothing sent.
        auto *first = find<QLineEdit>("teach.food.1");
        auto *hint = find<QLabel>("teach.foodHint");
        QVERIFY(hint->isHidden());
        QSignalSpy lines(&c(), &RobotClient::lineSent);
        for (const auto &[name, reason] : QList<QPair<QString, QString>>{
                 {"Stop", "\"stop\" is heard as a command"}, {"jam", "Bowl 3 has this name already"},
                 {"--", "at least one letter"}}) {
            first->setFocus();
            first->selectAll();
            QTest::keyClicks(first, name);
            QVERIFY2(hint->isVisible() && hint->text().startsWith("Bowl 1: ") && hint->text().contains(reason),
                     qPrintable(hint->text()));
            QTest::mouseClick(find<QPushButton>("teach.sendFoods"), Qt::LeftButton);
            const QString message = find<QLabel>("teach.message")->text();
            QVERIFY2(message.startsWith("Food names not sent: Food 1: ") && message.contains(reason), qPrintable(message));
        }
        first->selectAll();
        QTest::keyClick(first, Qt::Key_Delete);
        QVERIFY(hint->text().contains("needs a name"));
        QTest::keyClick(first, Qt::Key_Return);
        QTest::qWait(200);
        QCOMPARE(lines.count(), 0);
        QCOMPARE(QByteArray(c().state().foods[0]), QByteArray("rice"));

        // Bowls 1 and 2 trade names: fine once both are typed, and sent by way of a stand-in.
        QTest::keyClicks(first, "pea soup");
        QVERIFY(hint->text().contains("Bowl 2 has this name already"));
        auto *second = find<QLineEdit>("teach.food.2");
        second->setFocus();
        second->selectAll();
        QTest::keyClicks(second, "rice");
        QVERIFY(hint->isHidden());
        QTest::mouseClick(find<QPushButton>("teach.sendFoods"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(QByteArray(c().state().foods[1]), QByteArray("rice"), 3000);
        QCOMPARE(QByteArray(c().state().foods[0]), QByteArray("pea soup"));
        QVERIFY2(find<QLabel>("teach.message")->text().startsWith("The robot has the food names: bowl 1 \"pea soup\""),
                 qPrintable(find<QLabel>("teach.message")->text()));
        QCOMPARE(ConsoleModel::of(conn_.get())->profile().foods[1], QStringLiteral("rice"));
    }

    // The robot's refusal in words: with the person at the spoon nothing moves (error:15).
    void atTheSpoonTheTryIsRefusedInWords()
    {
        auto *sim = static_cast<SimLink *>(conn_->link());
        QVERIFY(sim->setPersonScript("away; until-mouth; z 40")); // comes to the spoon and stays
        QVERIFY(test::wait([&](auto cb) { c().goTo(proto::kSlotMouth, cb); }).ok);
        QVERIFY(armAt(poseOf(c().state(), proto::kSlotMouth)));
        QTRY_VERIFY_WITH_TIMEOUT(c().telemetry().flags & proto::kFlagPresent, 3000);
        chooseSlot(proto::kSlotRest);
        QTest::mouseClick(find<QPushButton>("teach.tryPose"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(find<QLabel>("teach.message")->text().contains("The person is at the spoon"), 3000);
        QVERIFY2(find<QLabel>("teach.message")->text().startsWith("The robot refused the try: "),
                 qPrintable(find<QLabel>("teach.message")->text()));
        QVERIFY(holdsStill(300));
        QCOMPARE(poseOf(c().telemetry()), poseOf(c().state(), proto::kSlotMouth));
        // A jog away from the face likewise.
        QTest::mouseClick(find<QPushButton>("teach.jogMinus.2"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(find<QLabel>("teach.message")->text().startsWith("The robot refused the jog: The person is at the spoon"), 3000);
        QVERIFY(holdsStill(300));
    }

    // A jog key held while the panel goes away: the focus moves while ~QWidget deletes the
    // children, after ~TeachPanel; the panel's focus handler must not run then (it did, on a
    // destroyed object), and the jog ends.
    void destroyedWhileAKeyIsHeldThenTheFocusMoves()
    {
        panel_.reset();
        QWidget window;
        auto *layout = new QVBoxLayout(&window);
        auto *elsewhere = new QLineEdit;
        elsewhere->setObjectName("elsewhere");
        auto *panel = new TeachPanel(conn_.get());
        layout->addWidget(elsewhere);
        layout->addWidget(panel);
        window.resize(900, 1000);
        window.show();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QTRY_VERIFY_WITH_TIMEOUT(panel->findChild<QGroupBox *>("teach.joints")->isEnabled(), 2000);
        auto *slider = panel->findChild<QSlider *>("teach.slider.1");
        QVERIFY(slider);
        slider->setFocus();
        QCOMPARE(QApplication::focusWidget(), slider);
        const int start = joint(1);
        QTest::keyPress(slider, Qt::Key_Right); // held: the jog repeats
        QTRY_VERIFY_WITH_TIMEOUT(joint(1) != start, 3000);
        QSignalSpy lines(&c(), &RobotClient::lineSent);
        QSignalSpy focus(qApp, &QApplication::focusChanged);
        delete panel; // the slider had the focus: it moves during the deletion
        QVERIFY(focus.count() > 0);
        elsewhere->setFocus();
        QTRY_VERIFY(elsewhere->hasFocus());
        QTest::qWait(200);
        for (const auto &args : lines)
            QVERIFY2(!args.at(0).toByteArray().startsWith("$J"), args.at(0).toByteArray().constData());
        QTRY_VERIFY_WITH_TIMEOUT(c().telemetry().state != proto::State::Jogging, 2000);
        QVERIFY(holdsStill());
    }

    void tryAWholeCycleSlowly()
    {
        find<QSpinBox>("teach.trySpeed")->setValue(30);
        QCOMPARE(QSettings().value("teach/trySpeed").toInt(), 30);
        auto *bowl = find<QComboBox>("teach.tryBowl");
        QCOMPARE(bowl->itemText(1), QStringLiteral("Bowl 2: soup"));
        QSignalSpy events(&c(), &RobotClient::eventReceived);
        QTest::mouseClick(find<QPushButton>("teach.tryCycle"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(c().state().value(proto::Setting::Speed), int16_t(30), 3000);
        QTRY_VERIFY_WITH_TIMEOUT(c().telemetry().state == proto::State::Scooping, 3000);
        auto seen = [&](const QString &e) {
            for (const auto &args : events)
                if (args.at(0).toString() == e)
                    return true;
            return false;
        };
        QTRY_VERIFY_WITH_TIMEOUT(seen("cycle 1 done"), 30000);
        QTRY_COMPARE_WITH_TIMEOUT(c().state().value(proto::Setting::Speed), int16_t(120), 3000);
        QVERIFY(find<QLabel>("teach.message")->text().contains("back to 120"));
    }

    void withoutARobot()
    {
        conn_->disconnectFromRobot();
        QTRY_VERIFY(!find<QGroupBox>("teach.joints")->isEnabled());
        QVERIFY(!find<QGroupBox>("teach.saveBox")->isEnabled());
        QVERIFY(find<QLabel>("teach.status")->text().contains("No robot"));
        panel_->setFocus();
        QTest::keyClick(panel_.get(), Qt::Key_Right); // nothing to send it to, nothing breaks
        panel_->startJog(1, 1, false);
        QVERIFY(panel_->grab().width() > 0);
    }

    void accessibleAndTranslatable()
    {
        for (QWidget *w : panel_->findChildren<QWidget *>()) {
            const bool control = qobject_cast<QAbstractButton *>(w) || qobject_cast<QSlider *>(w) ||
                                 qobject_cast<QLineEdit *>(w) || qobject_cast<QComboBox *>(w) ||
                                 qobject_cast<QAbstractSpinBox *>(w);
            if (control && !qobject_cast<QLineEdit *>(w->parentWidget()) &&
                !qobject_cast<QAbstractSpinBox *>(w->parentWidget()))
                QVERIFY2(!w->accessibleName().isEmpty(), qPrintable(w->objectName()));
        }
        test::MarkingTranslator marks{"spoonful::ui::TeachPanel"};
        QVERIFY(qApp->installTranslator(&marks));
        QTRY_VERIFY(find<QPushButton>("teach.save")->text().startsWith("«"));
        QVERIFY(find<QPushButton>("teach.up")->accessibleName().startsWith("«"));
        QVERIFY(find<QComboBox>("teach.slot")->itemText(0).startsWith("«"));
        QVERIFY(find<QLabel>("teach.status")->text().startsWith("«"));
        qApp->removeTranslator(&marks);
        QTRY_COMPARE(find<QPushButton>("teach.save")->text(), QStringLiteral("&Save pose"));

        // Usable when scaled: everything scrolls, so the panel asks for little room.
        QVERIFY(panel_->minimumSizeHint().width() < 640);
        QVERIFY(panel_->minimumSizeHint().height() < 400);
        const QImage shot = panel_->grab().toImage();
        QVERIFY(!shot.isNull());
        shot.save(QDir::temp().filePath("tst_teachpanel.png"));
    }
};

QTEST_MAIN(TestTeachPanel)
#include "tst_teachpanel.moc"
