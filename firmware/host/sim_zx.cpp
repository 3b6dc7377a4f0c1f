// sim_zx.cpp - the simulated ZX sensor's registers, sample clock and fault switches.
//
// Modelled: STATUS (DAV, OVF, SWP, HOVER; data bits clear when STATUS is read), DRE and DRCFG
// (stored), GESTURE, XPOS and ZPOS (latched by each sample), REGVER (0x01) and MODEL
// (setModel, 0x01 by default). GSPEED, DCM, LRNG, RRNG and every unlisted register read 0.
// Choices where the part's behaviour is not documented, made the simple way:
// - writes to read-only registers are acknowledged and ignored;
// - a multi-byte read returns consecutive registers, the register pointer wrapping 0xFF -> 0x00;
// - unplugged means unpowered: every transaction NACKs, no samples are taken, gestures are not
//   seen, and the registers come back with their power-on values when it is plugged in again;
// - transactions() counts every attempt, NACKed ones too (they occupy the bus as well).
#include "sim_zx.h"

#include "../spoonful/src/zx_registers.h"

namespace spoonful {
namespace sim {

namespace {

using namespace zxreg; // the register map, shared with the firmware's driver
constexpr uint8_t kRegStatus = kStatus;
constexpr uint8_t kRegDre = kDre;
constexpr uint8_t kRegDrcfg = kDrcfg;
constexpr uint8_t kRegGesture = kGesture;
constexpr uint8_t kRegXpos = kXpos;
constexpr uint8_t kRegZpos = kZpos;
constexpr uint8_t kRegRegver = kRegver;
constexpr uint8_t kRegModel = kModel;
constexpr uint8_t kDataBits = kDav | kOvf | kSwp | kHover | kHvg;

constexpr uint8_t kCentreX = 120;
constexpr uint32_t kSampleMs = 20; // about 50 samples a second

} // namespace

uint8_t SimZxSensor::readRegister(uint8_t reg)
{
    switch (reg) {
    case kRegStatus: {
        const uint8_t value = status_;
        status_ = static_cast<uint8_t>(status_ & ~kDataBits);
        return value;
    }
    case kRegDre: return dre_;
    case kRegDrcfg: return drcfg_;
    case kRegGesture: return gesture_;
    case kRegXpos: return xpos_;
    case kRegZpos: return zpos_;
    case kRegRegver: return 0x01;
    case kRegModel: return model_;
    default: return 0;
    }
}

bool SimZxSensor::read(uint8_t reg, uint8_t *data, uint8_t length)
{
    ++transactions_;
    if (!connected_ || (length > 0 && data == nullptr))
        return false;
    for (uint8_t i = 0; i < length; ++i)
        data[i] = readRegister(static_cast<uint8_t>(reg + i));
    return true;
}

bool SimZxSensor::write(uint8_t reg, uint8_t value)
{
    ++transactions_;
    if (!connected_)
        return false;
    if (reg == kRegDre)
        dre_ = value;
    else if (reg == kRegDrcfg)
        drcfg_ = value;
    return true;
}

void SimZxSensor::tick(uint32_t nowMs)
{
    if (!connected_) {
        status_ = 0;
        gesture_ = 0;
        zpos_ = 0;
        xpos_ = kCentreX;
        dre_ = kPowerOnDre;
        drcfg_ = kPowerOnDrcfg;
        lastSample_ = nowMs;
        return;
    }
    if (nowMs - lastSample_ < kSampleMs)
        return;
    lastSample_ = nowMs;
    if (z_ < 0 || z_ > kMaxCoordinate)
        return;
    if (status_ & kDav)
        status_ |= kOvf; // the previous sample was never read
    status_ |= kDav;
    zpos_ = static_cast<uint8_t>(z_);
    xpos_ = kCentreX;
}

void SimZxSensor::setDistance(int z)
{
    z_ = (z < 0 || z > kMaxCoordinate) ? -1 : z;
}

void SimZxSensor::swipe(uint8_t code)
{
    if (!connected_)
        return;
    gesture_ = code;
    status_ |= kSwp;
}

void SimZxSensor::hover()
{
    if (connected_)
        status_ |= kHover;
}

} // namespace sim
} // namespace spoonful
