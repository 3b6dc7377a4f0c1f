// linesplitter.h - cuts the robot's byte stream into lines and says what each one is.
//
// docs/protocol.md promises that a client can always tell replies from pushes by the first
// character: '<' telemetry, '[' event, '$' a reply's data line, "ok"/"error:N" a final reply.
// Anything else (noise before a handshake, a boot banner of another firmware) is Other.
#ifndef SPOONFUL_CORE_LINESPLITTER_H
#define SPOONFUL_CORE_LINESPLITTER_H

#include <QByteArray>
#include <QVector>

#include "protocol.h"

namespace spoonful {

struct WireLine {
    enum class Kind { Telemetry, Event, Data, Ok, Error, Other };
    Kind kind = Kind::Other;
    QByteArray text;           // the line without its newline (events without brackets)
    proto::Telemetry telemetry{}; // for Telemetry
    int error = 0;             // for Error
};

class LineSplitter {
public:
    // Feeds bytes; returns the lines they completed.
    QVector<WireLine> feed(const QByteArray &bytes);
    void clear() { partial_.clear(); }
    static WireLine classify(const QByteArray &line);

private:
    QByteArray partial_;
};

} // namespace spoonful

#endif
