// fuzz_telemetry - the console's reading of what a robot sends: the line splitter, the reply
// and push classification, the telemetry decoder, the event reader and the protocol client.
//
// Input: byte 0 seeds how the stream is cut into chunks (as a serial port delivers it), the rest
// is the stream from the robot.
// Asserts: LineSplitter gives the same lines however the stream is cut; each line is classified
// by its first characters as docs/protocol.md says (telemetry exactly when decodeTelemetry
// accepts it, and then encodeTelemetry gives the same 17 characters back; an event inside its
// brackets; "ok"; "error:N"; a '$' data line); describeEvent names a bowl 1-4 for a cycle.
// A RobotClient on a link that delivers the stream (the handshake and the reading of the whole
// state, answered by fuzz) keeps in its state() only values that pass the firmware's checks,
// and never sends a line of its own that could move the arm: only $V, $T 20, setting reads and
// pose reads.
#include <QCoreApplication>
#include <QSet>

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "check.h"
#include "consolemodel.h"
#include "linesplitter.h"
#include "link.h"
#include "robotclient.h"

using namespace spoonful;

namespace {

// A link that is open from the start and records what the client writes.
class FuzzLink : public Link {
public:
    void open() override {}
    void close() override {}
    qint64 write(const QByteArray &bytes) override
    {
        written += bytes;
        return bytes.size();
    }
    State state() const override { return State::Open; }
    QString name() const override { return QStringLiteral("fuzz"); }
    void deliver(const QByteArray &bytes) { emit received(bytes); }
    QByteArray written;
};

// The lines a client may send unasked: the handshake and the reading of the state.
QSet<QByteArray> allowedLines()
{
    QSet<QByteArray> ok{"$V", "$T 20"};
    char name[16];
    for (uint8_t id = 0; id < proto::kSettings; ++id)
        ok.insert("$" + QByteArray(name, proto::settingName(proto::Setting(id), name)));
    for (uint8_t slot = 0; slot < proto::kSlots; ++slot)
        ok.insert("$P " + QByteArray(name, proto::slotName(slot, name)));
    return ok;
}

bool zeroPose(const int16_t *p)
{
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        if (p[j] != 0)
            return false;
    return true;
}

void checkLine(const WireLine &w, const QByteArray &raw)
{
    FUZZ_CHECK(!raw.isEmpty() && raw.size() <= 256, "a line of %d bytes", int(raw.size()));
    proto::Telemetry t{};
    const bool decodes = raw.startsWith('<') && proto::decodeTelemetry(raw.constData(), size_t(raw.size()), t);
    FUZZ_CHECK((w.kind == WireLine::Kind::Telemetry) == decodes, "telemetry classification of \"%s\"",
               raw.constData());
    switch (w.kind) {
    case WireLine::Kind::Telemetry: {
        uint8_t out[proto::kTelemetryLength];
        proto::encodeTelemetry(w.telemetry, out);
        FUZZ_CHECK(std::memcmp(out, raw.constData(), proto::kTelemetryLength - 1) == 0 &&
                       out[proto::kTelemetryLength - 1] == '\n',
                   "telemetry \"%s\" does not encode back to itself", raw.constData());
        break;
    }
    case WireLine::Kind::Event: {
        FUZZ_CHECK(raw.startsWith('[') && raw.endsWith(']') && w.text == raw.mid(1, raw.size() - 2), "event \"%s\"",
                   raw.constData());
        RobotEvent e = describeEvent(QString::fromLatin1(w.text));
        if (e.kind == RobotEvent::Kind::Cycle)
            FUZZ_CHECK(e.bowl >= 1 && e.bowl <= proto::kMaxBowls, "cycle event of bowl %d", e.bowl);
        endsCycle(e);
        break;
    }
    case WireLine::Kind::Ok:
        FUZZ_CHECK(raw == "ok", "\"%s\" read as ok", raw.constData());
        break;
    case WireLine::Kind::Error:
        FUZZ_CHECK(raw.startsWith("error:"), "\"%s\" read as an error", raw.constData());
        break;
    case WireLine::Kind::Data:
        FUZZ_CHECK(raw.startsWith('$'), "\"%s\" read as data", raw.constData());
        break;
    case WireLine::Kind::Other:
        FUZZ_CHECK(!raw.startsWith('$') && raw != "ok" && !(raw.startsWith('[') && raw.endsWith(']')),
                   "\"%s\" read as noise", raw.constData());
        break;
    }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    static QCoreApplication app(*argc, *argv); // the client's timers need an event dispatcher
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0)
        return 0;
    uint32_t seed = data[0] * 2654435761u + 1;
    const QByteArray stream(reinterpret_cast<const char *>(data + 1), int(size - 1));

    // The whole stream at once, and in chunks.
    LineSplitter whole, chunked;
    const QVector<WireLine> all = whole.feed(stream);
    QVector<WireLine> pieces;
    FuzzLink link;
    RobotClient client;
    client.setLink(&link);
    for (int at = 0; at < stream.size();) {
        seed = seed * 1103515245u + 12345u;
        const int n = int((seed >> 16) % 16) + 1;
        const QByteArray chunk = stream.mid(at, n);
        pieces += chunked.feed(chunk);
        link.deliver(chunk);
        at += n;
    }
    FUZZ_CHECK(all.size() == pieces.size(), "%d lines whole, %d in chunks", int(all.size()), int(pieces.size()));

    // The raw lines, to hold each classification against.
    QList<QByteArray> raw;
    QByteArray partial;
    for (char c : stream) {
        if (c == '\n') {
            if (partial.endsWith('\r'))
                partial.chop(1);
            if (!partial.isEmpty())
                raw << partial;
            partial.clear();
        } else if (partial.size() < 256) {
            partial.append(c);
        }
    }
    FUZZ_CHECK(raw.size() == all.size(), "%d lines, %d newlines ending a line", int(all.size()), int(raw.size()));
    for (int k = 0; k < all.size(); ++k) {
        FUZZ_CHECK(all[k].kind == pieces[k].kind && all[k].text == pieces[k].text && all[k].error == pieces[k].error,
                   "line %d differs with the cut", k);
        checkLine(all[k], raw[k]);
    }

    // The client's state holds nothing the firmware's checks refuse.
    const Settings &s = client.state();
    for (uint8_t slot = 0; slot < proto::kSlots; ++slot)
        FUZZ_CHECK(zeroPose(s.poses[slot]) || validPose(s.poses[slot]), "client state: slot %u holds a bad pose",
                   slot);
    for (uint8_t id = 0; id < proto::kNumericSettings; ++id)
        FUZZ_CHECK(s.values[id] == 0 || validValue(proto::Setting(id), s.values[id]),
                   "client state: setting %u holds %d", id, s.values[id]);
    for (uint8_t b = 0; b < proto::kMaxBowls; ++b)
        FUZZ_CHECK(validFoodName(s.foods[b], uint8_t(strnlen(s.foods[b], sizeof s.foods[b]))),
                   "client state: food %u is \"%.12s\"", b, s.foods[b]);
    FUZZ_CHECK(client.pendingRequests() >= 0, "pending requests");

    static const QSet<QByteArray> allowed = allowedLines();
    for (const QByteArray &l : link.written.split('\n')) {
        if (!l.isEmpty())
            FUZZ_CHECK(allowed.contains(l), "the client sent \"%s\" of its own accord", l.constData());
    }
    client.setLink(nullptr);
    return 0;
}
