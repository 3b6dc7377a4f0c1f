// tst_settingspanel.cpp - the Settings panel's real widgets against the in-process simulated
// robot (SimLink, 20x), offscreen, with the pose library in a temporary directory.
//
// A setting changed in the panel shows the difference banner (with its details), the upload
// sends it and saves it ($W): the banner goes, and a new simulated robot on the same EEPROM file
// holds the value. A change on the robot's side shows the banner again and "Take the robot's
// values" copies it. Profiles are created, switched, exported and imported through the panel's
// own file dialogs; a damaged file is reported with the store's message and left as it was.
// Then: ranges from the protocol, no robot, accessible names, a language change, a render.
#include <QtTest>

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFrame>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTranslator>
#include <QTreeWidget>

#include "connection.h"
#include "consolemodel.h"
#include "profile.h"
#include "robotclient.h"
#include "robotwait.h"
#include "settingspanel.h"
#include "simlink.h"
#include "testconfig.h"

using namespace spoonful;
using spoonful::ui::SettingsPanel;

namespace {

const QByteArray kDamaged = "{\"schema\": 2, \"name\": \"Ana\", \"poses\": [";

} // namespace

class TestSettingsPanel : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    std::unique_ptr<QTemporaryDir> store_;
    std::unique_ptr<Connection> conn_;
    std::unique_ptr<SettingsPanel> panel_;

    RobotClient &c() { return *conn_->client(); }
    ConsoleModel *model() { return ConsoleModel::of(conn_.get()); }
    template <typename T> T *find(const QString &name)
    {
        T *w = panel_->findChild<T *>(name);
        if (!w)
            qWarning() << "no widget" << name;
        return w;
    }
    QString eeprom() const { return dir_.filePath("settings.eeprom"); }
    bool connectSim()
    {
        SimLink::Options o;
        o.speed = 20;
        o.eepromPath = eeprom();
        conn_->connectTo(std::make_unique<SimLink>(o));
        return QTest::qWaitFor([&] { return c().status() == RobotClient::Status::Ready; }, 10000) &&
               QTest::qWaitFor([&] { return c().hasTelemetry() && c().telemetry().state == proto::State::Idle; }, 10000);
    }
    bool bannerShown() { return find<QFrame>("settings.banner")->isVisible(); }
    void typeInto(QAbstractSpinBox *box, const QString &text)
    {
        box->setFocus();
        box->selectAll();
        QTest::keyClicks(box, text);
        QTest::keyClick(box, Qt::Key_Return);
    }
    QFileDialog *dialog(const QString &name)
    {
        QFileDialog *d = nullptr;
        const bool shown = QTest::qWaitFor([&] { return (d = panel_->findChild<QFileDialog *>(name)) && d->isVisible(); }, 3000);
        return shown ? d : nullptr;
    }

