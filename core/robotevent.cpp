// robotevent.cpp - see robotevent.h.
#include "robotevent.h"

#include <QStringList>

#include "protocol.h"
#include "robotwords.h"

namespace spoonful {

// --- Events --------------------------------------------------------------------------------

RobotEvent describeEvent(const QString &text)
{
    RobotEvent e;
    const QStringList w = text.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    const QString first = w.value(0);
    if (first == QLatin1String("voice")) {
        e.kind = RobotEvent::Kind::Voice;
        e.what = w.value(1);
    } else if (first == QLatin1String("cycle")) {
        bool ok = false;
        const int bowl = w.value(1).toInt(&ok);
        if (ok && bowl >= 1 && bowl <= proto::kMaxBowls && w.size() >= 3) {
            e.kind = RobotEvent::Kind::Cycle;
            e.bowl = bowl;
            e.what = w.value(2);
        }
    } else if (first == QLatin1String("move")) {
        e.kind = RobotEvent::Kind::Move;
        e.what = w.value(1);
    } else if (first == QLatin1String("stop")) {
        e.kind = RobotEvent::Kind::Stop;
    } else if (first == QLatin1String("resume")) {
        e.kind = RobotEvent::Kind::Resume;
    } else if (first == QLatin1String("reset")) {
        e.kind = RobotEvent::Kind::Reset;
    } else if (first == QLatin1String("jog")) {
        e.kind = RobotEvent::Kind::Jog;
        e.what = w.value(1);
    } else if (first == QLatin1String("fault")) {
        e.kind = RobotEvent::Kind::Fault;
        e.what = w.value(1);
    } else if (first == QLatin1String("close")) {
        e.kind = RobotEvent::Kind::Close;
    } else if (first == QLatin1String("boot")) {
        e.kind = RobotEvent::Kind::Boot;
        e.what = w.value(1);
    }
    e.words = eventWords(text);
    return e;
}

bool endsCycle(const RobotEvent &e)
{
    return e.kind == RobotEvent::Kind::Cycle &&
           (e.what == QLatin1String("done") || e.what == QLatin1String("abort"));
}

} // namespace spoonful
