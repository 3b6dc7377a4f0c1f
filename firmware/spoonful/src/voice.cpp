// voice.cpp - the voice-text matcher: phrase bytes in, a food, "stop" or "resume" out.
//
// How a phrase is read:
// - As words of lower-case ASCII. Letters and digits are word characters; everything else (the
//   '*' '#' '.' framing of the phone apps, CR, LF, spaces, punctuation, NUL, any byte that is
//   not a Latin-1 letter in UTF-8) separates words, so the framing needs no parsing of its own.
//   Latin-1 letters (UTF-8 C3 80..C3 BF) lose their accents: "sópa" is "sopa", "ß" is "ss",
//   "æ" is "ae". Only the first 16 characters of a word are compared.
// - Every word is checked for "stop"; only the first 12 words are matched against the foods and
//   "resume", which bounds the work on the Uno (a 63-byte line rarely holds more).
// - A food name is compared with each run of as many words as it has, joined by single spaces;
//   a multi-word name also with runs of one word fewer ("hotdog" for "hot dog", the missing
//   space costing one edit), and a one-word name with two neighbouring words run together
//   ("yo gurt" for "yogurt"). The distance is optimal-string-alignment Damerau-Levenshtein:
//   inserting, deleting or replacing a character, or swapping two neighbours, costs one edit.
//
// Product decisions (the word list is short on purpose):
// - Stop wins over everything. A stop that was not meant costs a pause and a "resume"; a stop
//   that was missed lets the arm keep moving towards a face. So any word that looks like
//   "stop" (one edit away and four letters long: "stob", "stap", even "shop"), "halt" or
//   "stopp" stops, wherever it sits in the phrase and whatever else the phrase names.
// - The edits allowed grow with the name: none up to 3 letters, 1 for 4-5, 2 for 6-8, 3 from 9.
//   Recognisers misspell food names ("rise", "soap", "yoghurt"), but a loose bound on a short
//   name turns filler words into food: with one edit for "soup", "soap" is soup while "some"
//   (two edits) stays filler; a 3-letter name with even one edit would match most 3-letter
//   words. A long name can absorb several errors and still be unlike any filler word.
// - A recogniser may cut a long word short ("yoga" for "yogurt"): a word of 4 or more letters
//   that starts with the food's first 3 letters and is within one edit of as much of the name
//   counts, at the name's full bound, so a closer match of another food still wins.
// - A food beats "resume" ("continue with the rice" feeds rice). Two foods equally close are
//   ambiguous: the robot asks rather than guesses.
//
// Memory: no heap, no tables in SRAM (SF_FLASH), no copy of the phrase: words are folded from
// it when compared, into a 16-byte candidate and an 11-byte name buffer; distance() keeps three
// 12-byte rows. Worst-case stack on the Uno is in tests/voice/tst_voice.cpp's header.
#include "voice.h"

#include "platform.h"
#include "protocol.h"

