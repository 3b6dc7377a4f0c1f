// voice.cpp - the voice-text matcher: phrase bytes in, a food, "stop" or "resume" out.
//
// How a phrase is read:
// - It is folded once into words of lower-case ASCII separated by single spaces (at most 63
//   characters: folding never lengthens text). Letters and digits are word characters;
//   everything else (the '*' '#' '.' framing of the phone apps, CR, LF, spaces, punctuation,
//   apostrophes, NUL, any character that is not a Latin-1 letter) separates words, so the
//   framing needs no parsing of its own. Latin-1 letters lose their accents: "sópa" is "sopa",
//   "ñ" is "n", and French "œ" (Latin Extended-A) is "oe". "ß" and "æ", of no language the
//   console speaks, are one letter ("s", "a"): one edit from "ss" and "ae", and 30 bytes less.
// - Bytes that are not UTF-8 (RFC 3629: a stray continuation byte, a sequence cut short, an
//   overlong form, a surrogate) make the phrase Damaged: no phone sends them, so the line was
//   damaged on the way, and a damaged line never serves or resumes. Stop still wins.
// - Every word is looked up in kWords (stop, resume, negation); only the first 12 words are
//   matched against the foods, which bounds the work on the Uno.
// - A food name is aligned with the phrase from the start of each of those words to the end
//   of any later word: one run of optimal-string-alignment Damerau-Levenshtein (inserting,
//   deleting or replacing a character, or swapping two neighbours, costs one edit) over the
//   folded text, read at every word end. So "ice cream" is found in "ice cream please",
//   "icecream" (the missing space is one edit), "hotdog" and "yo gurt" alike.
// - Plurals: a run ending in "s", "es" or "x" is also compared without that ending, when the
//   name does not end so ("potatoes", "pommes", "panes", "gateaux", "peas" for potato, pomme,
//   pan, gateau, pea). Articles are words of their own ("the soup", "la sopa", "les pommes").
//
// Product decisions (the word lists are short on purpose; docs/protocol.md lists them):
// - Stop wins over everything. A stop that was not meant costs a pause and a "resume"; a stop
//   that was missed lets the arm keep moving towards a face. So any word that looks like
//   "stop" (one edit away and four letters long: "stob", "stap", even "shop"), or is a stop
//   word of English, Spanish or French, stops, wherever it sits in the phrase. But a stop word
//   must not be an everyday word: Spanish "para" is also "for" ("arroz para mí") and "alto"
//   also "tall"/"loud", English "wait" is in many sentences, so these stop only when they are
//   the whole phrase ("¡para!", "wait wait").
// - Negation never serves: "no", "not", "don't" (read as "don" "t": a lone "t" is what the
//   apostrophe leaves of "n't"), "without", "never", Spanish "no", "sin", "ni", "nunca", French
//   "ne", "pas", "sans", "plus", "non", "jamais" anywhere in a phrase make it Negated, whatever
//   food it names ("no more rice", "ya no quiero arroz", "plus de riz"). Refusing "un peu plus
//   de riz" too is the price: a served bowl that was refused is worse than a repeated order.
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
// Memory and time: no heap, no tables in SRAM (SF_FLASH). The folded phrase (63 bytes), 12
// word starts and three rows of the alignment (18 cells each) are the stack; each food is only
// searched for a better score than the foods before it, and an alignment stops as soon as a
// whole row is over the bound. Figures for the Uno: docs/figures.md.
#include "codegen.h" // first: see codegen.h
#include "voice.h"

#include "platform.h"
#include "protocol.h"

