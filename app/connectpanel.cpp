// connectpanel.cpp - see connectpanel.h.
#include "connectpanel.h"

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QSettings>
#include <QStyle>
#include <QVBoxLayout>

#include <memory>

#include "bluetoothlink.h"
#include "bluetoothscan.h"
#include "connection.h"
#include "seriallink.h"

namespace spoonful::ui {

namespace {
const char kStartupKey[] = "connect/startup";
const char kLastKindKey[] = "connect/lastKind";
const char kLastTargetKey[] = "connect/lastTarget";
const char kLastNameKey[] = "connect/lastName";
const char kBaudKey[] = "connect/baud";
const char kSerialPathKey[] = "connect/serialPath";

QFont scaled(QFont f, double factor, bool bold)
{
    f.setPointSizeF(f.pointSizeF() * factor);
    f.setBold(bold);
    return f;
}
} // namespace

ConnectPanel::ConnectPanel(Connection *connection, QWidget *parent)
    : QWidget(parent), connection_(connection), scan_(new BluetoothScan(this))
{
    setObjectName(QStringLiteral("connectPanel"));
    auto *grid = new QGridLayout(this);
    grid->addWidget(buildStatus(), 0, 0, 1, 3);
    grid->addWidget(buildSimulated(), 1, 0);
    grid->addWidget(buildSerial(), 1, 1);
    grid->addWidget(buildBluetooth(), 1, 2);
    grid->setRowStretch(1, 1);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(2, 1);

    connect(connection_, &Connection::problem, this, [this](const QString &message) {
        problem_ = message;
        refresh();
    });
    RobotClient *client = connection_->client();
    connect(client, &RobotClient::statusChanged, this, [this](RobotClient::Status s) {
        if (s == RobotClient::Status::Ready)
            problem_.clear();
        watchLink();
        refresh();
    });
    connect(scan_, &BluetoothScan::devicesChanged, this, &ConnectPanel::showBluetoothDevices);
    connect(scan_, &BluetoothScan::message, this, &ConnectPanel::setBluetoothMessage);
    connect(scan_, &BluetoothScan::runningChanged, this, &ConnectPanel::showScanButton);

    ticker_.setInterval(250);
    connect(&ticker_, &QTimer::timeout, this, [this] {
        watchLink();
        refresh();
    });

    setTabOrder(disconnect_, startup_);
    setTabOrder(startup_, simConnect_);
    setTabOrder(simConnect_, ports_);
    setTabOrder(ports_, refreshPorts_);
    setTabOrder(refreshPorts_, path_);
    setTabOrder(path_, baud_);
    setTabOrder(baud_, serialConnect_);
    setTabOrder(serialConnect_, btScan_);
    setTabOrder(btScan_, btDevices_);
    setTabOrder(btDevices_, btAddress_);
    setTabOrder(btAddress_, btPair_);
    setTabOrder(btPair_, btConnect_);

    retranslate();
}

ConnectPanel::~ConnectPanel()
{
    for (const auto &c : linkConnections_)
        disconnect(c);
}

QGroupBox *ConnectPanel::buildStatus()
{
    statusBox_ = new QGroupBox(this);
    stateLabel_ = new QLabel(statusBox_);
    stateLabel_->setObjectName(QStringLiteral("connectionState"));
    stateLabel_->setFont(scaled(font(), 1.6, true));
    detailLabel_ = new QLabel(statusBox_);
    detailLabel_->setObjectName(QStringLiteral("connectionDetail"));
    detailLabel_->setWordWrap(true);
    problemIcon_ = new QLabel(statusBox_);
    problemLabel_ = new QLabel(statusBox_);
    problemLabel_->setObjectName(QStringLiteral("connectionProblem"));
    problemLabel_->setWordWrap(true);
    problemLabel_->setTextFormat(Qt::PlainText);
    problemLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse | Qt::TextSelectableByKeyboard);
    problemLabel_->setFont(scaled(font(), 1.15, true));
    hintLabel_ = new QLabel(statusBox_);
    hintLabel_->setObjectName(QStringLiteral("connectionHint"));
    hintLabel_->setWordWrap(true);
    disconnect_ = new QPushButton(statusBox_);
    disconnect_->setObjectName(QStringLiteral("disconnectButton"));
    startupLabel_ = new QLabel(statusBox_);
    startup_ = new QComboBox(statusBox_);
    startup_->setObjectName(QStringLiteral("startupChoice"));
    startupLabel_->setBuddy(startup_);

