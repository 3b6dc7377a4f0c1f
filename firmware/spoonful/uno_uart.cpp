// uno_uart.cpp - USART0 driver: split reception (real-time queue + ring), ring transmission.
//
// Ring indices are free-running 8-bit counters; the slot is the counter masked by the ring
// size (a power of two dividing 256), so head - tail is the fill level and a ring holds its
// full size. Each index has one writer (the interrupt or the main loop) and is a single byte,
// so reads are atomic without turning interrupts off.
#include "src/codegen.h" // first: see src/codegen.h
#include "uno_uart.h"

#include <avr/interrupt.h>
#include <avr/io.h>

#include "src/hal.h"
#include "src/protocol.h"

namespace uno {
namespace {

constexpr uint8_t kRxSize = 64;
constexpr uint8_t kTxSize = 128;
constexpr uint8_t kRtSize = 8;
static_assert((kRxSize & (kRxSize - 1)) == 0 && (kTxSize & (kTxSize - 1)) == 0
                  && (kRtSize & (kRtSize - 1)) == 0,
              "ring sizes must be powers of two");

volatile uint8_t rxRing[kRxSize];
volatile uint8_t rxHead, rxTail;   // head: the interrupt, tail: the main loop
volatile uint8_t rtQueue[kRtSize];
volatile uint8_t rtHead, rtTail;
volatile uint8_t txRing[kTxSize];
volatile uint8_t txHead, txTail;   // head: the main loop, tail: the interrupt
volatile uint16_t overruns;        // written by the interrupt only
// Two flags in bits of GPIOR0, a general-purpose I/O register whose bits the AVR sets, clears
// and tests with single instructions (sbi, cbi, sbis, sbic): shorter than bytes of RAM, and the
// main loop clearing one cannot undo the interrupt's change of the other. Nothing else uses it.
constexpr uint8_t kLossPending = _BV(0); // ordinary bytes were lost; the mark is not in the ring yet
constexpr uint8_t kStopHeld = _BV(1);    // a STOP found the queue full; delivered after it drains
volatile uint8_t &flags = GPIOR0;
inline bool flag(uint8_t f) { return (flags & f) != 0; }
inline void setFlag(uint8_t f) { flags |= f; }
inline void clearFlag(uint8_t f) { flags &= static_cast<uint8_t>(~f); }

// In-ring marks for "bytes were lost here" and "a RESET came here": real-time codes never
// enter the ring as data.
constexpr uint8_t kLostMark = spoonful::proto::kRtStop;
constexpr uint8_t kResetMark = spoonful::proto::kRtReset;

} // namespace

void uartBegin(uint16_t ubrr)
{
    UCSR0B = 0;
    UCSR0A = _BV(U2X0);
    UBRR0 = ubrr;
    UCSR0C = _BV(UCSZ01) | _BV(UCSZ00); // 8 data bits, no parity, 1 stop bit
    UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

ISR(USART_RX_vect)
{
    // The status belongs to the byte in UDR0 and must be read before it.
    const uint8_t status = UCSR0A;
    const uint8_t b = UDR0;
    uint8_t lost = 0;
    if (status & _BV(DOR0)) {
        // One or more bytes were lost before this one, and they may have been ordinary bytes
        // (a lost real-time byte cannot be told apart: treating it as ordinary only refuses one
        // more line).
        lost = 1;
        setFlag(kLossPending);
    }
    uint8_t head = rxHead;
    if (spoonful::proto::isRealtime(b)) {
        if (b == spoonful::proto::kRtReset && static_cast<uint8_t>(head - rxTail) < kRxSize) {
            // Its place in the stream, so that what came before it is dropped with it. With
            // no room, everything in the ring came before it: the drain takes it all.
            rxRing[head & (kRxSize - 1)] = kResetMark;
            rxHead = static_cast<uint8_t>(head + 1);
        }
        const uint8_t rt = rtHead;
        if (flag(kStopHeld)) {
            ++lost; // nothing may overtake the held STOP
        } else if (static_cast<uint8_t>(rt - rtTail) < kRtSize) {
            rtQueue[rt & (kRtSize - 1)] = b;
            rtHead = static_cast<uint8_t>(rt + 1);
        } else if (b == spoonful::proto::kRtStop) {
            setFlag(kStopHeld); // kept, not lost
        } else {
            ++lost;
        }
    } else {
        // The loss is marked in the ring ahead of the next ordinary byte that fits.
        const bool markFirst = flag(kLossPending);
        if (static_cast<uint8_t>(head - rxTail + markFirst) < kRxSize) { // room for both
            if (markFirst) {
                rxRing[head & (kRxSize - 1)] = kLostMark;
                head = static_cast<uint8_t>(head + 1);
            }
            rxRing[head & (kRxSize - 1)] = b;
            rxHead = static_cast<uint8_t>(head + 1);
            clearFlag(kLossPending);
        } else {
            ++lost;
            setFlag(kLossPending);
        }
    }
    overruns = static_cast<uint16_t>(overruns + lost);
}

ISR(USART_UDRE_vect)
{
    const uint8_t tail = txTail;
    if (tail != txHead) {
        UDR0 = txRing[tail & (kTxSize - 1)];
        txTail = static_cast<uint8_t>(tail + 1);
    } else {
        UCSR0B &= static_cast<uint8_t>(~_BV(UDRIE0)); // nothing left: stop asking
    }
}

int16_t uartRead()
{
    const uint8_t tail = rxTail;
    if (tail == rxHead) {
        // Bytes lost with nothing after them yet (the end of a phrase, say): report the loss
        // now, before a pause could end the damaged line as if it were whole.
        const uint8_t sreg = SREG;
        cli();
        const bool pending = flag(kLossPending);
        clearFlag(kLossPending);
        SREG = sreg;
        return pending ? spoonful::Hal::kLostBytes : -1;
    }
    const uint8_t b = rxRing[tail & (kRxSize - 1)];
    rxTail = static_cast<uint8_t>(tail + 1);
    return b == kLostMark ? spoonful::Hal::kLostBytes : b == kResetMark ? spoonful::Hal::kResetHere : b;
}

uint8_t uartRealtime()
{
    const uint8_t tail = rtTail;
    if (tail != rtHead) {
        const uint8_t b = rtQueue[tail & (kRtSize - 1)];
        rtTail = static_cast<uint8_t>(tail + 1);
        return b;
    }
    if (flag(kStopHeld)) {
        // The queue is empty, so everything that arrived before the STOP has been delivered.
        clearFlag(kStopHeld);
        return spoonful::proto::kRtStop;
    }
    return 0;
}

uint16_t uartTxFree()
{
    // In 8 bits: the ring holds at most kTxSize (128) bytes.
    return static_cast<uint8_t>(kTxSize - static_cast<uint8_t>(txHead - txTail));
}

void uartWrite(const uint8_t *data, uint8_t length)
{
    if (!data || !length)
        return;
    uint8_t head = txHead;
    for (uint8_t i = 0; i < length; ++i) {
        if (static_cast<uint8_t>(head - txTail) >= kTxSize)
            break; // the caller was told the free space: the excess is dropped
        txRing[head & (kTxSize - 1)] = data[i];
        head = static_cast<uint8_t>(head + 1);
    }
    txHead = head; // publish after the bytes are in place (both volatile: order kept)
    const uint8_t sreg = SREG;
    cli(); // UCSR0B is also written by the UDRE interrupt
    UCSR0B |= _BV(UDRIE0);
    SREG = sreg;
}

uint16_t uartOverruns()
{
    const uint8_t sreg = SREG;
    cli();
    const uint16_t n = overruns;
    SREG = sreg;
    return n;
}

} // namespace uno
