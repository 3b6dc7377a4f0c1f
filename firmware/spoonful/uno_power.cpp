// uno_power.cpp - soft start on D12 by Timer2 (see uno_power.h).
//
// Timer2 runs in CTC mode with TOP = OCR2A = 249 at clk/32: 2 us ticks, 500 us periods.
// Compare A (period start) raises D12 and loads the high time into OCR2B; compare B lowers
// D12. OCR2B is only changed at the period start, so a new level never cuts a period short.
// Both interrupts are a few instructions (sbi/cbi); D12 shares PORTB with three servo pins,
// and sbi/cbi are single instructions, so neither side can undo the other's bits.
// Late interrupts (another interrupt running, up to about 10 us) must not swap the edges:
// compare B lowers D12 only while TCNT2 is still past its match (else the counter has wrapped
// and compare A has begun the next high phase), and compare A lowers it at once if its match
// is already past. The high time also stays 4-5 ticks away from both ends of the period.
#include "src/codegen.h" // first: see src/codegen.h
#include "uno_power.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "uno_pins.h"

namespace uno {
namespace {

constexpr uint8_t kBit = portBit(kSoftStartPin);
volatile uint8_t highTicks; // read by compare A at each period start; set before it is enabled
uint8_t level;                              // main loop only

void stopTimer()
{
    TIMSK2 = 0;
    TCCR2B = 0;
    TIFR2 = _BV(OCF2A) | _BV(OCF2B) | _BV(TOV2);
}

} // namespace

void powerBegin()
{
    stopTimer();
    TCCR2A = 0; // no PWM on OC2A/OC2B (D11/D3, two servo pins), whatever ran before set
    PORTB &= static_cast<uint8_t>(~kBit);
    DDRB |= kBit;
    level = 0;
}

void powerSet(uint8_t newLevel)
{
    if (newLevel == level)
        return;
    // The high time is worked out before interrupts go off, and the barrier keeps avr-gcc from
    // moving it after cli() (see servoSet): inside, the division it once was held back the
    // first servo edge of every frame of the ramp by up to 15 us, a twitch of 1.5 degrees.
    uint8_t high = powerHighTicks(newLevel);
    __asm__ __volatile__("" : "+r"(high));
    const uint8_t sreg = SREG;
    cli();
    if (newLevel == 0 || newLevel == 255) {
        stopTimer();
        if (newLevel)
            PORTB |= kBit;
        else
            PORTB &= static_cast<uint8_t>(~kBit);
    } else {
        highTicks = high;
        if (level == 0 || level == 255) {
            // Start a fresh period now, in its high phase.
            OCR2A = kPowerPeriodTicks - 1;
            OCR2B = high;
            TCNT2 = 0;
            TCCR2A = _BV(WGM21); // mode 2: CTC, TOP = OCR2A
            TIFR2 = _BV(OCF2A) | _BV(OCF2B) | _BV(TOV2);
            TIMSK2 = _BV(OCIE2A) | _BV(OCIE2B);
            PORTB |= kBit;
            TCCR2B = _BV(CS21) | _BV(CS20); // clk/32
        }
    }
    level = newLevel;
    SREG = sreg;
}

uint8_t powerLevel() { return level; }

ISR(TIMER2_COMPA_vect)
{
    PORTB |= kBit;
    const uint8_t high = highTicks;
    OCR2B = high;
    if (TCNT2 >= high) // this interrupt came so late that the match is past: end the high now
        PORTB &= static_cast<uint8_t>(~kBit);
}

ISR(TIMER2_COMPB_vect)
{
    if (TCNT2 >= OCR2B) // else the counter has wrapped: the next period's high phase has begun
        PORTB &= static_cast<uint8_t>(~kBit);
}

} // namespace uno
