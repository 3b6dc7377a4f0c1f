// tst_voice.cpp - the voice-text matcher (firmware/spoonful/src/voice.cpp) as phone apps and
// the console feed it: framing, case and accents, filler words, misspellings, ambiguity, and
// any bytes at all.
//
// The table tests pin the product's behaviour phrase by phrase. The random tests compare the
// matcher with a plain restatement of its rules written with QString (accents removed by
// Unicode decomposition, distances by an unbounded table), so the Uno-sized version - folded
// on the fly, bounded, cut short - is checked against the obvious one on many inputs.
//
// Figures for the Uno, measured by hand (avr-gcc 5.4, -Os):
// - Stack: avr-g++ -std=gnu++14 -Os -mmcu=atmega328p -fstack-usage: the deepest call chain is
//   match 81 + distanceTo 11 + distance 52 = 144 bytes, return addresses included.
// - Flash 2010 bytes of .text, no .data, no .bss (avr-size on voice.o).
// - Time under simavr at 16 MHz: everyday phrases 0.6-7 ms; a phrase with "stop" under 1 ms;
//   gibberish searched to be slow, 10 ms with the factory foods and 34 ms with food names
//   built to be slow too.

#include <QtTest>

#include <algorithm>
#include <random>
#include <vector>

#include "voice.h"

using spoonful::voice::Kind;
using spoonful::voice::Match;
using spoonful::voice::kMaxPhrase;

Q_DECLARE_METATYPE(spoonful::voice::Kind)

namespace spoonful {
namespace voice {
// Readable QCOMPARE failures (found by argument-dependent lookup).
char *toString(const Kind &k)
{
    static const char *const names[] = {"Food", "Stop", "Resume", "None", "Ambiguous", "Empty"};
    const unsigned i = static_cast<unsigned>(k);
    return qstrdup(i < 6 ? names[i] : "?");
}
} // namespace voice
} // namespace spoonful