    auto *problemRow = new QHBoxLayout;
    problemRow->addWidget(problemIcon_, 0, Qt::AlignTop);
    auto *problemText = new QVBoxLayout;
    problemText->addWidget(problemLabel_);
    problemText->addWidget(hintLabel_);
    problemRow->addLayout(problemText, 1);

    auto *top = new QHBoxLayout;
    top->addWidget(stateLabel_);
    top->addWidget(detailLabel_, 1);
    top->addWidget(disconnect_);
    auto *startupRow = new QHBoxLayout;
    startupRow->addWidget(startupLabel_);
    startupRow->addWidget(startup_);
    startupRow->addStretch(1);

    auto *layout = new QVBoxLayout(statusBox_);
    layout->addLayout(top);
    layout->addLayout(problemRow);
    layout->addLayout(startupRow);

    connect(disconnect_, &QPushButton::clicked, this, &ConnectPanel::disconnectRobot);
    connect(startup_, &QComboBox::activated, this, [this] {
        QSettings().setValue(QLatin1String(kStartupKey), startup_->currentData());
    });
    return statusBox_;
}

QGroupBox *ConnectPanel::buildSimulated()
{
    simBox_ = new QGroupBox(this);
    simText_ = new QLabel(simBox_);
    simText_->setWordWrap(true);
    simConnect_ = new QPushButton(simBox_);
    simConnect_->setObjectName(QStringLiteral("simulatedButton"));
    auto *layout = new QVBoxLayout(simBox_);
    layout->addWidget(simText_);
    layout->addWidget(simConnect_);
    layout->addStretch(1);
    connect(simConnect_, &QPushButton::clicked, this, &ConnectPanel::connectSimulated);
    return simBox_;
}

QGroupBox *ConnectPanel::buildSerial()
{
    serialBox_ = new QGroupBox(this);
    ports_ = new QListWidget(serialBox_);
    ports_->setObjectName(QStringLiteral("serialPorts"));
    ports_->setMinimumHeight(fontMetrics().lineSpacing() * 5);
    refreshPorts_ = new QPushButton(serialBox_);
    refreshPorts_->setObjectName(QStringLiteral("refreshPorts"));
    pathLabel_ = new QLabel(serialBox_);
    path_ = new QLineEdit(serialBox_);
    path_->setObjectName(QStringLiteral("serialPath"));
    path_->setText(QSettings().value(QLatin1String(kSerialPathKey)).toString());
    pathLabel_->setBuddy(path_);
    baudLabel_ = new QLabel(serialBox_);
    baud_ = new QComboBox(serialBox_);
    baud_->setObjectName(QStringLiteral("baudRate"));
    baud_->addItem(QStringLiteral("9600"), 9600);
    baud_->addItem(QStringLiteral("115200"), 115200);
    baud_->setCurrentIndex(qMax(0, baud_->findData(QSettings().value(QLatin1String(kBaudKey), 9600).toInt())));
    baudLabel_->setBuddy(baud_);
    serialConnect_ = new QPushButton(serialBox_);
    serialConnect_->setObjectName(QStringLiteral("serialConnect"));
    serialStatus_ = new QLabel(serialBox_);
    serialStatus_->setObjectName(QStringLiteral("serialStatus"));
    serialStatus_->setWordWrap(true);
    serialStatus_->setTextFormat(Qt::PlainText);

    auto *fields = new QGridLayout;
    fields->addWidget(pathLabel_, 0, 0);
    fields->addWidget(path_, 0, 1);
    fields->addWidget(baudLabel_, 1, 0);
    fields->addWidget(baud_, 1, 1, Qt::AlignLeft);
    auto *layout = new QVBoxLayout(serialBox_);
    layout->addWidget(ports_, 1);
    layout->addWidget(refreshPorts_, 0, Qt::AlignLeft);
    layout->addLayout(fields);
    layout->addWidget(serialConnect_);
    layout->addWidget(serialStatus_);

    connect(refreshPorts_, &QPushButton::clicked, this, &ConnectPanel::refreshPorts);
    connect(ports_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem *item) {
        if (item && item->data(Qt::UserRole).isValid())
            path_->setText(item->data(Qt::UserRole).toString());
    });
    connect(ports_, &QListWidget::itemActivated, this, [this](QListWidgetItem *item) {
        if (item->data(Qt::UserRole).isValid())
            connectFromSerialFields();
    });
    connect(path_, &QLineEdit::returnPressed, this, &ConnectPanel::connectFromSerialFields);
    connect(serialConnect_, &QPushButton::clicked, this, &ConnectPanel::connectFromSerialFields);
    return serialBox_;
}

