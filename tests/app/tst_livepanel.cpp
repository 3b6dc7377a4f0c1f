// tst_livepanel.cpp - the Live panel against the simulated robot (SimLink, 20x), offscreen.
//
// A whole feed ($F 1) is watched through the widgets only: the ZX plot gains points, breaks
// where nothing is in range and carries the presence threshold; the joint numbers follow the
// telemetry; the arm drawing's tip is core forward kinematics of the telemetry under the
// robot's calibration; the state label walks through the cycle; the spoon's x, y, z series
// grow. Then: greyed without a robot, bad samples, the window preference, a runtime language
// change, light and dark renders (saved to /tmp), and the cost of 1000 samples.
#include <QtTest>

#include <QApplication>
#include <QLabel>
#include <QProgressBar>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTranslator>

#include <cmath>

#include "armview.h"
#include "connection.h"
#include "robotwait.h"
#include "armgeometry.h"
#include "livepanel.h"
#include "simlink.h"
#include "traceplot.h"
#include "testconfig.h"

using namespace spoonful;
using spoonful::ui::LivePanel;

namespace {

QString degrees(int16_t tenths) { return QStringLiteral("%1°").arg(QLocale().toString(tenths / 10.0, 'f', 1)); }

bool hasGapBetweenReadings(const QVector<QPointF> &points)
{
    // real ... NaN ... real, or NaN ... real ... NaN: the line stops and goes on.
    int changes = 0;
    for (int i = 1; i < points.size(); ++i)
        if (std::isnan(points[i].y()) != std::isnan(points[i - 1].y()))
            ++changes;
    return changes >= 2;
}

// Average lightness 0-255 and number of distinct colours of an image.
void imageStats(const QImage &image, double &lightness, int &colours)
{
    QSet<QRgb> seen;
    double sum = 0;
    int n = 0;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2) {
            const QRgb c = image.pixel(x, y);
            seen.insert(c);
            sum += QColor(c).lightness();
            ++n;
        }
    lightness = n ? sum / n : 0;
    colours = seen.size();
}

QPalette darkPalette()
{
    QPalette p;
    p.setColor(QPalette::Window, QColor(0x2b, 0x2b, 0x2b));
    p.setColor(QPalette::WindowText, QColor(0xe0, 0xe0, 0xe0));
    p.setColor(QPalette::Base, QColor(0x1e, 0x1e, 0x1e));
    p.setColor(QPalette::AlternateBase, QColor(0x32, 0x32, 0x32));
    p.setColor(QPalette::Text, QColor(0xe0, 0xe0, 0xe0));
    p.setColor(QPalette::Button, QColor(0x3a, 0x3a, 0x3a));
    p.setColor(QPalette::ButtonText, QColor(0xe0, 0xe0, 0xe0));
    p.setColor(QPalette::Highlight, QColor(0x3d, 0xae, 0xe9));
    p.setColor(QPalette::HighlightedText, Qt::black);
    p.setColor(QPalette::Light, QColor(0x50, 0x50, 0x50));
    p.setColor(QPalette::Midlight, QColor(0x45, 0x45, 0x45));
    p.setColor(QPalette::Mid, QColor(0x60, 0x60, 0x60));
    p.setColor(QPalette::Dark, QColor(0x90, 0x90, 0x90));
    p.setColor(QPalette::PlaceholderText, QColor(0x90, 0x90, 0x90));
    p.setColor(QPalette::Disabled, QPalette::Text, QColor(0x70, 0x70, 0x70));
    p.setColor(QPalette::Disabled, QPalette::WindowText, QColor(0x70, 0x70, 0x70));
    return p;
}

proto::Telemetry sample(proto::State state, uint8_t flags, const ServoPose &pose, uint16_t z)
{
    proto::Telemetry t{};
    t.state = state;
    t.flags = flags;
    std::copy(pose.begin(), pose.end(), t.joints);
    t.z = z;
    return t;
}

} // namespace

class TestLivePanel : public QObject {
    Q_OBJECT

    QString config_; // this program's own configuration directory

