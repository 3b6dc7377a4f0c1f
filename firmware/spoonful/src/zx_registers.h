// zx_registers.h - the ZX distance and gesture sensor's register map (XYZ Interactive / SparkFun),
// one definition for the firmware's driver and the simulated sensors of the host build.
#ifndef SPOONFUL_ZX_REGISTERS_H
#define SPOONFUL_ZX_REGISTERS_H

#include <stdint.h>

namespace spoonful {
namespace zxreg {

constexpr uint8_t kAddress = 0x10;

constexpr uint8_t kStatus = 0x00;  // event bits below; data bits clear when read
constexpr uint8_t kDre = 0x01;     // which events raise DR
constexpr uint8_t kDrcfg = 0x02;   // DR configuration (EN bit 7, polarity bit 0, edge bit 1)
constexpr uint8_t kGesture = 0x04; // last gesture: 0x01 right, 0x02 left, 0x03 up swipe
constexpr uint8_t kGspeed = 0x05;
constexpr uint8_t kDcm = 0x06;
constexpr uint8_t kXpos = 0x08;    // 0-240
constexpr uint8_t kZpos = 0x0A;    // 0-240, larger is farther; above 240 is an error
constexpr uint8_t kLrng = 0x0C;
constexpr uint8_t kRrng = 0x0E;
constexpr uint8_t kRegver = 0xFE;  // reads 0x01
constexpr uint8_t kModel = 0xFF;   // reads 0x01

constexpr uint8_t kExpectedModel = 0x01;
constexpr uint8_t kExpectedRegver = 0x01;
constexpr uint8_t kMaxCoordinate = 240;

// STATUS bits.
constexpr uint8_t kDav = 1 << 0;   // position data available
constexpr uint8_t kOvf = 1 << 1;   // a sample was lost
constexpr uint8_t kSwp = 1 << 2;   // swipe
constexpr uint8_t kHover = 1 << 3;
constexpr uint8_t kHvg = 1 << 4;   // hover gesture
constexpr uint8_t kEdge = 1 << 5;
constexpr uint8_t kHb = 1 << 7;    // heartbeat

constexpr uint8_t kPowerOnDre = 0x3F;
constexpr uint8_t kPowerOnDrcfg = 0x81;

} // namespace zxreg
} // namespace spoonful

#endif