private slots:
    void initTestCase()
    {
        QVERIFY(!spoonful::testing::ownConfiguration(QStringLiteral("tst_settingspanel")).isEmpty());
        QVERIFY(dir_.isValid());
    }
    void init()
    {
        QSettings().clear();
        QFile::remove(eeprom());
        store_.reset(new QTemporaryDir);
        QFile bad(store_->filePath("ana-bed.json"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write(kDamaged);
        bad.close();
        conn_.reset(new Connection);
        model()->setStoreDirectory(store_->path());
        QVERIFY(connectSim());
        panel_.reset(new SettingsPanel(conn_.get()));
        panel_->resize(900, 1000);
        panel_->show();
        QVERIFY(QTest::qWaitForWindowExposed(panel_.get()));
    }
    void cleanup()
    {
        panel_.reset();
        conn_.reset();
    }

    void differenceBannerAndUpload()
    {
        // A first start with a blank robot: a profile holding the robot's values, no banner.
        QCOMPARE(find<QComboBox>("settings.profile")->currentText(), QStringLiteral("My robot"));
        QVERIFY(!bannerShown());
        QVERIFY(find<QLabel>("settings.robot")->text().contains("holds this profile"));
        auto *speed = find<QSpinBox>("settings.value.speed");
        QCOMPARE(speed->value(), 120);

        typeInto(speed, "45");
        QCOMPARE(model()->profile().value(proto::Setting::Speed), 45);
        QTRY_VERIFY(bannerShown());
        QCOMPARE(find<QLabel>("settings.bannerText")->text(), QStringLiteral("1 difference with the robot"));
        auto *details = find<QTreeWidget>("settings.differences");
        QTest::mouseClick(find<QPushButton>("settings.details"), Qt::LeftButton);
        QVERIFY(details->isVisible());
        QCOMPARE(details->topLevelItemCount(), 1);
        // In the settings panel's words (its label for the field), the robot's name in the tooltip.
        QCOMPARE(details->topLevelItem(0)->text(0), QStringLiteral("Servo speed"));
        QCOMPARE(details->topLevelItem(0)->toolTip(0), QStringLiteral("setting speed"));
        // In the units the form shows, not the robot's raw numbers.
        QCOMPARE(details->topLevelItem(0)->text(1), QStringLiteral("45 deg/s"));
        QCOMPARE(details->topLevelItem(0)->text(2), QStringLiteral("120 deg/s"));
        QCOMPARE(c().state().value(proto::Setting::Speed), int16_t(120)); // nothing sent by itself

        // Two more: a calibration direction and the table plane (in inches).
        auto *dir2 = find<QComboBox>("settings.value.dir2");
        dir2->setFocus();
        QTest::keyClick(dir2, Qt::Key_Down); // +1 -> -1
        QCOMPARE(model()->profile().value(proto::Setting::Dir2), -1);
        QTest::keyClick(dir2, Qt::Key_Up);
        QCOMPARE(model()->profile().value(proto::Setting::Dir2), 1);
        typeInto(find<QDoubleSpinBox>("settings.value.table"), "-0.5");
        QCOMPARE(model()->profile().value(proto::Setting::Table), -5);
        typeInto(find<QSpinBox>("settings.value.wait"), "30");
        QTRY_COMPARE(find<QLabel>("settings.bannerText")->text(), QStringLiteral("3 differences with the robot"));
        QStringList words;
        for (int i = 0; i < details->topLevelItemCount(); ++i)
            words << details->topLevelItem(i)->text(0);
        QCOMPARE(words, QStringList({"Servo speed", "Wait at the mouth (0: for ever)",
                                     "Table plane (height in the base frame)"}));
        QCOMPARE(details->topLevelItem(1)->text(1), QStringLiteral("30 s"));
        QCOMPARE(details->topLevelItem(2)->text(1), QStringLiteral("-0.5 in")); // tenths of an inch on the robot
        // Said again in the language chosen (here a marking one) with the panel's own words.
        {
            test::MarkingTranslator marks{"spoonful::ui::SettingsPanel"};
            QVERIFY(qApp->installTranslator(&marks));
            QTRY_COMPARE(details->topLevelItem(0)->text(0), QStringLiteral("«Servo speed:»"));
            qApp->removeTranslator(&marks);
            QTRY_COMPARE(details->topLevelItem(0)->text(0), QStringLiteral("Servo speed"));
        }

        QTest::mouseClick(find<QPushButton>("settings.upload"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(find<QLabel>("settings.message")->text().startsWith("Uploaded"), 10000);
        QVERIFY(!bannerShown());
        QCOMPARE(c().state().value(proto::Setting::Speed), int16_t(45));

        // In the EEPROM: a new robot on the same file has the values, and the banner stays away.
        conn_->disconnectFromRobot();
        QTRY_VERIFY(find<QLabel>("settings.robot")->text().contains("No robot"));
        QVERIFY(!find<QPushButton>("settings.upload")->isEnabled());
        QVERIFY(connectSim());
        QCOMPARE(c().state().value(proto::Setting::Speed), int16_t(45));
        QCOMPARE(c().state().value(proto::Setting::Table), int16_t(-5));
        QCOMPARE(c().state().value(proto::Setting::Wait), int16_t(30));
        QTRY_VERIFY(find<QLabel>("settings.robot")->text().contains("holds this profile"));
        QVERIFY(!bannerShown());
    }

    // The food fields: a name the robot would refuse stays out of the profile with the reason;
    // bowls 1 and 2 trade names, which one edit at a time could not do, and the upload sends it.
    void foodNamesSwappedAndRefused()
    {
        auto *first = find<QLineEdit>("settings.food.1");
        auto *second = find<QLineEdit>("settings.food.2");
        auto *hint = find<QLabel>("settings.foodHint");
        QCOMPARE(first->text(), QStringLiteral("rice"));
        QVERIFY(hint->isHidden());
        auto type = [](QLineEdit *field, const QString &text) {
            field->setFocus();
            field->selectAll();
            QTest::keyClicks(field, text);
        };
        type(first, "Halt");
        QVERIFY2(hint->isVisible() && hint->text().startsWith("Bowl 1: \"halt\" is heard as a command"),
                 qPrintable(hint->text()));
        QTest::keyClick(first, Qt::Key_Return);
        QVERIFY2(find<QLabel>("settings.message")->text().startsWith("Not changed yet: Food 1: "),
                 qPrintable(find<QLabel>("settings.message")->text()));
        QCOMPARE(model()->profile().foods[0], QStringLiteral("rice"));

        type(first, "soup");
        QVERIFY(hint->text().contains("Bowl 2 has this name already"));
        QTest::keyClick(first, Qt::Key_Return);
        QCOMPARE(model()->profile().foods[0], QStringLiteral("rice")); // the swap is half typed
        type(second, "rice");
        QVERIFY(hint->isHidden());
        QTest::keyClick(second, Qt::Key_Return);
        QCOMPARE(model()->profile().foods[0], QStringLiteral("soup"));
        QCOMPARE(model()->profile().foods[1], QStringLiteral("rice"));
        QTRY_COMPARE(find<QLabel>("settings.bannerText")->text(), QStringLiteral("2 differences with the robot"));

        QTest::mouseClick(find<QPushButton>("settings.upload"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(find<QLabel>("settings.message")->text().startsWith("Uploaded"), 10000);
        QVERIFY2(find<QLabel>("settings.message")->text().contains("2 change(s)"),
                 qPrintable(find<QLabel>("settings.message")->text()));
        QCOMPARE(QByteArray(c().state().foods[0]), QByteArray("soup"));
        QCOMPARE(QByteArray(c().state().foods[1]), QByteArray("rice"));
        QVERIFY(!bannerShown());
    }

    void takeTheRobotsValues()
    {
        QVERIFY(!bannerShown());
        // Someone changed the robot (a terminal, another console): shown, not overwritten.
        QVERIFY(test::wait([&](auto cb) { c().setSetting(proto::Setting::Presence, 60, cb); }).ok);
        QVERIFY(test::wait([&](auto cb) { c().setFood(0, "porridge", cb); }).ok);
        QTRY_VERIFY(bannerShown());
        QCOMPARE(find<QLabel>("settings.bannerText")->text(), QStringLiteral("2 differences with the robot"));
        QVERIFY(find<QLabel>("settings.robot")->text().contains("other values"));
        QCOMPARE(find<QSpinBox>("settings.value.presence")->value(), 80); // the profile's
        QTest::mouseClick(find<QPushButton>("settings.takeRobot"), Qt::LeftButton);
        QVERIFY(!bannerShown());
        QCOMPARE(find<QSpinBox>("settings.value.presence")->value(), 60);
        QCOMPARE(model()->profile().foods[0], QStringLiteral("porridge"));
        QCOMPARE(model()->store().load(model()->profileId()).profile->value(proto::Setting::Presence), 60);
        QCOMPARE(c().state().value(proto::Setting::Presence), int16_t(60));
    }

    void profilesCreateSwitchExportImport()
    {
        // The damaged file is reported with the store's message, and left alone.
        auto *library = find<QLabel>("settings.library");
        QVERIFY(!library->isVisible()); // on the third page, "Profile, lock and firmware"
        panel_->showPageOf(library);
        QVERIFY(library->isVisible());
        QVERIFY2(library->text().contains("ana-bed.json"), qPrintable(library->text()));

        auto *combo = find<QComboBox>("settings.profile");
        QCOMPARE(combo->count(), 1);
        auto *newName = find<QLineEdit>("settings.newName");
        newName->setFocus();
        QTest::keyClicks(newName, "Night");
        auto *from = find<QComboBox>("settings.newFrom");
        from->setCurrentIndex(2); // factory defaults
        QTest::mouseClick(find<QPushButton>("settings.create"), Qt::LeftButton);
        QCOMPARE(combo->count(), 2);
        QCOMPARE(combo->currentText(), QStringLiteral("Night"));
        QCOMPARE(QSettings().value("settings/lastProfile").toString(), QStringLiteral("night"));
        typeInto(find<QSpinBox>("settings.value.presence"), "55");
        QTRY_VERIFY(bannerShown());

        // Rename: the display name changes, the file stays.
        auto *name = find<QLineEdit>("settings.name");
        name->setFocus();
        name->selectAll();
        QTest::keyClicks(name, "Night in bed");
        QTest::keyClick(name, Qt::Key_Return);
        QTRY_COMPARE(combo->currentText(), QStringLiteral("Night in bed"));
        QCOMPARE(model()->profileId(), QStringLiteral("night"));

        // Switch back by keyboard: the other profile's values, no banner.
        combo->setFocus();
        const int mine = combo->findData("my-robot");
        QTest::keyClick(combo, mine < combo->currentIndex() ? Qt::Key_Up : Qt::Key_Down);
        QCOMPARE(model()->profileId(), QStringLiteral("my-robot"));
        QCOMPARE(find<QSpinBox>("settings.value.presence")->value(), 80);
        QVERIFY(!bannerShown());
        QTest::keyClick(combo, mine < combo->currentIndex() ? Qt::Key_Up : Qt::Key_Down);
        QCOMPARE(model()->profileId(), QStringLiteral("night"));
        QCOMPARE(find<QSpinBox>("settings.value.presence")->value(), 55);

        // Export through the panel's dialog, then import the file back: a new profile, equal.
        QTemporaryDir out;
        const QString file = out.filePath("night.json");
        QTest::mouseClick(find<QPushButton>("settings.export"), Qt::LeftButton);
        QFileDialog *d = dialog("settings.exportDialog");
        QVERIFY(d);
        d->selectFile(file);
        static_cast<QDialog *>(d)->accept(); // QFileDialog's own accept() checks the file
        QTRY_VERIFY(QFile::exists(file));
        QVERIFY(find<QLabel>("settings.message")->text().startsWith("Exported"));

        QTest::mouseClick(find<QPushButton>("settings.import"), Qt::LeftButton);
        d = dialog("settings.importDialog");
        QVERIFY(d);
        d->selectFile(file);
        static_cast<QDialog *>(d)->accept(); // QFileDialog's own accept() checks the file
        // The imported copy gets an id of its own, from its (renamed) display name.
        QTRY_COMPARE(model()->profileId(), QStringLiteral("night-in-bed"));
        QCOMPARE(combo->count(), 3);
        QCOMPARE(combo->currentData().toString(), QStringLiteral("night-in-bed"));
        QCOMPARE(find<QSpinBox>("settings.value.presence")->value(), 55);
        Profile a = *model()->store().load("night").profile, b = *model()->store().load("night-in-bed").profile;
        a.id = b.id;
        QVERIFY(a == b);

        // A bad file: the store's message, nothing imported, the file untouched.
        panel_->importFrom(store_->filePath("ana-bed.json"));
        const QString message = find<QLabel>("settings.message")->text();
        QVERIFY2(message.startsWith("Not imported") && message.contains("ana-bed.json"), qPrintable(message));
        QCOMPARE(combo->count(), 3);
        QFile bad(store_->filePath("ana-bed.json"));
        QVERIFY(bad.open(QIODevice::ReadOnly));
        QCOMPARE(bad.readAll(), kDamaged);

        // A new console opens the profile used last.
        panel_.reset();
        Connection other;
        ConsoleModel::of(&other)->setStoreDirectory(store_->path());
        SettingsPanel again(&other);
        QCOMPARE(again.findChild<QComboBox *>("settings.profile")->currentData().toString(), QStringLiteral("night-in-bed"));
    }

    void editorsFollowTheProtocol()
    {
        for (int i = 0; i < proto::kNumericSettings; ++i) {
            const auto s = proto::Setting(i);
            const proto::SettingRange r = proto::settingRange(s);
            QWidget *w = find<QWidget>(QStringLiteral("settings.value.") + settingName(s));
            QVERIFY2(w, qPrintable(settingName(s)));
            if (auto *b = qobject_cast<QSpinBox *>(w)) {
                QCOMPARE(b->minimum(), int(r.min));
                QCOMPARE(b->maximum(), int(r.max));
            } else if (auto *d = qobject_cast<QDoubleSpinBox *>(w)) {
                QCOMPARE(qRound(d->minimum() * 10), int(r.min));
                QCOMPARE(qRound(d->maximum() * 10), int(r.max));
            } else {
                // A list of what each value means (+1 / -1, no switch / one / two, gestures off / on):
                // every value in the protocol's range that the robot takes, once.
                auto *c = qobject_cast<QComboBox *>(w);
                QVERIFY2(c, qPrintable(settingName(s)));
                QList<int> values, valid;
                for (int k = 0; k < c->count(); ++k)
                    values << c->itemData(k).toInt();
                for (int v = r.min; v <= r.max; ++v)
                    if (validValue(s, v))
                        valid << v;
                std::sort(values.begin(), values.end());
                QCOMPARE(values, valid);
            }
        }
        // The slower approach can be set down to its minimum of 5 but no lower.
        auto *approach = find<QSpinBox>("settings.value.approach");
        typeInto(approach, "3");
        QCOMPARE(model()->profile().value(proto::Setting::Approach),
                 proto::settingDefault(proto::Setting::Approach)); // the factory value stays
        typeInto(approach, "5");
        QCOMPARE(model()->profile().value(proto::Setting::Approach), 5);
    }

    // Every row of the difference table in the words the panels use: a setting as the settings
    // form labels it, a pose as the Teach panel lists it, a food as its field is named.
    void differenceWords()
    {
        Profile console = Profile::defaults(), robot = console;
        console.poses[proto::kSlotMouth][0] += 5;
        console.poses[2 + proto::kPhases + proto::Dip][1] += 5; // bowl 2's dip
        console.setValue(proto::Setting::Drawback, robot.value(proto::Setting::Drawback) + 100);
        console.setValue(proto::Setting::Off3, robot.value(proto::Setting::Off3) + 1);
        console.foods[1] = QStringLiteral("pea soup");
        QStringList labels, keys;
        for (const Difference &d : diff(console, robot))
            labels << d.label, keys << d.what;
        QCOMPARE(labels, QStringList({"Mouth", "Bowl 2: dip", "Draw-back time", "Elbow offset", "Food in bowl 2"}));
        QCOMPARE(keys, QStringList({"pose mouth", "pose b2.dip", "setting drawback", "setting off3", "food 2"}));
        for (int i = 0; i < proto::kNumericSettings; ++i) {
            const QString label = settingLabel(proto::Setting(i));
            QVERIFY2(!label.contains('&') && !label.endsWith(':') && label != settingName(proto::Setting(i)),
                     qPrintable(label));
            QCOMPARE(find<QWidget>("settings.value." + settingName(proto::Setting(i)))->accessibleName(), label);
        }
    }

    void accessibleAndTranslatable()
    {
        for (QWidget *w : panel_->findChildren<QWidget *>()) {
            const bool control = qobject_cast<QAbstractButton *>(w) || qobject_cast<QLineEdit *>(w) ||
                                 qobject_cast<QComboBox *>(w) || qobject_cast<QAbstractSpinBox *>(w) ||
                                 qobject_cast<QTreeWidget *>(w);
            if (control && !qobject_cast<QAbstractSpinBox *>(w->parentWidget()))
                QVERIFY2(!w->accessibleName().isEmpty(), qPrintable(w->objectName()));
        }
        test::MarkingTranslator marks{"spoonful::ui::SettingsPanel"};
        QVERIFY(qApp->installTranslator(&marks));
        QTRY_VERIFY(find<QPushButton>("settings.upload")->text().startsWith("«"));
        QVERIFY(find<QLabel>("settings.robot")->text().startsWith("«"));
        QVERIFY(find<QComboBox>("settings.newFrom")->itemText(0).startsWith("«"));
        qApp->removeTranslator(&marks);
        QTRY_COMPARE(find<QPushButton>("settings.upload")->text(), QStringLiteral("&Upload to robot"));
        QVERIFY(panel_->minimumSizeHint().width() < 640);
        const QImage shot = panel_->grab().toImage();
        QVERIFY(!shot.isNull());
        shot.save(QDir::temp().filePath("tst_settingspanel.png"));
    }
};

QTEST_MAIN(TestSettingsPanel)
#include "tst_settingspanel.moc"
