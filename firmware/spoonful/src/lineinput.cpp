// lineinput.cpp - see lineinput.h.
#include "lineinput.h"

namespace spoonful {

bool LineInput::push(uint8_t b, uint32_t now)
{
    lastByte_ = now;
    if (b == '\r' || b == '\n')
        return finish();
    if (!started_) {
        if (b == ' ' || b == '\t')
            return false;
        started_ = true;
        line_.kind = b == '$' ? Kind::Command : Kind::Voice;
        if (b == '*') {
            starred_ = true;
            return false; // the framing is not part of the phrase
        }
    } else if (starred_ && (b == '#' || b == '.')) {
        return finish();
    }
    if (b == 0 || (b < 0x20 && b != '\t') || b == 0x7F || (b >= 0x80 && line_.kind == Kind::Command))
        badByte_ = true;
    if (line_.length >= proto::kLineMax) {
        overflow_ = true;
        return false;
    }
    line_.text[line_.length++] = static_cast<char>(b);
    return false;
}

bool LineInput::pause(uint32_t now)
{
    if (!started_ || ready_ || now - lastByte_ < proto::kPhrasePauseMs)
        return false;
    return finish();
}

bool LineInput::finish()
{
    if (!started_)
        return false; // a blank line, or the LF of a CR LF pair
    // Trailing blanks are not part of the line.
    while (line_.length > 0 && (line_.text[line_.length - 1] == ' ' || line_.text[line_.length - 1] == '\t'))
        --line_.length;
    line_.text[line_.length] = 0;
    line_.error = lost_       ? proto::Error::Overrun
                : overflow_ ? proto::Error::LineTooLong
                : badByte_  ? proto::Error::BadByte
                            : proto::Error::None;
    started_ = starred_ = overflow_ = badByte_ = lost_ = false;
    ready_ = true;
    return true;
}

void LineInput::consume()
{
    ready_ = false;
    line_.length = 0;
    line_.text[0] = 0;
}

void LineInput::reset()
{
    consume();
    started_ = starred_ = overflow_ = badByte_ = lost_ = false;
}

} // namespace spoonful
