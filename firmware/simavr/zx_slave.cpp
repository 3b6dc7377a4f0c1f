// zx_slave.cpp - the ZX sensor's register file on simavr's TWI messages (see zx_slave.h).
//
// simavr's master side sends this slave a message for each bus event and expects the reply at
// once, inside the same call: START carrying the address byte (answer ACK to take part), WRITE
// with a data byte (answer ACK), READ (answer READ with the data byte), STOP. A slave that does
// not answer is NACKed, which is how an unplugged sensor looks to the firmware.
#include "zx_slave.h"

namespace avrsim {

namespace {
const char *kIrqNames[2] = {"8<zx.in", "32>zx.out"};
} // namespace

bool ZxSlave::attach(avr_t *avr)
{
    avr_ = avr;
    avr_irq_t *twiIn = avr_io_getirq(avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_INPUT);
    avr_irq_t *twiOut = avr_io_getirq(avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_OUTPUT);
    if (!twiIn || !twiOut)
        return false;
    irq_ = avr_alloc_irq(&avr->irq_pool, 0, 2, kIrqNames);
    avr_irq_register_notify(irq_ + 1, &ZxSlave::onMessage, this);
    avr_connect_irq(irq_ + 0, twiIn);
    avr_connect_irq(twiOut, irq_ + 1);
    return true;
}

void ZxSlave::setPlugged(bool plugged)
{
    model_.setPlugged(plugged);
    if (!plugged)
        selected_ = false;
}

void ZxSlave::tick(uint64_t now) { model_.tick(now / kCyclesPerMs); }

void ZxSlave::onMessage(avr_irq_t *, uint32_t value, void *param)
{
    avr_twi_msg_irq_t m;
    m.u.v = value;
    static_cast<ZxSlave *>(param)->message(m.u.twi.msg, m.u.twi.addr, m.u.twi.data);
}

void ZxSlave::reply(uint8_t msg, uint8_t data)
{
    avr_raise_irq(irq_ + 0, avr_twi_irq_msg(msg, selectedAddr_, data));
}

void ZxSlave::message(uint8_t msg, uint8_t addr, uint8_t data)
{
    if (msg & TWI_COND_STOP)
        selected_ = false;
    if (msg & TWI_COND_START) {
        // The address phase (simavr sends START with SLA+R/W); a repeated start re-addresses.
        selected_ = false;
        if ((addr >> 1) != kAddress)
            return;
        ++transactions_;
        if (!model_.plugged())
            return; // no ACK: the master sees a missing device
        selected_ = true;
        selectedAddr_ = addr;
        written_ = 0;
        reply(TWI_COND_ACK, 1);
        return;
    }
    if (!selected_)
        return;
    if (msg & TWI_COND_WRITE) {
        reply(TWI_COND_ACK, 1);
        if (written_++ == 0)
            pointer_ = data;
        else
            model_.write(pointer_++, data);
    } else if (msg & TWI_COND_READ) {
        reply(TWI_COND_READ, model_.read(pointer_++));
    }
}

} // namespace avrsim