    template <typename T>
    static T *find(QWidget &root, const char *name)
    {
        T *w = root.findChild<T *>(QLatin1String(name));
        if (!w)
            qWarning() << "no widget" << name;
        return w;
    }

private slots:
    void initTestCase()
    {
        config_ = spoonful::testing::ownConfiguration(QStringLiteral("tst_livepanel"));
        QVERIFY(!config_.isEmpty());
    }

    void noRobot()
    {
        Connection connection;
        LivePanel panel(&connection);
        panel.resize(1000, 700);
        panel.show();
        auto *banner = find<QLabel>(panel, "liveBanner");
        auto *content = find<QWidget>(panel, "liveContent");
        QVERIFY(banner && content);
        QVERIFY(!banner->isHidden());
        QCOMPARE(banner->text(), QStringLiteral("No robot connected"));
        QVERIFY(!find<QLabel>(panel, "liveState")->isEnabled());
        QVERIFY(!find<QProgressBar>(panel, "liveJointGauge0")->isEnabled());
        QVERIFY(find<QSpinBox>(panel, "liveWindow")->isEnabled()); // a preference, robot or not
        QVERIFY(!panel.armView()->hasPose());
        QVERIFY(std::isnan(panel.armView()->tipPosition().x()));
        const QImage image = panel.grab().toImage();
        QVERIFY(!image.isNull());
        image.save(QStringLiteral("/tmp/livepanel-norobot.png"));
        // At 200% a 1920x1080 screen is 960x540 logical pixels; the window's tabs and Stop bar
        // need some of that.
        qInfo() << "minimum size" << panel.minimumSizeHint() << "at device pixel ratio"
                << panel.devicePixelRatioF();
        QVERIFY(panel.minimumSizeHint().width() <= 900 && panel.minimumSizeHint().height() <= 470);
    }