namespace {

const QByteArray kDefaultFoods = "rice,soup,yogurt,bread"; // the factory bowls

// The matcher called as the firmware calls it: a byte buffer and an array of C strings.
Match run(const QByteArray &phrase, const QByteArrayList &foods)
{
    std::vector<const char *> names;
    for (const QByteArray &f : foods)
        names.push_back(f.constData());
    return spoonful::voice::match(phrase.constData(), static_cast<uint8_t>(phrase.size()),
                                  names.data(), static_cast<uint8_t>(names.size()));
}

QString describe(const Match &m)
{
    char *kind = spoonful::voice::toString(m.kind);
    const QString name = QString::fromLatin1(kind);
    delete[] kind;
    return QStringLiteral("%1 food %2 other %3 distance %4")
        .arg(name)
        .arg(m.food)
        .arg(m.other)
        .arg(m.distance);
}

bool sameMatch(const Match &a, const Match &b)
{
    if (a.kind != b.kind)
        return false;
    switch (a.kind) {
    case Kind::Food:
        return a.food == b.food && a.distance == b.distance;
    case Kind::Ambiguous:
        return a.food == b.food && a.other == b.other;
    default:
        return true;
    }
}

// --- The rules restated plainly, for the random tests -----------------------------------------
namespace plain {

// One character folded to lower-case ASCII by Unicode decomposition ("é" is "e" plus an
// accent); empty for a separator. Only ASCII and U+00C0..U+00FF count as letters.
QString fold(QChar c)
{
    const ushort u = c.unicode();
    if (u < 0x80)
        return c.isLetterOrNumber() ? QString(c.toLower()) : QString();
    if (u < 0xC0 || u > 0xFF || u == 0xD7 || u == 0xF7 || u == 0xDE || u == 0xFE)
        return QString();
    if (u == 0xDF)
        return QStringLiteral("ss");
    if (u == 0xC6 || u == 0xE6)
        return QStringLiteral("ae");
    if (u == 0xD8 || u == 0xF8)
        return QStringLiteral("o");
    if (u == 0xD0 || u == 0xF0)
        return QStringLiteral("d");
    const QString d = c.decomposition();
    return d.isEmpty() ? QString() : QString(d.at(0).toLower());
}

QStringList words(const QByteArray &bytes)
{
    QStringList out;
    QString word;
    for (QChar c : QString::fromUtf8(bytes)) {
        const QString f = fold(c);
        if (!f.isEmpty()) {
            word += f;
            continue;
        }
        if (!word.isEmpty())
            out << word.left(16);
        word.clear();
    }
    if (!word.isEmpty())
        out << word.left(16);
    return out;
}

int osa(const QString &a, const QString &b)
{
    const int n = a.size(), m = b.size();
    std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1));
    for (int i = 0; i <= n; ++i)
        d[i][0] = i;
    for (int j = 0; j <= m; ++j)
        d[0][j] = j;
    for (int i = 1; i <= n; ++i) {
        for (int j = 1; j <= m; ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1,
                                d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    }
    return d[n][m];
}

Match match(const QByteArray &phrase, const QByteArrayList &foods)
{
    Match r = {Kind::Empty, 0, 0, 0};
    QStringList heard = words(phrase.left(kMaxPhrase));
    if (heard.isEmpty())
        return r;
    for (const QString &w : heard) {
        if ((w.size() == 4 && osa(w, "stop") <= 1) || w == "halt" || w == "stopp") {
            r.kind = Kind::Stop;
            return r;
        }
    }
    heard = heard.mid(0, 12);
    const int n = heard.size();
    bool resume = false;
    for (const QString &w : heard)
        resume = resume || osa(w, "resume") <= 1 || osa(w, "continue") <= 1;

    int best = 1000;
    int tied = -1;
    for (int f = 0; f < foods.size(); ++f) {
        QString name = words(foods[f]).join(' ').left(11);
        if (name.endsWith(' '))
            name.chop(1);
        if (name.isEmpty())
            continue;
        const int nameWords = int(name.count(' ')) + 1;
        const int letters = int(name.size()) - (nameWords - 1);
        const int bound = letters <= 3 ? 0 : letters <= 5 ? 1 : letters <= 8 ? 2 : 3;
        int score = 1000;
        for (int i = 0; i < n; ++i) {
            if (i + nameWords <= n)
                score = std::min(score, osa(heard.mid(i, nameWords).join(' '), name));
            if (nameWords == 1 && i + 2 <= n)
                score = std::min(score, osa(heard[i] + heard[i + 1], name));
            if (nameWords > 1 && i + nameWords - 1 <= n)
                score = std::min(score, osa(heard.mid(i, nameWords - 1).join(' '), name));
            const QString &w = heard[i];
            if (w.size() >= 4 && w.size() < name.size() && w.left(3) == name.left(3)
                && osa(w, name.left(w.size())) <= 1)
                score = std::min(score, bound);
        }
        if (score > bound)
            continue;
        if (score < best) {
            best = score;
            r.food = uint8_t(f);
            tied = -1;
        } else if (score == best && tied < 0) {
            tied = f;
        }
    }
    if (best < 1000) {
        r.kind = tied >= 0 ? Kind::Ambiguous : Kind::Food;
        r.other = uint8_t(tied >= 0 ? tied : 0);
        r.distance = uint8_t(best);
        return r;
    }
    r.kind = resume ? Kind::Resume : Kind::None;
    return r;
}

} // namespace plain

// What every answer must satisfy, whatever the input.
QString insane(const Match &m, const QByteArrayList &foods)
{
    const int count = foods.size();
    switch (m.kind) {
    case Kind::Food:
        if (m.food >= count || foods[m.food].isEmpty() || m.distance > 3)
            return "bad food " + describe(m);
        return QString();
    case Kind::Ambiguous:
        if (m.food >= count || m.other >= count || m.food >= m.other)
            return "bad ambiguity " + describe(m);
        return QString();
    case Kind::Stop:
    case Kind::Resume:
    case Kind::None:
    case Kind::Empty:
        return QString();
    }
    return "bad kind " + describe(m);
}

// Phrases that look like what a recogniser sends: words from a vocabulary, sometimes
// misspelt, capitalised or accented, between framing, separators and stray bytes.
class PhraseMaker {
public:
    explicit PhraseMaker(uint32_t seed) : rng(seed) {}

