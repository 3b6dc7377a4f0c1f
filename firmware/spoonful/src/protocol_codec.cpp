// protocol_codec.cpp - the numbers of wire protocol v1 as text and bytes: decimal and integer
// arguments, the telemetry line, and $V's state= checksum. The names and words are protocol.cpp's
// tables. Compiled into the firmware and into the console's core alike.
#include "codegen.h" // first: see codegen.h
#include "protocol.h"
#include "platform.h"

namespace spoonful {
namespace proto {

namespace {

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

// Bitwise, like the EEPROM's CRC (store.cpp): flash matters more than the microseconds.
uint16_t stateChecksum(const void *bytes, uint16_t n)
{
    const uint8_t *p = static_cast<const uint8_t *>(bytes);
    uint16_t crc = 0xFFFF;
    while (n-- > 0) {
        crc = static_cast<uint16_t>(crc ^ (*p++ << 8));
        for (uint8_t bit = 0; bit < 8; ++bit)
            crc = static_cast<uint16_t>((crc << 1) ^ ((crc & 0x8000) ? 0x1021 : 0));
    }
    return crc;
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
    uint32_t v = 0;
    for (; i < length; ++i) {
        if (!isDigit(text[i]) || v > 214748364) // then v * 10 would be past int32 already
            return false;
        v = v * 10 + static_cast<uint8_t>(text[i] - '0'); // at most 2147483649: no wrap
        if (v > 2147483647u)
            return false;
    }
    out = negative ? -static_cast<int32_t>(v) : static_cast<int32_t>(v);
    return true;
}

namespace {
const char kInt32Max[] SF_FLASH = "2147483647";
} // namespace

bool parseClamped(const char *text, uint8_t length, int16_t &out)
{
    uint8_t i = 0;
    bool negative = false;
    if (i < length && (text[i] == '-' || text[i] == '+'))
        negative = text[i++] == '-';
    if (i == length)
        return false;
    uint16_t v = 0;
    uint8_t n = 0; // digits after the leading zeros, which count for nothing
    for (; i < length; ++i) {
        const char c = text[i];
        if (!isDigit(c))
            return false;
        if (v == 0 && c == '0')
            continue;
        ++n;
        v = v >= 3276 ? 32767 : static_cast<uint16_t>(v * 10u + static_cast<uint8_t>(c - '0'));
    }
    // Within int32 as parseInt() has it: at most ten digits, and ten no more than its largest.
    if (n > 10)
        return false;
    const char *top = text + length - n;
    for (uint8_t k = 0; n == 10 && k < 10; ++k) {
        const char m = static_cast<char>(sf_flash_byte(&kInt32Max[k]));
        if (top[k] != m) {
            if (top[k] > m)
                return false;
            break;
        }
    }
    out = static_cast<int16_t>(negative ? -static_cast<int16_t>(v) : static_cast<int16_t>(v));
    return true;
}

bool parseDeci(const char *text, uint8_t length, int16_t &out)
{
    // An optional sign, a whole part of at least one digit, then one decimal after a point or
    // none. In 16 bits (the Uno multiplies them in hardware): the whole part stops at 3276.
    uint8_t i = 0;
    bool negative = false;
    if (i < length && (text[i] == '-' || text[i] == '+'))
        negative = text[i++] == '-';
    const uint8_t first = i;
    uint16_t v = 0;
    for (; i < length && text[i] != '.'; ++i) {
        if (!isDigit(text[i]) || v > 3276) // then v * 10 would be past 3276 already
            return false;
        v = static_cast<uint16_t>(v * 10u + static_cast<uint8_t>(text[i] - '0'));
    }
    if (i == first || v > 3276)
        return false;
    v = static_cast<uint16_t>(v * 10u);
    if (i < length) {
        if (i + 2 != length || !isDigit(text[i + 1]))
            return false; // exactly one decimal after a point
        v = static_cast<uint16_t>(v + static_cast<uint8_t>(text[i + 1] - '0'));
    }
    if (v > 32767)
        return false;
    out = static_cast<int16_t>(negative ? -static_cast<int16_t>(v) : static_cast<int16_t>(v));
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
