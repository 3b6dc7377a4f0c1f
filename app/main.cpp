// main.cpp - the caregiver console: options, languages, the window, the first connection.
//
//   spoonful-console [--sim | --port PATH | --bt ADDRESS] [--speed X] [--language CODE]
//                    [--screenshots DIR] [--measure-startup]
//
// Without an option it connects to what the preferences say: the simulated robot unless the
// caregiver chose otherwise in the Connect view.
#include <QApplication>
#include <QIcon>
#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QElapsedTimer>
#include <QPushButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>

#include <cstdio>
#include <cstring>

#include "connection.h"
#include "connectpanel.h"
#include "language.h"
#include "linkconfig.h"
#include "mainwindow.h"
#include "screenshots.h"
#include "stopbar.h"
#include "textsize.h"

using namespace spoonful;
using namespace spoonful::ui;

namespace {

// Reports the time from main() to the first painted window, then (for information) to a
// Ready robot, and quits.
class StartupProbe : public QObject {
public:
    StartupProbe(const QElapsedTimer &since, MainWindow &window)
        : QObject(&window), since_(since), window_(window)
    {
        window.stopBar()->stopButton()->installEventFilter(this);
    }

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        if (event->type() == QEvent::Paint && !painted_) {
            painted_ = true;
            // After this paint has finished and the event loop is free again: usable.
            QTimer::singleShot(0, this, [this] {
                std::printf("startup: usable window after %lld ms\n", (long long)since_.elapsed());
                std::fflush(stdout);
                waitForRobot();
            });
        }
        return QObject::eventFilter(watched, event);
    }

private:
    void waitForRobot()
    {
        RobotClient *client = window_.connection()->client();
        auto report = [this] {
            std::printf("startup: robot Ready after %lld ms\n", (long long)since_.elapsed());
            QCoreApplication::exit(0);
        };
        if (client->status() == RobotClient::Status::Ready)
            return report();
        connect(client, &RobotClient::statusChanged, this, [report](RobotClient::Status s) {
            if (s == RobotClient::Status::Ready)
                report();
        });
        QTimer::singleShot(15000, this, [] {
            std::printf("startup: no Ready robot within 15 s\n");
            QCoreApplication::exit(0);
        });
    }

    QElapsedTimer since_;
    MainWindow &window_;
    bool painted_ = false;
};

bool wantsScreenshots(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--screenshots") == 0 || std::strncmp(argv[i], "--screenshots=", 14) == 0)
            return true;
    return false;
}

} // namespace