    QByteArray phrase(const QByteArrayList &foods = {})
    {
        static const char *const vocabulary[] = {
            "rice", "soup", "yogurt", "bread", "stop", "halt", "stopp", "resume", "continue",
            "ice", "cream", "mashed", "peas", "stir", "fry", "yo", "gurt", "yoga", "yoghurt",
            "please", "some", "your", "thank", "you", "i", "want", "and", "sopa", "arroz",
            "spaghetti", "tea", "pie", "nice", "rise", "soap", "the", "more"};
        static const char *const separators[] = {
            " ", "  ", "*", "#", ".", "\r\n", "\n", ",", "-", "'", "\xE2\x80\x99", "\xC3",
            "\xC3\x97", "\x80", "\xFF"};
        QByteArray out;
        if (pick(4) == 0)
            out += '*';
        if (pick(4) == 0) { // many short words: the limit of 12 words matched
            static const char *const shorts[] = {"a ", "i ", "x ", "um ", "no ", "ok "};
            for (int k = 6 + pick(10); k > 0; --k)
                out += shorts[pick(6)];
        }
        const int pieces = 1 + pick(7);
        for (int p = 0; p < pieces; ++p) {
            const int what = pick(10);
            if (what < 2 && !foods.isEmpty()) {
                out += mangle(foods[pick(int(foods.size()))]); // often a bowl's own name
                out += separators[pick(sizeof separators / sizeof *separators)];
            } else if (what < 5) {
                out += mangle(vocabulary[pick(sizeof vocabulary / sizeof *vocabulary)]);
                out += separators[pick(sizeof separators / sizeof *separators)];
            } else if (what < 8) {
                out += separators[pick(sizeof separators / sizeof *separators)];
            } else {
                for (int k = 1 + pick(3); k > 0; --k)
                    out += char(pick(256));
            }
        }
        if (pick(3) == 0)
            out += "#\r\n"[pick(3)];
        return out.left(pick(2) ? kMaxPhrase : pick(kMaxPhrase + 1));
    }

    QByteArrayList foods()
    {
        static const char *const pool[] = {
            "rice", "soup", "yogurt", "bread", "ice cream", "mashed peas", "stir-fry", "tea",
            "spaghetti", "", "", "arroz", "sopa", "pie", "peas", "pear", "hot dog", " - "};
        QByteArrayList out;
        for (int n = pick(5); n > 0; --n)
            out << pool[pick(sizeof pool / sizeof *pool)];
        return out;
    }

    // Any bytes at all, weighted towards the ones that mean something to the matcher.
    QByteArray bytes()
    {
        QByteArray out;
        for (int n = pick(kMaxPhrase + 1); n > 0; --n) {
            const int what = pick(8);
            if (what == 0)
                out += char(0);
            else if (what == 1)
                out += char(0xC3);
            else if (what == 2)
                out += char(0x80 + pick(0x80));
            else if (what < 6)
                out += "stopriceyougrtabSTOPRICE  *#."[pick(29)];
            else
                out += char(pick(256));
        }
        return out;
    }

    int pick(int n) { return int(rng() % uint32_t(n)); }

private:
    QByteArray mangle(QByteArray w)
    {
        static const char letters[] = "abcdeioprstuy";
        for (int edits = pick(6) < 3 ? 0 : pick(3); edits > 0 && !w.isEmpty(); --edits) {
            const int at = pick(int(w.size()));
            switch (pick(4)) {
            case 0: w[at] = letters[pick(13)]; break;
            case 1: w.insert(at, letters[pick(13)]); break;
            case 2: w.remove(at, 1); break;
            default:
                if (at + 1 < w.size())
                    std::swap(w[at], w[at + 1]);
            }
        }
        if (pick(4) == 0)
            w = w.toUpper();
        if (pick(6) == 0)
            w.replace("o", "\xC3\xB3"); // ó
        if (pick(8) == 0)
            w.replace("e", "\xC3\x89"); // É
        return w;
    }

    std::mt19937 rng;
};

} // namespace

class TestVoice : public QObject {
    Q_OBJECT

private slots:
    void match_data();
    void match();
    void noFoods();
    void unusedBowls();
    void readsOnlyLengthBytes();
    void agreesWithPlainRules();
    void anyBytes();
};

