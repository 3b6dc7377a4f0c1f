// screenshots.cpp - see screenshots.h.
#include "screenshots.h"

#include <QAbstractButton>
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QLineEdit>
#include <QPixmap>
#include <QTemporaryDir>
#include <QThread>

#include <functional>

#include "connection.h"
#include "connectpanel.h"
#include "mainwindow.h"
#include "livepanel.h"
#include "linkconfig.h"
#include "trafficview.h"

namespace spoonful::ui {

namespace {

bool waitFor(const std::function<bool()> &done, int ms)
{
    QDeadlineTimer deadline(ms);
    while (!done()) {
        if (deadline.hasExpired())
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(2);
    }
    return true;
}

void settle(int ms)
{
    waitFor([] { return false; }, ms);
}

} // namespace

QStringList renderScreenshots(MainWindow &window, const ScreenshotOptions &options, QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return QStringList();
    };
    QDir dir(options.directory);
    if (!dir.mkpath(QStringLiteral(".")))
        return fail(QStringLiteral("cannot create %1").arg(options.directory));

    RobotClient *client = window.connection()->client();
    window.resize(options.size);
    window.show();
    auto state = [client] { return client->hasTelemetry() ? client->telemetry().state : proto::State::Starting; };
    auto ready = [&] { return client->status() == RobotClient::Status::Ready && state() == proto::State::Idle; };

    // A robot that has been set up once: a blank EEPROM would show its (true) store warning.
    // So save the defaults first, then start the robot again on that EEPROM.
    QTemporaryDir eeprom;
    LinkConfig robot = LinkConfig::simulated();
    robot.sim.speed = options.speed;
    robot.sim.eepromPath = eeprom.filePath(QStringLiteral("robot.eeprom"));
    if (const QString problem = robot.problem(); !problem.isEmpty())
        return fail(problem);
    window.connectPanel()->setSimulatorOptions(robot.sim);
    window.connectPanel()->connectSimulated();
    if (!waitFor(ready, 30000))
        return fail(QStringLiteral("the simulated robot did not become ready"));
    bool saved = false;
    client->save([&saved](const RobotResult &r) { saved = r.ok; });
    if (!waitFor([&] { return saved; }, 10000))
        return fail(QStringLiteral("the simulated robot did not save its settings"));
    window.connectPanel()->disconnectRobot(); // writes the EEPROM file
    window.trafficView()->clear();
    window.connectPanel()->connectSimulated();
    if (!waitFor(ready, 30000))
        return fail(QStringLiteral("the simulated robot did not start again"));
    if (auto *live = qobject_cast<LivePanel *>(window.panel(MainWindow::View::Live)))
        live->setWindowSeconds(10); // a preference, but this run has its own (see main.cpp)

    QStringList written;
    auto shoot = [&](MainWindow::View view) {
        window.showView(view);
        settle(150); // layouts, and a frame of the plots
        const QString path = dir.filePath(MainWindow::viewKey(view) + QStringLiteral(".png"));
        if (window.grab().save(path))
            written << path;
    };

    shoot(MainWindow::View::Connect);

    // A spoonful, asked for as the person would ("rice" through the Voice view): watch it on
    // Live, take the picture while the person eats.
    QWidget *voice = window.panel(MainWindow::View::Voice);
    auto *phrase = voice->findChild<QLineEdit *>(QStringLiteral("voice.input"));
    auto *send = voice->findChild<QAbstractButton *>(QStringLiteral("voice.send"));
    if (phrase && send) {
        window.showView(MainWindow::View::Voice);
        phrase->setText(QStringLiteral("rice"));
        send->click();
    } else {
        client->feed(0);
    }
    window.showView(MainWindow::View::Live);
    if (!waitFor([&] { return state() == proto::State::Eating; }, 60000))
        return fail(QStringLiteral("the simulated robot did not reach the person"));
    shoot(MainWindow::View::Live);

    shoot(MainWindow::View::Teach);
    shoot(MainWindow::View::Settings);
    if (phrase)
        phrase->setText(QStringLiteral("soup please")); // its match shows before sending
    shoot(MainWindow::View::Voice);
    shoot(MainWindow::View::Traffic);

    if (written.size() != MainWindow::kViews)
        return fail(QStringLiteral("could not write every picture into %1").arg(options.directory));
    return written;
}

} // namespace spoonful::ui