int main(int argc, char **argv)
{
    QElapsedTimer since;
    since.start();
    // Pictures from a fresh console: preferences, profiles and data of their own, in a
    // directory that goes away, so that neither the user's layout or profiles show in them nor
    // they change the user's. And no screen needed: offscreen unless told otherwise.
    QTemporaryDir screenshotHome;
    if (wantsScreenshots(argc, argv)) {
        for (const char *var : {"XDG_CONFIG_HOME", "XDG_DATA_HOME", "XDG_CACHE_HOME"})
            qputenv(var, QFile::encodeName(screenshotHome.path()));
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
    }

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("The Spoonful caregiver console."));
    parser.addHelpOption();
    const QCommandLineOption sim(QStringLiteral("sim"), QStringLiteral("Connect to the simulated robot (the default)."));
    const QCommandLineOption port(QStringLiteral("port"), QStringLiteral("Connect to the robot on this serial port."),
                                  QStringLiteral("PATH"));
    const QCommandLineOption bt(QStringLiteral("bt"), QStringLiteral("Connect to the robot's Bluetooth module."),
                                QStringLiteral("ADDRESS"));
    const QCommandLineOption speed(QStringLiteral("speed"),
                                   QStringLiteral("The simulated robot's time factor (1 = real time)."),
                                   QStringLiteral("X"), QStringLiteral("1"));
    const QCommandLineOption language(QStringLiteral("language"),
                                      QStringLiteral("Use this language now (en, es, fr) without changing the preference."),
                                      QStringLiteral("CODE"));
    const QCommandLineOption screenshots(QStringLiteral("screenshots"),
                                         QStringLiteral("Save a picture of each main view into DIR, then exit."),
                                         QStringLiteral("DIR"));
    const QCommandLineOption measure(QStringLiteral("measure-startup"),
                                     QStringLiteral("Print the milliseconds from start to a usable window, then exit."));
    parser.addOptions({sim, port, bt, speed, language, screenshots, measure});
    {
        // Help, or a mistake in the options, is text: said without a display (a QApplication
        // would abort where there is none), by a QCoreApplication that prints it and exits.
        QStringList args;
        for (int i = 0; i < argc; ++i)
            args << QString::fromLocal8Bit(argv[i]);
        if (!parser.parse(args) || parser.isSet(QStringLiteral("help")) || parser.isSet(QStringLiteral("help-all"))) {
            QCoreApplication text(argc, argv);
            QCoreApplication::setApplicationName(QStringLiteral("spoonful-console"));
            parser.process(text); // exits
            return 2;
        }
    }

    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("Spoonful"));
    QCoreApplication::setApplicationName(QStringLiteral("Spoonful Console"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/spoonful.png")));
    parser.process(app);

    const int choices = int(parser.isSet(sim)) + int(parser.isSet(port)) + int(parser.isSet(bt));
    if (choices > 1) {
        std::fprintf(stderr, "spoonful-console: choose one of --sim, --port and --bt\n");
        return 2;
    }
    // The robot asked for, as the one LinkConfig the console knows, checked before any window.
    bool speedOk = false;
    SimLink::Options simOptions;
    simOptions.speed = parser.value(speed).toDouble(&speedOk);
    if (!speedOk || !LinkConfig::simulated(simOptions).problem().isEmpty()) {
        std::fprintf(stderr, "spoonful-console: --speed takes a number above 0, at most 1000\n");
        return 2;
    }
    const LinkConfig chosen = parser.isSet(port) ? LinkConfig::serial(parser.value(port))
                              : parser.isSet(bt) ? LinkConfig::bluetooth(parser.value(bt))
                                                 : LinkConfig::simulated(simOptions);
    if (const QString problem = chosen.problem(); !problem.isEmpty()) {
        std::fprintf(stderr, "spoonful-console: %s\n", qPrintable(problem));
        return 2;
    }

    if (parser.isSet(language))
        Language::apply(parser.value(language));
    else if (parser.isSet(screenshots))
        Language::apply(QStringLiteral("en")); // the documentation's pictures
    else
        Language::apply(Language::preferred());
    if (!parser.isSet(screenshots))
        TextSizeMenu::apply(TextSizeMenu::preferred()); // the pictures at the normal size

    MainWindow window;

    if (parser.isSet(screenshots)) {
        ScreenshotOptions options;
        options.directory = parser.value(screenshots);
        QString error;
        const QStringList files = renderScreenshots(window, options, &error);
        if (files.isEmpty()) {
            std::fprintf(stderr, "spoonful-console: screenshots: %s\n", qPrintable(error));
            return 1;
        }
        for (const QString &f : files)
            std::printf("%s\n", qPrintable(f));
        return 0;
    }

    // The simulated robot keeps its EEPROM between runs, as a real one would.
    const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    if (!data.isEmpty() && QDir().mkpath(data))
        simOptions.eepromPath = data + QStringLiteral("/simulated-robot.eeprom");
    window.connectPanel()->setSimulatorOptions(simOptions);

    switch (chosen.kind) {
    case LinkConfig::Kind::Serial:
        window.connectPanel()->connectSerial(chosen.port, chosen.baud);
        break;
    case LinkConfig::Kind::Bluetooth:
        window.connectPanel()->connectBluetooth(QBluetoothAddress(chosen.address));
        break;
    case LinkConfig::Kind::Simulated:
        if (parser.isSet(sim))
            window.connectPanel()->connectSimulated();
        else
            window.connectPanel()->connectAtStartup();
        break;
    }

    if (parser.isSet(measure))
        new StartupProbe(since, window);
    window.show();
    return app.exec();
}