QGroupBox *ConnectPanel::buildBluetooth()
{
    btBox_ = new QGroupBox(this);
    btScan_ = new QPushButton(btBox_);
    btScan_->setObjectName(QStringLiteral("bluetoothScan"));
    btDevices_ = new QListWidget(btBox_);
    btDevices_->setObjectName(QStringLiteral("bluetoothDevices"));
    btDevices_->setMinimumHeight(fontMetrics().lineSpacing() * 5);
    btAddressLabel_ = new QLabel(btBox_);
    btAddress_ = new QLineEdit(btBox_);
    btAddress_->setObjectName(QStringLiteral("bluetoothAddress"));
    btAddressLabel_->setBuddy(btAddress_);
    btPair_ = new QPushButton(btBox_);
    btPair_->setObjectName(QStringLiteral("bluetoothPair"));
    btConnect_ = new QPushButton(btBox_);
    btConnect_->setObjectName(QStringLiteral("bluetoothConnect"));
    btStatus_ = new QLabel(btBox_);
    btStatus_->setObjectName(QStringLiteral("bluetoothStatus"));
    btStatus_->setWordWrap(true);
    btStatus_->setTextFormat(Qt::PlainText);

    auto *address = new QHBoxLayout;
    address->addWidget(btAddressLabel_);
    address->addWidget(btAddress_, 1);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(btPair_);
    buttons->addWidget(btConnect_);
    auto *layout = new QVBoxLayout(btBox_);
    layout->addWidget(btScan_, 0, Qt::AlignLeft);
    layout->addWidget(btDevices_, 1);
    layout->addLayout(address);
    layout->addLayout(buttons);
    layout->addWidget(btStatus_);

    connect(btScan_, &QPushButton::clicked, this, &ConnectPanel::scanBluetooth);
    connect(btDevices_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem *item) {
        if (item)
            btAddress_->setText(item->data(Qt::UserRole).toString());
    });
    connect(btDevices_, &QListWidget::itemActivated, this, [this] { connectFromBluetoothFields(); });
    connect(btAddress_, &QLineEdit::returnPressed, this, &ConnectPanel::connectFromBluetoothFields);
    connect(btConnect_, &QPushButton::clicked, this, &ConnectPanel::connectFromBluetoothFields);
    connect(btPair_, &QPushButton::clicked, this, [this] {
        const QBluetoothAddress address(btAddress_->text().trimmed());
        if (address.isNull())
            setBluetoothMessage(tr("Type or choose the robot's Bluetooth address first "
                                   "(six pairs of hex digits, e.g. 98:D3:31:FB:2C:11)."), true);
        else
            scan_->pair(address);
    });
    return btBox_;
}

