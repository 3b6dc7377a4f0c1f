// linesplitter.cpp - see linesplitter.h.
#include "linesplitter.h"

namespace spoonful {

namespace {
const int kMaxLine = 256; // far beyond anything the robot sends: a runaway line is noise
}

QVector<WireLine> LineSplitter::feed(const QByteArray &bytes)
{
    QVector<WireLine> lines;
    for (char c : bytes) {
        if (c == '\n') {
            if (partial_.endsWith('\r'))
                partial_.chop(1);
            if (!partial_.isEmpty())
                lines.push_back(classify(partial_));
            partial_.clear();
        } else if (partial_.size() < kMaxLine) {
            partial_.append(c);
        }
    }
    return lines;
}

WireLine LineSplitter::classify(const QByteArray &line)
{
    WireLine w;
    w.text = line;
    if (line.startsWith('<')) {
        if (proto::decodeTelemetry(line.constData(), size_t(line.size()), w.telemetry))
            w.kind = WireLine::Kind::Telemetry;
    } else if (line.startsWith('[') && line.endsWith(']')) {
        w.kind = WireLine::Kind::Event;
        w.text = line.mid(1, line.size() - 2);
    } else if (line.startsWith('$')) {
        w.kind = WireLine::Kind::Data;
    } else if (line == "ok") {
        w.kind = WireLine::Kind::Ok;
    } else if (line.startsWith("error:")) {
        bool ok = false;
        w.error = line.mid(6).toInt(&ok);
        if (ok)
            w.kind = WireLine::Kind::Error;
    }
    return w;
}

} // namespace spoonful
