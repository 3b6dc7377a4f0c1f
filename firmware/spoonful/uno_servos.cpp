// uno_servos.cpp - the Timer1 servo driver (see uno_servos.h for the scheme).
//
// Timing of one frame (0.5 us ticks from the frame start):
//   0            compare A: latch pending values, count the frame, prepare slot 0
//   kLead        compare B, slot 0: channel 0 rises
//   + width[0]   compare B, slot 1: channel 0 falls, channel 1 rises ... slot 6: the last falls
// Every compare-B interrupt writes the ports first, from masks prepared by the previous one,
// so each edge lies a constant number of cycles after its compare match and a pulse is exactly
// the difference of two compare values (plus the jitter of whatever interrupt was running).
#include "src/codegen.h" // first: see src/codegen.h
#include "uno_servos.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <avr/pgmspace.h>

#include "uno_pins.h"

namespace uno {
namespace {

constexpr uint16_t kFrameTicks = 40000; // 20 ms
constexpr uint16_t kLeadTicks = 200;    // 100 us of slack for the frame-start interrupt
constexpr uint16_t kIdle = 0xFFFF;      // a compare value TCNT1 never reaches (TOP < 40000)
static_assert(kLeadTicks + kServoCount * kServoMaxTicks < kFrameTicks, "six pulses fit a frame");

constexpr uint8_t kMaskB = servoMaskB();
constexpr uint8_t kMaskD = servoMaskD();

constexpr uint8_t bitB(uint8_t j) { return onPortB(kServoPin[j]) ? portBit(kServoPin[j]) : 0; }
constexpr uint8_t bitD(uint8_t j) { return onPortD(kServoPin[j]) ? portBit(kServoPin[j]) : 0; }
// The port bits each channel raises, B then D; the last row, for a silent channel or none, none.
const uint8_t kBits[kServoCount + 1][2] PROGMEM = {{bitB(0), bitD(0)}, {bitB(1), bitD(1)},
    {bitB(2), bitD(2)}, {bitB(3), bitD(3)}, {bitB(4), bitD(4)}, {bitB(5), bitD(5)}, {0, 0}};

// Written by the main loop with interrupts off, read by the frame-start interrupt.
volatile uint16_t pendingWidth[kServoCount];
volatile uint8_t pendingActive; // bit j: joint j has been set
// Frames started since servosBegin(), 20 ms each: the robot's clock (servoMillis), and in its
// low half (the AVR is little-endian) the frame count servoFrames() reports.
union FrameCount {
    uint32_t all;
    uint16_t low;
};
volatile FrameCount frames;

// Interrupt-only state.
uint16_t width[kServoCount];
uint8_t activeLeft; // the active bits of the channels not yet prepared, next one in bit 0
// The slot of the next edge and the port B bits to raise there sit in two of the chip's
// general-purpose I/O registers, which the interrupts reach with one-word in and out
// instructions rather than the two-word lds and sts of RAM (GPIOR0 is the UART driver's).
volatile uint8_t &slot = GPIOR1;
volatile uint8_t &nextB = GPIOR2;
uint8_t nextD; // port D bits to raise at the next edge

// The port bits for the rise at slot s (none past the last channel or for a silent one).
// Inlined, so that the interrupts call nothing and save only the registers they use.
inline __attribute__((always_inline)) void prepare(uint8_t s)
{
    const uint8_t left = activeLeft;
    const uint8_t *bits = kBits[(left & 1) ? s : kServoCount];
    nextB = pgm_read_byte(bits);
    nextD = pgm_read_byte(bits + 1);
    activeLeft = static_cast<uint8_t>(left / 2u); // left >> 1 came out as a 16-bit shift
}

} // namespace

__attribute__((noinline)) void servosBegin()
{
    PORTB &= static_cast<uint8_t>(~kMaskB);
    PORTD &= static_cast<uint8_t>(~kMaskD);
    DDRB |= kMaskB; // driven low rather than floating, so a powered servo sees no noise
    DDRD |= kMaskD;
    // Silent channels keep their slots at 90 degrees' width. pendingActive and activeLeft are
    // zero from start-up (.bss): no channel pulses until its first servoSet().
    volatile uint16_t *w = pendingWidth;
    uint8_t n = kServoCount;
    __asm__("" : "+r"(n)); // a loop, not six copies of its body (8 B less)
    for (; n != 0; --n)
        *w++ = servoTicks(900);
    TIMSK1 = 0;
    TCCR1B = 0;                     // stop while configuring, whatever ran before set
    TCCR1A = 0;                     // no hardware output on OC1A/OC1B (D9/D10): we drive them
    TCNT1 = 0;
    OCR1A = kFrameTicks - 1;        // TOP
    OCR1B = kIdle;
    TIFR1 = _BV(OCF1A) | _BV(OCF1B) | _BV(TOV1) | _BV(ICF1);
    TIMSK1 = _BV(OCIE1A) | _BV(OCIE1B);
    TCCR1B = _BV(WGM12) | _BV(CS11); // mode 4 (CTC, TOP = OCR1A), clk/8
}

bool servoSet(uint8_t joint, int16_t decidegrees)
{
    if (joint >= kServoCount || decidegrees < 0 || decidegrees > kServoMaxDecidegrees)
        return false;
    uint16_t ticks = servoTicks(decidegrees);
    // Make the values exist before interrupts go off: avr-gcc 5.4 has been seen moving such
    // arithmetic into the cli()...sei() section (cli() only orders memory, not registers),
    // which delayed the timer interrupts and made the pulses jitter (the joint's bit, a shift
    // loop, was still computed inside).
    uint8_t bit = static_cast<uint8_t>(1u << joint);
    __asm__ __volatile__("" : "+r"(ticks), "+r"(bit));
    const uint8_t sreg = SREG;
    cli();
    pendingWidth[joint] = ticks;
    pendingActive |= bit;
    SREG = sreg;
    return true;
}

uint16_t servoFrames()
{
    const uint8_t sreg = SREG;
    cli();
    const uint16_t n = frames.low;
    SREG = sreg;
    return n;
}

// The frame's start plus the ticks since (2000 a millisecond). With interrupts off, a frame
// may have begun whose interrupt has not run yet: its flag is up and the counter has wrapped.
uint32_t servoMillis()
{
    const uint8_t sreg = SREG;
    cli();
    uint32_t f = frames.all;
    uint16_t t = TCNT1;
    if ((TIFR1 & _BV(OCF1A)) && t < kFrameTicks / 2)
        t = static_cast<uint16_t>(t + kFrameTicks); // below 60000: 16 bits
    SREG = sreg;
    __asm__ __volatile__("" : "+r"(f)); // the multiplication after interrupts are back on
    uint32_t ms = f * 20;
    // At most 29 subtractions: fewer bytes than a call of the division, and no registers to save.
    for (; t >= 2000; t = static_cast<uint16_t>(t - 2000))
        ++ms;
    return ms;
}

// Called by the watchdog interrupt, with interrupts off: nothing can come between the writes.
void servosHalt()
{
    TIMSK1 = 0;
    TCCR1B = 0;
    PORTB &= static_cast<uint8_t>(~kMaskB);
    PORTD &= static_cast<uint8_t>(~kMaskD);
}

// Frame start: TCNT1 has just wrapped to 0.
ISR(TIMER1_COMPA_vect)
{
    // A pulse still high here means an edge was missed (interrupts blocked for more than a
    // pulse width): end it rather than let it run for a whole frame.
    PORTB &= static_cast<uint8_t>(~kMaskB);
    PORTD &= static_cast<uint8_t>(~kMaskD);
    // Byte by byte: some 80 cycles (5 us) longer than six copies written out, far inside the
    // kLeadTicks before the first edge, and 66 bytes of flash shorter.
    const volatile uint8_t *from = reinterpret_cast<const volatile uint8_t *>(pendingWidth);
    uint8_t *to = reinterpret_cast<uint8_t *>(width);
    for (uint8_t n = sizeof width; n != 0; --n)
        *to++ = *from++;
    // prepare(0) with the first channel's bits as the constants they are.
    const uint8_t active = pendingActive;
    activeLeft = static_cast<uint8_t>(active / 2u);
    nextB = (active & 1) ? bitB(0) : 0;
    nextD = (active & 1) ? bitD(0) : 0;
    frames.all = frames.all + 1;
    slot = 0;
    OCR1B = kLeadTicks;
}

// One edge: the previous channel falls and the next rises, in the same port writes.
ISR(TIMER1_COMPB_vect)
{
    PORTB = static_cast<uint8_t>((PORTB & ~kMaskB) | nextB);
    PORTD = static_cast<uint8_t>((PORTD & ~kMaskD) | nextD);
    const uint8_t s = slot;
    if (s < kServoCount) {
        // The compare value of this edge is the one OCR1B holds (reading it back uses no
        // temporary register: datasheet, 16-bit registers).
        OCR1B = static_cast<uint16_t>(OCR1B + width[s]);
        slot = static_cast<uint8_t>(s + 1);
        prepare(static_cast<uint8_t>(s + 1));
    }
    // After the last fall OCR1B keeps its value, which the count has passed: the timer meets
    // it again only after the next frame's start, which sets the first edge of that frame.
}

} // namespace uno