    void watchesAFeed()
    {
        Connection connection;
        LivePanel panel(&connection);
        panel.resize(1280, 860);
        panel.show();
        RobotClient *client = connection.client();

        auto *banner = find<QLabel>(panel, "liveBanner");
        auto *content = find<QWidget>(panel, "liveContent");
        auto *stateLabel = find<QLabel>(panel, "liveState");
        auto *bowlLabel = find<QLabel>(panel, "liveBowl");
        auto *distanceLabel = find<QLabel>(panel, "liveDistance");
        auto *presenceLabel = find<QLabel>(panel, "livePresence");
        auto *distancePlot = find<ui::TracePlot>(panel, "liveDistancePlot");
        auto *spoonPlot = find<ui::TracePlot>(panel, "liveSpoonPlot");
        auto *armView = find<ui::ArmView>(panel, "liveArmView");
        QVERIFY(banner && content && stateLabel && bowlLabel && distanceLabel && presenceLabel &&
                distancePlot && spoonPlot && armView);
        QLabel *jointValues[proto::kJoints];
        QProgressBar *gauges[proto::kJoints];
        for (int j = 0; j < proto::kJoints; ++j) {
            jointValues[j] = panel.findChild<QLabel *>(QStringLiteral("liveJointValue%1").arg(j));
            gauges[j] = panel.findChild<QProgressBar *>(QStringLiteral("liveJointGauge%1").arg(j));
            QVERIFY(jointValues[j] && gauges[j]);
            QCOMPARE(gauges[j]->minimum(), int(arm::jointMin(uint8_t(j))));
            QCOMPARE(gauges[j]->maximum(), int(arm::jointMax(uint8_t(j))));
        }

        SimLink::Options options;
        options.speed = 20;
        connection.connectTo(std::make_unique<SimLink>(options));
        QTRY_VERIFY_WITH_TIMEOUT(client->status() == RobotClient::Status::Ready, 20000);
        QVERIFY(banner->isHidden());
        QVERIFY(stateLabel->isEnabled() && gauges[0]->isEnabled());
        QTRY_COMPARE_WITH_TIMEOUT(stateLabel->text(), LivePanel::stateText(proto::State::Idle), 20000);

        // The threshold line sits at the robot's presence setting, and follows it.
        const int presence = client->state().value(proto::Setting::Presence);
        QCOMPARE(distancePlot->referenceValue(0), double(presence));
        bool set = false;
        client->setSetting(proto::Setting::Presence, presence + 20, [&](const RobotResult &r) { set = r.ok; });
        QTRY_VERIFY_WITH_TIMEOUT(set, 10000);
        QCOMPARE(distancePlot->referenceValue(0), double(presence + 20));
        QCOMPARE(distancePlot->referenceValue(1), double(client->state().value(proto::Setting::MouthZ)));

        // The taught poses are drawn where forward kinematics puts them.
        const Calibration cal = calibrationOf(client->state());
        QCOMPARE(armView->markerCount(), 2 + int(proto::kPhases) * client->state().value(proto::Setting::Bowls));
        for (int i = 0; i < armView->markerCount(); ++i) {
            QVERIFY(!armView->markerLabel(i).isEmpty());
            QVERIFY(armView->markerTip(i).allFinite());
        }
        ServoPose mouth;
        std::copy(client->state().pose(proto::kSlotMouth), client->state().pose(proto::kSlotMouth) + 6, mouth.begin());
        QVERIFY((armView->markerTip(1) - forwardKinematics(mouth, cal).tip).norm() < 1e-9);
        QCOMPARE(armView->markerLabel(1), QStringLiteral("mouth"));
        QCOMPARE(armView->table(), client->state().value(proto::Setting::Table) / 10.0);

        const int zxBefore = distancePlot->realPointCount(0);
        const int xyzBefore[3] = {spoonPlot->realPointCount(0), spoonPlot->realPointCount(1),
                                  spoonPlot->realPointCount(2)};

        // Every sample, checked against what the widgets show right after the panel saw it.
        QStringList states, bowls;
        int samples = 0, labelMismatches = 0, gaugeMismatches = 0, tipMismatches = 0, plotMismatches = 0,
            nothingInRange = 0, distanceMismatches = 0, presentSamples = 0;
        double worstTip = 0;
        bool rendered = false;
        auto watch = connect(client, &RobotClient::telemetryReceived, this, [&](const proto::Telemetry &t) {
            ++samples;
            if (states.isEmpty() || states.last() != stateLabel->text())
                states << stateLabel->text();
            if (bowls.isEmpty() || bowls.last() != bowlLabel->text())
                bowls << bowlLabel->text();
            ServoPose pose;
            for (int j = 0; j < proto::kJoints; ++j) {
                pose[j] = t.joints[j];
                if (jointValues[j]->text() != degrees(t.joints[j]))
                    ++labelMismatches;
                if (gauges[j]->value() != t.joints[j])
                    ++gaugeMismatches;
            }
            const Eigen::Vector3d expected = forwardKinematics(pose, cal).tip;
            const double error = (armView->tipPosition() - expected).norm();
            worstTip = std::max(worstTip, error);
            if (!(error < 1e-9))
                ++tipMismatches;
            // The newest point of each xyz series is this sample's tip.
            for (int axis = 0; axis < 3; ++axis) {
                const QVector<QPointF> pts = spoonPlot->points(axis);
                if (pts.isEmpty() || std::abs(pts.back().y() - expected[axis]) > 1e-9)
                    ++plotMismatches;
            }
            const QVector<QPointF> zx = distancePlot->points(0);
            if (t.z == proto::kNoDistance) {
                ++nothingInRange;
                if (zx.isEmpty() || !std::isnan(zx.back().y()))
                    ++plotMismatches;
                if (distanceLabel->text() != QStringLiteral("Distance: nothing in range"))
                    ++distanceMismatches;
            } else if (zx.isEmpty() || zx.back().y() != t.z) {
                ++plotMismatches;
            }
            if (t.flags & proto::kFlagPresent) {
                ++presentSamples;
                if (presenceLabel->text() != QStringLiteral("Someone is at the spoon"))
                    ++labelMismatches;
            }
            // A render in the middle of the spoonful, light and dark, to look at.
            if (!rendered && t.state == proto::State::Eating) {
                rendered = true;
                panel.grab().save(QStringLiteral("/tmp/livepanel-light.png"));
                const QPalette light = qApp->palette();
                qApp->setPalette(darkPalette());
                QCoreApplication::sendPostedEvents(); // the palette reaches the widgets
                panel.grab().save(QStringLiteral("/tmp/livepanel-dark.png"));
                qApp->setPalette(light);
                QCoreApplication::sendPostedEvents();
            }
        });

        bool fed = false;
        client->feed(0, [&](const RobotResult &r) { fed = r.ok; });
        QTRY_VERIFY_WITH_TIMEOUT(fed, 10000);
        const QString idle = LivePanel::stateText(proto::State::Idle);
        QTRY_VERIFY_WITH_TIMEOUT(states.contains(LivePanel::stateText(proto::State::Returning)) &&
                                     states.last() == idle,
                                 60000);
        disconnect(watch);
        qInfo().noquote() << "states:" << states.join(QStringLiteral(" > "));
        qInfo().noquote() << "bowl:" << bowls.join(QStringLiteral(" > "));

        // The cycle's states, in order.
        const QList<proto::State> cycle = {proto::State::Scooping, proto::State::Carrying,
                                           proto::State::Approaching, proto::State::AtMouth,
                                           proto::State::Eating, proto::State::Returning, proto::State::Idle};
        int at = 0;
        for (proto::State s : cycle) {
            const int found = states.indexOf(LivePanel::stateText(s), at);
            QVERIFY2(found >= 0, qPrintable(LivePanel::stateText(s) + " missing from " + states.join(", ")));
            at = found + 1;
        }
        QVERIFY(bowls.contains(QStringLiteral("Bowl 1: rice")));
        QCOMPARE(bowls.last(), QStringLiteral("Last spoonful: bowl 1 (rice)"));

        QVERIFY(samples > 100);
        QCOMPARE(labelMismatches, 0);
        QCOMPARE(gaugeMismatches, 0);
        QVERIFY2(tipMismatches == 0, qPrintable(QStringLiteral("worst tip error %1 in").arg(worstTip)));
        QCOMPARE(plotMismatches, 0);
        QCOMPARE(distanceMismatches, 0);
        QVERIFY(presentSamples > 0);

        // The ZX plot grew, shows gaps for "nothing in range" and never the 4095 marker.
        QVERIFY(nothingInRange > 0);
        QVERIFY(distancePlot->realPointCount(0) > zxBefore);
        const QVector<QPointF> zx = distancePlot->points(0);
        QVERIFY(hasGapBetweenReadings(zx));
        for (const QPointF &p : zx)
            QVERIFY(std::isnan(p.y()) || (p.y() >= 0 && p.y() <= 240));
        for (int axis = 0; axis < 3; ++axis)
            QVERIFY(spoonPlot->realPointCount(axis) > xyzBefore[axis] + 100);

        // The renders are real pictures, and the dark one is dark.
        QVERIFY(rendered);
        QImage light(QStringLiteral("/tmp/livepanel-light.png")), dark(QStringLiteral("/tmp/livepanel-dark.png"));
        QVERIFY(!light.isNull() && !dark.isNull());
        QCOMPARE(light.size(), panel.size() * panel.devicePixelRatioF());
        double lightL = 0, darkL = 0;
        int lightColours = 0, darkColours = 0;
        imageStats(light, lightL, lightColours);
        imageStats(dark, darkL, darkColours);
        qInfo() << "render lightness light" << lightL << "dark" << darkL << "colours" << lightColours << darkColours;
        QVERIFY(lightColours > 20 && darkColours > 20);
        QVERIFY(lightL > 150 && darkL < 100);

        // Small (a 1080p screen at 200%, less the window's own bars): still readable.
        const QSize size = panel.size();
        panel.resize(900, 470);
        panel.grab().save(QStringLiteral("/tmp/livepanel-small.png"));
        panel.resize(size);

        // Joint numbers match the latest telemetry also after the run.
        for (int j = 0; j < proto::kJoints; ++j)
            QCOMPARE(jointValues[j]->text(), degrees(client->telemetry().joints[j]));

        // Gone: greyed, said so, and the lines break.
        connection.disconnectFromRobot();
        QTRY_VERIFY(!banner->isHidden());
        QCOMPARE(banner->text(), QStringLiteral("No robot connected"));
        QVERIFY(!stateLabel->isEnabled());
        QVERIFY(!gauges[0]->isEnabled());
        QVERIFY(std::isnan(distancePlot->points(0).back().y()));
        for (int axis = 0; axis < 3; ++axis)
            QVERIFY(std::isnan(spoonPlot->points(axis).back().y()));
        panel.grab().save(QStringLiteral("/tmp/livepanel-disconnected.png"));

        // And back on a new link: live again.
        connection.connectTo(std::make_unique<SimLink>(options));
        QTRY_VERIFY_WITH_TIMEOUT(client->status() == RobotClient::Status::Ready, 20000);
        QVERIFY(stateLabel->isEnabled() && gauges[0]->isEnabled());
        QVERIFY(banner->isHidden());
        QCOMPARE(bowlLabel->text(), QStringLiteral("No spoonful yet")); // a fresh robot
    }

