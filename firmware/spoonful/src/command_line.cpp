// command_line.cpp - see command_line.h.
#include "codegen.h" // first: see codegen.h
#include "command_line.h"

#include "platform.h"

namespace spoonful {

namespace {
bool isSpace(char c) { return c == ' ' || c == '\t'; }
} // namespace

Parsed parse(const char *text, uint8_t length)
{
    Parsed r = {};
    uint8_t i = 1; // skip '$'
    r.name.p = text + i;
    while (i < length && !isSpace(text[i]) && text[i] != proto::kAssign)
        ++i;
    r.name.n = static_cast<uint8_t>(text + i - r.name.p);
    if (i < length && text[i] == proto::kAssign) {
        r.assign = true;
        r.value.p = text + i + 1;
        r.value.n = static_cast<uint8_t>(length - i - 1);
        return r;
    }
    while (i < length) {
        while (i < length && isSpace(text[i]))
            ++i;
        if (i == length)
            break;
        Token t = {text + i, 0};
        while (i < length && !isSpace(text[i]))
            ++i;
        t.n = static_cast<uint8_t>(text + i - t.p);
        if (r.count == kMaxArgs) {
            r.tooMany = true;
            break;
        }
        r.args[r.count++] = t;
    }
    return r;
}

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// The protocol's own comparison: one copy of it in the Uno's flash.
bool is(const Token &t, const char *flashWord) { return proto::equalsFlash(t.p, t.n, flashWord); }

bool parsePose(const Token *args, int16_t pose[proto::kJoints])
{
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        if (!proto::parseDeci(args[j].p, args[j].n, pose[j]))
            return false;
    return true;
}

} // namespace spoonful
