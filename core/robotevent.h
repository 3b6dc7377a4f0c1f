// robotevent.h - what an event line from the robot is about, for the console and the CLI.
#ifndef SPOONFUL_CORE_ROBOTEVENT_H
#define SPOONFUL_CORE_ROBOTEVENT_H

#include <QString>

namespace spoonful {

// --- Events --------------------------------------------------------------------------------

struct RobotEvent {
    // Close: a move or jog towards the mouth held short because the face was closer than the
    // taught mouth (the arm is Idle there). Boot: the robot restarted ("power", "watchdog",
    // "reset"); a cycle it cut short follows as "cycle N abort".
    enum class Kind { Voice, Cycle, Move, Stop, Resume, Reset, Jog, Fault, Close, Boot, Other };
    Kind kind = Kind::Other;
    int bowl = 0;  // 1-based, for Cycle events
    QString what;  // the word after the bowl or the kind: "start", "done", "food", "timeout" ...
    QString words; // in words for people (robotwords.h eventWords), or empty
};
// What an event line ("cycle 2 start", without the brackets) is about.
RobotEvent describeEvent(const QString &text);
// A cycle that is over: done or abort (after a new order, a move, a stop and a new command, a
// reset or a restart). Every "cycle N start" is followed by exactly one of them.
bool endsCycle(const RobotEvent &e);

} // namespace spoonful

#endif
