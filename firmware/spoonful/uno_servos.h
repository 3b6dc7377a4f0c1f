// uno_servos.h - six servo pulses from Timer1, 50 Hz, double-buffered.
//
// Timer1 counts 0.5 us ticks (prescaler 8) in CTC mode with TOP = OCR1A = 39999: exactly
// 20 ms a frame, set by the hardware, not by interrupt timing. The compare-A interrupt starts
// a frame: it latches the values set since the last frame and counts the frame. The
// compare-B interrupt then walks the six channels one after the other (at most 6 x 2.4 ms),
// each edge scheduled at an absolute timer value, so interrupt latency never accumulates.
// A joint emits nothing (its pin stays low) until its first servoSet().
#ifndef SPOONFUL_UNO_SERVOS_H
#define SPOONFUL_UNO_SERVOS_H

#include <stdint.h>

namespace uno {

constexpr int16_t kServoMaxDecidegrees = 1800;

void servosBegin(); // pins low, timer running, no pulses; with interrupts off (UnoHal::begin)
bool servoSet(uint8_t joint, int16_t decidegrees);   // false (and no change) if out of range
uint16_t servoFrames();                              // frames started since servosBegin()
// Milliseconds since servosBegin(), from the frames and Timer1's count: the robot's clock, so
// that no other timer (nor its interrupt every millisecond) is needed.
uint32_t servoMillis();
void servosHalt(); // pins low and timer stopped, at once; with interrupts off (the watchdog's)

// Pulse width in 0.5 us ticks: 544 us at 0 degrees to 2400 us at 180.0 degrees.
constexpr uint16_t kServoMinTicks = 1088;
constexpr uint16_t kServoMaxTicks = 4800;
constexpr uint16_t servoTicks(int16_t decidegrees)
{
    // 3712 ticks over 1800 tenths = 2 + 14/225 per tenth: 16-bit arithmetic only.
    return static_cast<uint16_t>(kServoMinTicks + 2 * static_cast<uint16_t>(decidegrees)
                                 + (static_cast<uint16_t>(decidegrees) * 14u + 112u) / 225u);
}
static_assert(servoTicks(0) == kServoMinTicks && servoTicks(1800) == kServoMaxTicks
                  && servoTicks(900) == 2944,
              "544 us at 0, 1472 us at 90.0, 2400 us at 180.0 degrees");

} // namespace uno

#endif
