// bluezpairing.h - pairs the robot's HC-06 through BlueZ itself, with no desktop agent running.
//
// Qt's Bluetooth module pairs only where a desktop already runs a BlueZ pairing agent; on a
// plain Linux desktop (or a kiosk) nobody answers the module's PIN request and pairing fails.
// So the console brings its own agent: BluezPairing registers an org.bluez.Agent1 object on the
// system bus, asks the device to pair, answers the PIN request with the PIN the caregiver typed
// (1234 is the HC-06's factory PIN), marks the device trusted so that later connections need no
// questions, and unregisters the agent again. The agent answers only for the device being
// paired: a stranger's phone that tries to pair with this computer meanwhile is rejected.
//
// Every failure comes back as one sentence that names the fix (docs/links.md). The bus is a
// parameter so that tests run it against a mock BlueZ on a private bus.
#ifndef SPOONFUL_CORE_BLUEZPAIRING_H
#define SPOONFUL_CORE_BLUEZPAIRING_H

#include <QDBusConnection>
#include <QDBusMessage>
#include <QDBusObjectPath>
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>

namespace spoonful {

namespace detail {
class BluezAgent;
}

class BluezPairing : public QObject {
    Q_OBJECT
public:
    static constexpr const char *kFactoryPin = "1234";
    static constexpr const char *kAgentPath = "/org/spoonful/pairing_agent";
    static constexpr int kPairTimeoutMs = 60000; // a module that is off or out of range

    explicit BluezPairing(const QDBusConnection &bus = QDBusConnection::systemBus(),
                          QObject *parent = nullptr);
    ~BluezPairing() override;

    // Starts pairing the device with this address ("98:D3:31:F5:1A:2B"); finished() follows,
    // once. A PIN is 1-16 characters (legacy pairing); an empty one means the factory PIN.
    // False (and nothing sent) if a pairing is already under way or the PIN is not valid.
    bool pair(const QString &address, const QString &pin = QString());
    bool busy() const { return busy_; }
    // How many times BlueZ asked for the PIN during the last pairing (0: it was paired already,
    // or the module uses Secure Simple Pairing and needed no PIN).
    int pinRequests() const { return pinRequests_; }

    static bool validPin(const QString &pin);

signals:
    // ok: the device is paired and trusted. Otherwise message says what went wrong and what to do.
    void finished(bool ok, const QString &message);

private:
    // The agent's question: is this the device being paired? (Counts the PIN requests.)
    bool answersFor(const QDBusObjectPath &device, bool pinRequest);

    void findDevice();
    void registerAgent();
    void requestPair();
    void trust();
    void call(const QDBusMessage &msg, int timeoutMs, bool alreadyIsFine, std::function<void()> then);
    void finish(bool ok, const QString &message);
    QString describeError(const QString &name, const QString &text) const;

    QDBusConnection bus_;
    detail::BluezAgent *agent_ = nullptr;
    bool busy_ = false;
    bool agentRegistered_ = false;
    QString address_;
    QString pin_;
    QDBusObjectPath device_;
    int pinRequests_ = 0;
};

} // namespace spoonful

#endif
