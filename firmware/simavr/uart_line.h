// uart_line.h - the serial line between the HC-06 and the simulated chip's USART0.
//
// simavr's own UART model is not the chip's in three ways that matter here (toolchain notes):
// it counts a parity bit on every 8N1 frame, it buffers 64 received bytes where the chip holds
// two plus its shift register, and it hands out each sent byte when the firmware writes it
// rather than when its stop bit has gone out. This class plays the line instead:
// - Host to chip: bytes wait in a queue and go onto the wire back to back at the HC-06's baud
//   (the standard rate nearest the chip's), one frame each. A frame is complete when its stop
//   bit is sampled, half a bit before its end; it then enters the chip's 2-byte receive FIFO
//   (simavr's buffer, never filled past two), or the shift register when the FIFO is full. A
//   start bit that finds a byte still waiting in the shift register loses that byte (a data
//   overrun, as the datasheet has it), and the next byte to enter the FIFO carries DOR. The
//   byte moves from the shift register into the FIFO as soon as the firmware reads UDR0.
//   Frames that end while the receiver is off (RXEN0 clear, during a reset) are lost.
// - Chip to host: a byte is delivered one frame after the transmitter takes it.
// - The frame time (start + data + parity + stop bits) is set from UBRR0/U2X0/UCSR0C each time
//   the firmware writes them, and written into simavr's cycles_per_byte, which paces UDRE.
#ifndef SPOONFUL_AVRSIM_UART_LINE_H
#define SPOONFUL_AVRSIM_UART_LINE_H

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <utility>

#include "simavr_api.h"

namespace avrsim {

class UartLine {
public:
    bool attach(avr_t *avr); // false if the chip has no USART0
    void onReset();          // the chip reset: receiver off, FIFO empty, shift register free

    // Bytes from the host, onto the wire after those already queued.
    void send(const uint8_t *data, size_t length);
    size_t queued() const { return pending_.size() + (receiving_ ? 1 : 0); }
    // Appends the bytes whose stop bit has reached the host by cycle now.
    void takeSent(uint64_t now, std::string &out);

    // Called after every instruction: cheap unless the firmware read UDR0 or a line event is due.
    void poll(uint64_t now)
    {
        if (now >= next_ || uart_->input.read != seenRead_)
            service(now);
    }

    // A byte's stop bit was sampled by the receiver (whether or not the chip could keep it).
    std::function<void(uint8_t byte, uint64_t cycle)> onReceived;

    uint64_t framesReceived() const { return received_; }
    uint64_t overruns() const { return overruns_; }     // bytes lost to a full receive buffer
    uint64_t lostReceiverOff() const { return lostOff_; }
    uint64_t bytesSent() const { return sent_; }
    double chipBaud() const { return kCpuHz / chipBitCycles_; }
    double hostBaud() const { return kCpuHz / hostBitCycles_; }
    unsigned frameBits() const { return bits_; }

private:
    static void onOutput(avr_irq_t *irq, uint32_t value, void *param);
    static void onConfig(void *owner, avr_t *avr, uint16_t addr, uint8_t value);
    void configure();
    void service(uint64_t now);
    void lineEvent();
    void frameComplete(uint8_t byte, uint64_t cycle);
    unsigned fifoCount() const;
    void pushFifo(uint8_t byte, bool dor);
    void showDor();

    avr_t *avr_ = nullptr;
    avr_uart_t *uart_ = nullptr;
    WriteHook hooks_[4];

    unsigned bits_ = 10;
    double chipBitCycles_ = 16000000.0 / 9615.0;
    double hostBitCycles_ = 16000000.0 / 9600.0;

    // Host to chip.
    std::deque<uint8_t> pending_;
    bool receiving_ = false;
    uint8_t frameByte_ = 0;
    double frameStart_ = 0;
    double lineFree_ = 0;            // when the wire is idle again after the last frame
    uint64_t next_ = UINT64_MAX;     // cycle of the next start bit or stop-bit sample
    bool shiftFull_ = false;
    uint8_t shiftByte_ = 0;
    bool shiftDor_ = false;
    bool lossPending_ = false;       // the next byte into the FIFO carries DOR
    std::deque<bool> fifoDor_;       // DOR of each byte in simavr's FIFO, oldest first
    uint16_t seenRead_ = 0;
    uint64_t received_ = 0, overruns_ = 0, lostOff_ = 0;

    // Chip to host.
    std::deque<std::pair<uint64_t, uint8_t>> outgoing_;
    uint64_t txFree_ = 0;
    uint64_t sent_ = 0;
};

} // namespace avrsim

#endif
