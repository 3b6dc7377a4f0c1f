// kinematics.cpp - see kinematics.h.
#include "kinematics.h"
#include "arm.h"
#include <math.h>

namespace spoonful {

namespace {
const float kDegToRad = 0.017453292f;
const uint8_t kPathSamples = 16; // 1/16 of a move is at most ~11 degrees of any joint
}

float dhAngle(const Settings &s, uint8_t joint, int16_t servo)
{
    uint8_t off = static_cast<uint8_t>(proto::Setting::Off1) + joint;
    uint8_t dir = static_cast<uint8_t>(proto::Setting::Dir1) + joint;
    return static_cast<float>(s.values[dir] * (servo - s.values[off])) * 0.1f;
}

ArmHeights armHeights(const Settings &s, const int16_t pose[proto::kJoints])
{
    float t2 = dhAngle(s, proto::Shoulder, pose[proto::Shoulder]);
    float t23 = t2 + dhAngle(s, proto::Elbow, pose[proto::Elbow]);
    float t234 = t23 + dhAngle(s, proto::WristPitch, pose[proto::WristPitch]);
    ArmHeights h;
    float elbowR = arm::kUpperArm * cosf(t2 * kDegToRad);
    h.elbow = arm::kBaseHeight + arm::kUpperArm * sinf(t2 * kDegToRad);
    float wristR = elbowR + arm::kForearm * cosf(t23 * kDegToRad);
    h.wrist = h.elbow + arm::kForearm * sinf(t23 * kDegToRad);
    h.tipReach = wristR + arm::kSpoon * cosf(t234 * kDegToRad);
    h.tip = h.wrist + arm::kSpoon * sinf(t234 * kDegToRad);
    h.pitch = t234;
    return h;
}

bool aboveTable(const Settings &s, const int16_t pose[proto::kJoints])
{
    float table = static_cast<float>(s.value(proto::Setting::Table)) * 0.1f;
    ArmHeights h = armHeights(s, pose);
    return h.elbow >= table && h.wrist >= table && h.tip >= table;
}

bool pathAboveTable(const Settings &s, const int16_t a[proto::kJoints],
                    const int16_t b[proto::kJoints])
{
    int16_t p[proto::kJoints];
    for (uint8_t k = 0; k <= kPathSamples; ++k) {
        for (uint8_t j = 0; j < proto::kJoints; ++j)
            p[j] = static_cast<int16_t>(a[j] + (static_cast<int32_t>(b[j] - a[j]) * k) / kPathSamples);
        if (!aboveTable(s, p))
            return false;
    }
    return true;
}

} // namespace spoonful
