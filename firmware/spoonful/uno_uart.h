// uno_uart.h - the HC-06 link on USART0 (D0/D1), interrupt driven, never blocking.
//
// Our own driver instead of the core's Serial, so that the receive interrupt can take the
// protocol's real-time bytes out of the stream as they arrive (hal.h), and so that
// HardwareSerial's code and buffers are not linked at all.
// - Reception: real-time bytes go to an 8-byte queue, all others to a 64-byte ring.
//   A STOP that finds the queue full is still remembered and delivered after the queued bytes;
//   real-time bytes after it are dropped until then, so nothing can overtake it.
//   Data overruns (DOR), a full ring and a full queue count as overruns. A loss of ordinary
//   bytes is also marked in the ring where it happened (a real-time code, which no ordinary
//   byte can be, stands for it), so uartRead() reports it in its place in the stream; so is the
//   place where a RESET arrived.
// - Transmission: a 128-byte ring drained by the data-register-empty interrupt.
#ifndef SPOONFUL_UNO_UART_H
#define SPOONFUL_UNO_UART_H

#include <stdint.h>

namespace uno {

// Baud register for double speed (U2X0 = 1): baud = F_CPU / (8 * (UBRR + 1)), rounded.
constexpr uint16_t uartUbrr(uint32_t baud)
{
    return static_cast<uint16_t>((F_CPU + 4 * baud) / (8 * baud) - 1);
}
constexpr uint32_t uartActualBaud(uint32_t baud) { return F_CPU / (8UL * (uartUbrr(baud) + 1UL)); }
// Rate error in tenths of a percent, without sign.
constexpr uint32_t uartErrorPermille(uint32_t baud)
{
    return uartActualBaud(baud) > baud ? (uartActualBaud(baud) - baud) * 1000 / baud
                                       : (baud - uartActualBaud(baud)) * 1000 / baud;
}
// An 8N1 receiver in double-speed mode tolerates about +/-4.5% in total (ATmega328P datasheet,
// asynchronous operating range), shared with the other end's error: we allow 2.5% for ours.
// 9600 gives 0.2%, 115200 gives 2.1% (the same as the Arduino core), 230400 is refused.
constexpr bool uartBaudOk(uint32_t baud)
{
    return baud >= 2400 && baud <= 250000 && uartUbrr(baud) <= 4095 && uartErrorPermille(baud) <= 25;
}

void uartBegin(uint16_t ubrr);
int16_t uartRead();           // next ordinary byte, -1, or spoonful::Hal::kLostBytes
uint8_t uartRealtime();       // next real-time byte, or 0
uint16_t uartTxFree();
void uartWrite(const uint8_t *data, uint8_t length); // drops what does not fit
uint16_t uartOverruns();

} // namespace uno

#endif
