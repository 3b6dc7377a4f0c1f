// bluezpairing.cpp - see bluezpairing.h. BlueZ's D-Bus API: doc/agent-api.txt,
// doc/device-api.txt and doc/adapter-api.txt in the BlueZ sources.
#include "bluezpairing.h"

#include <QDBusArgument>
#include <QDBusContext>
#include <QDBusMessage>
#include <QDBusMetaType>
#include <QDBusPendingCallWatcher>
#include <QDBusPendingReply>
#include <QDBusVariant>

#include <functional>

namespace spoonful {

namespace {

const QString kBluez = QStringLiteral("org.bluez");
const QString kAgentManager = QStringLiteral("org.bluez.AgentManager1");
const QString kAdapter = QStringLiteral("org.bluez.Adapter1");
const QString kDevice = QStringLiteral("org.bluez.Device1");
const QString kProperties = QStringLiteral("org.freedesktop.DBus.Properties");

using InterfaceMap = QMap<QString, QVariantMap>;
using ManagedObjects = QMap<QDBusObjectPath, InterfaceMap>;

void registerTypes()
{
    static const bool once = [] {
        qDBusRegisterMetaType<InterfaceMap>();
        qDBusRegisterMetaType<ManagedObjects>();
        return true;
    }();
    (void)once;
}

} // namespace

namespace detail {

// The org.bluez.Agent1 object. BlueZ calls it; it answers only for the device being paired.
class BluezAgent : public QObject, protected QDBusContext {
    Q_OBJECT
    Q_CLASSINFO("D-Bus Interface", "org.bluez.Agent1")
public:
    using Asker = std::function<bool(const QDBusObjectPath &, bool pinRequest)>;
    BluezAgent(Asker ask, QString pin, QObject *parent)
        : QObject(parent), ask_(std::move(ask)), pin_(std::move(pin))
    {
    }
    void setPin(const QString &pin) { pin_ = pin; }

public slots:
    Q_SCRIPTABLE void Release() {}
    Q_SCRIPTABLE QString RequestPinCode(const QDBusObjectPath &device)
    {
        if (!ask_(device, true))
            return reject();
        return pin_;
    }
    Q_SCRIPTABLE void DisplayPinCode(const QDBusObjectPath &device, const QString &)
    {
        if (!ask_(device, false))
            reject();
    }
    // Secure Simple Pairing (newer modules than the HC-06): a numeric PIN serves as passkey.
    Q_SCRIPTABLE uint RequestPasskey(const QDBusObjectPath &device)
    {
        bool numeric = false;
        const uint passkey = pin_.toUInt(&numeric);
        if (!ask_(device, true) || !numeric || passkey > 999999) {
            reject();
            return 0;
        }
        return passkey;
    }
    Q_SCRIPTABLE void DisplayPasskey(const QDBusObjectPath &device, uint, ushort)
    {
        if (!ask_(device, false))
            reject();
    }
    // A module without display or keys confirms "just works"; we asked for this pairing.
    Q_SCRIPTABLE void RequestConfirmation(const QDBusObjectPath &device, uint)
    {
        if (!ask_(device, false))
            reject();
    }
    Q_SCRIPTABLE void RequestAuthorization(const QDBusObjectPath &device)
    {
        if (!ask_(device, false))
            reject();
    }
    Q_SCRIPTABLE void AuthorizeService(const QDBusObjectPath &device, const QString &)
    {
        if (!ask_(device, false))
            reject();
    }
    Q_SCRIPTABLE void Cancel() {}

private:
    QString reject()
    {
        sendErrorReply(QStringLiteral("org.bluez.Error.Rejected"),
                       QStringLiteral("Spoonful pairs only the robot it was asked to pair"));
        return QString();
    }
    Asker ask_;
    QString pin_;
};

} // namespace detail

BluezPairing::BluezPairing(const QDBusConnection &bus, QObject *parent)
    : QObject(parent), bus_(bus)
{
    registerTypes();
    agent_ = new detail::BluezAgent(
        [this](const QDBusObjectPath &device, bool pinRequest) {
            return answersFor(device, pinRequest);
        },
        QString::fromLatin1(kFactoryPin), this);
}

BluezPairing::~BluezPairing()
{
    if (agentRegistered_) {
        bus_.call(QDBusMessage::createMethodCall(kBluez, QStringLiteral("/org/bluez"), kAgentManager,
                                                 QStringLiteral("UnregisterAgent"))
                      << QVariant::fromValue(QDBusObjectPath(QString::fromLatin1(kAgentPath))),
                  QDBus::Block, 1000);
    }
    bus_.unregisterObject(QString::fromLatin1(kAgentPath));
}

bool BluezPairing::validPin(const QString &pin)
{
    if (pin.isEmpty() || pin.size() > 16)
        return false;
    for (const QChar c : pin)
        if (c.unicode() < 0x21 || c.unicode() > 0x7e)
            return false; // the module takes printable ASCII only
    return true;
}

bool BluezPairing::pair(const QString &address, const QString &pin)
{
    const QString p = pin.isEmpty() ? QString::fromLatin1(kFactoryPin) : pin;
    if (busy_ || !validPin(p))
        return false;
    busy_ = true;
    address_ = address.trimmed().toUpper();
    pin_ = p;
    agent_->setPin(p);
    pinRequests_ = 0;
    device_ = QDBusObjectPath();
    if (!bus_.isConnected()) {
        // Finished later, as every other outcome is: callers connect after calling pair().
        QMetaObject::invokeMethod(this, [this] {
            finish(false, tr("The system's message bus (D-Bus) is not reachable, so Bluetooth "
                             "cannot be used: log in to a desktop session, or start dbus."));
        }, Qt::QueuedConnection);
        return true;
    }
    findDevice();
    return true;
}

bool BluezPairing::answersFor(const QDBusObjectPath &device, bool pinRequest)
{
    if (!busy_ || device != device_)
        return false;
    if (pinRequest)
        ++pinRequests_;
    return true;
}

void BluezPairing::findDevice()
{
    auto msg = QDBusMessage::createMethodCall(kBluez, QStringLiteral("/"),
                                              QStringLiteral("org.freedesktop.DBus.ObjectManager"),
                                              QStringLiteral("GetManagedObjects"));
    auto *w = new QDBusPendingCallWatcher(bus_.asyncCall(msg, 5000), this);
    connect(w, &QDBusPendingCallWatcher::finished, this, [this](QDBusPendingCallWatcher *w) {
        w->deleteLater();
        QDBusPendingReply<ManagedObjects> reply = *w;
        if (reply.isError()) {
            finish(false, describeError(reply.error().name(), reply.error().message()));
            return;
        }
        const ManagedObjects objects = reply.value();
        QList<QDBusObjectPath> adapters;
        bool anyPowered = false;
        for (auto it = objects.cbegin(); it != objects.cend(); ++it) {
            if (it->contains(kAdapter)) {
                adapters << it.key();
                anyPowered |= it->value(kAdapter).value(QStringLiteral("Powered")).toBool();
            }
        }
        if (adapters.isEmpty()) {
            finish(false, tr("This computer has no Bluetooth adapter that BlueZ can use: plug "
                             "one in, or unblock it with 'rfkill unblock bluetooth'."));
            return;
        }
        for (auto it = objects.cbegin(); it != objects.cend(); ++it) {
            const QVariantMap d = it->value(kDevice);
            if (d.isEmpty() || d.value(QStringLiteral("Address")).toString().toUpper() != address_)
                continue;
            const QDBusObjectPath adapter = qvariant_cast<QDBusObjectPath>(d.value(QStringLiteral("Adapter")));
            if (!objects.value(adapter).value(kAdapter).value(QStringLiteral("Powered")).toBool()) {
                finish(false, tr("Bluetooth is switched off: turn it on in the system's settings "
                                 "(or 'bluetoothctl power on'), then pair again."));
                return;
            }
            device_ = it.key();
            if (d.value(QStringLiteral("Paired")).toBool()) {
                trust(); // paired before, by us or by the system's settings
                return;
            }
            registerAgent();
            return;
        }
        finish(false, anyPowered
                          ? tr("The robot %1 is not in range, or has not been found yet: switch it "
                               "on (the module's light blinks), bring it within a few metres and "
                               "search again.").arg(address_)
                          : tr("Bluetooth is switched off: turn it on in the system's settings "
                               "(or 'bluetoothctl power on'), then pair again."));
    });
}

void BluezPairing::registerAgent()
{
    const QString path = QString::fromLatin1(kAgentPath);
    if (!bus_.objectRegisteredAt(path) &&
        !bus_.registerObject(path, agent_, QDBusConnection::ExportScriptableSlots)) {
        finish(false, tr("The console could not offer its pairing agent on D-Bus (%1).")
                          .arg(bus_.lastError().message()));
        return;
    }
    auto msg = QDBusMessage::createMethodCall(kBluez, QStringLiteral("/org/bluez"), kAgentManager,
                                              QStringLiteral("RegisterAgent"));
    msg << QVariant::fromValue(QDBusObjectPath(path)) << QStringLiteral("KeyboardDisplay");
    call(msg, 5000, true, [this] {
        agentRegistered_ = true;
        requestPair();
    });
}

void BluezPairing::requestPair()
{
    auto msg = QDBusMessage::createMethodCall(kBluez, device_.path(), kDevice, QStringLiteral("Pair"));
    call(msg, kPairTimeoutMs, true, [this] { trust(); });
}

// Trusted: BlueZ lets the robot reconnect later without asking anyone.
void BluezPairing::trust()
{
    auto msg = QDBusMessage::createMethodCall(kBluez, device_.path(), kProperties, QStringLiteral("Set"));
    msg << kDevice << QStringLiteral("Trusted") << QVariant::fromValue(QDBusVariant(true));
    call(msg, 5000, false, [this] { finish(true, tr("Paired with the robot %1.").arg(address_)); });
}

// Sends msg to BlueZ; an error reply ends the pairing in words (AlreadyExists counts as done
// where alreadyIsFine: a device paired, or our agent registered, before), else then() goes on.
void BluezPairing::call(const QDBusMessage &msg, int timeoutMs, bool alreadyIsFine, std::function<void()> then)
{
    auto *w = new QDBusPendingCallWatcher(bus_.asyncCall(msg, timeoutMs), this);
    connect(w, &QDBusPendingCallWatcher::finished, this,
            [this, alreadyIsFine, then = std::move(then)](QDBusPendingCallWatcher *w) {
                w->deleteLater();
                QDBusPendingReply<> reply = *w;
                const bool already = reply.isError() &&
                                     reply.error().name() == QLatin1String("org.bluez.Error.AlreadyExists");
                if (reply.isError() && !(alreadyIsFine && already)) {
                    finish(false, describeError(reply.error().name(), reply.error().message()));
                    return;
                }
                then();
            });
}

void BluezPairing::finish(bool ok, const QString &message)
{
    if (agentRegistered_) {
        auto msg = QDBusMessage::createMethodCall(kBluez, QStringLiteral("/org/bluez"), kAgentManager,
                                                  QStringLiteral("UnregisterAgent"));
        msg << QVariant::fromValue(QDBusObjectPath(QString::fromLatin1(kAgentPath)));
        bus_.call(msg, QDBus::Block, 2000); // before finished(), so a new pair() starts clean
        agentRegistered_ = false;
    }
    bus_.unregisterObject(QString::fromLatin1(kAgentPath));
    busy_ = false;
    emit finished(ok, message);
}

QString BluezPairing::describeError(const QString &name, const QString &text) const
{
    if (name == QLatin1String("org.bluez.Error.AuthenticationFailed") ||
        name == QLatin1String("org.bluez.Error.AuthenticationRejected"))
        return tr("The robot refused the PIN %1. The HC-06's factory PIN is 1234; if it was "
                  "changed at set-up, type that one.").arg(pin_);
    if (name == QLatin1String("org.bluez.Error.AuthenticationCanceled"))
        return tr("Pairing was cancelled before the robot answered: try again.");
    if (name == QLatin1String("org.bluez.Error.AuthenticationTimeout") ||
        name == QLatin1String("org.bluez.Error.ConnectionAttemptFailed") ||
        name == QLatin1String("org.bluez.Error.PageTimeout") ||
        name == QLatin1String("org.freedesktop.DBus.Error.NoReply"))
        return tr("The robot did not answer: check that it is switched on (the module's light "
                  "blinks) and within a few metres, then pair again.");
    if (name == QLatin1String("org.bluez.Error.InProgress"))
        return tr("Another pairing with the robot is under way (perhaps in the system's "
                  "Bluetooth settings): finish or cancel it, then pair again.");
    if (name == QLatin1String("org.bluez.Error.NotReady"))
        return tr("Bluetooth is switched off: turn it on in the system's settings "
                  "(or 'bluetoothctl power on'), then pair again.");
    if (name == QLatin1String("org.freedesktop.DBus.Error.ServiceUnknown") ||
        name == QLatin1String("org.freedesktop.DBus.Error.NameHasNoOwner"))
        return tr("The Bluetooth service (BlueZ) is not running: install the 'bluez' package "
                  "and start it with 'sudo systemctl start bluetooth'.");
    if (name == QLatin1String("org.freedesktop.DBus.Error.AccessDenied"))
        return tr("This user may not pair Bluetooth devices: log in at the computer's own "
                  "screen, or ask the administrator to allow it.");
    return tr("Pairing failed: %1 (%2).").arg(text, name);
}

} // namespace spoonful

#include "bluezpairing.moc"
