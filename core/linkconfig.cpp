// linkconfig.cpp - see linkconfig.h.
#include "linkconfig.h"

#include <QBluetoothAddress>
#include <QCoreApplication>
#include <QSettings>

#include "bluetoothlink.h"
#include "seriallink.h"

namespace spoonful {

namespace {

// The connect panel's keys (app/connectpanel.cpp, app/serialportbox.h): one memory of the
// last robot, whichever part of the console reads it.
constexpr char kLastKindKey[] = "connect/lastKind";
constexpr char kLastTargetKey[] = "connect/lastTarget";
constexpr char kLastNameKey[] = "connect/lastName";
constexpr char kBaudKey[] = "connect/baud";

} // namespace

LinkConfig LinkConfig::simulated(const SimLink::Options &options)
{
    LinkConfig c;
    c.sim = options;
    return c;
}

LinkConfig LinkConfig::serial(const QString &port, qint32 baud)
{
    LinkConfig c;
    c.kind = Kind::Serial;
    c.port = port;
    c.baud = baud;
    return c;
}

LinkConfig LinkConfig::bluetooth(const QString &address, const QString &name)
{
    LinkConfig c;
    c.kind = Kind::Bluetooth;
    c.address = address.trimmed();
    c.name = name;
    return c;
}

QString LinkConfig::problem() const
{
    switch (kind) {
    case Kind::Simulated:
        if (!(sim.speed > 0.0 && sim.speed <= kMaxSimSpeed))
            return QCoreApplication::translate("spoonful::LinkConfig",
                                               "The simulated robot's speed must be above 0 and "
                                               "at most %1 (1 is real time), not %2.")
                .arg(kMaxSimSpeed)
                .arg(sim.speed);
        return QString();
    case Kind::Serial:
        if (port.trimmed().isEmpty())
            return QCoreApplication::translate("spoonful::LinkConfig",
                                               "No serial port given: choose the robot's port "
                                               "(such as /dev/ttyACM0 or /dev/rfcomm0).");
        if (baud < 300 || baud > 4000000)
            return QCoreApplication::translate("spoonful::LinkConfig",
                                               "%1 is not a baud rate for the serial port: the "
                                               "robot speaks at 9600.")
                .arg(baud);
        return QString();
    case Kind::Bluetooth:
        if (QBluetoothAddress(address).isNull())
            return QCoreApplication::translate("spoonful::LinkConfig",
                                               "\"%1\" is not a Bluetooth address: it is written "
                                               "like 98:D3:31:FB:12:34.")
                .arg(address);
        return QString();
    }
    return QCoreApplication::translate("spoonful::LinkConfig", "Unknown kind of link.");
}

QString LinkConfig::kindKey(Kind kind)
{
    switch (kind) {
    case Kind::Serial: return QStringLiteral("serial");
    case Kind::Bluetooth: return QStringLiteral("bluetooth");
    case Kind::Simulated: break;
    }
    return QStringLiteral("simulated");
}

LinkConfig LinkConfig::load(const QSettings &s)
{
    const QString kind = s.value(QLatin1String(kLastKindKey)).toString();
    const QString target = s.value(QLatin1String(kLastTargetKey)).toString();
    LinkConfig c;
    if (kind == kindKey(Kind::Serial))
        c = serial(target, s.value(QLatin1String(kBaudKey), kDefaultBaud).toInt());
    else if (kind == kindKey(Kind::Bluetooth))
        c = bluetooth(target, s.value(QLatin1String(kLastNameKey)).toString());
    return c.problem().isEmpty() ? c : LinkConfig();
}

void LinkConfig::save(QSettings &s) const
{
    s.setValue(QLatin1String(kLastKindKey), kindKey(kind));
    s.setValue(QLatin1String(kLastTargetKey), kind == Kind::Serial      ? port
                                              : kind == Kind::Bluetooth ? address
                                                                        : QString());
    s.setValue(QLatin1String(kLastNameKey), kind == Kind::Bluetooth ? name : QString());
    if (kind == Kind::Serial)
        s.setValue(QLatin1String(kBaudKey), baud);
}

bool LinkConfig::operator==(const LinkConfig &o) const
{
    if (kind != o.kind)
        return false;
    switch (kind) {
    case Kind::Serial: return port == o.port && baud == o.baud;
    case Kind::Bluetooth: return QBluetoothAddress(address) == QBluetoothAddress(o.address) && name == o.name;
    case Kind::Simulated: break;
    }
    return sim.speed == o.sim.speed && sim.eepromPath == o.sim.eepromPath && sim.person == o.sim.person
           && sim.personScript == o.sim.personScript && sim.zxConnected == o.sim.zxConnected
           && sim.baud == o.sim.baud && sim.tickMs == o.sim.tickMs;
}

std::unique_ptr<Link> makeLink(const LinkConfig &config, QString *error)
{
    const QString problem = config.problem();
    if (error)
        *error = problem;
    if (!problem.isEmpty())
        return nullptr;
    switch (config.kind) {
    case LinkConfig::Kind::Serial:
        return std::make_unique<SerialLink>(config.port, config.baud);
    case LinkConfig::Kind::Bluetooth:
        return std::make_unique<BluetoothLink>(
            QBluetoothAddress(config.address),
            config.name.isEmpty() ? QStringLiteral("HC-06") : config.name);
    case LinkConfig::Kind::Simulated:
        break;
    }
    return std::make_unique<SimLink>(config.sim);
}

} // namespace spoonful