static void food(const char *tag, const QByteArray &phrase, const QByteArray &foods, int index,
                 int distance)
{
    QTest::newRow(tag) << phrase << foods << Kind::Food << index << 0 << distance;
}

static void ambiguous(const char *tag, const QByteArray &phrase, const QByteArray &foods,
                      int first, int second)
{
    QTest::newRow(tag) << phrase << foods << Kind::Ambiguous << first << second << 0;
}

static void kind(const char *tag, const QByteArray &phrase, const QByteArray &foods, Kind k)
{
    QTest::newRow(tag) << phrase << foods << k << 0 << 0 << 0;
}

void TestVoice::match_data()
{
    QTest::addColumn<QByteArray>("phrase");
    QTest::addColumn<QByteArray>("foods"); // comma separated; an empty name is an unused bowl
    QTest::addColumn<Kind>("kind");
    QTest::addColumn<int>("food");         // Food and Ambiguous
    QTest::addColumn<int>("other");        // Ambiguous
    QTest::addColumn<int>("distance");     // Food

    const QByteArray d = kDefaultFoods;

    // Framing as the phone apps send it (hardware.md).
    food("bt voice control", "*Rice please#", d, 0, 0);
    food("star dot", "*rice.", d, 0, 0);
    food("bare", "rice", d, 0, 0);
    food("crlf", "rice\r\n", d, 0, 0);
    food("lf upper", "RICE\n", d, 0, 0);
    food("cr", "rice\r", d, 0, 0);
    food("star hash", "*rice#", d, 0, 0);
    food("spaces", "  rice  ", d, 0, 0);
    food("star hash crlf", "*Yogurt#\r\n", d, 2, 0);
    kind("stop bt voice control", "*Stop#", d, Kind::Stop);
    kind("stop star dot", "*stop.", d, Kind::Stop);
    kind("stop bare", "stop", d, Kind::Stop);
    kind("stop crlf", "stop\r\n", d, Kind::Stop);
    kind("stop lf upper", "STOP\n", d, Kind::Stop);
    kind("stop cr", "stop\r", d, Kind::Stop);
    kind("stop exclaimed", "Stop!", d, Kind::Stop);
    kind("resume framed", "*Resume#", d, Kind::Resume);

    // Case and accents.
    food("mixed case", "rIcE", d, 0, 0);
    food("accent folded", "s\xC3\xB3pa", "arroz,sopa,yogur", 1, 0);        // sópa
    food("upper accent", "S\xC3\x93PA", "arroz,sopa,yogur", 1, 0);         // SÓPA
    food("spanish", "arroz", "arroz,sopa,yogur", 0, 0);
    food("spanish yogur", "*Yogur por favor#", "arroz,sopa,yogur", 2, 0);
    food("grave and circumflex", "cr\xC3\xAApe", "rice,crepe", 1, 0);      // crêpe
    food("sharp s", "stra\xC3\x9F" "e", "rice,strasse", 1, 0);             // straße
    food("ae ligature", "\xC3\x86gir", "rice,aegir", 1, 0);                // Ægir
    food("o slash", "sm\xC3\xB8rrebr\xC3\xB8" "d", "rice,smorrebrod", 1, 0); // smørrebrød
    food("y diaeresis", "\xC3\xBFogurt", d, 2, 0);                          // ÿogurt
    food("curly apostrophe", "rice\xE2\x80\x99s", d, 0, 0);                // rice’s
    food("latin-1 byte splits", "s\xF3pa", "arroz,sopa,yogur", 1, 1);      // "s pa": "spa"
    food("broken utf-8", "\xC3rice\xC3", d, 0, 0);
    food("digits are letters", "soup2", d, 1, 1);
    kind("stop accented", "ST\xC3\x96P", d, Kind::Stop);                    // STÖP
    kind("multiplication sign splits", "st\xC3\x97op", "rice", Kind::None);

    // Filler words.
    kind("thank you", "thank you", d, Kind::None);
    food("some soup", "I want some soup please", d, 1, 0);
    food("your rice", "your rice", d, 0, 0);
    food("rice please", "Rice please", d, 0, 0);
    food("want rice", "I want rice please", d, 0, 0);
    food("some bread", "can I have some bread now", d, 3, 0);
    kind("hello", "hello", d, Kind::None);
    kind("some is not soup", "some", d, Kind::None);
    food("nice is rice", "nice", "rice,soup,yogurt", 0, 1);

    // Misspelling classes.
    food("substitution rise", "rise", d, 0, 1);
    food("substitution soap", "soap", d, 1, 1);
    food("insertion", "yoghurt", d, 2, 1);
    food("insertion short", "rices", d, 0, 1);
    food("deletion", "yogrt", d, 2, 1);
    food("deletion short", "brad", d, 3, 1);
    food("transposition", "rcie", d, 0, 1);
    food("transposition long", "yougrt", d, 2, 1);
    food("two edits, six letters", "yagurd", d, 2, 2);
    kind("two edits, four letters", "rase", d, Kind::None);
    kind("three edits, six letters", "yagard", d, Kind::None);
    food("split word", "yo gurt", d, 2, 0);
    food("split short word", "*ri ce#", d, 0, 0);
    food("cut short", "yoga", d, 2, 2);
    food("cut short, exact start", "yogu", d, 2, 2);
    food("closer food beats cut short", "yoga rice", d, 0, 0);
    kind("cut short needs three letters", "yoxu", d, Kind::None);
    food("three letters: exact", "tea", "tea,jam,pie", 0, 0);
    kind("three letters: no edits", "tee", "tea,jam,pie", Kind::None);
    food("nine letters: two edits", "spagetty", "rice,spaghetti", 1, 2);
    food("nine letters: three edits max", "spagetiy", "rice,spaghetti", 1, 3);
    kind("nine letters: four edits", "spagxtiyy", "rice,spaghetti", Kind::None);

    // Stop wins over everything.
    kind("stop in a phrase", "please stop the rice", d, Kind::Stop);
    kind("stop after food", "rice stop", d, Kind::Stop);
    kind("stop and resume", "resume stop", d, Kind::Stop);
    kind("halt", "Halt!", d, Kind::Stop);
    kind("stopp", "*Stopp#", d, Kind::Stop);
    kind("stob", "stob", d, Kind::Stop);
    kind("stap", "stap", d, Kind::Stop);
    kind("shop is a safe false stop", "shop", d, Kind::Stop);
    kind("swapped stop", "tsop", d, Kind::Stop);
    kind("stop needs four letters", "sto", d, Kind::None);
    kind("stoop is not stop", "stoop", "rice", Kind::None);

    // Resume, and food over resume.
    kind("resume", "resume", d, Kind::Resume);
    kind("continue", "continue please", d, Kind::Resume);
    kind("resume misspelt", "rezume", d, Kind::Resume);
    kind("continue cut", "contine", d, Kind::Resume);
    food("food beats resume", "continue with the rice", d, 0, 0);

    // Ambiguity, lower index first.
    ambiguous("rice and soup", "rice and soup", d, 0, 1);
    ambiguous("soup or rice", "soup or rice", d, 0, 1);
    ambiguous("three way tie", "bread soup rice", d, 0, 1);
    ambiguous("tie at one edit", "peat", "rice,peas,pear", 1, 2);
    food("closer beats tie", "peas", "rice,peas,pear", 1, 0);
    food("closest of two", "rice and soap", d, 0, 0);

    // Nothing, and no letters at all.
    kind("empty", "", d, Kind::Empty);
    kind("framing only", "*#", d, Kind::Empty);
    kind("line ending only", "\r\n", d, Kind::Empty);
    kind("punctuation only", "*...!?#", d, Kind::Empty);
    kind("NUL only", QByteArray(5, '\0'), d, Kind::Empty);
    kind("accent without letter", "\xC3\x97\xC3", d, Kind::Empty);
    kind("high bytes only", "\x80\xBF\xE2\x80\xFF", d, Kind::Empty);
    kind("numbers", "42", d, Kind::None);
    food("NUL separates", QByteArray("\0rice\0", 6), d, 0, 0);

    // Multi-word names, hyphens, four bowls.
    const QByteArray multi = "soup,ice cream,mashed peas,stir-fry";
    food("two words", "ice cream please", multi, 1, 0);
    food("two words misspelt", "ice creme", multi, 1, 2);
    food("two words swapped letters", "ice craem", multi, 1, 1);
    food("two words run together", "icecream", multi, 1, 1);
    food("two words, one short", "mash peas", multi, 2, 2);
    ambiguous("two foods named", "some mashed peas and soup", multi, 0, 2);
    food("hyphen heard as space", "stir fry", multi, 3, 0);
    food("hyphen heard as hyphen", "*Stir-Fry#", multi, 3, 0);
    // "ice" is one edit from "rice": exact "ice cream" still wins, a misheard one ties.
    food("ice alone is near rice", "ice", "rice,ice cream", 0, 1);
    food("ice cream beats rice", "ice cream", "rice,ice cream", 1, 0);
    ambiguous("misheard ice cream ties rice", "ice craem", "rice,ice cream", 0, 1);
    food("bowl 0", "rice", d, 0, 0);
    food("bowl 1", "soup", d, 1, 0);
    food("bowl 2", "yogurt", d, 2, 0);
    food("bowl 3", "bread", d, 3, 0);

    // Long words and long phrases.
    food("long word ignored", "supercalifragilisticexpialidocious rice", d, 0, 0);
    kind("long word is no food", "ricericericericericerice", d, Kind::None);
    food("14 letters: 11 and 3 edits", "cauliflowerxyz", "rice,cauliflower", 1, 3);
    kind("15 letters: 11 and 4 edits", "cauliflowerxyzw", "rice,cauliflower", Kind::None);
    kind("15 letters, then a word", "abcdefghijklmno dog", "hot dog,rice", Kind::None);
    food("over-long name cut at 11", "strawberry", "rice,strawberry jam", 1, 0);
    food("over-long name cut mid-word", "mashed pota", "rice,mashed potato", 1, 0);
    kind("long word is no stop", "stopstopstopstopstop", d, Kind::None);
    kind("stop after long word", "xxxxxxxxxxxxxxxxxxxxxxxxxxxxxx stop", d, Kind::Stop);
    food("twelfth word counts", "a b c d e f g h j k l rice", d, 0, 0);
    kind("thirteenth word is not matched", "a b c d e f g h j k l m rice", d, Kind::None);
    kind("stop counts anywhere", "a b c d e f g h j k l m n o p q stop", d, Kind::Stop);
    const QByteArray longest = "*please could I have a little more of the yogurt now, thanks#";
    food("63 bytes", longest + "\r\n", d, 2, 0);
    kind("63 bytes of stop", "*the rice was good but now i would really like you to stop it#\n",
         d, Kind::Stop);
}

