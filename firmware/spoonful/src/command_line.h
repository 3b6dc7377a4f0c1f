// command_line.h - a '$' line split into its command name and arguments, before any of it is
// understood: the tokens point into the line itself (no copies in the Uno's SRAM).
#ifndef SPOONFUL_COMMAND_LINE_H
#define SPOONFUL_COMMAND_LINE_H

#include <stdint.h>
#include "protocol.h"

namespace spoonful {

const uint8_t kMaxArgs = 8;

struct Token {
    const char *p;
    uint8_t n;
};

// "name args..." (after the '$'); the name ends at ' ' or '='.
struct Parsed {
    Token name;
    bool assign;      // "$name=value"
    Token value;      // after '='
    Token args[kMaxArgs];
    uint8_t count;
    bool tooMany;     // more than kMaxArgs arguments: the line is malformed
};

Parsed parse(const char *text, uint8_t length);
char lower(char c);
bool is(const Token &t, const char *flashWord); // the token, case aside, is that word in flash
bool parsePose(const Token *args, int16_t pose[proto::kJoints]); // kJoints decimal angles

} // namespace spoonful

#endif
