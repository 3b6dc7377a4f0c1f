// lineinput.cpp - see lineinput.h.
#include "codegen.h" // first: see codegen.h
#include "lineinput.h"

#include "hal.h"
#include "voice.h"

namespace spoonful {

void LineInput::letter(uint8_t b)
{
    if (wordLength_ < kWordMax)
        word_[wordLength_] = static_cast<char>(b | 0x20); // ASCII letters: lower case
    if (wordLength_ <= kWordMax)
        ++wordLength_; // kWordMax + 1 marks a run too long to be a stop word
}

void LineInput::endWord()
{
    if (wordLength_ > 0 && wordLength_ <= kWordMax && voice::isStopWord(word_, wordLength_))
        stopWord_ = true;
    wordLength_ = 0;
}

bool LineInput::push(int16_t in, uint32_t now)
{
    lastByte_ = static_cast<uint16_t>(now);
    if (in == Hal::kResetHere)
        return false; // its RESET drained up to here already (robot.cpp)
    if (in == Hal::kLostBytes) {
        // The lost bytes belong to the line under way, or to the next one if none is: its
        // start may be what went missing. Either way that line is not executed.
        lost_ = true;
        endWord(); // a word cut by the loss is no word
        return false;
    }
    const uint8_t b = static_cast<uint8_t>(in);
    const bool isLetter = (b >= 'a' && b <= 'z') || (b >= 'A' && b <= 'Z');
    if (isLetter)
        letter(b);
    else
        endWord();
    if (b == '\r' || b == '\n')
        return finish();
    if (!started_) {
        if (b == ' ' || b == '\t')
            return false;
        started_ = true;
        line_.kind = b == proto::kCommandStart ? Kind::Command : Kind::Voice;
        if (b == proto::kPhraseStart) {
            starred_ = true;
            return false; // the framing is not part of the phrase
        }
    } else if (starred_ && (b == proto::kPhraseEnd || b == proto::kPhraseEndDot)) {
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
    // Only a phone's phrase may end on silence; a command waits for its terminator - unless it
    // is damaged already: it will be refused anyway, and ending it here keeps it from
    // swallowing the next, whole line.
    const uint16_t quiet = static_cast<uint16_t>(static_cast<uint16_t>(now) - lastByte_);
    if (!started_ || ready_ || quiet < proto::kPhrasePauseMs)
        return false;
    endWord(); // silence ends a word too
    if (line_.kind == Kind::Command && !(lost_ || overflow_ || badByte_)) {
        // A command that went quiet and then heard a stop word has lost its terminator: what
        // follows the gap is someone else's phrase (a phone's bare "stop"). It must not wait.
        if (!(gapped_ && stopWord_)) {
            gapped_ = true;
            lastByte_ = static_cast<uint16_t>(now); // one gap per pause, not one per poll
            return false;
        }
        lost_ = true;
    }
    return finish();
}

bool LineInput::finish()
{
    endWord();
    if (!started_)
        return false; // a blank line, or the LF of a CR LF pair (a loss stays for the next line)
    // Trailing blanks are not part of the line.
    while (line_.length > 0 && (line_.text[line_.length - 1] == ' ' || line_.text[line_.length - 1] == '\t'))
        --line_.length;
    line_.text[line_.length] = 0;
    line_.error = lost_       ? proto::Error::Overrun
                : overflow_ ? proto::Error::LineTooLong
                : badByte_  ? proto::Error::BadByte
                            : proto::Error::None;
    line_.stopWord = stopWord_;
    clearFlags();
    ready_ = true;
    return true;
}

// Out of line: one body for finish() and reset() (16 B less of the Uno's flash).
__attribute__((noinline)) void LineInput::clearFlags()
{
    started_ = starred_ = overflow_ = badByte_ = lost_ = stopWord_ = gapped_ = false;
}

// Out of line: LTO would copy it into each of its callers.
__attribute__((noinline)) void LineInput::consume()
{
    ready_ = false;
    line_.length = 0;
    line_.text[0] = 0;
    line_.stopWord = false;
}

void LineInput::reset()
{
    consume();
    clearFlags();
    wordLength_ = 0;
}

} // namespace spoonful