void ConnectPanel::retranslate()
{
    statusBox_->setTitle(tr("Connection"));
    disconnect_->setText(tr("&Disconnect"));
    disconnect_->setAccessibleName(tr("Disconnect from the robot"));
    disconnect_->setToolTip(tr("Close the connection; the console stops trying to reconnect"));
    problemIcon_->setPixmap(style()->standardIcon(QStyle::SP_MessageBoxWarning)
                                .pixmap(fontMetrics().height() * 2));
    problemLabel_->setAccessibleName(tr("Connection problem"));
    stateLabel_->setAccessibleName(tr("Connection state"));
    detailLabel_->setAccessibleName(tr("Connection details"));
    startupLabel_->setText(tr("At start-up, connect &to:"));
    const QString startup = QSettings().value(QLatin1String(kStartupKey), QStringLiteral("simulated")).toString();
    startup_->clear();
    startup_->addItem(tr("the simulated robot"), QStringLiteral("simulated"));
    startup_->addItem(tr("the last robot used"), QStringLiteral("last"));
    startup_->addItem(tr("nothing"), QStringLiteral("none"));
    startup_->setCurrentIndex(qMax(0, startup_->findData(startup)));
    startup_->setAccessibleName(tr("What to connect to at start-up"));

    simBox_->setTitle(tr("Simulated robot"));
    simText_->setText(tr("The robot's own firmware running on this computer, with a simulated "
                         "arm, sensor and person: try everything without hardware."));
    simConnect_->setText(tr("Connect to the &simulated robot"));
    simConnect_->setAccessibleName(tr("Connect to the simulated robot"));

    serialBox_->setTitle(tr("Serial port (USB cable, /dev/rfcomm0)"));
    ports_->setAccessibleName(tr("Serial ports found"));
    refreshPorts_->setText(tr("Re&fresh list"));
    refreshPorts_->setAccessibleName(tr("Refresh the list of serial ports"));
    pathLabel_->setText(tr("&Port:"));
    path_->setPlaceholderText(tr("/dev/ttyACM0, /dev/rfcomm0, /dev/pts/3 ..."));
    path_->setAccessibleName(tr("Serial port path"));
    path_->setToolTip(tr("Any serial device, pseudo-terminals and /dev/rfcomm0 included; Enter connects"));
    baudLabel_->setText(tr("&Baud rate:"));
    baud_->setAccessibleName(tr("Baud rate"));
    serialConnect_->setText(tr("Connect to this p&ort"));
    serialConnect_->setAccessibleName(tr("Connect to the serial port"));
    serialStatus_->setAccessibleName(tr("Serial port status"));
    if (portsListed_)
        refreshPorts();

    btBox_->setTitle(tr("Bluetooth (HC-06)"));
    showScanButton();
    btDevices_->setAccessibleName(tr("Bluetooth devices found"));
    btAddressLabel_->setText(tr("Addr&ess:"));
    btAddress_->setPlaceholderText(tr("98:D3:31:FB:2C:11"));
    btAddress_->setAccessibleName(tr("Bluetooth address"));
    btPair_->setText(tr("P&air"));
    btPair_->setAccessibleName(tr("Pair with the Bluetooth device"));
    btConnect_->setText(tr("Co&nnect"));
    btConnect_->setAccessibleName(tr("Connect over Bluetooth"));
    btStatus_->setAccessibleName(tr("Bluetooth status"));
    if (bluetoothMessage_.isEmpty())
        btStatus_->setText(tr("Pair the robot's module once (PIN 1234), then connect."));
    showBluetoothDevices();
    refresh();
}

void ConnectPanel::showScanButton()
{
    const bool running = scan_->running();
    btScan_->setText(running ? tr("Stop sear&ching") : tr("Search for devi&ces"));
    btScan_->setAccessibleName(running ? tr("Stop the Bluetooth search") : tr("Search for Bluetooth devices"));
}

void ConnectPanel::changeEvent(QEvent *event)
{
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange)
        retranslate();
}

