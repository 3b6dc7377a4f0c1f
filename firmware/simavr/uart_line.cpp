// uart_line.cpp - the serial line model (see uart_line.h).
#include "uart_line.h"

#include <cmath>

namespace avrsim {

namespace {

constexpr unsigned kFifoSlots = uart_fifo_fifo_size; // simavr's buffer: 64, we use two
constexpr unsigned kChipFifo = 2;                    // the ATmega328P's receive buffer
constexpr uint8_t kRxen = 1 << 4;                    // UCSR0B
constexpr uint8_t kDor = 1 << 3;                     // UCSR0A

// The rate an HC-06 can be set to that is nearest the chip's (AT+BAUD1..AT+BAUDC and 250k).
double nearestStandardBaud(double baud)
{
    static const double kRates[] = {1200, 2400, 4800, 9600, 19200, 38400, 57600, 115200, 230400, 250000};
    double best = kRates[0];
    for (double r : kRates)
        if (std::fabs(r - baud) < std::fabs(best - baud))
            best = r;
    return best;
}

uint64_t ceilCycle(double t) { return static_cast<uint64_t>(std::ceil(t)); }

} // namespace

bool UartLine::attach(avr_t *avr)
{
    avr_ = avr;
    uart_ = reinterpret_cast<avr_uart_t *>(findModule(avr, "uart", '0'));
    if (!uart_)
        return false;
    // No console echo of the output and no usleep() when the firmware polls UCSR0A: the harness
    // owns both the bytes and the pacing.
    uint32_t flags = 0;
    avr_ioctl(avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                            &UartLine::onOutput, this);
    const uint16_t regs[] = {reg::UCSR0A, reg::UCSR0C, reg::UBRR0L, reg::UBRR0H};
    for (int i = 0; i < 4; ++i) {
        hooks_[i].after = &UartLine::onConfig;
        hooks_[i].owner = this;
        hooks_[i].install(avr, regs[i]);
    }
    seenRead_ = uart_->input.read;
    configure();
    return true;
}

void UartLine::onReset()
{
    // simavr emptied its FIFO and cleared the registers; the shift register's byte is gone too.
    shiftFull_ = false;
    lossPending_ = false;
    fifoDor_.clear();
    seenRead_ = uart_->input.read;
    configure();
}

void UartLine::onConfig(void *owner, avr_t *, uint16_t, uint8_t)
{
    static_cast<UartLine *>(owner)->configure();
}

void UartLine::configure()
{
    const uint8_t *d = avr_->data;
    const unsigned ubrr = d[reg::UBRR0L] | ((d[reg::UBRR0H] & 0x0F) << 8);
    const bool u2x = d[reg::UCSR0A] & 0x02;
    static const unsigned kDataBits[8] = {5, 6, 7, 8, 8, 8, 8, 9};
    const unsigned dataBits = kDataBits[((d[reg::UCSR0C] >> 1) & 3) | ((d[reg::UCSR0B] & 0x04) ? 4 : 0)];
    const unsigned parity = (d[reg::UCSR0C] >> 4) & 3 ? 1 : 0;
    const unsigned stopBits = (d[reg::UCSR0C] & 0x08) ? 2 : 1;
    bits_ = 1 + dataBits + parity + stopBits;
    chipBitCycles_ = static_cast<double>((ubrr + 1) * (u2x ? 8 : 16));
    hostBitCycles_ = kCpuHz / nearestStandardBaud(kCpuHz / chipBitCycles_);
    // simavr's transmitter pacing (UDRE every cycles_per_byte), mended to the real frame.
    uart_->cycles_per_byte = static_cast<avr_cycle_count_t>(bits_ * chipBitCycles_);
}

void UartLine::send(const uint8_t *data, size_t length)
{
    for (size_t i = 0; i < length; ++i)
        pending_.push_back(data[i]);
    if (!receiving_ && next_ == UINT64_MAX && !pending_.empty()) {
        frameStart_ = std::max(lineFree_, static_cast<double>(avr_->cycle));
        next_ = ceilCycle(frameStart_);
    }
}

unsigned UartLine::fifoCount() const
{
    return (uart_->input.write + kFifoSlots - uart_->input.read) & (kFifoSlots - 1);
}

void UartLine::pushFifo(uint8_t byte, bool dor)
{
    uart_->input.buffer[uart_->input.write] = byte;
    uart_->input.write = (uart_->input.write + 1) & (kFifoSlots - 1);
    fifoDor_.push_back(dor);
    // simavr throttles reads faster than cycles_per_byte since rxc_raise_time: start afresh.
    uart_->rx_cnt = 0;
    uart_->rxc_raise_time = avr_->cycle;
    avr_raise_interrupt(avr_, &uart_->rxc);
    showDor();
}

void UartLine::showDor()
{
    uint8_t &a = avr_->data[reg::UCSR0A];
    if (!fifoDor_.empty() && fifoDor_.front())
        a = static_cast<uint8_t>(a | kDor);
    else
        a = static_cast<uint8_t>(a & ~kDor);
}

void UartLine::service(uint64_t now)
{
    const uint16_t read = uart_->input.read;
    if (read != seenRead_) {
        // The firmware read UDR0 (or simavr flushed the buffer when RXEN0 went off).
        seenRead_ = read;
        while (fifoDor_.size() > fifoCount())
            fifoDor_.pop_front();
        if (shiftFull_ && fifoCount() < kChipFifo) {
            shiftFull_ = false;
            pushFifo(shiftByte_, shiftDor_);
        }
        showDor();
        if (fifoCount() && !avr_regbit_get(avr_, uart_->rxc.raised))
            avr_raise_interrupt(avr_, &uart_->rxc);
    }
    while (now >= next_)
        lineEvent();
}

void UartLine::lineEvent()
{
    if (!receiving_) {
        // A start bit. A byte still in the shift register is overwritten by this frame.
        if (pending_.empty()) {
            next_ = UINT64_MAX;
            return;
        }
        if (shiftFull_) {
            shiftFull_ = false;
            ++overruns_;
            lossPending_ = true;
        }
        frameByte_ = pending_.front();
        pending_.pop_front();
        receiving_ = true;
        next_ = ceilCycle(frameStart_ + (bits_ - 0.5) * hostBitCycles_);
        return;
    }
    // The stop bit is sampled: the frame is complete.
    receiving_ = false;
    const uint64_t at = next_;
    lineFree_ = frameStart_ + bits_ * hostBitCycles_;
    if (pending_.empty()) {
        next_ = UINT64_MAX;
    } else {
        frameStart_ = lineFree_;
        next_ = ceilCycle(frameStart_);
    }
    frameComplete(frameByte_, at);
}

void UartLine::frameComplete(uint8_t byte, uint64_t cycle)
{
    ++received_;
    if (onReceived)
        onReceived(byte, cycle);
    if (!(avr_->data[reg::UCSR0B] & kRxen)) {
        ++lostOff_;
        return;
    }
    if (fifoCount() < kChipFifo) {
        pushFifo(byte, lossPending_);
    } else {
        shiftFull_ = true;
        shiftByte_ = byte;
        shiftDor_ = lossPending_;
    }
    lossPending_ = false;
}

void UartLine::onOutput(avr_irq_t *, uint32_t value, void *param)
{
    UartLine *self = static_cast<UartLine *>(param);
    // The transmitter starts the frame now, or when the previous one has gone out.
    const uint64_t frame = static_cast<uint64_t>(self->bits_ * self->chipBitCycles_);
    const uint64_t start = std::max<uint64_t>(self->avr_->cycle, self->txFree_);
    self->txFree_ = start + frame;
    self->outgoing_.emplace_back(self->txFree_, static_cast<uint8_t>(value));
}

void UartLine::takeSent(uint64_t now, std::string &out)
{
    while (!outgoing_.empty() && outgoing_.front().first <= now) {
        out += static_cast<char>(outgoing_.front().second);
        outgoing_.pop_front();
        ++sent_;
    }
}

} // namespace avrsim
