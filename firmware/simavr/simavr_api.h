// simavr_api.h - simavr 1.6's C headers, once, for the C++ harness.
//
// The headers carry their own extern "C" blocks, but not all of them, and some need sim_avr.h
// first; including them here in one order keeps every harness file the same.
#ifndef SPOONFUL_AVRSIM_SIMAVR_API_H
#define SPOONFUL_AVRSIM_SIMAVR_API_H

extern "C" {
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_io.h>
#include <sim_irq.h>
#include <sim_cycle_timers.h>
#include <sim_regbit.h>
#include <avr_ioport.h>
#include <avr_uart.h>
#include <avr_twi.h>
#include <avr_extint.h>
#include <avr_eeprom.h>
#include <avr_watchdog.h>
}

#include <cstdint>
#include <cstring>

namespace avrsim {

constexpr uint32_t kCpuHz = 16000000; // the Uno's crystal
constexpr uint64_t kCyclesPerMs = kCpuHz / 1000;

// ATmega328P data-space addresses of the registers the harness touches.
constexpr uint16_t kRamStart = 0x100, kRamEnd = 0x8FF; // 2 KB of SRAM
constexpr uint8_t kPaint = 0xA5; // the free stack's paint (uno_chip.h)

namespace reg {
constexpr uint16_t SPL = 0x5D, SPH = 0x5E;
constexpr uint16_t MCUSR = 0x54;
constexpr uint16_t EECR = 0x3F;
constexpr uint16_t TWSR = 0xB9, TWCR = 0xBC;
constexpr uint16_t UCSR0A = 0xC0, UCSR0B = 0xC1, UCSR0C = 0xC2, UBRR0L = 0xC4, UBRR0H = 0xC5;
} // namespace reg

// MCUSR bits.
constexpr uint8_t kPorf = 1 << 0, kExtrf = 1 << 1, kWdrf = 1 << 3;

inline double cyclesToMs(uint64_t cycles) { return static_cast<double>(cycles) / kCyclesPerMs; }
inline double cyclesToSeconds(uint64_t cycles) { return static_cast<double>(cycles) / kCpuHz; }

// Finds one of the chip's peripheral modules by its simavr kind ("uart", "watchdog", ...).
inline avr_io_t *findModule(avr_t *avr, const char *kind, char uartName = 0)
{
    for (avr_io_t *io = avr->io_port; io; io = io->next) {
        if (std::strcmp(io->kind, kind) != 0)
            continue;
        if (uartName && reinterpret_cast<avr_uart_t *>(io)->name != uartName)
            continue;
        return io;
    }
    return nullptr;
}

// Puts a write hook in front of whatever simavr has on an I/O register (or plain storage when
// nothing has): simavr allows one handler per address, so hooks chain by hand.
struct WriteHook {
    avr_io_write_t previous = nullptr;
    void *previousParam = nullptr;
    void (*after)(void *owner, avr_t *avr, uint16_t addr, uint8_t value) = nullptr;
    void (*before)(void *owner, avr_t *avr, uint16_t addr, uint8_t value) = nullptr; // optional
    void *owner = nullptr;
    uint8_t old = 0; // the register's value before this write, for after()

    static void dispatch(avr_t *avr, avr_io_addr_t addr, uint8_t value, void *param)
    {
        WriteHook *h = static_cast<WriteHook *>(param);
        h->old = avr->data[addr];
        if (h->before)
            h->before(h->owner, avr, addr, value);
        if (h->previous)
            h->previous(avr, addr, value, h->previousParam);
        else
            avr->data[addr] = value;
        h->after(h->owner, avr, addr, value);
    }
    void install(avr_t *avr, uint16_t addr)
    {
        auto &slot = avr->io[AVR_DATA_TO_IO(addr)].w;
        previous = slot.c;
        previousParam = slot.param;
        slot.c = &WriteHook::dispatch;
        slot.param = this;
    }
};

} // namespace avrsim

#endif
