// check.h - what a fuzz target asserts: a broken invariant says what broke, then aborts, and
// libFuzzer keeps the input that did it.
#ifndef SPOONFUL_FUZZ_CHECK_H
#define SPOONFUL_FUZZ_CHECK_H

#include <cstdio>
#include <cstdlib>
#include <string>

#define FUZZ_CHECK(cond, ...)                                                              \
    do {                                                                                   \
        if (!(cond)) {                                                                     \
            std::fprintf(stderr, "invariant broken at %s:%d: %s\n  ", __FILE__, __LINE__, #cond); \
            std::fprintf(stderr, __VA_ARGS__);                                             \
            std::fputc('\n', stderr);                                                      \
            std::abort();                                                                  \
        }                                                                                  \
    } while (0)

namespace fuzz {
// Bytes as a message can show them: control and non-ASCII bytes as \xNN.
inline std::string shown(const std::string &bytes)
{
    std::string out;
    char hex[5];
    for (unsigned char c : bytes) {
        if (c >= 0x20 && c < 0x7F && c != '\\') {
            out.push_back(static_cast<char>(c));
        } else {
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            out += hex;
        }
    }
    return out;
}
} // namespace fuzz

#endif