void TestVoice::match()
{
    QFETCH(QByteArray, phrase);
    QFETCH(QByteArray, foods);
    QFETCH(Kind, kind);
    QFETCH(int, food);
    QFETCH(int, other);
    QFETCH(int, distance);
    QVERIFY(phrase.size() <= kMaxPhrase);

    const Match m = run(phrase, foods.split(','));
    QCOMPARE(m.kind, kind);
    if (kind == Kind::Food || kind == Kind::Ambiguous)
        QCOMPARE(int(m.food), food);
    if (kind == Kind::Ambiguous)
        QCOMPARE(int(m.other), other);
    if (kind == Kind::Food)
        QCOMPARE(int(m.distance), distance);
}

void TestVoice::noFoods()
{
    const char *const none[1] = {nullptr};
    QCOMPARE(spoonful::voice::match("rice", 4, nullptr, 4).kind, Kind::None);
    QCOMPARE(spoonful::voice::match("rice", 4, none, 0).kind, Kind::None);
    QCOMPARE(spoonful::voice::match("stop", 4, nullptr, 0).kind, Kind::Stop);
    QCOMPARE(spoonful::voice::match("resume", 6, nullptr, 0).kind, Kind::Resume);
    QCOMPARE(spoonful::voice::match("", 0, nullptr, 0).kind, Kind::Empty);
    QCOMPARE(spoonful::voice::match(nullptr, 10, nullptr, 0).kind, Kind::Empty);
}

