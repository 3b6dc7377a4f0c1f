// zx.cpp - the ZX sensor driver: probe, poll, fault tracking and fresh-reading rules.
//
// Every I2C access goes through the Hal, which returns false instead of hanging, so a missing
// or failing sensor turns into a Fault here and never into a stuck loop.
//
// I2C bus cost (each register read is address+W, register, address+R, one data byte = 4 bytes
// on the wire plus start/stop conditions; about 0.4 ms at 100 kHz, Wire blocks for it):
// - every kPollMs while healthy: STATUS                       4 bytes
//   + ZPOS when DAV is set                                    4 bytes
//   + GESTURE when SWP is set                                 4 bytes
//   + MODEL once every kModelCheckMs                          4 bytes
//   so 8 bytes a poll with someone in range (400 bytes/s), at worst 16 bytes, about 1.5 ms;
// - every kRetryMs while faulty, one probe: MODEL, REGVER, DRE write (3 bytes), STATUS,
//   at most 15 bytes; a missing sensor NACKs its address byte, so 1 byte.
// Registers are read one at a time, as the vendor library does: multi-byte reads with an
// auto-incrementing register pointer are not documented for this part.
#include "codegen.h" // first: see codegen.h
#include "zx.h"

#include "protocol.h"
#include "zx_registers.h"

