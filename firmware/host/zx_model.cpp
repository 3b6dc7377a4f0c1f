// zx_model.cpp - the ZX sensor's registers and sample clock (see zx_model.h).
#include "zx_model.h"

#include "../spoonful/src/zx_registers.h"

namespace spoonful {
namespace sim {

namespace {
using namespace zxreg; // the register map, shared with the firmware's driver
constexpr uint8_t kDataBits = kDav | kOvf | kSwp | kHover | kHvg;
constexpr uint8_t kCentreX = 120;
constexpr uint64_t kSampleMs = 20;
} // namespace

void ZxModel::powerOn()
{
    status_ = 0;
    gesture_ = 0;
    zpos_ = 0;
    xpos_ = kCentreX;
    dre_ = kPowerOnDre;
    drcfg_ = kPowerOnDrcfg;
    lastSample_ = now_;
}

void ZxModel::setPlugged(bool plugged)
{
    if (plugged && !plugged_)
        powerOn();
    plugged_ = plugged;
}

void ZxModel::setDistance(int z) { z_ = (z < 0 || z > kMaxCoordinate) ? -1 : z; }

void ZxModel::swipe(uint8_t code)
{
    if (!plugged_)
        return;
    gesture_ = code;
    status_ |= kSwp;
}

void ZxModel::hover()
{
    if (plugged_)
        status_ |= kHover;
}

void ZxModel::tick(uint64_t nowMs)
{
    now_ = nowMs;
    if (!plugged_ || nowMs - lastSample_ < kSampleMs)
        return;
    lastSample_ = nowMs;
    if (z_ < 0)
        return;
    if (status_ & kDav)
        status_ |= kOvf; // the previous sample was never read
    status_ |= kDav;
    zpos_ = static_cast<uint8_t>(z_);
    xpos_ = kCentreX;
}

uint8_t ZxModel::read(uint8_t reg)
{
    switch (reg) {
    case kStatus: {
        const uint8_t value = status_;
        status_ = static_cast<uint8_t>(status_ & ~kDataBits);
        return value;
    }
    case kDre: return dre_;
    case kDrcfg: return drcfg_;
    case kGesture: return gesture_;
    case kXpos: return xpos_;
    case kZpos: return zpos_;
    case kRegver: return kExpectedRegver;
    case kModel: return model_;
    default: return 0;
    }
}

void ZxModel::write(uint8_t reg, uint8_t value)
{
    if (reg == kDre)
        dre_ = value;
    else if (reg == kDrcfg)
        drcfg_ = value;
}

} // namespace sim
} // namespace spoonful