    void badSamplesChangeNothingElse()
    {
        LivePanel panel(nullptr); // no connection at all
        ServoPose wild{-5000, 9999, 0, 1800, 900, 730};
        panel.addSample(sample(proto::State('Z'), 0x3f, wild, 3000), 1.0);
        panel.addSample(sample(proto::State::Idle, 0, wild, 240), qQNaN());
        panel.addSample(sample(proto::State::Idle, 0, wild, 10), 0.5); // from the past
        auto *state = find<QLabel>(panel, "liveState");
        QCOMPARE(state->text(), LivePanel::stateText(proto::State::Idle));
        QVERIFY(std::isnan(panel.distancePlot()->points(0).front().y())); // 3000 is no reading
        QCOMPARE(find<QProgressBar>(panel, "liveJointGauge1")->value(), int(arm::jointMax(1)));
        QCOMPARE(find<QProgressBar>(panel, "liveJointGauge0")->value(), 0);
        panel.addSample(sample(proto::State('Z'), 0, wild, 3000), 2.0);
        QCOMPARE(state->text(), QStringLiteral("Unknown state"));
        QVERIFY(!panel.grab().isNull());
    }

    void windowIsAPreference()
    {
        {
            LivePanel panel(nullptr);
            panel.show();
            auto *window = find<QSpinBox>(panel, "liveWindow");
            QVERIFY(window);
            QCOMPARE(window->value(), 30);
            QCOMPARE(panel.distancePlot()->window(), 30.0);
            window->setFocus();
            window->selectAll();
            QTest::keyClicks(window, QStringLiteral("12"));
            QTest::keyClick(window, Qt::Key_Enter);
            QCOMPARE(window->value(), 12);
            QCOMPARE(panel.distancePlot()->window(), 12.0);
            QCOMPARE(panel.spoonPlot()->window(), 12.0);
            for (int i = 0; i < 400; ++i) // 20 s at 20 Hz: only the last 12 s stay
                panel.addSample(sample(proto::State::Idle, proto::kFlagZxOk, {900, 900, 900, 900, 900, 730}, 100),
                                i * 0.05);
            const QVector<QPointF> pts = panel.distancePlot()->points(0);
            QVERIFY(pts.front().x() >= 19.95 - 12.0 - 0.05 - 1e-9);
            QVERIFY(qAbs(pts.size() - 241) <= 1);
        }
        // In this program's own preferences, not in a file named outright that every test
        // (and the console the caregiver uses) would share.
        QCOMPARE(QSettings().value(QStringLiteral("live/window")).toInt(), 12);
        QVERIFY2(QSettings().fileName().startsWith(config_), qPrintable(QSettings().fileName()));
        LivePanel again(nullptr);
        QCOMPARE(again.windowSeconds(), 12);
        again.setWindowSeconds(30);
    }

