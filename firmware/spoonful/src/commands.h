// commands.h - executing one finished line: a '$' command or voice text.
//
// Every path ends in exactly one reply. Arguments are parsed and checked in full before
// anything changes, so a rejected line leaves the robot exactly as it was.
#ifndef SPOONFUL_COMMANDS_H
#define SPOONFUL_COMMANDS_H

#include <stdint.h>
#include "lineinput.h"

namespace spoonful {

class Robot;

class Commands {
public:
    static void execute(Robot &robot, const LineInput::Line &line, uint32_t now);
};

} // namespace spoonful

#endif
