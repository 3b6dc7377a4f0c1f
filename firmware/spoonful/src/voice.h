// voice.h - turning what a phone's speech recogniser sends into a food, "stop" or "resume".
//
// One matcher for the robot and the console (the console compiles this file too), so the
// console shows exactly what the robot will do with a phrase. No heap, no STL, bounded stack.
// The words it knows (stop, resume, negation; English, Spanish, French) and why: voice.cpp.
#ifndef SPOONFUL_VOICE_H
#define SPOONFUL_VOICE_H

#include <stdint.h>

namespace spoonful {
namespace voice {

enum class Kind : uint8_t {
    Food = 0,   // food is the index of the food named
    Stop,       // "stop", "basta", "arrête" and friends; wins over everything else in the phrase
    Resume,     // "resume", "continue", "sigue", "reprends"
    None,       // nothing recognisable
    Ambiguous,  // two foods match equally well: food and other are both set
    Empty,      // no letters at all
    Negated,    // a negation ("no", "don't", "sin", "pas" ...): never serves, never resumes
    Damaged,    // bytes that are not valid UTF-8: a damaged line, refused whatever it names
};

struct Match {
    Kind kind;
    uint8_t food;     // index into foods, for Food and Ambiguous
    uint8_t other;    // the second food, for Ambiguous
    uint8_t distance; // edits between the heard word(s) and the food name, for Food
};

constexpr uint8_t kMaxPhrase = 63;

// phrase: bytes as received (UTF-8, any case, optional '*' ... '#'/'.' framing, CR/LF).
// foods: count names (folded as foodName() makes them; any UTF-8 is folded again); empty
// names and null pointers are skipped (a bowl not in use).
Match match(const char *phrase, uint8_t length, const char *const *foods, uint8_t count);

// Is this word (lower-case ASCII, n letters) a stop word of any language ("stop" within one
// edit, "halt", "basta", "arrete" ...)? The matcher's own test, for the words of damaged lines
// (lineinput.h). The words that stop only when said alone ("para", "wait") are not.
bool isStopWord(const char *word, uint8_t n);

// A food name as typed (UTF-8, any case) folded to what the robot stores and compares: lower
// case a-z, accents dropped ("Plátano" is "platano", "œ" "oe", "ß" "s"), spaces and hyphens
// kept. Writes at most cap (below 254) characters to out and returns how many, cap + 1 when
// the name is longer, or kBadName for a byte or character no name may hold (a digit,
// punctuation, a letter outside Latin-1 and œ, invalid UTF-8).
constexpr uint8_t kBadName = 0xFF;
uint8_t foodName(const char *text, uint8_t length, char *out, uint8_t cap);

} // namespace voice
} // namespace spoonful

#endif
