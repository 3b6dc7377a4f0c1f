// lock.cpp - the setup lock: see lock.h, docs/protocol.md ("The setup lock"), docs/eeprom.md.
#include "codegen.h" // first: see codegen.h
#include "lock.h"

namespace spoonful {

using proto::Error;

namespace {

uint8_t recordByte(Board &hal, uint8_t i) { return hal.storeRead(static_cast<uint16_t>(kLockAddress + i)); }
void writeRecord(Board &hal, uint8_t i, uint8_t value)
{
    hal.storeWrite(static_cast<uint16_t>(kLockAddress + i), value);
}

// "-": no code. A code never starts with it, so the first character alone tells.
bool isNoCode(const Token &code) { return code.p[0] == proto::kNoCode; }

bool validLength(uint8_t n) { return static_cast<uint8_t>(n - proto::kCodeMin) <= proto::kCodeMax - proto::kCodeMin; }

// Whether the record holds this code ("-": no code). Also the read-back check after a write.
bool holds(Board &hal, const Token &code)
{
    const uint8_t n = recordByte(hal, 0);
    if (isNoCode(code))
        return n == kLockNoCode;
    bool right = n == code.n;
    for (uint8_t i = 0; right && i < n; ++i)
        right = recordByte(hal, static_cast<uint8_t>(1 + i)) == static_cast<uint8_t>(code.p[i]);
    return right;
}

} // namespace

bool Lock::allows(Board &hal, uint32_t now)
{
    const uint16_t t = static_cast<uint16_t>(now >> proto::kLockIdleShift);
    if (open_ && static_cast<uint16_t>(t - lastUse_) < proto::kLockIdleSteps) {
        lastUse_ = t;
        return true;
    }
    open_ = false;
    return recordByte(hal, 0) == kLockNoCode;
}

Error Lock::command(Board &hal, const Parsed &p, bool still, bool recovering, uint32_t now)
{
    const uint8_t n = recordByte(hal, 0);
    // A length that no code has: a damaged record. It unlocks nothing; only the way back in
    // (recovering) replaces it.
    const bool damaged = n != kLockNoCode && !validLength(n);
    if (p.count == 0) {
        open_ = false; // answered as a locked command would be now
        return n == kLockNoCode ? Error::None : damaged ? Error::StoreFailed : Error::Locked;
    }
    if (p.count > 2)
        return Error::Malformed;
    const Token &code = p.args[1];
    if (p.count == 2) {
        if (!still)
            return Error::Busy; // EEPROM writes block for up to 30 ms, as $W's do
        // Checked before the old code: a typo in the new one costs no try.
        if (!isNoCode(code) && !validLength(code.n))
            return Error::OutOfRange;
    }
    if (p.count == 1 || !recovering) {
        // Inside the delay the code is not even compared: trying fast gains a stranger nothing.
        const uint16_t t = static_cast<uint16_t>(now >> proto::kLockRetryShift);
        if (static_cast<uint16_t>(t - lastFail_) < wait_)
            return Error::TryLater;
        if (damaged)
            return Error::StoreFailed;
        if (!holds(hal, p.args[0])) {
            if (wait_ < proto::kLockRetryMaxSteps)
                wait_ = static_cast<uint16_t>(2 * wait_ + 1);
            lastFail_ = t;
            return Error::WrongCode;
        }
        wait_ = 0;
        open_ = true;
        lastUse_ = static_cast<uint16_t>(now >> proto::kLockIdleShift);
        if (p.count == 1)
            return Error::None;
    }
    // The characters first, the length last: a first code cut short by a power loss leaves
    // the record without a code, as it was; a change cut short leaves a code nobody typed, and
    // the way back in.
    for (uint8_t i = 0; i < code.n; ++i)
        writeRecord(hal, static_cast<uint8_t>(1 + i), static_cast<uint8_t>(code.p[i]));
    writeRecord(hal, 0, isNoCode(code) ? kLockNoCode : code.n);
    return holds(hal, code) ? Error::None : Error::StoreFailed;
}

} // namespace spoonful