namespace spoonful {

namespace {

// The register map is zx_registers.h; these are the names this driver reads with.
constexpr uint8_t kRegStatus = zxreg::kStatus;
constexpr uint8_t kRegDre = zxreg::kDre;
constexpr uint8_t kRegGesture = zxreg::kGesture;
constexpr uint8_t kRegZpos = zxreg::kZpos;
constexpr uint8_t kRegRegver = zxreg::kRegver;
constexpr uint8_t kRegModel = zxreg::kModel;
constexpr uint8_t kModel = zxreg::kExpectedModel;
constexpr uint8_t kRegver = zxreg::kExpectedRegver;

constexpr uint8_t kStatusDav = zxreg::kDav;
constexpr uint8_t kStatusSwp = zxreg::kSwp;
constexpr uint8_t kStatusHover = zxreg::kHover;
constexpr uint8_t kStatusHvg = zxreg::kHvg;

// DRE: which events raise the DR line. We poll and do not wire DR, but a sensor that raises
// it for exactly the events we read is the least surprising set-up: range and coordinates
// (position), swipe, hover and hover-gesture; no edge events.
constexpr uint8_t kDreEvents = 0x1F;

constexpr uint8_t kMaxCoordinate = zxreg::kMaxCoordinate; // above it: an error (vendor library)

// The vendor's swipe codes equal our enum values; a switch would cost a 3-byte table in SRAM.
static_assert(static_cast<uint8_t>(ZxSensor::Gesture::Right) == 0x01 &&
                  static_cast<uint8_t>(ZxSensor::Gesture::Left) == 0x02 &&
                  static_cast<uint8_t>(ZxSensor::Gesture::Up) == 0x03,
              "GESTURE codes map straight onto ZxSensor::Gesture");

ZxSensor::Gesture gestureFromCode(uint8_t code)
{
    // 0x05-0x08 are called hover codes by some drivers, but that is unconfirmed: an unknown
    // code is dropped rather than acted on. Hover itself comes from the STATUS bits.
    if (code >= 0x01 && code <= 0x03)
        return static_cast<ZxSensor::Gesture>(code);
    return ZxSensor::Gesture::None;
}

// One register read, out of line (a host build calls the Hal through its vtable; on the Uno it
// makes no difference).
__attribute__((noinline)) bool readFrom(Board &hal, uint8_t reg, uint8_t &value)
{
    return hal.i2cRead(ZxSensor::kAddress, reg, &value, 1);
}

// Milliseconds from a 16-bit time stamp (zx.h) to now; right across the wrap, as in 32 bits.
uint16_t since(uint16_t then, uint32_t now)
{
    return static_cast<uint16_t>(static_cast<uint16_t>(now) - then);
}

} // namespace

void ZxSensor::begin(Board &hal, uint32_t now)
{
    failures_ = 0;
    badRun_ = 0;
    haveZ_ = false;
    pending_ = Gesture::None;
    lastPoll_ = static_cast<uint16_t>(now);
    lastProbe_ = static_cast<uint16_t>(now);
    setFault(probe(hal));
}

// Identity check and set-up. Does not count towards failures_: the caller acts on the result.
ZxSensor::Fault ZxSensor::probe(Board &hal)
{
    uint8_t value = 0;
    if (!readFrom(hal, kRegModel, value))
        return Fault::NoAnswer;
    if (value != kModel)
        return Fault::WrongModel;
    if (!readFrom(hal, kRegRegver, value))
        return Fault::NoAnswer;
    if (value != kRegver)
        return Fault::WrongModel; // another register map: the addresses above may not hold
    if (!hal.i2cWrite(kAddress, kRegDre, kDreEvents))
        return Fault::NoAnswer;
    // Reading STATUS clears whatever the sensor collected before we were listening.
    if (!readFrom(hal, kRegStatus, value))
        return Fault::NoAnswer;
    return Fault::None;
}

bool ZxSensor::readRegister(Board &hal, uint8_t reg, uint8_t &value)
{
    if (readFrom(hal, reg, value)) {
        failures_ = 0;
        return true;
    }
    if (++failures_ >= kFailLimit)
        setFault(Fault::NoAnswer);
    return false;
}

void ZxSensor::setFault(Fault f)
{
    const bool wasOk = ok();
    fault_ = f;
    if (wasOk == ok())
        return;
    faultChanged_ = true;
    failures_ = 0;
    badRun_ = 0;
    if (!ok()) {
        // Nothing read before the fault is trusted after it: a wrong part may have answered
        // STATUS with garbage. A lost gesture is safer than an invented one.
        haveZ_ = false;
        pending_ = Gesture::None;
        lastProbe_ = lastPoll_; // the first retry comes kRetryMs after the fault
    }
}

void ZxSensor::poll(Board &hal, uint32_t now)
{
    // Unsigned differences keep every timer right across the 49-day millis() wrap.
    if (!ok()) {
        if (since(lastProbe_, now) < kRetryMs)
            return;
        lastProbe_ = static_cast<uint16_t>(now);
        lastPoll_ = static_cast<uint16_t>(now);
        setFault(probe(hal)); // a good probe clears any fault, BadData included
        return;
    }

    if (since(lastPoll_, now) < kPollMs)
        return;
    lastPoll_ = static_cast<uint16_t>(now);
    if (haveZ_ && since(zAt_, now) > kFreshMs)
        haveZ_ = false; // else a reading 65.5 s old would look fresh once its stamp wraps

    uint8_t value = 0;
    // STATUS reads can succeed from any part that ACKs 0x10; MODEL tells a swapped one apart.
    if (since(lastProbe_, now) >= kModelCheckMs) {
        lastProbe_ = static_cast<uint16_t>(now);
        if (!readRegister(hal, kRegModel, value))
            return;
        if (value != kModel) {
            setFault(Fault::WrongModel);
            return;
        }
    }

    if (!readRegister(hal, kRegStatus, value))
        return;
    const uint8_t status = value;

    if (status & kStatusDav) {
        if (!readRegister(hal, kRegZpos, value))
            return;
        if (value > kMaxCoordinate) {
            if (++badRun_ >= kBadLimit) {
                setFault(Fault::BadData);
                return;
            }
        } else {
            z_ = value;
            zAt_ = static_cast<uint16_t>(now);
            haveZ_ = true;
            badRun_ = 0;
        }
    }

    // One slot: a newer gesture replaces an unreported one. When a swipe and a hover arrive
    // in the same STATUS, the swipe wins: it is the deliberate one.
    Gesture g = Gesture::None;
    if (status & kStatusSwp) {
        if (!readRegister(hal, kRegGesture, value))
            return;
        g = gestureFromCode(value);
    }
    if (g == Gesture::None && (status & (kStatusHover | kStatusHvg)))
        g = Gesture::Hover;
    if (g != Gesture::None)
        pending_ = g;
}

uint16_t ZxSensor::z(uint32_t now) const
{
    if (!ok() || !haveZ_ || since(zAt_, now) > kFreshMs)
        return proto::kNoDistance;
    return z_;
}

bool ZxSensor::present(uint32_t now, int16_t threshold) const
{
    const uint16_t distance = z(now);
    // A distance is a byte (z_), so it compares with the threshold in 16 bits.
    return distance != proto::kNoDistance && static_cast<int16_t>(distance) <= threshold;
}

ZxSensor::Gesture ZxSensor::takeGesture()
{
    const Gesture g = pending_;
    pending_ = Gesture::None;
    return g;
}

bool ZxSensor::takeFaultChange()
{
    const bool changed = faultChanged_;
    faultChanged_ = false;
    return changed;
}

} // namespace spoonful