namespace spoonful {
namespace voice {
namespace {

static_assert(kMaxPhrase == proto::kLineMax, "a voice phrase is one protocol line");

constexpr uint8_t kMaxWord = 16;                  // characters compared per word
constexpr uint8_t kMaxWords = 12;                 // words matched against foods and "resume"
constexpr uint8_t kMaxName = proto::kFoodNameMax; // longest food name (and "continue")
constexpr uint8_t kNoScore = 0xFF;
constexpr uint8_t kAllWords = 0xFF;

// The ASCII letter of each Latin-1 letter, by the low 5 bits of its UTF-8 second byte (upper
// case C3 80..9F and lower case C3 A0..BF follow one pattern). 0: not a letter (the
// multiplication and division signs, thorn). 'A' stands for "ae", 'S' for "ss"; C3 BF is not
// a second sharp s but y with diaeresis.
const char kLatin1[32] SF_FLASH = {
    'a', 'a', 'a', 'a', 'a', 'a', 'A', 'c', 'e', 'e', 'e', 'e', 'i', 'i', 'i', 'i',
    'd', 'n', 'o', 'o', 'o', 'o', 'o', 0,   'o', 'u', 'u', 'u', 'u', 'y', 0,   'S',
};

const char kStop[] SF_FLASH = "stop";
const char kStopp[] SF_FLASH = "stopp";
const char kHalt[] SF_FLASH = "halt";
const char kResume[] SF_FLASH = "resume";
const char kContinue[] SF_FLASH = "continue";

// The character at text[i], folded, and i moved past it: a lower-case letter or a digit,
// 'A' for "ae", 'S' for "ss", or 0 for a separator. i < length on entry.
char decode(const char *text, uint8_t length, uint8_t &i)
{
    const uint8_t b = static_cast<uint8_t>(text[i++]);
    if (b >= 'A' && b <= 'Z')
        return static_cast<char>(b + ('a' - 'A'));
    if ((b >= 'a' && b <= 'z') || (b >= '0' && b <= '9'))
        return static_cast<char>(b);
    if (b != 0xC3 || i >= length)
        return 0;
    const uint8_t t = static_cast<uint8_t>(text[i]);
    if ((t & 0xC0) != 0x80)
        return 0; // a broken sequence: the next byte is read on its own
    ++i;
    return t == 0xBF ? 'y' : static_cast<char>(sf_flash_byte(&kLatin1[t & 0x1F]));
}

// The first index from i on whose character is (letters) or is not (!letters) a word character.
uint8_t skip(const char *text, uint8_t length, uint8_t i, bool letters)
{
    while (i < length) {
        const uint8_t at = i;
        if ((decode(text, length, i) != 0) == letters)
            return at;
    }
    return length;
}

// Where the word after the one starting at i starts (or length).
uint8_t nextWord(const char *text, uint8_t length, uint8_t i)
{
    return skip(text, length, skip(text, length, i, false), true);
}

// Folds up to `words` words of text into out, each cut to kMaxWord characters, with joiner
// between them (0: run together); returns the characters written, at most cap. A result of
// cap may have been cut short.
uint8_t fold(const char *text, uint8_t length, uint8_t words, char joiner, char *out, uint8_t cap)
{
    uint8_t n = 0;
    uint8_t word = 0; // characters seen of the current word, 0 between words
    for (uint8_t i = 0; i < length;) {
        char c = decode(text, length, i);
        if (c == 0) {
            if (word > 0 && --words == 0)
                break;
            word = 0;
            continue;
        }
        char second = 0;
        if (c == 'A') {
            c = 'a';
            second = 'e';
        } else if (c == 'S') {
            c = 's';
            second = 's';
        }
        for (; c != 0 && word < kMaxWord; c = second, second = 0, ++word) {
            const bool join = word == 0 && n > 0 && joiner != 0;
            if (n + (join ? 2 : 1) > cap)
                return n;
            if (join)
                out[n++] = joiner;
            out[n++] = c;
        }
    }
    return n;
}

// Optimal-string-alignment distance between a (na characters) and b (nb <= kMaxName), or
// bound + 1 as soon as it is sure to exceed bound. Rows run over b: three fit in 36 bytes.
uint8_t distance(const char *a, uint8_t na, const char *b, uint8_t nb, uint8_t bound)
{
    const uint8_t over = static_cast<uint8_t>(bound + 1);
    if (nb > kMaxName || (na > nb ? na - nb : nb - na) > bound)
        return over;
    uint8_t rows[3][kMaxName + 1];
    uint8_t *before = rows[0]; // row i - 2, for swaps
    uint8_t *prev = rows[1];   // row i - 1
    uint8_t *cur = rows[2];
    for (uint8_t j = 0; j <= nb; ++j)
        prev[j] = j;
    for (uint8_t i = 1; i <= na; ++i) {
        const char ai = a[i - 1];
        cur[0] = i;
        uint8_t rowMin = i;
        for (uint8_t j = 1; j <= nb; ++j) {
            uint8_t v = static_cast<uint8_t>(prev[j - 1] + (ai == b[j - 1] ? 0 : 1));
            if (prev[j] + 1 < v)
                v = static_cast<uint8_t>(prev[j] + 1);
            if (cur[j - 1] + 1 < v)
                v = static_cast<uint8_t>(cur[j - 1] + 1);
            if (i > 1 && j > 1 && ai == b[j - 2] && a[i - 2] == b[j - 1] && before[j - 2] + 1 < v)
                v = static_cast<uint8_t>(before[j - 2] + 1);
            cur[j] = v;
            if (v < rowMin)
                rowMin = v;
        }
        // No row's minimum is below the one before it (a swap reaches back two rows, but the
        // row between already holds a cell no larger), so the distance can only be larger.
        if (rowMin > bound)
            return over;
        uint8_t *spare = before;
        before = prev;
        prev = cur;
        cur = spare;
    }
    return prev[nb] > bound ? over : prev[nb];
}

// Whether word (n characters) is within bound edits of a constant word in flash, copied into
// scratch (kMaxName characters) to be compared.
bool near(const char *word, uint8_t n, const char *flashWord, char *scratch, uint8_t bound)
{
    uint8_t len = 0;
    for (char c; len < kMaxName && (c = static_cast<char>(sf_flash_byte(flashWord + len))) != 0;)
        scratch[len++] = c;
    return distance(word, n, scratch, len, bound) <= bound;
}

bool isStop(const char *word, uint8_t n, char *scratch)
{
    return (n == 4 && (near(word, n, kStop, scratch, 1) || near(word, n, kHalt, scratch, 0)))
        || (n == 5 && near(word, n, kStopp, scratch, 0));
}

bool isResume(const char *word, uint8_t n, char *scratch)
{
    return near(word, n, kResume, scratch, 1) || near(word, n, kContinue, scratch, 1);
}

// The edits allowed for a name of this many letters (see the header comment).
uint8_t boundFor(uint8_t letters)
{
    return letters <= 3 ? 0 : letters <= 5 ? 1 : letters <= 8 ? 2 : 3;
}

// The best distance of the folded food name (nb characters) over the first `words` words of
// the phrase, or kNoScore if none is within the name's bound. heard: kMaxWord of scratch.
uint8_t scoreFood(const char *phrase, uint8_t length, uint8_t words, const char *name,
                  uint8_t nb, char *heard)
{
    uint8_t nameWords = 1;
    for (uint8_t j = 0; j < nb; ++j)
        nameWords = static_cast<uint8_t>(nameWords + (name[j] == ' ' ? 1 : 0));
    const uint8_t bound = boundFor(static_cast<uint8_t>(nb - (nameWords - 1)));
    uint8_t best = static_cast<uint8_t>(bound + 1);
    uint8_t at = skip(phrase, length, 0, true);
    for (uint8_t w = 0; w < words && best > 0; ++w, at = nextWord(phrase, length, at)) {
        const char *text = phrase + at;
        const uint8_t left = static_cast<uint8_t>(length - at);
        // k 0: as many words as the name has, joined by spaces. k 1: a multi-word name
        // against one word fewer, a one-word name against two words run together.
        for (uint8_t k = 0; k < 2; ++k) {
            const bool together = k == 1 && nameWords == 1;
            const uint8_t run = static_cast<uint8_t>(k == 0 ? nameWords : together ? 2 : nameWords - 1);
            if (w + run > words)
                continue;
            const uint8_t na = fold(text, left, run, together ? 0 : ' ', heard, kMaxWord);
            const uint8_t d = distance(heard, na, name, nb, bound);
            if (d < best)
                best = d;
        }
        // A word cut short by the recogniser.
        const uint8_t na = fold(text, left, 1, 0, heard, kMaxWord);
        if (best > bound && na >= 4 && na < nb && heard[0] == name[0] && heard[1] == name[1]
            && heard[2] == name[2] && distance(heard, na, name, na, 1) <= 1)
            best = bound;
    }
    return best > bound ? kNoScore : best;
}

} // namespace

Match match(const char *phrase, uint8_t length, const char *const *foods, uint8_t count)
{
    Match m = {Kind::Empty, 0, 0, 0};
    if (phrase == nullptr)
        length = 0;
    if (length > kMaxPhrase)
        length = kMaxPhrase;

    char heard[kMaxWord]; // one or a few words of the phrase, folded
    char name[kMaxName];  // a constant word or a food name, folded
    bool resume = false;
    uint8_t words = 0;
    for (uint8_t at = skip(phrase, length, 0, true); at < length;
         at = nextWord(phrase, length, at)) {
        const uint8_t n = fold(phrase + at, static_cast<uint8_t>(length - at), 1, 0, heard,
                               kMaxWord);
        if (isStop(heard, n, name)) {
            m.kind = Kind::Stop;
            return m;
        }
        if (words < kMaxWords) {
            ++words;
            resume = resume || isResume(heard, n, name);
        }
    }
    if (words == 0)
        return m;

    uint8_t best = kNoScore;
    bool tie = false;
    for (uint8_t f = 0; foods != nullptr && f < count; ++f) {
        const char *food = foods[f];
        if (food == nullptr)
            continue;
        uint8_t raw = 0;
        while (raw < kMaxPhrase && food[raw] != 0)
            ++raw;
        const uint8_t nb = fold(food, raw, kAllWords, ' ', name, kMaxName);
        if (nb == 0)
            continue; // a bowl not in use
        const uint8_t score = scoreFood(phrase, length, words, name, nb, heard);
        if (score < best) {
            best = score;
            m.food = f;
            tie = false;
        } else if (score != kNoScore && score == best && !tie) {
            tie = true;
            m.other = f;
        }
    }
    if (best != kNoScore) {
        m.kind = tie ? Kind::Ambiguous : Kind::Food;
        m.distance = best;
        if (!tie)
            m.other = 0;
        return m;
    }
    m.kind = resume ? Kind::Resume : Kind::None;
    return m;
}

} // namespace voice
} // namespace spoonful
