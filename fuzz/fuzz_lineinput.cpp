// fuzz_lineinput - arbitrary bytes into the firmware's LineInput, with time passing.
//
// Input: bytes as received, one per millisecond (9600 baud), except an escape 0xFF c:
//   c & 3 == 0: a gap of (c >> 2) * 8 ms with nothing received (the pause may end a line),
//   c & 3 == 1: bytes were lost on reception here (the Hal::kLostBytes mark),
//   c & 3 == 2: the RESET real-time byte (reset()),
//   c & 3 == 3: a literal 0xFF byte.
// Asserts, for every line handed on: NUL-terminated, at most proto::kLineMax long, no blank at
// its end, error None, LineTooLong, BadByte or Overrun; a line without error holds no CR,
// LF, NUL or other control byte but TAB (and no byte >= 0x80 in a '$' command); the line that
// spans a loss (or the next one, when the loss fell between lines) and only that one is
// Overrun, unless a reset dropped it first (or a command ended by the pause after a gap and a
// stop word, lineinput.h); only a voice line or a damaged command ends on the pause (item 7);
// stopWord is set exactly when a run of ASCII letters received for the line (dropped bytes of a
// long line too; a loss, a pause or any other byte ends a run) is a stop word (spec item 5).
#include <cstddef>
#include <cstdint>

#include "check.h"
#include "hal.h"
#include "lineinput.h"
#include "voice.h"

using spoonful::LineInput;
namespace proto = spoonful::proto;

namespace {

struct Model {
    bool lostPending = false; // a loss that the next finished line must carry
    char word[17] = {};       // the run of letters under way, lower case
    unsigned wordLength = 0;  // 17: too long to be a stop word
    bool stopWord = false;    // a stop word in the line under way

    void byte(int b)
    {
        bool letter = (b >= 'a' && b <= 'z') || (b >= 'A' && b <= 'Z');
        if (!letter) {
            endWord();
            return;
        }
        if (wordLength < 16)
            word[wordLength] = static_cast<char>(b | 0x20);
        if (wordLength <= 16)
            ++wordLength;
    }
    void endWord()
    {
        if (wordLength > 0 && wordLength <= 16 &&
            spoonful::voice::isStopWord(word, static_cast<uint8_t>(wordLength)))
            stopWord = true;
        wordLength = 0;
    }
};

void checkLine(const LineInput &in, Model &m, bool byPause)
{
    const LineInput::Line &l = in.line();
    FUZZ_CHECK(l.length <= proto::kLineMax, "length %u", l.length);
    FUZZ_CHECK(l.text[l.length] == 0, "line not NUL-terminated at %u", l.length);
    FUZZ_CHECK(l.error == proto::Error::None || l.error == proto::Error::LineTooLong ||
                   l.error == proto::Error::BadByte || l.error == proto::Error::Overrun,
               "error %u", static_cast<unsigned>(l.error));
    FUZZ_CHECK(l.kind == LineInput::Kind::Command || l.kind == LineInput::Kind::Voice, "kind");
    if (l.length > 0) {
        // (A blank just inside a phone's '*' framing stays: the matcher reads it as a separator.)
        char first = l.text[0], last = l.text[l.length - 1];
        FUZZ_CHECK(l.kind == LineInput::Kind::Voice || (first != ' ' && first != '\t'), "leading blank");
        FUZZ_CHECK(last != ' ' && last != '\t', "trailing blank");
    }
    if (l.error == proto::Error::None) {
        for (uint8_t i = 0; i < l.length; ++i) {
            uint8_t b = static_cast<uint8_t>(l.text[i]);
            FUZZ_CHECK(b >= 0x20 || b == '\t', "control byte 0x%02x at %u in a clean line", b, i);
            FUZZ_CHECK(b != 0x7F, "DEL in a clean line");
            FUZZ_CHECK(!(b >= 0x80 && l.kind == LineInput::Kind::Command),
                       "byte 0x%02x in a clean command", b);
        }
        FUZZ_CHECK(l.kind != LineInput::Kind::Command || l.text[0] == '$', "command without '$'");
    }
    FUZZ_CHECK(l.stopWord == m.stopWord, "stopWord %d, expected %d, in \"%s\"", l.stopWord, m.stopWord,
               l.text);
    m.stopWord = false;
    // A command that went quiet and then heard a stop word lost its terminator (lineinput.h): it
    // ends on the next pause as if bytes were lost.
    const bool cutCommand = byPause && l.kind == LineInput::Kind::Command && l.stopWord;
    if (m.lostPending)
        FUZZ_CHECK(l.error == proto::Error::Overrun, "the line after a loss is not refused (error %u)",
                   static_cast<unsigned>(l.error));
    else
        FUZZ_CHECK(l.error != proto::Error::Overrun || cutCommand, "Overrun without a loss: \"%s\"", l.text);
    m.lostPending = false;
    if (byPause)
        FUZZ_CHECK(l.kind == LineInput::Kind::Voice || l.error != proto::Error::None,
                   "a whole '$' command ended on the pause: \"%s\"", l.text);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    LineInput in;
    Model m;
    uint32_t now = 1000, lastByte = now;
    auto settle = [&](bool completed, bool byPause) {
        FUZZ_CHECK(completed == in.ready(), "push/pause result disagrees with ready()");
        if (completed) {
            m.endWord(); // the line's end ends its last word
            checkLine(in, m, byPause);
            in.consume();
            FUZZ_CHECK(!in.ready(), "still ready after consume()");
        }
    };
    for (size_t i = 0; i < size; ++i) {
        uint8_t b = data[i];
        if (b == 0xFF && i + 1 < size) {
            uint8_t c = data[++i];
            switch (c & 3) {
            case 0:
                now += static_cast<uint32_t>(c >> 2) * 8;
                if (now - lastByte >= proto::kPhrasePauseMs)
                    m.endWord(); // silence ends a word too (lineinput.cpp)
                settle(in.pause(now), true);
                continue;
            case 1:
                m.endWord();
                m.lostPending = true;
                lastByte = now;
                settle(in.push(spoonful::Hal::kLostBytes, now), false);
                continue;
            case 2:
                in.reset();
                m.lostPending = false;
                m.stopWord = false;
                m.wordLength = 0;
                continue;
            default:
                break; // the byte itself
            }
        }
        now += 1;
        lastByte = now;
        m.byte(b);
        settle(in.push(b, now), false);
        settle(in.pause(now), true);
    }
    now += proto::kPhrasePauseMs;
    settle(in.pause(now), true);
    return 0;
}
