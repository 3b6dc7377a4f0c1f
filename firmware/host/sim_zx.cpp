// sim_zx.cpp - the simulated ZX sensor's bus side (see sim_zx.h).
#include "sim_zx.h"

namespace spoonful {
namespace sim {

bool SimZxSensor::read(uint8_t reg, uint8_t *data, uint8_t length)
{
    ++transactions_;
    if (!connected() || (length > 0 && data == nullptr))
        return false;
    for (uint8_t i = 0; i < length; ++i)
        data[i] = ZxModel::read(static_cast<uint8_t>(reg + i));
    return true;
}

bool SimZxSensor::write(uint8_t reg, uint8_t value)
{
    ++transactions_;
    if (!connected())
        return false;
    ZxModel::write(reg, value);
    return true;
}

} // namespace sim
} // namespace spoonful
