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
const uint8_t kBitB[kServoCount] PROGMEM = {bitB(0), bitB(1), bitB(2), bitB(3), bitB(4), bitB(5)};
const uint8_t kBitD[kServoCount] PROGMEM = {bitD(0), bitD(1), bitD(2), bitD(3), bitD(4), bitD(5)};

// Written by the main loop with interrupts off, read by the frame-start interrupt.
volatile uint16_t pendingWidth[kServoCount];
volatile uint8_t pendingActive; // bit j: joint j has been set
volatile uint16_t frames;
volatile uint32_t frameMs; // the time at the start of this frame: the robot's clock (servoMillis)

// Interrupt-only state.
uint16_t width[kServoCount];
uint8_t activeLeft; // the active bits of the channels not yet prepared, next one in bit 0
uint8_t slot;
uint16_t edge;        // compare value of the next edge
uint8_t nextB, nextD; // port bits to raise at the next edge

// The port bits for the rise at slot s (none past the last channel or for a silent one).
// Inlined, so that the interrupts call nothing and save only the registers they use.
inline __attribute__((always_inline)) void prepare(uint8_t s)
{
    const uint8_t left = activeLeft;
    if (s < kServoCount && (left & 1)) {
        nextB = pgm_read_byte(&kBitB[s]);
        nextD = pgm_read_byte(&kBitD[s]);
    } else {
        nextB = 0;
        nextD = 0;
    }
    activeLeft = static_cast<uint8_t>(left >> 1);
}

} // namespace

__attribute__((noinline)) void servosBegin()
{
    PORTB &= static_cast<uint8_t>(~kMaskB);
    PORTD &= static_cast<uint8_t>(~kMaskD);
    DDRB |= kMaskB; // driven low rather than floating, so a powered servo sees no noise
    DDRD |= kMaskD;
    for (uint8_t j = 0; j < kServoCount; ++j)
        pendingWidth[j] = servoTicks(900);
    pendingActive = 0;
    activeLeft = 0;
    TIMSK1 = 0;
    TCCR1B = 0;                     // stop while configuring (the core set up 8-bit PWM)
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
    const uint16_t n = frames;
    SREG = sreg;
    return n;
}

// The frame's start plus the ticks since (2000 a millisecond). With interrupts off, a frame
// may have begun whose interrupt has not run yet: its flag is up and the counter has wrapped.
uint32_t servoMillis()
{
    const uint8_t sreg = SREG;
    cli();
    uint32_t ms = frameMs;
    uint16_t t = TCNT1;
    if ((TIFR1 & _BV(OCF1A)) && t < kFrameTicks / 2)
        t = static_cast<uint16_t>(t + kFrameTicks); // below 60000: 16 bits
    SREG = sreg;
    // At most 29 subtractions: fewer bytes than a call of the division, and no registers to save.
    for (; t >= 2000; t = static_cast<uint16_t>(t - 2000))
        ++ms;
    return ms;
}

void servosHalt()
{
    const uint8_t sreg = SREG;
    cli();
    TIMSK1 = 0;
    TCCR1B = 0;
    PORTB &= static_cast<uint8_t>(~kMaskB);
    PORTD &= static_cast<uint8_t>(~kMaskD);
    SREG = sreg;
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
    activeLeft = pendingActive;
    frames = static_cast<uint16_t>(frames + 1);
    frameMs = frameMs + 20;
    slot = 0;
    prepare(0);
    edge = kLeadTicks;
    OCR1B = kLeadTicks;
}

// One edge: the previous channel falls and the next rises, in the same port writes.
ISR(TIMER1_COMPB_vect)
{
    PORTB = static_cast<uint8_t>((PORTB & ~kMaskB) | nextB);
    PORTD = static_cast<uint8_t>((PORTD & ~kMaskD) | nextD);
    const uint8_t s = slot;
    if (s < kServoCount) {
        edge = static_cast<uint16_t>(edge + width[s]);
        OCR1B = edge;
        slot = static_cast<uint8_t>(s + 1);
        prepare(static_cast<uint8_t>(s + 1));
    } else {
        OCR1B = kIdle; // all low until the next frame
    }
}

} // namespace uno
