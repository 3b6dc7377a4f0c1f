// lineinput.h - assembling serial bytes into lines, as phones and consoles send them.
//
// A line ends at CR or LF, at '#' or '.' when it began with '*' (phone voice apps), or after
// proto::kPhrasePauseMs of silence (apps that send no terminator at all). Leading whitespace and
// blank lines are dropped. A line that is too long, or holds a NUL or control byte (or any
// non-ASCII byte in a '$' command), is consumed to its end and handed on with its error, so it
// gets exactly one reply and nothing else happens. Real-time bytes never get here (hal.h).
#ifndef SPOONFUL_LINEINPUT_H
#define SPOONFUL_LINEINPUT_H

#include <stdint.h>
#include "protocol.h"

namespace spoonful {

class LineInput {
public:
    enum class Kind : uint8_t { Command, Voice };
    struct Line {
        char text[proto::kLineMax + 1]; // NUL-terminated; a voice line without its '*' framing
        uint8_t length;
        Kind kind;
        proto::Error error; // LineTooLong or BadByte, else None
    };

    // One byte in. Returns true when it completed a line (then read line(), then consume()).
    // Must not be called while ready().
    bool push(uint8_t b, uint32_t now);
    // Ends a partial line after the pause. Returns true when it did.
    bool pause(uint32_t now);
    bool ready() const { return ready_; }
    const Line &line() const { return line_; }
    void consume();
    void reset(); // drop any partial line (the RESET real-time byte)
    // Bytes were lost on reception: the line being received (or the next one, if none is)
    // cannot be trusted, whatever it looks like.
    void lost() { lost_ = true; }

private:
    bool finish();

    Line line_ = {};
    bool started_ = false; // a non-blank byte has arrived
    bool starred_ = false;
    bool ready_ = false;
    bool overflow_ = false;
    bool badByte_ = false;
    bool lost_ = false;
    uint32_t lastByte_ = 0;
};

} // namespace spoonful

#endif