    void followsTheLanguage()
    {
        LivePanel panel(nullptr);
        panel.show();
        auto *name = find<QLabel>(panel, "liveJointName3");
        auto *banner = find<QLabel>(panel, "liveBanner");
        QCOMPARE(name->text(), QStringLiteral("Wrist pitch"));
        test::MarkingTranslator marking;
        QVERIFY(qApp->installTranslator(&marking));
        QTRY_COMPARE(name->text(), QStringLiteral("«Wrist pitch»"));
        QCOMPARE(banner->text(), QStringLiteral("«No robot connected»"));
        QCOMPARE(panel.distancePlot()->accessibleName(), QStringLiteral("«ZX distance plot»"));
        QCOMPARE(panel.armView()->accessibleName(), QStringLiteral("«Arm drawing»"));
        QCOMPARE(find<QProgressBar>(panel, "liveJointGauge3")->accessibleName(),
                 QStringLiteral("««Wrist pitch» angle gauge»"));
        qApp->removeTranslator(&marking);
        QTRY_COMPARE(name->text(), QStringLiteral("Wrist pitch"));
    }

    void everyDisplayHasAnAccessibleName()
    {
        LivePanel panel(nullptr);
        int checked = 0;
        for (QWidget *w : panel.findChildren<QWidget *>()) {
            const bool display = qobject_cast<QLabel *>(w) || qobject_cast<QProgressBar *>(w) ||
                                 qobject_cast<QSpinBox *>(w) || qobject_cast<ui::TracePlot *>(w) ||
                                 qobject_cast<ui::ArmView *>(w);
            if (!display || w->objectName().startsWith(QLatin1String("qt_")))
                continue;
            QVERIFY2(!w->accessibleName().isEmpty(), qPrintable(w->objectName()));
            ++checked;
        }
        QVERIFY(checked >= 30);
    }

