// robotwords.h - the robot's refusals and events in words for the person at the console.
//
// RobotResult::message() and the event text are short and fixed ("error 15: person at the
// spoon", "[close]"): logs, the traffic view and scripts read them. These are the sentences a
// caregiver reads instead: what happened and what to do, translated (context
// "spoonful::RobotWords"; the console loads the translations, the CLI speaks English).
#ifndef SPOONFUL_CORE_ROBOTWORDS_H
#define SPOONFUL_CORE_ROBOTWORDS_H

#include <QString>

namespace spoonful {

struct RobotResult;

// What "error:code" means, as a sentence: "The person is at the spoon: the arm waits until
// they have drawn back". A code the console does not know is said as such.
QString errorWords(int code);
// A reply in words: empty for ok; the error's sentence; a timeout or a link that went away.
QString resultWords(const RobotResult &r);
// An event line (without brackets) in words, or empty when it needs none for people
// (telemetry-like steps of a cycle: start, mouth, eating, done).
QString eventWords(const QString &event);

} // namespace spoonful

#endif