namespace spoonful {
namespace voice {
namespace {

static_assert(kMaxPhrase == proto::kLineMax, "a voice phrase is one protocol line");

constexpr uint8_t kMaxWords = 12;                 // words matched against foods
constexpr uint8_t kMaxName = proto::kFoodNameMax; // longest food name, folded
constexpr uint8_t kNoScore = 0xFF;
constexpr uint8_t kNoCut = 0xFF; // align(): a table word, no plurals, no cut-short words
constexpr uint8_t kCutDone = 0x40; // align(): past the first word (above any distance)

// What decode() returns besides a folded character ('O' is "oe").
constexpr uint8_t kSeparator = 0;
constexpr uint8_t kInvalid = 1;

// The ASCII letter of each Latin-1 letter, by the low 5 bits of its UTF-8 second byte (upper
// case C3 80..9F and lower case C3 A0..BF follow one pattern). 0: not a letter (the
// multiplication and division signs, thorn). C3 BF is not a second sharp s but y with diaeresis.
const char kLatin1[32] SF_FLASH = {
    'a', 'a', 'a', 'a', 'a', 'a', 'a', 'c', 'e', 'e', 'e', 'e', 'i', 'i', 'i', 'i',
    'd', 'n', 'o', 'o', 'o', 'o', 'o', 0,   'o', 'u', 'u', 'u', 'u', 'y', 0,   's',
};

// The words with a meaning of their own, in groups after a tag byte: their class, plus kFuzzy
// when one edit is allowed (for a stop word only at the same length: "stob", not "stops" or
// "top"), plus kLonger when the word heard may also be one letter longer or shorter. Each class
// is a bit of its own, so that read() gathers the classes of a phrase's words in one byte;
// kPlain (none of them) is only returned. Each word starts with a capital, so one tag serves
// a whole group. Folded as the phrase is: "arrête" is "arrete", "detén" "deten", "continúa" is
// one edit from "continue". The tags are octal escapes below 'A', which no letter can extend.
// No word is near one of another class, so the order of the groups decides nothing.
enum : uint8_t {
    kStopWord = 1, kAloneStop = 2, kResumeWord = 4, kNegation = 8, kClass = 15, kPlain = 64,
    kFuzzy = 16, kLonger = 32
};
const char kWords[] SF_FLASH =
    // Stop anywhere: English, Spanish ("basta", "detente", "detén"), French ("arrête", "arrêtez").
    "\21StopArrete\1HaltStoppBastaDetenteDetenArretezHalte"
    // Stop when they are the whole phrase.
    "\2WaitParaAltoEsperaAttends"
    // Resume: "continue" covers Spanish "continúa" and French "continuez"; "reprends".
    "\64ResumeContinueReprends\4Sigue"
    // Negation.
    "\10NoNotTDontWithoutNeverSinNiNuncaNePasSansPlusNonJamais";
constexpr uint8_t kMaxTableWord = 8;

// The character at p, folded, and p moved past it: a lower-case letter or a digit, 'O' for
// "oe", kSeparator, or kInvalid. p < end on entry.
uint8_t decode(const char *&p, const char *end)
{
    const uint8_t b = static_cast<uint8_t>(*p++);
    if (b < 0x80) {
        const uint8_t lower = static_cast<uint8_t>(b | 0x20); // only letters have case
        if (lower >= 'a' && lower <= 'z')
            return lower;
        return b >= '0' && b <= '9' ? b : kSeparator;
    }
    // A lead byte and its continuation bytes: C2..DF one more, E0..EF two, F0..F4 three. (The
    // overlong three- and four-byte forms and encoded surrogates pass: they are well-formed
    // sequences no recogniser sends either, and read as separators.)
    uint8_t more = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : 1;
    if (b < 0xC2 || b > 0xF4 || end - p < more)
        return kInvalid;
    const uint8_t t = static_cast<uint8_t>(*p);
    do {
        if ((*p & 0xC0) != 0x80)
            return kInvalid;
        ++p;
    } while (--more > 0);
    if (b == 0xC3)
        return t == 0xBF ? 'y' : sf_flash_byte(&kLatin1[t & 0x1F]);
    return b == 0xC5 && (t & 0xFE) == 0x92 ? 'O' : kSeparator; // Œ œ
}

// Writes the folded character c ('O': the two letters "oe") at out[n]; returns the new n.
uint8_t put(char *out, uint8_t n, uint8_t c)
{
    if (c == 'O') {
        out[n++] = 'o';
        c = 'e';
    }
    out[n++] = static_cast<char>(c);
    return n;
}

// Folds text (at most kMaxPhrase bytes) into out as words separated by single spaces (see the
// header comment) and returns their length, plus kDamaged if text is not valid UTF-8; out
// holds length characters, as folding never lengthens text.
constexpr uint8_t kDamaged = 0x80;
uint8_t fold(const char *text, uint8_t length, char *out)
{
    char *o = out;
    uint8_t damaged = 0;
    bool gap = false;
    for (const char *p = text, *const end = text + length; p < end;) {
        uint8_t c = decode(p, end);
        if (c == kInvalid)
            damaged = kDamaged;
        if (c <= kInvalid) {
            gap = o != out;
            continue;
        }
        if (gap)
            *o++ = ' ';
        gap = false;
        if (c == 'O') {
            *o++ = 'o';
            c = 'e';
        }
        *o++ = static_cast<char>(c);
    }
    return static_cast<uint8_t>((o - out) | damaged);
}

// The fewest edits from the folded name b (nb characters, kMaxName at most) to the folded
// text t, from its start to the end of any of its words, or more than within if none is
// within. For a food (cut is its bound, not kNoCut) a plural ending may be dropped, and a
// first word cut short counts at cut. Three rows: a swap reads two rows up. The loop stops
// when a whole row is over within (no later row's minimum is below it).
uint8_t align(const char *t, uint8_t len, const char *b, uint8_t nb, uint8_t within, uint8_t cut)
{
    // The cells of one column of the three rows side by side: [0] row i, [1] row i - 1, [2]
    // row i - 2. Each row shifts the older ones along as it is computed, so every cell a step
    // reads is at a fixed distance from one pointer (cheap on the AVR). Column -1 is room
    // for that pointer; column j is cells[j + 1].
    uint8_t cells[kMaxName + 2][3];
    uint8_t *c = cells[1];
    for (uint8_t j = 0; j <= nb; ++j, c += 3)
        *c = j;
    uint8_t best = static_cast<uint8_t>(within + 1);
    char last = 0; // t[i - 2]; 0 matches nothing, as no folded text holds a NUL
    for (uint8_t i = 1; i <= len; ++i) {
        const char a = t[i - 1];
        c = cells[1];
        c[2] = c[1];
        c[1] = c[0];
        c[0] = i;
        c = cells[0];
        uint8_t rowMin = i;
        char bLast = 0; // b[j - 2]
        const char *bp = b;
        const uint8_t square = static_cast<uint8_t>(nb + 1 - i); // j at column i
        uint8_t corner = 0xFF;                                   // row i, column i
        for (uint8_t j = nb; j != 0; --j) {
            const char bj = *bp++;
            // c is column j - 2 (already shifted), c + 3 column j - 1, c + 6 column j.
            const uint8_t up = c[6];
            // Neighbouring cells differ by at most one, so a matching character simply
            // carries the diagonal; otherwise the cheapest neighbour plus one edit.
            uint8_t v = c[4];
            if (a != bj) {
                if (up < v)
                    v = up;
                if (c[3] < v)
                    v = c[3];
                if (a == bLast && last == bj && c[2] < v)
                    v = c[2]; // the swap of two neighbours
                ++v;
            }
            c[8] = c[7];
            c[7] = up;
            c[6] = v;
            if (j == square)
                corner = v;
            if (v < rowMin)
                rowMin = v;
            bLast = bj;
            c += 3;
        }
        const uint8_t *end = c + 3; // column nb: rows i, i - 1, i - 2
        if (i == len || t[i] == ' ') { // a word ends here
            uint8_t d = end[0];
            if (cut != kNoCut) {
                const char e = bLast; // b[nb - 1], after the loop
                if ((a == 's' || a == 'x') && e != a && last > ' ') {
                    if (end[1] < d)
                        d = end[1];
                    if (a == 's' && last == 'e' && e != 'e' && i >= 3 && t[i - 3] != ' '
                        && end[2] < d)
                        d = end[2];
                }
                if (cut < d && i >= 4 && i < nb && corner <= 1) {
                    uint8_t same = 0; // letters the word and the name start with
                    while (same < 3 && t[same] == b[same])
                        ++same;
                    if (same == 3)
                        d = cut;
                }
                cut |= kCutDone; // only the first word may be cut short
            }
            if (d < best)
                best = d;
        }
        // Done when no cell of this row is within, nor the last one's end: a plural's
        // candidate is read up to two rows later.
        if (rowMin > within && end[1] > within)
            break;
        last = a;
    }
    return best;
}

// The class of a folded word of n characters (kWords, or kPlain).
uint8_t classify(const char *word, uint8_t n)
{
    char entry[kMaxTableWord];
    const char *p = kWords;
    uint8_t c = sf_flash_byte(p++);
    uint8_t edits = 0, kind = 0, slack = 0;
    while (c != 0) {
        if (c < 'A') { // a group's tag
            edits = (c & kFuzzy) ? 1 : 0;
            kind = c & kClass;
            slack = c >= kLonger ? 1 : 0;
            c = sf_flash_byte(p++);
        }
        char *e = entry;
        do
            *e++ = static_cast<char>(c | 0x20);
        while ((c = sf_flash_byte(p++)) >= 'a');
        const uint8_t len = static_cast<uint8_t>(e - entry);
        if (static_cast<uint8_t>(n - len + slack) <= static_cast<uint8_t>(slack + slack)
            && align(word, n, entry, len, edits, kNoCut) <= edits)
            return kind;
    }
    return kPlain;
}

// The edits allowed for a name of this many letters (see the header comment).
uint8_t boundFor(uint8_t letters)
{
    return static_cast<uint8_t>((letters > 3) + (letters > 5) + (letters > 8));
}

} // namespace

bool isStopWord(const char *word, uint8_t n) { return classify(word, n) == kStopWord; }

uint8_t foodName(const char *text, uint8_t length, char *out, uint8_t cap)
{
    uint8_t n = 0;
    for (const char *p = text, *const end = text + length; p < end;) {
        const char raw = *p;
        uint8_t c = decode(p, end);
        if (raw == ' ' || raw == '-')
            c = static_cast<uint8_t>(raw);
        else if (c <= '9') // a separator, a digit, or not UTF-8
            return kBadName;
        char two[2];
        for (uint8_t k = 0, m = put(two, 0, c); k < m; ++k, n = n > cap ? n : static_cast<uint8_t>(n + 1))
            if (n < cap)
                out[n] = two[k];
    }
    return n;
}

namespace {

// A phrase as the matcher reads it: folded.
struct Heard {
    uint8_t n; // characters of text
    char text[kMaxPhrase];
};

// Folds the phrase into h and reads its words: Stop, Damaged, Empty, Negated, or None for a
// phrase to match against the foods (resume: it holds a resume word).
Kind read(Heard &h, const char *phrase, uint8_t length, bool &resume)
{
    const uint8_t folded = fold(phrase, length, h.text);
    h.n = folded & ~kDamaged;
    uint8_t heard = 0; // the classes of the words, kPlain included: 0 for no word at all
    const char *const end = h.text + h.n;
    for (const char *w = h.text; w < end;) {
        const char *e = w;
        while (e < end && *e != ' ')
            ++e;
        const uint8_t kind = classify(w, static_cast<uint8_t>(e - w));
        if (kind == kStopWord)
            return Kind::Stop;
        heard |= kind;
        w = e + 1;
    }
    resume = heard & kResumeWord;
    return heard == kAloneStop ? Kind::Stop // every word one of those
         : folded & kDamaged   ? Kind::Damaged
         : heard == 0          ? Kind::Empty
         : heard & kNegation   ? Kind::Negated
                               : Kind::None;
}

// The edits between the food name and the closest run of the phrase's words, if it is within
// the name's bound and no more than limit (the best score of the foods before: a worse one
// cannot win, an equal one ties); kNoScore otherwise, and for a bowl not in use.
__attribute__((noinline)) uint8_t score(const Heard &h, const char *food, uint8_t limit)
{
    if (food == nullptr)
        return kNoScore;
    char name[kMaxPhrase];
    uint8_t raw = 0;
    while (raw < kMaxPhrase && food[raw] != 0)
        ++raw;
    uint8_t nb = fold(food, raw, name) & ~kDamaged;
    if (nb > kMaxName)
        nb = kMaxName; // a longer name is compared as far as a stored one goes
    if (nb > 0 && name[nb - 1] == ' ')
        --nb;
    uint8_t letters = 0;
    for (uint8_t j = 0; j < nb; ++j)
        if (name[j] != ' ')
            ++letters;
    const uint8_t bound = boundFor(letters);
    const uint8_t most = limit < bound ? limit : bound;
    uint8_t best = static_cast<uint8_t>(most + 1);
    // From the start of each of the first kMaxWords words.
    for (uint8_t s = 0, w = 0; s < h.n && w < kMaxWords && best > 0 && nb > 0; ++w) {
        const uint8_t d = align(h.text + s, static_cast<uint8_t>(h.n - s), name, nb,
                                static_cast<uint8_t>(best - 1), bound);
        if (d < best)
            best = d;
        while (s < h.n && h.text[s++] != ' ') {
        }
    }
    return best > most ? kNoScore : best;
}

} // namespace

Match match(const char *phrase, uint8_t length, const char *const *foods, uint8_t count)
{
    Match m = {Kind::Empty, 0, 0, 0};
    if (phrase == nullptr)
        length = 0;
    if (length > kMaxPhrase)
        length = kMaxPhrase;
    Heard h;
    bool resume = false;
    m.kind = read(h, phrase, length, resume);
    if (m.kind != Kind::None)
        return m;

    uint8_t best = kNoScore;
    bool tie = false;
    for (uint8_t f = 0; foods != nullptr && f < count; ++f) {
        const uint8_t d = score(h, foods[f], best);
        if (d == kNoScore)
            continue;
        if (d < best) {
            best = d;
            m.food = f;
            tie = false;
        } else if (!tie) {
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
