// twi_mend.cpp - TWINT and the SLA+W status codes as the datasheet has them (see twi_mend.h).
#include "twi_mend.h"

namespace avrsim {

namespace {
constexpr uint8_t kTwint = 1 << 7, kTwen = 1 << 2;
// Master transmitter status codes (TWSR & 0xF8), from the datasheet's TWI chapter.
constexpr uint8_t kSlaWAck = 0x18, kSlaWNack = 0x20, kDataAck = 0x28, kDataNack = 0x30;
} // namespace

bool TwiMend::attach(avr_t *avr)
{
    twi_ = reinterpret_cast<avr_twi_t *>(findModule(avr, "twi"));
    if (!twi_)
        return false;
    hook_.before = &TwiMend::beforeTwcr;
    hook_.after = &TwiMend::afterTwcr;
    hook_.owner = this;
    hook_.install(avr, reg::TWCR);
    return true;
}

void TwiMend::beforeTwcr(void *owner, avr_t *, uint16_t, uint8_t)
{
    TwiMend *self = static_cast<TwiMend *>(owner);
    // simavr's state: START sent, no address yet. This write then sends the SLA+R/W in TWDR.
    const uint8_t state = self->twi_->state;
    self->addressing_ = (state & TWI_COND_START) && !(state & (TWI_COND_ADDR | TWI_COND_SLAVE));
}

void TwiMend::afterTwcr(void *owner, avr_t *avr, uint16_t addr, uint8_t value)
{
    TwiMend *self = static_cast<TwiMend *>(owner);
    avr_twi_t *twi = self->twi_;
    if (self->addressing_ && (twi->state & TWI_COND_ADDR) && !(twi->peer_addr & 1)) {
        // The SLA+W just went out: its status is still queued in simavr's timer.
        if (twi->next_twstate == kDataAck || twi->next_twstate == kDataNack) {
            twi->next_twstate = twi->next_twstate == kDataAck ? kSlaWAck : kSlaWNack;
            ++self->addressCodesMended_;
        }
    }
    if ((value & kTwint) && (value & kTwen) && (avr->data[addr] & kTwint)) {
        avr->data[addr] = static_cast<uint8_t>(avr->data[addr] & ~kTwint);
        ++self->flagsCleared_;
    }
}

} // namespace avrsim
