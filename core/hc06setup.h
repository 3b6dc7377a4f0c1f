// hc06setup.h - sets up the robot's HC-06 module over a USB-serial adapter: version, name, PIN
// and baud rate, in either of the two AT dialects the module is sold with.
//
// The module takes AT commands only while no Bluetooth link is up, so set-up is done with the
// module wired to a USB-serial adapter (docs/hc06.md has the wiring). Two dialects exist:
// - Legacy (the original firmware, "linvorV1.8" and alike): no line ending; the module ends a
//   command by a pause of about a second, and answers without a line ending ("OKsetname").
// - CrLf (clones with firmware "3.0-20170609"): commands end in CR LF, answers are lines ending
//   in "OK" or "ERROR", and the forms are AT+NAME:x, AT+PSWD:x, AT+UART=rate,0,0.
// detect() finds the baud rate and the dialect by itself: it sends "AT" and waits out the
// pause (a legacy module answers), then sends the CR LF that completes "AT\r\n" for a clone.
// After a baud change the setup follows the module to its new rate and checks it answers.
//
// One operation at a time; each ends with exactly one done() carrying a readable message.
#ifndef SPOONFUL_CORE_HC06SETUP_H
#define SPOONFUL_CORE_HC06SETUP_H

#include <QByteArray>
#include <QList>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include <functional>
#include <memory>

namespace spoonful {

class Link;

class Hc06Setup : public QObject {
    Q_OBJECT
public:
    enum class Dialect { Unknown, Legacy, CrLf };
    Q_ENUM(Dialect)
    enum class Operation { Detect, Version, Rename, SetPin, SetBaud };
    Q_ENUM(Operation)

    // Opens a link to the module at this baud rate (a SerialLink on the adapter's port).
    using LinkFactory = std::function<std::unique_ptr<Link>(qint32 baud)>;
    struct Timing {
        int pauseMs = 1200;   // longer than the legacy module's end-of-command pause (~1 s)
        int answerMs = 800;   // how long a module may take to answer once the command ended
    };

    explicit Hc06Setup(LinkFactory factory, QObject *parent = nullptr);
    Hc06Setup(LinkFactory factory, Timing timing, QObject *parent = nullptr);
    ~Hc06Setup() override;

    // The baud rates a module can be set to, and the ones detect() tries (9600 first: the
    // factory rate and the robot's).
    static const QList<qint32> &baudRates();
    static bool validName(const QString &name);  // 1-20 printable ASCII characters, no space
    static bool validPin(const QString &pin);    // 4 digits

    // Each returns false (and does nothing) if an operation is under way or the argument is
    // not valid; otherwise done() follows once.
    bool detect();
    bool readVersion();
    bool rename(const QString &name);
    bool setPin(const QString &pin);
    bool setBaud(qint32 baud);

    bool busy() const { return op_ != nullptr; }
    Dialect dialect() const { return dialect_; }
    qint32 baud() const { return baud_; }      // the module's rate, once detected
    QString version() const { return version_; }

signals:
    // ok, a sentence for the caregiver, and the value read (the version) where there is one.
    void done(spoonful::Hc06Setup::Operation op, bool ok, const QString &message, const QString &value);

private:
    struct Pending;
    bool start(Operation op);
    void openAt(qint32 baud, std::function<void(bool, const QString &)> then);
    void command(const QByteArray &bytes, std::function<void(const QByteArray &)> then);
    void tryBaud(int index);
    void afterDetect(std::function<void()> then);
    void finish(bool ok, const QString &message, const QString &value = QString());
    void onBytes(const QByteArray &bytes);
    void replyEnded();
    QString notAnswering() const;

    LinkFactory factory_;
    Timing timing_;
    std::unique_ptr<Link> link_;
    std::unique_ptr<Pending> op_;
    Dialect dialect_ = Dialect::Unknown;
    qint32 baud_ = 0;
    QString version_;
    QByteArray reply_;
    std::function<void(const QByteArray &)> replyDone_;
    QTimer replyTimer_;
};

} // namespace spoonful

#endif
