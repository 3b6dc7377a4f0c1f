// voice.h - turning what a phone's speech recogniser sends into a food, "stop" or "resume".
//
// One matcher for the robot and the console (the console compiles this file too), so the
// console shows exactly what the robot will do with a phrase. No heap, no STL, bounded stack.
#ifndef SPOONFUL_VOICE_H
#define SPOONFUL_VOICE_H

#include <stdint.h>

namespace spoonful {
namespace voice {

enum class Kind : uint8_t {
    Food = 0,   // food is the index of the food named
    Stop,       // "stop" and friends; wins over everything else in the phrase
    Resume,     // "resume", "continue"
    None,       // nothing recognisable
    Ambiguous,  // two foods match equally well: food and other are both set
    Empty,      // no letters at all
};

struct Match {
    Kind kind;
    uint8_t food;     // index into foods, for Food and Ambiguous
    uint8_t other;    // the second food, for Ambiguous
    uint8_t distance; // edits between the heard word(s) and the food name, for Food
};

constexpr uint8_t kMaxPhrase = 63;

// phrase: bytes as received (UTF-8, any case, optional '*' ... '#'/'.' framing, CR/LF).
// foods: count names, lower case ASCII; empty names are skipped (a bowl not in use).
Match match(const char *phrase, uint8_t length, const char *const *foods, uint8_t count);

// Is this word (lower-case ASCII, n letters) a stop word ("stop" within one edit, "halt",
// "stopp")? The matcher's own test, for the words of damaged lines (lineinput.h).
bool isStopWord(const char *word, uint8_t n);

} // namespace voice
} // namespace spoonful

#endif