void ConnectPanel::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    // Listing ports asks udev about every tty: done when someone looks, not at start-up.
    if (!portsListed_)
        refreshPorts();
}

// --- connecting -------------------------------------------------------------------------

void ConnectPanel::beginConnecting()
{
    problem_.clear();
    retryAt_ = QDeadlineTimer(QDeadlineTimer::Forever);
    retryAttempt_ = 0;
    watchLink();
    refresh();
}

void ConnectPanel::connectSimulated()
{
    // The old link goes first: a simulated robot writes its EEPROM file when it goes, and the
    // new one must read what the old one wrote (and a serial port must be free to reopen).
    connection_->disconnectFromRobot();
    connection_->connectTo(std::make_unique<SimLink>(simOptions_));
    remember(QStringLiteral("simulated"), QString(), QString(), 0);
    beginConnecting();
}

void ConnectPanel::connectSerial(const QString &path, qint32 baud)
{
    const QString p = path.trimmed();
    if (p.isEmpty()) {
        // Nothing to open: the robot in use (if any) stays connected.
        serialStatus_->setText(tr("Type the serial port's name first, e.g. /dev/ttyACM0, "
                                  "/dev/ttyUSB0 or /dev/rfcomm0."));
        return;
    }
    serialStatus_->clear();
    if (path_->text() != p)
        path_->setText(p);
    baud_->setCurrentIndex(qMax(0, baud_->findData(baud)));
    connection_->disconnectFromRobot();
    connection_->connectTo(std::make_unique<SerialLink>(p, baud));
    remember(QStringLiteral("serial"), p, QString(), baud);
    QSettings().setValue(QLatin1String(kSerialPathKey), p);
    beginConnecting();
}

void ConnectPanel::connectFromSerialFields()
{
    connectSerial(path_->text(), baud_->currentData().toInt());
}

void ConnectPanel::connectBluetooth(const QBluetoothAddress &address, const QString &name)
{
    if (address.isNull()) {
        setBluetoothMessage(tr("That is not a Bluetooth address: it has six pairs of hex digits, "
                               "e.g. 98:D3:31:FB:2C:11."), true);
        return;
    }
    scan_->stop();
    if (btAddress_->text() != address.toString())
        btAddress_->setText(address.toString());
    const QString who = name.isEmpty() ? QStringLiteral("HC-06") : name;
    connection_->disconnectFromRobot();
    connection_->connectTo(std::make_unique<BluetoothLink>(address, who));
    remember(QStringLiteral("bluetooth"), address.toString(), who, 0);
    beginConnecting();
}

void ConnectPanel::connectFromBluetoothFields()
{
    const QBluetoothAddress address(btAddress_->text().trimmed());
    QString name;
    for (const BluetoothScan::Device &d : scan_->devices())
        if (d.address == address)
            name = d.name;
    connectBluetooth(address, name);
}

void ConnectPanel::disconnectRobot()
{
    connection_->disconnectFromRobot();
    problem_.clear();
    retryAt_ = QDeadlineTimer(QDeadlineTimer::Forever);
    watchLink();
    refresh();
}

void ConnectPanel::connectAtStartup()
{
    QSettings s;
    const QString choice = s.value(QLatin1String(kStartupKey), QStringLiteral("simulated")).toString();
    if (choice == QLatin1String("none"))
        return;
    if (choice == QLatin1String("last")) {
        const QString kind = s.value(QLatin1String(kLastKindKey)).toString();
        const QString target = s.value(QLatin1String(kLastTargetKey)).toString();
        if (kind == QLatin1String("serial") && !target.isEmpty())
            return connectSerial(target, s.value(QLatin1String(kBaudKey), 9600).toInt());
        if (kind == QLatin1String("bluetooth") && !QBluetoothAddress(target).isNull())
            return connectBluetooth(QBluetoothAddress(target), s.value(QLatin1String(kLastNameKey)).toString());
    }
    connectSimulated();
}