void TestVoice::unusedBowls()
{
    // Empty, null and separator-only names are bowls not in use: skipped, indices kept.
    const char *const foods[4] = {"", "soup", nullptr, "rice"};
    Match m = spoonful::voice::match("rice", 4, foods, 4);
    QCOMPARE(m.kind, Kind::Food);
    QCOMPARE(int(m.food), 3);
    m = spoonful::voice::match("rice and soup", 13, foods, 4);
    QCOMPARE(m.kind, Kind::Ambiguous);
    QCOMPARE(int(m.food), 1);
    QCOMPARE(int(m.other), 3);
    QCOMPARE(run("*#", {"", "", "", ""}).kind, Kind::Empty);
    QCOMPARE(run("rice", {"", "", "", ""}).kind, Kind::None);
    QCOMPARE(run("rice", {" ", "-", "", ""}).kind, Kind::None);
    QCOMPARE(run("continue", {"", "", "", ""}).kind, Kind::Resume);
}

void TestVoice::readsOnlyLengthBytes()
{
    const char *const foods[1] = {"rice"};
    QCOMPARE(spoonful::voice::match("stop", 3, foods, 1).kind, Kind::None);    // "sto"
    QCOMPARE(spoonful::voice::match("rice", 0, foods, 1).kind, Kind::Empty);
    // Longer than a protocol line: only the first kMaxPhrase bytes are read.
    const QByteArray filler(kMaxPhrase, ' ');
    QByteArray tail = filler + "stop";
    QCOMPARE(spoonful::voice::match(tail.constData(), uint8_t(tail.size()), foods, 1).kind,
             Kind::Empty);
    tail = QByteArray(kMaxPhrase - 4, ' ') + "rice" + "stop";
    QCOMPARE(spoonful::voice::match(tail.constData(), uint8_t(tail.size()), foods, 1).kind,
             Kind::Food);
}

