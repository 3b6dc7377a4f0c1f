// linkconfig.h - which robot to connect to, and the one place a link is built from it.
//
// The console's connect panel, its command line, the screenshots and the CLI all say "this
// robot" as a LinkConfig: the simulated robot (with its options), a serial port (a USB cable,
// /dev/rfcomm0, a pseudo-terminal of spoonful-sim) or an HC-06 by its Bluetooth address.
// makeLink builds the link; a config that cannot work is refused there with a sentence that
// says what is wrong. Whether the link then opens is the link's to say (Link::failed), e.g. no
// Bluetooth adapter on this computer (Failure::NoAdapter). Messages are translated
// (spoonful::LinkConfig).
#ifndef SPOONFUL_CORE_LINKCONFIG_H
#define SPOONFUL_CORE_LINKCONFIG_H

#include <QString>

#include <memory>

#include "simlink.h"

class QSettings;

namespace spoonful {

class Link;

struct LinkConfig {
    enum class Kind { Simulated, Serial, Bluetooth };
    static constexpr qint32 kDefaultBaud = 9600; // the HC-06's and the sketch's
    static constexpr double kMaxSimSpeed = 1000.0;

    Kind kind = Kind::Simulated;
    SimLink::Options sim; // Simulated
    QString port;         // Serial: the device path
    qint32 baud = kDefaultBaud; // Serial
    QString address;      // Bluetooth: "98:D3:31:FB:12:34"
    QString name;         // Bluetooth: what people call the module; empty: "HC-06"

    static LinkConfig simulated(const SimLink::Options &options = {});
    static LinkConfig serial(const QString &port, qint32 baud = kDefaultBaud);
    static LinkConfig bluetooth(const QString &address, const QString &name = QString());

    // Why no link can be built from it, for people; empty when one can. A serial port needs a
    // path and a baud rate from 300 to 4,000,000; Bluetooth an address; the simulated robot a
    // speed above 0 and at most kMaxSimSpeed.
    QString problem() const;

    // The last robot connected, as the console keeps it: connect/lastKind ("simulated",
    // "serial", "bluetooth"), connect/lastTarget (path or address), connect/lastName and
    // connect/baud. Nothing kept, or something unusable: the simulated robot.
    static LinkConfig load(const QSettings &settings);
    void save(QSettings &settings) const;
    static QString kindKey(Kind kind); // "simulated", "serial", "bluetooth"

    bool operator==(const LinkConfig &o) const;
    bool operator!=(const LinkConfig &o) const { return !(*this == o); }
};

// The one place a link is built: a SimLink, a SerialLink or a BluetoothLink. nullptr, with
// the problem in error (when given), when config.problem() is not empty.
std::unique_ptr<Link> makeLink(const LinkConfig &config, QString *error = nullptr);

} // namespace spoonful

#endif