    void thousandSamplesAreCheap()
    {
        LivePanel panel(nullptr);
        panel.resize(1280, 860);
        panel.show();
        QVector<proto::Telemetry> input;
        for (int i = 0; i < 1000; ++i) {
            const double phase = i / 40.0;
            ServoPose pose{int16_t(900 + 500 * std::sin(phase)), int16_t(900 + 300 * std::cos(phase)),
                           int16_t(600 + 200 * std::sin(2 * phase)), int16_t(700), int16_t(900), int16_t(730)};
            const uint16_t z = (i / 100) % 2 ? proto::kNoDistance : uint16_t(120 + 100 * std::sin(phase));
            input << sample(proto::State::Carrying, proto::kFlagZxOk, pose, z);
        }
        QElapsedTimer timer;
        timer.start();
        for (int i = 0; i < input.size(); ++i)
            panel.addSample(input[i], i * 0.05);
        const double addMs = timer.nsecsElapsed() / 1e6;
        // The same again with the event loop run after each sample: label layouts and the
        // (rate-capped) repaints that fall due.
        timer.restart();
        for (int i = 0; i < input.size(); ++i) {
            panel.addSample(input[i], 50.0 + i * 0.05);
            QCoreApplication::processEvents();
        }
        const double loopMs = timer.nsecsElapsed() / 1e6;
        timer.restart();
        const QPixmap frame = panel.grab();
        const double frameMs = timer.nsecsElapsed() / 1e6;
        QStringList parts;
        for (QWidget *w : std::initializer_list<QWidget *>{panel.armView(), panel.distancePlot(), panel.spoonPlot()}) {
            timer.restart();
            for (int k = 0; k < 20; ++k)
                w->grab();
            parts << QStringLiteral("%1 %2 ms").arg(w->objectName()).arg(timer.nsecsElapsed() / 20e6, 0, 'f', 2);
        }
        qInfo().noquote() << QStringLiteral("LivePanel: 1000 telemetry samples in %1 ms (%2 us each); with "
                                            "the event loop after each: %3 ms; one whole-panel frame %4 ms (%5)")
                                 .arg(addMs, 0, 'f', 1)
                                 .arg(addMs * 1000.0 / input.size(), 0, 'f', 1)
                                 .arg(loopMs, 0, 'f', 1)
                                 .arg(frameMs, 0, 'f', 1)
                                 .arg(parts.join(QStringLiteral(", ")));
        QVERIFY(!frame.isNull());
        // 100 s of samples in a 30 s window: old points are gone, the newest stay.
        QVERIFY(panel.distancePlot()->points(0).front().x() >= 99.95 - 30.0 - 0.05 - 1e-9);
        QVERIFY(qAbs(panel.spoonPlot()->points(0).size() - 601) <= 1);
        // The figures above are the benchmark (20 Hz telemetry leaves 50 ms per sample); they are
        // printed, not asserted: a loaded machine or the sanitizers must not fail the behaviour.
    }
};

QTEST_MAIN(TestLivePanel)
#include "tst_livepanel.moc"