void TestVoice::agreesWithPlainRules()
{
    PhraseMaker maker(20240611);
    int foodsSeen = 0, stops = 0, ambiguous = 0, resumes = 0;
    for (int i = 0; i < 60000; ++i) {
        const QByteArrayList foods = maker.foods();
        const QByteArray phrase = maker.phrase(foods);
        const Match got = run(phrase, foods);
        const Match want = plain::match(phrase, foods);
        if (!sameMatch(got, want))
            QFAIL(qPrintable(QStringLiteral("phrase %1 foods %2: got %3, want %4")
                                 .arg(QString::fromLatin1(phrase.toHex(' ')),
                                      QString::fromLatin1(foods.join(',')), describe(got),
                                      describe(want))));
        const QString bad = insane(got, foods);
        if (!bad.isEmpty())
            QFAIL(qPrintable(bad));
        foodsSeen += got.kind == Kind::Food;
        stops += got.kind == Kind::Stop;
        ambiguous += got.kind == Kind::Ambiguous;
        resumes += got.kind == Kind::Resume;
    }
    // The generator must exercise the interesting answers, not only None.
    QVERIFY(foodsSeen > 10000);
    QVERIFY(stops > 2000);
    QVERIFY(ambiguous > 1000);
    QVERIFY(resumes > 1000);
}

void TestVoice::anyBytes()
{
    PhraseMaker maker(7);
    const QByteArrayList foods[] = {
        {"rice", "soup", "yogurt", "bread"}, {"ice cream", "", "stir-fry", "tea"}, {}, {"a"}};
    int empties = 0;
    for (int i = 0; i < 200000; ++i) {
        const QByteArray phrase = maker.bytes();
        const QByteArrayList &names = foods[i % 4];
        const Match m = run(phrase, names);
        const QString bad = insane(m, names);
        if (!bad.isEmpty())
            QFAIL(qPrintable("phrase " + phrase.toHex(' ') + ": " + bad));
        // Empty exactly when no byte is a letter or digit (nor a Latin-1 letter in UTF-8).
        const bool letters = !plain::words(phrase).isEmpty();
        if ((m.kind == Kind::Empty) == letters)
            QFAIL(qPrintable("phrase " + phrase.toHex(' ') + ": " + describe(m)));
        empties += m.kind == Kind::Empty;
    }
    QVERIFY(empties > 1000);
}

QTEST_APPLESS_MAIN(TestVoice)
#include "tst_voice.moc"
