// arm.h - the Braccio arm as the paper models it: joint limits, link lengths, calibration.
//
// Shared by the firmware (limits, table-plane check) and the console's kinematics, so both
// agree on what is reachable. Angles are servo degrees in tenths, as on the wire.
#ifndef SPOONFUL_ARM_H
#define SPOONFUL_ARM_H

#include <stdint.h>

namespace spoonful {
namespace arm {

// Limits the official Braccio library enforces, in tenths of a degree.
inline int16_t jointMin(uint8_t j)
{
    switch (j) {
    case 1: return 150;  // shoulder 15
    case 5: return 100;  // gripper 10 (open)
    default: return 0;
    }
}
inline int16_t jointMax(uint8_t j)
{
    switch (j) {
    case 1: return 1650; // shoulder 165
    case 5: return 730;  // gripper 73 (closed)
    default: return 1800;
    }
}
inline bool withinLimits(uint8_t j, int16_t v) { return v >= jointMin(j) && v <= jointMax(j); }

// The paper's Table II (Craig's modified DH), inches: d1 = 3, a2 = 5, a3 = 5, a4 = 12 (spoon tip).
constexpr float kBaseHeight = 3.0f;
constexpr float kUpperArm = 5.0f;
constexpr float kForearm = 5.0f;
constexpr float kSpoon = 12.0f;

// Default calibration for DH joints 1-4 (base, shoulder, elbow, wrist pitch):
// theta_i = dir_i * (servo_i - off_i) / 10 degrees. Base 90 faces +x0; shoulder 90 stands
// upright (theta2 = 90 above horizontal); elbow and wrist 90 continue the previous link.
inline int16_t defaultOffset(uint8_t j) { return j == 1 ? 0 : 900; }
inline int8_t defaultDirection(uint8_t) { return 1; }

} // namespace arm
} // namespace spoonful

#endif