void ConnectPanel::remember(const QString &kind, const QString &target, const QString &name, qint32 baud)
{
    QSettings s;
    s.setValue(QLatin1String(kLastKindKey), kind);
    s.setValue(QLatin1String(kLastTargetKey), target);
    s.setValue(QLatin1String(kLastNameKey), name);
    if (baud > 0)
        s.setValue(QLatin1String(kBaudKey), baud);
}

// --- state ------------------------------------------------------------------------------

void ConnectPanel::watchLink()
{
    Link *link = connection_->link();
    Reconnector *reconnector = connection_->reconnector();
    if (link == watchedLink_ && reconnector == watchedReconnector_)
        return;
    for (const auto &c : linkConnections_)
        disconnect(c);
    linkConnections_.clear();
    watchedLink_ = link;
    watchedReconnector_ = reconnector;
    retryAt_ = QDeadlineTimer(QDeadlineTimer::Forever);
    if (link) {
        linkConnections_ << connect(link, &Link::opened, this, &ConnectPanel::refresh)
                         << connect(link, &Link::closed, this, &ConnectPanel::refresh)
                         << connect(link, &Link::failed, this, &ConnectPanel::refresh);
    }
    if (reconnector) {
        linkConnections_ << connect(reconnector, &Reconnector::retrying, this, [this](int attempt, int delayMs) {
            retryAttempt_ = attempt;
            retryAt_ = QDeadlineTimer(delayMs);
            refresh();
        });
    }
    if (link)
        ticker_.start();
    else
        ticker_.stop();
}

ConnectPanel::State ConnectPanel::state() const
{
    switch (connection_->client()->status()) {
    case RobotClient::Status::Handshaking:
        return State::Handshaking;
    case RobotClient::Status::Syncing:
        return State::Syncing;
    case RobotClient::Status::Ready:
        return State::Ready;
    case RobotClient::Status::Incompatible:
        return State::Incompatible;
    case RobotClient::Status::Disconnected:
        break;
    }
    const Link *link = connection_->link();
    if (link && link->state() != Link::State::Closed)
        return State::Connecting;
    return State::Disconnected;
}

QString ConnectPanel::stateName(State state)
{
    switch (state) {
    case State::Disconnected:
        return tr("Disconnected");
    case State::Connecting:
        return tr("Connecting");
    case State::Handshaking:
        return tr("Handshaking");
    case State::Syncing:
        return tr("Syncing");
    case State::Ready:
        return tr("Ready");
    case State::Incompatible:
        return tr("Incompatible");
    }
    return QString();
}

QString ConnectPanel::detail() const
{
    const Link *link = connection_->link();
    const QString name = link ? link->name() : QString();
    switch (state()) {
    case State::Disconnected: {
        if (!link)
            return tr("Not connected. Choose a robot below.");
        const Reconnector *r = connection_->reconnector();
        if (r && r->retryPending() && !retryAt_.isForever()) {
            const int seconds = int((retryAt_.remainingTime() + 999) / 1000);
            return tr("Trying %1 again in %n s (attempt %2).", nullptr, qMax(0, seconds))
                .arg(name).arg(retryAttempt_ + 1);
        }
        return tr("%1 is closed.").arg(name);
    }
    case State::Connecting:
        return tr("Opening %1 ...").arg(name);
    case State::Handshaking:
        return tr("Checking which firmware %1 runs ...").arg(name);
    case State::Syncing:
        return tr("Reading the settings and poses of %1 ...").arg(name);
    case State::Ready:
        return tr("Connected to %1, firmware %2.").arg(name, connection_->client()->firmwareVersion());
    case State::Incompatible:
        return tr("The console sends nothing to %1: its firmware speaks another protocol.").arg(name);
    }
    return QString();
}

QString ConnectPanel::summary() const
{
    const State s = state();
    if (s != State::Ready && !problem_.isEmpty())
        return tr("%1: %2").arg(stateName(s), problem_);
    return tr("%1: %2").arg(stateName(s), detail());
}

