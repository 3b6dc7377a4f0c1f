// hc06setup.cpp - see hc06setup.h. Command forms and answers: docs/hc06.md.
#include "hc06setup.h"

#include "link.h"

namespace spoonful {

namespace {

constexpr int kQuietMs = 250; // a legacy answer has ended when the module is quiet this long

// AT+BAUD<n> of the legacy firmware: n = 1 (1200) ... 8 (115200).
int legacyBaudCode(qint32 baud)
{
    static const qint32 rates[] = {1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200};
    for (int i = 0; i < 8; ++i)
        if (rates[i] == baud)
            return i + 1;
    return 0;
}

} // namespace

struct Hc06Setup::Pending {
    Operation op;
    std::function<void()> afterDetect; // the operation proper, once the module answers
};

Hc06Setup::Hc06Setup(LinkFactory factory, QObject *parent) : Hc06Setup(std::move(factory), Timing(), parent) {}

Hc06Setup::Hc06Setup(LinkFactory factory, Timing timing, QObject *parent)
    : QObject(parent), factory_(std::move(factory)), timing_(timing)
{
    replyTimer_.setSingleShot(true);
    connect(&replyTimer_, &QTimer::timeout, this, &Hc06Setup::replyEnded);
}

Hc06Setup::~Hc06Setup() = default;

const QList<qint32> &Hc06Setup::baudRates()
{
    static const QList<qint32> rates{9600, 115200, 57600, 38400, 19200};
    return rates;
}

bool Hc06Setup::validName(const QString &name)
{
    if (name.isEmpty() || name.size() > 20)
        return false;
    for (const QChar c : name)
        if (c.unicode() <= 0x20 || c.unicode() > 0x7e)
            return false;
    return true;
}

bool Hc06Setup::validPin(const QString &pin)
{
    if (pin.size() != 4)
        return false;
    for (const QChar c : pin)
        if (!c.isDigit() || c.unicode() > 0x7f)
            return false;
    return true;
}

bool Hc06Setup::start(Operation op)
{
    if (op_)
        return false;
    op_ = std::make_unique<Pending>();
    op_->op = op;
    return true;
}

// --- The line ------------------------------------------------------------------------------

void Hc06Setup::openAt(qint32 baud, std::function<void(bool, const QString &)> then)
{
    replyTimer_.stop();
    replyDone_ = nullptr;
    if (link_) { // perhaps inside its own received(): let it go once that returns
        link_->disconnect(this);
        link_->close();
        link_.release()->deleteLater();
    }
    link_ = factory_(baud);
    Link *link = link_.get();
    connect(link, &Link::received, this, &Hc06Setup::onBytes);
    connect(link, &Link::opened, this, [then] { then(true, QString()); });
    connect(link, &Link::failed, this, [this, then](Link::Failure, const QString &message) {
        if (!op_)
            return; // lost between operations: the next one opens it again
        replyTimer_.stop();
        replyDone_ = nullptr;
        then(false, message);
    });
    link->open();
}

// Sends bytes and collects the answer: a CrLf module's ends with its OK or ERROR line; a
// legacy module's (or no answer) ends after its pause, then a quiet spell.
void Hc06Setup::command(const QByteArray &bytes, std::function<void(const QByteArray &)> then)
{
    reply_.clear();
    replyDone_ = std::move(then);
    link_->write(bytes);
    const bool lineEnded = bytes.endsWith("\r\n");
    replyTimer_.start(lineEnded ? timing_.answerMs : timing_.pauseMs + timing_.answerMs);
}

void Hc06Setup::onBytes(const QByteArray &bytes)
{
    if (!replyDone_)
        return; // nothing asked: noise, or an answer that came too late
    reply_ += bytes;
    if (reply_.endsWith("\r\n") && (reply_.contains("OK") || reply_.contains("ERROR"))) {
        replyTimer_.stop();
        replyEnded();
        return;
    }
    replyTimer_.start(kQuietMs);
}

void Hc06Setup::replyEnded()
{
    auto then = std::move(replyDone_);
    replyDone_ = nullptr;
    if (then)
        then(reply_);
}

// --- Detection -----------------------------------------------------------------------------

bool Hc06Setup::detect()
{
    if (!start(Operation::Detect))
        return false;
    dialect_ = Dialect::Unknown;
    tryBaud(0);
    return true;
}

void Hc06Setup::tryBaud(int index)
{
    if (index >= baudRates().size()) {
        finish(false, notAnswering());
        return;
    }
    const qint32 baud = baudRates().at(index);
    openAt(baud, [this, index, baud](bool ok, const QString &message) {
        if (!ok) {
            finish(false, message); // the port itself: no permission, not found, busy
            return;
        }
        command("AT", [this, index, baud](const QByteArray &r) {
            if (r.contains("OK")) {
                dialect_ = Dialect::Legacy;
                baud_ = baud;
                afterDetect(nullptr);
                return;
            }
            command("\r\n", [this, index, baud](const QByteArray &r2) { // completes "AT\r\n"
                if (r2.contains("OK")) {
                    dialect_ = Dialect::CrLf;
                    baud_ = baud;
                    afterDetect(nullptr);
                    return;
                }
                tryBaud(index + 1);
            });
        });
    });
}

void Hc06Setup::afterDetect(std::function<void()> then)
{
    if (then) { // an operation asked: detect first unless the module answered already
        if (dialect_ != Dialect::Unknown && link_ && link_->state() == Link::State::Open) {
            then();
            return;
        }
        op_->afterDetect = std::move(then);
        dialect_ = Dialect::Unknown;
        tryBaud(0);
        return;
    }
    if (op_->afterDetect) {
        auto next = std::move(op_->afterDetect);
        op_->afterDetect = nullptr;
        next();
        return;
    }
    finish(true, tr("The module answers at %1 baud (%2 commands).")
                     .arg(baud_)
                     .arg(dialect_ == Dialect::Legacy ? tr("original") : tr("CR LF")));
}

QString Hc06Setup::notAnswering() const
{
    return tr("The module did not answer at any baud rate. Check that it is not connected over "
              "Bluetooth (its light must blink, not glow), that its TX goes to the adapter's RX and "
              "its RX to the adapter's TX, and that it has power (docs/hc06.md).");
}

// --- Operations ----------------------------------------------------------------------------

bool Hc06Setup::readVersion()
{
    if (!start(Operation::Version))
        return false;
    afterDetect([this] {
        const bool legacy = dialect_ == Dialect::Legacy;
        command(legacy ? QByteArray("AT+VERSION") : QByteArray("AT+VERSION\r\n"), [this, legacy](const QByteArray &r) {
            QString v = QString::fromLatin1(r).trimmed();
            if (legacy) {
                if (v.startsWith(QLatin1String("OK")))
                    v = v.mid(2);
            } else {
                const int colon = v.indexOf(QLatin1Char(':'));
                const int end = v.indexOf(QLatin1Char('\r'));
                v = colon < 0 ? QString() : v.mid(colon + 1, end < 0 ? -1 : end - colon - 1).trimmed();
            }
            if (v.isEmpty()) {
                finish(false, tr("The module did not say its version."));
                return;
            }
            version_ = v;
            finish(true, tr("Module firmware: %1.").arg(v), v);
        });
    });
    return true;
}

bool Hc06Setup::rename(const QString &name)
{
    if (!validName(name) || !start(Operation::Rename))
        return false;
    afterDetect([this, name] {
        const bool legacy = dialect_ == Dialect::Legacy;
        const QByteArray n = name.toLatin1();
        command(legacy ? "AT+NAME" + n : "AT+NAME:" + n + "\r\n", [this, legacy, name](const QByteArray &r) {
            const bool ok = legacy ? r.contains("OKsetname") : r.contains("OK");
            finish(ok, ok ? tr("The module is now called \"%1\"; phones see the new name after "
                               "searching again.").arg(name)
                          : tr("The module did not take the name (it answered \"%1\").")
                                .arg(QString::fromLatin1(r).trimmed()));
        });
    });
    return true;
}

bool Hc06Setup::setPin(const QString &pin)
{
    if (!validPin(pin) || !start(Operation::SetPin))
        return false;
    afterDetect([this, pin] {
        const bool legacy = dialect_ == Dialect::Legacy;
        const QByteArray p = pin.toLatin1();
        command(legacy ? "AT+PIN" + p : "AT+PSWD:" + p + "\r\n", [this, legacy](const QByteArray &r) {
            const bool ok = legacy ? r.contains("OKsetPIN") : r.contains("OK");
            finish(ok, ok ? tr("The PIN is changed. Pair again with the new PIN: computers and "
                               "phones paired before must forget the robot first.")
                          : tr("The module did not take the PIN (it answered \"%1\").")
                                .arg(QString::fromLatin1(r).trimmed()));
        });
    });
    return true;
}

bool Hc06Setup::setBaud(qint32 baud)
{
    if (!legacyBaudCode(baud) || !baudRates().contains(baud) || !start(Operation::SetBaud))
        return false;
    afterDetect([this, baud] {
        const bool legacy = dialect_ == Dialect::Legacy;
        const QByteArray cmd = legacy ? "AT+BAUD" + QByteArray::number(legacyBaudCode(baud))
                                      : "AT+UART=" + QByteArray::number(baud) + ",0,0\r\n";
        command(cmd, [this, legacy, baud](const QByteArray &r) {
            if (!(legacy ? r.contains("OK" + QByteArray::number(baud)) : r.contains("OK"))) {
                finish(false, tr("The module did not take %1 baud (it answered \"%2\").")
                                  .arg(baud).arg(QString::fromLatin1(r).trimmed()));
                return;
            }
            // Follow it: the module answers at the new rate from now on.
            openAt(baud, [this, legacy, baud](bool ok, const QString &message) {
                if (!ok) {
                    finish(false, message);
                    return;
                }
                command(legacy ? QByteArray("AT") : QByteArray("AT\r\n"), [this, baud](const QByteArray &r2) {
                    if (!r2.contains("OK")) {
                        finish(false, tr("The module took %1 baud but does not answer at it: "
                                         "detect it again.").arg(baud));
                        return;
                    }
                    baud_ = baud;
                    finish(true, tr("The module now talks at %1 baud. The robot's firmware must "
                                    "use the same rate (SPOONFUL_BAUD, 9600 unless it was built "
                                    "otherwise).").arg(baud));
                });
            });
        });
    });
    return true;
}

void Hc06Setup::finish(bool ok, const QString &message, const QString &value)
{
    replyTimer_.stop();
    replyDone_ = nullptr;
    const Operation op = op_ ? op_->op : Operation::Detect;
    op_.reset();
    emit done(op, ok, message, value);
}

} // namespace spoonful
