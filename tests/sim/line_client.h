// line_client.h - a minimal client of wire protocol v1 over a real QSerialPort, for tests.
//
// It splits what the robot sends into lines and sorts each as docs/protocol.md says a client
// can: telemetry ('<', decoded with proto::decodeTelemetry), events ('['), data lines ('$',
// which must come immediately before their "ok") and final replies ("ok", "error:N").
// Anything else is a protocol violation, kept for the test to assert on. Everything received
// stays in one ordered log, so tests can check the order of events, replies and telemetry.
//
// One exception, because it is physics rather than protocol: a reset stops the UART in the
// middle of whatever it was sending, and the robot's first line after any reset is a
// "[boot ...]" event. So a line that does not parse (or is empty) is excused if a boot event
// follows it or is glued to its end; it is counted in cutByReset().
#ifndef SPOONFUL_TESTS_SIM_LINE_CLIENT_H
#define SPOONFUL_TESTS_SIM_LINE_CLIENT_H

#include <QByteArray>
#include <QObject>
#include <QSerialPort>
#include <QStringList>
#include <QVector>
#include <functional>

#include "protocol.h"

namespace simtest {

struct Item {
    enum Kind { Telemetry, Event, Data, Ok, Error };
    Kind kind;
    QByteArray line;                   // without the newline
    spoonful::proto::Telemetry t = {}; // Telemetry
    int error = 0;                     // Error: N
    QByteArray data;                   // Ok / Error: the data line just before it, if any

    bool isFinal() const { return kind == Ok || kind == Error; }
    char state() const { return static_cast<char>(t.state); }
};

struct Reply {
    bool received = false;
    bool ok = false;
    int error = 0;
    QByteArray data; // the data line, or empty
    int index = -1;  // where the final reply sits in the log
    QByteArray text() const { return received ? (ok ? "ok" : "error:" + QByteArray::number(error)) : "(no reply)"; }
};

class LineClient : public QObject {
    Q_OBJECT
public:
    explicit LineClient(QObject *parent = nullptr);

    bool open(const QString &path, qint32 baud = 9600, QString *why = nullptr);
    void close();
    bool isOpen() const { return port_.isOpen(); }

    // Sends bytes exactly as given (no terminator added).
    void send(const QByteArray &bytes);
    // Sends bytes (exactly as given) and waits for the next final reply.
    Reply request(const QByteArray &bytes, int timeoutMs);
    // Sends line + "\r" and waits for its reply.
    Reply command(const QByteArray &line, int timeoutMs = 5000) { return request(line + "\r", timeoutMs); }

    // Lets the event loop run (serial input, the simulator's stderr) for about ms.
    void pump(int ms);
    // Pumps until pred() holds or timeoutMs pass; returns pred().
    bool waitFor(const std::function<bool()> &pred, int timeoutMs);

    // The log.
    int size() const { return items_.size(); }
    const Item &at(int i) const { return items_.at(i); }
    int finals(int from = 0) const;
    Reply reply(int finalNumber) const;          // the n-th final reply (0-based), overall
    int indexOfEvent(const QByteArray &event, int from = 0) const;
    bool waitForEvent(const QByteArray &event, int from, int timeoutMs);
    QVector<const Item *> telemetry(int from = 0, int to = -1) const;
    const Item *lastTelemetry() const;
    // Waits for n telemetry lines after index from.
    bool waitForTelemetry(int from, int n, int timeoutMs);
    // Waits for a telemetry line after from whose state is one of states.
    bool waitForState(const char *states, int from, int timeoutMs);
    QList<QByteArray> events(int from = 0, int to = -1) const;

    QStringList violations() const;
    int cutByReset() const { return cut_; }
    uint64_t bytesReceived() const { return bytes_; }

private:
    void onReadyRead();
    void handleLine(QByteArray line);
    void violation(const QString &what) { violations_ << what; }

    QSerialPort port_;
    QByteArray partial_;
    bool synced_ = false;      // the first line after opening may be the tail of an older one
    QVector<Item> items_;
    QVector<int> finalAt_;     // indices into items_ of the final replies
    QStringList violations_;
    QString suspect_;          // why the last line did not parse, until we know if a boot follows
    int cut_ = 0;
    uint64_t bytes_ = 0;
};

} // namespace simtest

#endif
