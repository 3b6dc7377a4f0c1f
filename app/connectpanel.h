// connectpanel.h - choosing the robot and seeing how the connection is doing.
//
// Three ways to a robot: the simulated robot (the default, so the console is useful with no
// hardware), a serial port (listed ports, or any path typed in: ptys and /dev/rfcomm0 are not
// listed), and Bluetooth (search, HC-06 modules first, pair, connect). Above them the state
// of the connection, always: Disconnected / Connecting / Handshaking / Syncing / Ready /
// Incompatible, the countdown to the next automatic retry, and the last failure in core's
// words, which say what to do about it.
//
// Each of those is its own box (ConnectionStatusBox, SimulatedRobotBox, SerialPortBox,
// BluetoothBox), speaking in this panel's translation context (ConnectPanel::tr). The panel
// follows the link and works out the state; every link is built by core's one factory (linkconfig.h).
//
// Preferences: "connect/startup" (simulated, last or none: what to connect to at start-up),
// "connect/last*" (the last robot chosen), "connect/serialPath", "connect/baud".
#ifndef SPOONFUL_APP_CONNECTPANEL_H
#define SPOONFUL_APP_CONNECTPANEL_H

#include <QBluetoothAddress>
#include <QDeadlineTimer>
#include <QPointer>
#include <QTimer>
#include <QWidget>

#include <memory>

#include "linkconfig.h"
#include "simlink.h"

namespace spoonful {
class Connection;
class Link;
class Reconnector;
}

namespace spoonful::ui {

class BluetoothBox;
class ModuleSetupBox;
class ConnectionStatusBox;
class SerialPortBox;
class SimulatedRobotBox;

class ConnectPanel : public QWidget {
    Q_OBJECT
public:
    enum class State { Disconnected, Connecting, Handshaking, Syncing, Ready, Incompatible };
    Q_ENUM(State)

    explicit ConnectPanel(spoonful::Connection *connection, QWidget *parent = nullptr);
    ~ConnectPanel() override;

    State state() const;
    static QString stateName(State state);  // translated
    QString detail() const;                 // the line under the state, e.g. the retry countdown
    QString summary() const;                // one line for the status bar
    QString problem() const { return problem_; }   // the failure shown, empty if none
    QString bluetoothMessage() const;
    QString serialMessage() const;

    // How the simulated robot is made (speed, EEPROM file); the default runs in real time
    // with an EEPROM in memory.
    void setSimulatorOptions(const spoonful::SimLink::Options &options) { simOptions_ = options; }
    const spoonful::SimLink::Options &simulatorOptions() const { return simOptions_; }

public slots:
    void connectSimulated();
    void connectSerial(const QString &path, qint32 baud = 9600);
    void connectBluetooth(const QBluetoothAddress &address, const QString &name = QString());
    void disconnectRobot();
    // What the preferences say: the simulated robot unless "connect/startup" says otherwise.
    void connectAtStartup();
    void refreshPorts();
    void scanBluetooth();

signals:
    void summaryChanged(const QString &summary);

protected:
    void changeEvent(QEvent *event) override;

private:
public:
    // Connects to the robot config names (core's LinkConfig: the one factory of links, shared
    // with the command line, the screenshots and the CLI) and remembers it for "last".
    void connectTo(const spoonful::LinkConfig &config);

private:
    void watchLink();     // follows the Connection onto a new link and reconnector
    void refresh();       // state, detail, problem, buttons
    void beginConnecting();

    spoonful::Connection *connection_;
    spoonful::SimLink::Options simOptions_;
    QPointer<spoonful::Link> watchedLink_;
    QPointer<spoonful::Reconnector> watchedReconnector_;
    QList<QMetaObject::Connection> linkConnections_;
    QDeadlineTimer retryAt_{QDeadlineTimer::Forever}; // when the next retry comes; forever: unknown
    int retryAttempt_ = 0;
    QString problem_;
    QString lastSummary_;
    QTimer ticker_;        // the countdown, and link states that change without a signal

    ConnectionStatusBox *status_ = nullptr;
    SimulatedRobotBox *simulated_ = nullptr;
    SerialPortBox *serial_ = nullptr;
    BluetoothBox *bluetooth_ = nullptr;
    ModuleSetupBox *moduleSetup_ = nullptr;
};

} // namespace spoonful::ui

#endif
