// protocol.cpp - the parts of wire protocol v1 that are code: names, ranges, numbers, telemetry.
// Compiled into the firmware and into the console's core alike.
#include "protocol.h"
#include "platform.h"

namespace spoonful {
namespace proto {

namespace {

// Setting names and ranges, in proto::Setting order. Kept in flash on the AVR.
struct SettingRow {
    char name[9];
    int16_t min, max, def;
};
const SettingRow kSettingRows[] SF_FLASH = {
    {"speed", 10, 180, 60},
    {"approach", 5, 90, 20},
    {"near", 0, 90, 30},
    {"presence", 1, 240, 80},
    {"drawback", 200, 10000, 1500},
    {"mouthz", 0, 240, 30},
    {"wait", 0, 600, 0},
    {"bowls", 1, 4, 3},
    {"table", -100, 200, 0},
    {"off1", -1800, 1800, 900},
    {"off2", -1800, 1800, 0},
    {"off3", -1800, 1800, 900},
    {"off4", -1800, 1800, 900},
    {"dir1", -1, 1, 1},
    {"dir2", -1, 1, 1},
    {"dir3", -1, 1, 1},
    {"dir4", -1, 1, 1},
    {"food1", 0, 0, 0},
    {"food2", 0, 0, 0},
    {"food3", 0, 0, 0},
    {"food4", 0, 0, 0},
};
static_assert(sizeof(kSettingRows) / sizeof(kSettingRows[0]) == kSettings, "one row per setting");

const char kPhaseNames[kPhases][9] SF_FLASH = {"approach", "dip", "scoop", "lift"};

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// Compares text (not NUL-terminated, any case) with a NUL-terminated name in flash.
bool equalsFlash(const char *text, uint8_t length, const char *flashName)
{
    for (uint8_t i = 0; i < length; ++i) {
        char n = static_cast<char>(sf_flash_byte(flashName + i));
        if (n == 0 || lower(text[i]) != n)
            return false;
    }
    return sf_flash_byte(flashName + length) == 0;
}

uint8_t copyFlash(const char *flashName, char *out)
{
    uint8_t n = 0;
    while ((out[n] = static_cast<char>(sf_flash_byte(flashName + n))) != 0)
        ++n;
    return n;
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

void put12(uint16_t v, uint8_t *out)
{
    out[0] = static_cast<uint8_t>(0x30 + ((v >> 6) & 0x3F));
    out[1] = static_cast<uint8_t>(0x30 + (v & 0x3F));
}

bool get6(char c, uint8_t &v)
{
    uint8_t b = static_cast<uint8_t>(c);
    if (b < 0x30 || b > 0x6F)
        return false;
    v = static_cast<uint8_t>(b - 0x30);
    return true;
}

bool get12(const char *p, uint16_t &v)
{
    uint8_t hi, lo;
    if (!get6(p[0], hi) || !get6(p[1], lo))
        return false;
    v = static_cast<uint16_t>((hi << 6) | lo);
    return true;
}

} // namespace

#if !defined(__AVR__)
const char *errorName(Error e)
{
    switch (e) {
    case Error::None: return "none";
    case Error::UnknownCommand: return "unknown command";
    case Error::Malformed: return "malformed";
    case Error::OutOfRange: return "out of range";
    case Error::LineTooLong: return "line too long";
    case Error::BadByte: return "bad byte";
    case Error::NoMatch: return "no match";
    case Error::Ambiguous: return "ambiguous";
    case Error::Busy: return "busy";
    case Error::SensorFault: return "sensor fault";
    case Error::NotReady: return "not ready";
    case Error::BelowTable: return "below table";
    case Error::StoreFailed: return "store failed";
    case Error::NothingToResume: return "nothing to resume";
    case Error::Overrun: return "overrun";
    case Error::AtSpoon: return "person at the spoon";
    case Error::BadName: return "bad food name";
    }
    return "unknown error";
}
#endif

bool isState(uint8_t c)
{
    switch (c) {
    case 'B': case 'I': case 'J': case 'M': case 'S': case 'C':
    case 'A': case 'W': case 'E': case 'R': case 'H':
        return true;
    default:
        return false;
    }
}

int8_t parseSlot(const char *text, uint8_t length)
{
    if (equalsFlash(text, length, SF_STR("rest")))
        return kSlotRest;
    if (equalsFlash(text, length, SF_STR("mouth")))
        return kSlotMouth;
    // bN.phase
    if (length < 4 || lower(text[0]) != 'b' || text[2] != '.')
        return -1;
    if (text[1] < '1' || text[1] > '0' + kMaxBowls)
        return -1;
    uint8_t bowl0 = static_cast<uint8_t>(text[1] - '1');
    for (uint8_t p = 0; p < kPhases; ++p)
        if (equalsFlash(text + 3, static_cast<uint8_t>(length - 3), kPhaseNames[p]))
            return static_cast<int8_t>(bowlSlot(bowl0, p));
    return -1;
}

uint8_t slotName(uint8_t slot, char *out)
{
    if (slot == kSlotRest)
        return copyFlash(SF_STR("rest"), out);
    if (slot == kSlotMouth)
        return copyFlash(SF_STR("mouth"), out);
    if (slot >= kSlots) {
        out[0] = 0;
        return 0;
    }
    uint8_t i = static_cast<uint8_t>(slot - 2);
    out[0] = 'b';
    out[1] = static_cast<char>('1' + i / kPhases);
    out[2] = '.';
    return static_cast<uint8_t>(3 + copyFlash(kPhaseNames[i % kPhases], out + 3));
}

SettingRange settingRange(Setting s)
{
    const SettingRow *row = &kSettingRows[static_cast<uint8_t>(s)];
    SettingRange r;
    r.min = static_cast<int16_t>(sf_flash_word(&row->min));
    r.max = static_cast<int16_t>(sf_flash_word(&row->max));
    r.def = static_cast<int16_t>(sf_flash_word(&row->def));
    return r;
}

int8_t parseSettingName(const char *text, uint8_t length)
{
    for (uint8_t i = 0; i < kSettings; ++i)
        if (equalsFlash(text, length, kSettingRows[i].name))
            return static_cast<int8_t>(i);
    return -1;
}

uint8_t settingName(Setting s, char *out)
{
    return copyFlash(kSettingRows[static_cast<uint8_t>(s)].name, out);
}

void encodeTelemetry(const Telemetry &t, uint8_t *out)
{
    out[0] = '<';
    out[1] = static_cast<uint8_t>(t.state);
    out[2] = static_cast<uint8_t>(0x30 + (t.flags & 0x3F));
    for (uint8_t j = 0; j < kJoints; ++j) {
        int16_t a = t.joints[j];
        put12(static_cast<uint16_t>(a < 0 ? 0 : (a > 4095 ? 4095 : a)), out + 3 + 2 * j);
    }
    put12(t.z > kNoDistance ? kNoDistance : t.z, out + 15);
    out[17] = '\n';
}

bool decodeTelemetry(const char *line, size_t length, Telemetry &t)
{
    if (length != kTelemetryLength - 1 || line[0] != '<' || !isState(static_cast<uint8_t>(line[1])))
        return false;
    uint8_t flags;
    if (!get6(line[2], flags))
        return false;
    Telemetry d;
    d.state = static_cast<State>(line[1]);
    d.flags = flags;
    for (uint8_t j = 0; j < kJoints; ++j) {
        uint16_t v;
        if (!get12(line + 3 + 2 * j, v) || v > 1800)
            return false;
        d.joints[j] = static_cast<int16_t>(v);
    }
    if (!get12(line + 15, d.z) || (d.z > 240 && d.z != kNoDistance))
        return false;
    t = d;
    return true;
}

bool parseInt(const char *text, uint8_t length, int32_t &out)
{
    uint8_t i = 0;
    bool negative = false;
    if (i < length && (text[i] == '-' || text[i] == '+'))
        negative = text[i++] == '-';
    if (i == length)
        return false;
    int32_t v = 0;
    for (; i < length; ++i) {
        if (!isDigit(text[i]))
            return false;
        int32_t d = text[i] - '0';
        if (v > (2147483647 - d) / 10) // would overflow int32
            return false;
        v = v * 10 + d;
    }
    out = negative ? -v : v;
    return true;
}

bool parseDeci(const char *text, uint8_t length, int16_t &out)
{
    // The whole part is a plain integer (sign included); one decimal may follow a point.
    uint8_t dot = 0;
    while (dot < length && text[dot] != '.')
        ++dot;
    int32_t whole;
    if (!parseInt(text, dot, whole))
        return false;
    const bool negative = text[0] == '-';
    if (negative)
        whole = -whole;
    if (whole > 3276)
        return false;
    int32_t tenths = 0;
    if (dot < length) {
        if (dot + 2 != length || !isDigit(text[dot + 1]))
            return false; // exactly one decimal after a point
        tenths = text[dot + 1] - '0';
    }
    int32_t v = whole * 10 + tenths;
    if (v > 32767)
        return false;
    out = static_cast<int16_t>(negative ? -v : v);
    return true;
}

uint8_t formatDeci(int16_t tenths, char *out)
{
    uint8_t n = 0;
    int32_t v = tenths;
    if (v < 0) {
        out[n++] = '-';
        v = -v;
    }
    char digits[6];
    uint8_t d = 0;
    int32_t whole = v / 10;
    do {
        digits[d++] = static_cast<char>('0' + whole % 10);
        whole /= 10;
    } while (whole > 0);
    while (d > 0)
        out[n++] = digits[--d];
    out[n++] = '.';
    out[n++] = static_cast<char>('0' + v % 10);
    out[n] = 0;
    return n;
}

} // namespace proto
} // namespace spoonful