QString ConnectPanel::bluetoothMessage() const { return btStatus_->text(); }

QString ConnectPanel::serialMessage() const { return serialStatus_->text(); }

void ConnectPanel::refresh()
{
    const State s = state();
    stateLabel_->setText(stateName(s));
    detailLabel_->setText(detail());
    const bool showProblem = s != State::Ready && !problem_.isEmpty();
    problemIcon_->setVisible(showProblem);
    problemLabel_->setVisible(showProblem);
    hintLabel_->setVisible(showProblem);
    if (showProblem) {
        problemLabel_->setText(problem_);
        const Reconnector *r = connection_->reconnector();
        if (s == State::Incompatible)
            hintLabel_->setText(tr("Nothing will be sent to this robot until its firmware matches."));
        else if (r && r->active())
            hintLabel_->setText(tr("The console keeps trying by itself. To use another robot, "
                                   "choose it below."));
        else
            hintLabel_->setText(tr("Choose a robot below to try again."));
    }
    disconnect_->setEnabled(connection_->link() != nullptr);
    const QString now = summary();
    if (now != lastSummary_) {
        lastSummary_ = now;
        emit summaryChanged(now);
    }
}

// --- lists ------------------------------------------------------------------------------

void ConnectPanel::refreshPorts()
{
    portsListed_ = true;
    const QString current = path_->text();
    ports_->clear();
    QList<QSerialPortInfo> ports = QSerialPortInfo::availablePorts();
    // USB adapters (an Uno, a USB-serial cable) first: they are what people plug in.
    std::stable_sort(ports.begin(), ports.end(), [](const QSerialPortInfo &a, const QSerialPortInfo &b) {
        if (a.hasVendorIdentifier() != b.hasVendorIdentifier())
            return a.hasVendorIdentifier();
        return a.portName() < b.portName();
    });
    for (const QSerialPortInfo &p : ports) {
        QString text = p.systemLocation();
        QStringList about;
        if (!p.description().isEmpty())
            about << p.description();
        if (!p.manufacturer().isEmpty())
            about << p.manufacturer();
        if (!about.isEmpty())
            text += QStringLiteral(" (%1)").arg(about.join(QStringLiteral(", ")));
        auto *item = new QListWidgetItem(text, ports_);
        item->setData(Qt::UserRole, p.systemLocation());
    }
    if (ports.isEmpty()) {
        auto *item = new QListWidgetItem(tr("No serial ports found. Plug in the robot's USB cable "
                                            "and refresh, or type a port below."), ports_);
        item->setFlags(Qt::NoItemFlags);
    }
    if (path_->text() != current)
        path_->setText(current);
}

void ConnectPanel::scanBluetooth()
{
    if (scan_->running()) {
        scan_->stop();
        setBluetoothMessage(tr("Search stopped."), false);
        return;
    }
    scan_->start();
}

void ConnectPanel::showBluetoothDevices()
{
    const QString current = btAddress_->text();
    btDevices_->clear();
    for (const BluetoothScan::Device &d : scan_->devices()) {
        QString text = QStringLiteral("%1  %2").arg(d.name.isEmpty() ? tr("(no name)") : d.name,
                                                    d.address.toString());
        if (d.paired)
            text += QLatin1String("  ") + tr("(paired)");
        if (d.likelyRobot)
            text += QLatin1String("  ") + tr("- probably the robot");
        auto *item = new QListWidgetItem(text, btDevices_);
        item->setData(Qt::UserRole, d.address.toString());
    }
    if (btAddress_->text() != current)
        btAddress_->setText(current);
}

void ConnectPanel::setBluetoothMessage(const QString &text, bool problem)
{
    bluetoothMessage_ = text;
    bluetoothProblem_ = problem;
    btStatus_->setText(text);
    QFont f = font();
    f.setBold(problem);
    btStatus_->setFont(f);
}

} // namespace spoonful::ui
