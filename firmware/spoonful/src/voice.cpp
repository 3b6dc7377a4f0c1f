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
// Memory and time: no heap, no tables in SRAM (SF_FLASH), no copy of the phrase: words are
// folded from it when compared, into a 16-byte buffer (plus 11 bytes for a name, 12 for word
// lengths), and distance() keeps two 12-byte rows. Runs whose lengths already rule them out
// are never folded, and each food is only searched for a better score than the foods before
// it. The Uno figures (stack, flash, time) are in the header of tests/voice/tst_voice.cpp.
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

// Folds the next `words` words of text from at on into out: each word cut to kMaxWord
// characters, joiner between words (0: run them together), separators before the first word
// skipped. Returns the characters written (0: no word left); what does not fit in cap is
// dropped. Moves at past the words read, so that folding one word at a time walks the phrase.
uint8_t fold(const char *text, uint8_t length, uint8_t &at, uint8_t words, char joiner,
             char *out, uint8_t cap)
{
    uint8_t n = 0;
    uint8_t word = 0; // characters seen of the current word, 0 between words
    bool full = false;
    uint8_t i = at;
    while (i < length) {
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
            full = full || n + (join ? 2 : 1) > cap;
            if (full)
                continue; // never a joiner without the word after it
            if (join)
                out[n++] = joiner;
            out[n++] = c;
        }
    }
    at = i;
    return n;
}

// Optimal-string-alignment distance between a (na characters) and b (nb <= kMaxName), or
// bound + 1 as soon as it is sure to exceed bound. Rows run over b, and only the band of
// columns within bound of the diagonal is computed: a cell further out is over the bound
// anyway, and the cells just outside the band are written as over so that the band's edges
// read them so. A swap needs the cell two rows up and two columns left, so row i is written
// over row i - 2, whose cells wait in twoBack and oneBack until they are used: two rows of
// 12 bytes whatever the phrase.
uint8_t distance(const char *a, uint8_t na, const char *b, uint8_t nb, uint8_t bound)
{
    const uint8_t over = static_cast<uint8_t>(bound + 1);
    if (nb > kMaxName || (na > nb ? na - nb : nb - na) > bound)
        return over;
    if (na == 0 || nb == 0)
        return static_cast<uint8_t>(na + nb); // all insertions; within bound, checked above
    uint8_t rows[2][kMaxName + 1];
    uint8_t *prev = rows[0]; // row i - 1
    uint8_t *row = rows[1];  // row i - 2, becoming row i (row 1 reads garbage here, but only
                             // into twoBack and oneBack, which no swap uses before row 2)
    for (uint8_t j = 0; j <= nb; ++j)
        prev[j] = j <= bound ? j : over;
    char last = 0; // a[i - 2]; 0 matches nothing, as no folded text holds a NUL
    for (uint8_t i = 1; i <= na; ++i) {
        const char ai = a[i - 1];
        const uint8_t lo = i > bound ? static_cast<uint8_t>(i - bound) : 1;
        const uint8_t hi = nb - i > bound ? static_cast<uint8_t>(i + bound) : nb;
        uint8_t twoBack = lo >= 2 ? row[lo - 2] : 0; // row i - 2, column j - 2
        uint8_t oneBack = row[lo - 1];               // row i - 2, column j - 1
        uint8_t left = lo == 1 ? i : over;           // row i, column j - 1
        row[lo - 1] = left;
        uint8_t diag = prev[lo - 1];                 // row i - 1, column j - 1
        char bLast = lo >= 2 ? b[lo - 2] : 0;        // b[j - 2]
        uint8_t rowMin = over;
        for (uint8_t j = lo; j <= hi; ++j) {
            const uint8_t up = prev[j];
            const uint8_t up2 = row[j]; // row i - 2, column j
            const char bj = b[j - 1];
            // Neighbouring cells differ by at most one, so a matching character simply
            // carries the diagonal; otherwise the cheapest neighbour plus one edit.
            uint8_t v = diag;
            if (ai != bj) {
                if (up < v)
                    v = up;
                if (left < v)
                    v = left;
                if (ai == bLast && last == bj && twoBack < v)
                    v = twoBack; // the swap of two neighbours
                ++v;
            }
            row[j] = v;
            if (v < rowMin)
                rowMin = v;
            left = v;
            diag = up;
            bLast = bj;
            twoBack = oneBack;
            oneBack = up2;
        }
        if (hi < nb)
            row[hi + 1] = over;
        // No row's minimum is below the one before it (a swap reaches back two rows, but the
        // row between already holds a cell no larger), so the distance can only be larger.
        if (rowMin > bound)
            return over;
        uint8_t *spare = prev;
        prev = row;
        row = spare;
        last = ai;
    }
    return prev[nb] > bound ? over : prev[nb];
}

// distance() from word (n characters) to a constant word of len characters in flash, copied
// into scratch (kMaxName characters) to be compared. The lengths are checked first: most
// words are not worth the copy.
uint8_t distanceTo(const char *word, uint8_t n, const char *flashWord, uint8_t len,
                   char *scratch, uint8_t bound)
{
    if (n + bound < len || n > len + bound)
        return kNoScore;
    for (uint8_t j = 0; j < len; ++j)
        scratch[j] = static_cast<char>(sf_flash_byte(flashWord + j));
    return distance(word, n, scratch, len, bound);
}

