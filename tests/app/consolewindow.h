// consolewindow.h - the console's main window as main() opens it with no options, for the tests
// that drive the whole window (tst_mainwindow, tst_fitscreen): on the built-in simulated robot,
// run at 8 times real time so that a spoonful takes seconds.
#ifndef SPOONFUL_TESTS_CONSOLEWINDOW_H
#define SPOONFUL_TESTS_CONSOLEWINDOW_H

#include <QTest>

#include <memory>

#include "connection.h"
#include "connectpanel.h"
#include "mainwindow.h"
#include "simlink.h"

namespace spoonful::testing {

// Makes the window, connects it to the simulated robot and shows it; true once it is active.
inline bool openConsoleWindow(std::unique_ptr<ui::MainWindow> &w)
{
    w = std::make_unique<ui::MainWindow>();
    SimLink::Options o;
    o.speed = 8;
    w->connectPanel()->setSimulatorOptions(o);
    w->connectPanel()->connectAtStartup(); // what main() does without options
    w->show();
    w->activateWindow();
    return QTest::qWaitForWindowActive(w.get());
}

// True once the window's robot is Ready and idle (at rest), within 20 s.
inline bool consoleReadyAndIdle(ui::MainWindow &w)
{
    RobotClient *client = w.connection()->client();
    return QTest::qWaitFor([client] {
        return client->status() == RobotClient::Status::Ready && client->hasTelemetry() &&
               client->telemetry().state == proto::State::Idle;
    }, 20000);
}

} // namespace spoonful::testing

#endif
