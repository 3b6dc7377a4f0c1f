// command_run.h - one line's run, inside the commands unit: the handlers of commands.cpp and
// commands_settings.cpp share the robot and the time the line was taken.
#ifndef SPOONFUL_COMMAND_RUN_H
#define SPOONFUL_COMMAND_RUN_H

#include <stdint.h>
#include "command_line.h"
#include "lineinput.h"
#include "robot.h"

namespace spoonful {

class CommandRun {
public:
    CommandRun(Robot &r, uint32_t now) : r_(r), now_(now) {}

    void voice(const LineInput::Line &line);
    void command(const LineInput::Line &line);

private:
    proto::Error run(const Parsed &p);
    proto::Error setting(const Parsed &p); // commands_settings.cpp
    proto::Error pose(const Parsed &p);    // commands_settings.cpp
    // Static, so that no pointer to a run leaves the dispatch: LTO then keeps its robot as the
    // constant address it is, where the calls it leaves out of line would have it read from the
    // stack.
    static proto::Error jog(Robot &r, uint32_t now, const Parsed &p);
    proto::Error unlock(const Parsed &p);
    static proto::Error resume(Robot &r, uint32_t now);
    bool needsCode(const Parsed &p, char c) const;
    proto::Error version();
    proto::Error status();
    bool editable() const { return r_.feeding().mayEditSettings(); }
    proto::Error notEditable() const; // why not: the truest answer, as the other commands give

    Robot &r_;
    uint32_t now_;
};

} // namespace spoonful

#endif