bool isStop(const char *word, uint8_t n, char *scratch)
{
    return (n == 4 && distanceTo(word, n, kStop, 4, scratch, 1) <= 1)
        || (n == 4 && distanceTo(word, n, kHalt, 4, scratch, 0) == 0)
        || (n == 5 && distanceTo(word, n, kStopp, 5, scratch, 0) == 0);
}

bool isResume(const char *word, uint8_t n, char *scratch)
{
    return distanceTo(word, n, kResume, 6, scratch, 1) <= 1
        || distanceTo(word, n, kContinue, 8, scratch, 1) <= 1;
}

// The edits allowed for a name of this many letters (see the header comment).
uint8_t boundFor(uint8_t letters)
{
    return letters <= 3 ? 0 : letters <= 5 ? 1 : letters <= 8 ? 2 : 3;
}

// The best distance of the folded food name (nb characters) over the first `words` words of
// the phrase, whose folded lengths are in lengths, or kNoScore if none is within the name's
// bound or within limit (the best score of the foods before: a worse one cannot win, so the
// search narrows as it goes). heard: kMaxWord characters of scratch.
uint8_t scoreFood(const char *phrase, uint8_t length, const uint8_t *lengths, uint8_t words,
                  const char *name, uint8_t nb, uint8_t limit, char *heard)
{
    uint8_t nameWords = 1;
    for (uint8_t j = 0; j < nb; ++j)
        nameWords = static_cast<uint8_t>(nameWords + (name[j] == ' ' ? 1 : 0));
    const uint8_t bound = boundFor(static_cast<uint8_t>(nb - (nameWords - 1)));
    const uint8_t most = limit < bound ? limit : bound;
    uint8_t best = static_cast<uint8_t>(most + 1);
    uint8_t at = 0;
    for (uint8_t w = 0; w < words && best > 0; ++w) {
        const uint8_t start = at;
        const uint8_t len = fold(phrase, length, at, 1, 0, heard, kMaxWord);
        // A word cut short by the recogniser (only while nothing is within bound, and so only
        // when limit allows the bound). Scores are minima: the order of the checks is free.
        if (best > bound && len >= 4 && len < nb && heard[0] == name[0]
            && heard[1] == name[1] && heard[2] == name[2] && distance(heard, len, name, len, 1) <= 1)
            best = bound;
        // k 0: as many words as the name has, joined by spaces. k 1: a multi-word name
        // against one word fewer, a one-word name against two words run together.
        for (uint8_t k = 0; k < 2; ++k) {
            const bool together = k == 1 && nameWords == 1;
            const uint8_t run =
                static_cast<uint8_t>(k == 0 ? nameWords : together ? 2 : nameWords - 1);
            if (w + run > words)
                continue;
            // Lengths first: most runs are too long or too short to be folded at all.
            uint8_t na = static_cast<uint8_t>(together ? 0 : run - 1);
            for (uint8_t r = 0; r < run; ++r)
                na = static_cast<uint8_t>(na + lengths[w + r]);
            const uint8_t within = static_cast<uint8_t>(best - 1); // only better runs matter
            if (best == 0 || na + within < nb || na > nb + within)
                continue;
            if (run > 1 || k > 0) { // one word is in heard already, until a run replaces it
                uint8_t from = start;
                fold(phrase, length, from, run, together ? 0 : ' ', heard, kMaxWord);
            }
            const uint8_t d = distance(heard, na, name, nb, within);
            if (d < best)
                best = d;
        }
    }
    return best > most ? kNoScore : best;
}

} // namespace

bool isStopWord(const char *word, uint8_t n)
{
    char scratch[kMaxName];
    return n <= kMaxWord && isStop(word, n, scratch);
}

Match match(const char *phrase, uint8_t length, const char *const *foods, uint8_t count)
{
    Match m = {Kind::Empty, 0, 0, 0};
    if (phrase == nullptr)
        length = 0;
    if (length > kMaxPhrase)
        length = kMaxPhrase;

    char heard[kMaxWord];          // one or a few words of the phrase, folded
    char name[kMaxName];           // a constant word or a food name, folded
    uint8_t lengths[kMaxWords];    // folded length of each word matched against foods
    bool resume = false;
    uint8_t words = 0;
    for (uint8_t at = 0;;) {
        const uint8_t n = fold(phrase, length, at, 1, 0, heard, kMaxWord);
        if (n == 0)
            break; // no word left
        if (isStop(heard, n, name)) {
            m.kind = Kind::Stop;
            return m;
        }
        if (words < kMaxWords) {
            lengths[words++] = n;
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
        uint8_t from = 0;
        const uint8_t nb = fold(food, raw, from, kAllWords, ' ', name, kMaxName);
        if (nb == 0)
            continue; // a bowl not in use
        const uint8_t score = scoreFood(phrase, length, lengths, words, name, nb, best, heard);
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
