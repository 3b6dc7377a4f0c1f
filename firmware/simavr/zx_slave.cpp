// zx_slave.cpp - the ZX sensor's register file on simavr's TWI messages (see zx_slave.h).
//
// simavr's master side sends this slave a message for each bus event and expects the reply at
// once, inside the same call: START carrying the address byte (answer ACK to take part), WRITE
// with a data byte (answer ACK), READ (answer READ with the data byte), STOP. A slave that does
// not answer is NACKed, which is how an unplugged sensor looks to the firmware.
#include "zx_slave.h"

namespace avrsim {

namespace {

constexpr uint8_t kRegStatus = 0x00, kRegDre = 0x01, kRegDrcfg = 0x02, kRegGesture = 0x04;
constexpr uint8_t kRegXpos = 0x08, kRegZpos = 0x0A, kRegRegver = 0xFE, kRegModel = 0xFF;
constexpr uint8_t kDav = 1 << 0, kOvf = 1 << 1, kSwp = 1 << 2, kHover = 1 << 3, kHvg = 1 << 4;
constexpr uint8_t kDataBits = kDav | kOvf | kSwp | kHover | kHvg;
constexpr uint64_t kSampleCycles = 20 * kCyclesPerMs;
constexpr int kMaxCoordinate = 240;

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
    powerOn();
    return true;
}

void ZxSlave::powerOn()
{
    status_ = 0;
    gesture_ = 0;
    zpos_ = 0;
    xpos_ = 120;
    dre_ = 0x3F;
    drcfg_ = 0x81;
    selected_ = false;
    lastSample_ = avr_ ? avr_->cycle : 0;
}

void ZxSlave::setPlugged(bool plugged)
{
    if (plugged && !plugged_)
        powerOn();
    plugged_ = plugged;
    if (!plugged)
        selected_ = false;
}

void ZxSlave::setDistance(int z) { z_ = (z < 0 || z > kMaxCoordinate) ? -1 : z; }

void ZxSlave::swipe(uint8_t code)
{
    if (!plugged_)
        return;
    gesture_ = code;
    status_ |= kSwp;
}

void ZxSlave::hover()
{
    if (plugged_)
        status_ |= kHover;
}

void ZxSlave::tick(uint64_t now)
{
    if (!plugged_ || now - lastSample_ < kSampleCycles)
        return;
    lastSample_ = now;
    if (z_ < 0)
        return;
    if (status_ & kDav)
        status_ |= kOvf; // the previous sample was never read
    status_ |= kDav;
    zpos_ = static_cast<uint8_t>(z_);
    xpos_ = 120;
}

uint8_t ZxSlave::readRegister(uint8_t reg)
{
    switch (reg) {
    case kRegStatus: {
        const uint8_t v = status_;
        status_ = static_cast<uint8_t>(status_ & ~kDataBits);
        return v;
    }
    case kRegDre: return dre_;
    case kRegDrcfg: return drcfg_;
    case kRegGesture: return gesture_;
    case kRegXpos: return xpos_;
    case kRegZpos: return zpos_;
    case kRegRegver: return 0x01;
    case kRegModel: return 0x01;
    default: return 0;
    }
}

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
        if (!plugged_)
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
        if (written_++ == 0) {
            pointer_ = data;
        } else {
            if (pointer_ == kRegDre)
                dre_ = data;
            else if (pointer_ == kRegDrcfg)
                drcfg_ = data;
            ++pointer_; // read-only registers take the write and ignore it
        }
    } else if (msg & TWI_COND_READ) {
        reply(TWI_COND_READ, readRegister(pointer_++));
    }
}

} // namespace avrsim
