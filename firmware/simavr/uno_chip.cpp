// uno_chip.cpp - the simulated Spoonful board (see uno_chip.h).
#include "uno_chip.h"

#include <cerrno>
#include <cstdarg>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <vector>

namespace avrsim {

namespace {

constexpr uint16_t kRamStart = 0x100, kRamEnd = 0x8FF; // ATmega328P: 2 KB of SRAM
constexpr uint8_t kPaint = 0xA5;
constexpr uint32_t kWdtVector = 6 * 4;           // WDT_vect, byte address (4-byte vectors)
constexpr uint64_t kEepromWriteCycles = 3400 * 16; // 3.4 ms (datasheet: 3.3 ms typical)
constexpr uint8_t kEempe = 1 << 2, kEepe = 1 << 1;
constexpr uint16_t kWdtcsr = 0x60;
constexpr uint8_t kWdce = 1 << 4, kWde = 1 << 3, kWdie = 1 << 6;
constexpr uint64_t kStopWindow = 1000 * kCyclesPerMs;
constexpr uint64_t kConfirmCycles = 50 * kCyclesPerMs; // a change is confirmed one frame later
constexpr uint64_t kWithholdLimit = 3000 * kCyclesPerMs;
constexpr uint8_t kRtStop = 0x18;

UnoChip *g_chip = nullptr; // the watchdog's ioctl has no user pointer: one chip per process

double seconds(uint64_t cycle) { return static_cast<double>(cycle) / kCpuHz; }

void simavrLog(avr_t *, const int level, const char *format, va_list ap)
{
    // Errors only: its traces (loading, "reset") and warnings are noise here, such as the
    // Arduino core's writes of OCR registers in timer mode 0 at start-up ("UNSUPPORTED").
    if (level > LOG_ERROR)
        return;
    std::fputs("avrsim: simavr: ", stderr);
    std::vfprintf(stderr, format, ap);
}

} // namespace

UnoChip::UnoChip() { g_chip = this; }

UnoChip::~UnoChip()
{
    if (avr_)
        avr_terminate(avr_);
    g_chip = nullptr;
}

void UnoChip::say(const char *format, ...)
{
    if (!note)
        return;
    char text[512];
    va_list ap;
    va_start(ap, format);
    std::vsnprintf(text, sizeof text, format, ap);
    va_end(ap);
    note(text);
}

void UnoChip::noSleep(avr_t *, avr_cycle_count_t)
{
    // simavr would usleep() for a sleeping core; pacing belongs to the harness.
}

bool UnoChip::load(const Options &options, std::string &error)
{
    options_ = options;
    avr_global_logger_set(&simavrLog);
    if (!readElfFacts(options.elf, facts_, error))
        return false;
    elf_firmware_t firmware;
    std::memset(&firmware, 0, sizeof firmware);
    if (elf_read_firmware(options.elf.c_str(), &firmware) != 0) {
        error = options.elf + ": simavr cannot load it";
        return false;
    }
    avr_ = avr_make_mcu_by_name("atmega328p");
    if (!avr_) {
        error = "this simavr has no atmega328p";
        return false;
    }
    avr_init(avr_);
    avr_->frequency = kCpuHz;
    avr_load_firmware(avr_, &firmware);
    // simavr copied the images into the chip; its symbol table it may keep for tracing.
    std::free(firmware.flash);
    std::free(firmware.eeprom);
    firmware.flash = firmware.eeprom = nullptr;
    avr_->frequency = kCpuHz; // the ELF carries no .mmcu section; the Uno's crystal it is
    avr_->sleep = &UnoChip::noSleep;
    run_ = avr_->run;

    if (!line_.attach(avr_) || !servos_.attach(avr_) || !zx_.attach(avr_) || !twi_.attach(avr_)) {
        error = "the simulated chip lacks USART0, a port or the TWI";
        return false;
    }
    line_.onReceived = [this](uint8_t b, uint64_t c) { onByte(b, c); };
    servos_.onPower = [this](ServoProbe::Power p, uint64_t c) {
        say("power %s t=%.6f", powerName(p), seconds(c));
    };
    servos_.onFirstPulses = [this](const int *tenths, uint64_t resetAt, uint64_t last) {
        char j[80];
        std::snprintf(j, sizeof j, "%d.%d,%d.%d,%d.%d,%d.%d,%d.%d,%d.%d", tenths[0] / 10, std::abs(tenths[0] % 10),
                      tenths[1] / 10, std::abs(tenths[1] % 10), tenths[2] / 10, std::abs(tenths[2] % 10),
                      tenths[3] / 10, std::abs(tenths[3] % 10), tenths[4] / 10, std::abs(tenths[4] % 10),
                      tenths[5] / 10, std::abs(tenths[5] % 10));
        say("first pulses after reset t=%.6f after=%.3fms power=%s j=%s", seconds(last),
            cyclesToMs(last - resetAt), powerName(servos_.power()), j);
    };

    watchdog_ = findModule(avr_, "watchdog");
    if (!watchdog_) {
        error = "the simulated chip has no watchdog";
        return false;
    }
    watchdogIoctlOriginal_ = watchdog_->ioctl;
    watchdog_->ioctl = &UnoChip::watchdogIoctl;

    avr_io_t *ee = findModule(avr_, "eeprom");
    avr_eeprom_desc_t desc{nullptr, 0, 0};
    desc.size = 1024;
    if (ee)
        avr_ioctl(avr_, AVR_IOCTL_EEPROM_GET, &desc); // simavr 1.6 answers -1 even when it worked
    if (!ee || !desc.ee) {
        error = "the simulated chip has no EEPROM";
        return false;
    }
    eeprom_ = desc.ee;
    eecrHook_.after = &UnoChip::onEecr;
    eecrHook_.owner = this;
    eecrHook_.install(avr_, reg::EECR);
    wdtcsrHook_.after = &UnoChip::onWdtcsr;
    wdtcsrHook_.owner = this;
    wdtcsrHook_.install(avr_, kWdtcsr);
    if (!options.eeprom.empty()) {
        std::FILE *f = std::fopen(options.eeprom.c_str(), "rb");
        if (f) {
            std::vector<uint8_t> image(1025);
            const size_t n = std::fread(image.data(), 1, image.size(), f);
            std::fclose(f);
            if (n != 1024) {
                error = options.eeprom + ": not a 1024-byte EEPROM image";
                return false;
            }
            std::memcpy(eeprom_, image.data(), 1024);
        } else if (errno == ENOENT) {
            std::memset(eeprom_, 0xFF, 1024); // a new chip
            if (!saveEeprom(error))
                return false;
        } else {
            error = options.eeprom + ": " + std::strerror(errno);
            return false;
        }
    }

    powerOnSram();
    mendAfterReset();
    avr_->data[reg::MCUSR] = options.optiboot ? 0 : kPorf; // a power-on reset
    return true;
}

void UnoChip::powerOnSram()
{
    // Power-on leaves the SRAM undefined: a pattern, new at each power-on, where simavr has
    // zeros, so that .noinit holds garbage the firmware must recognise as such.
    uint32_t x = powerPattern_;
    for (uint16_t a = kRamStart; a <= kRamEnd; ++a) {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        avr_->data[a] = static_cast<uint8_t>(x >> 24);
    }
    powerPattern_ = x;
    // Paint the stack area: the C runtime clears .bss and copies .data, all below _end.
    if (facts_.staticEnd && facts_.staticEnd < kRamEnd)
        std::memset(avr_->data + facts_.staticEnd, kPaint, kRamEnd + 1 - facts_.staticEnd);
}

void UnoChip::keepSram(const std::vector<uint8_t> &before)
{
    // A watchdog or external reset leaves the SRAM as it was: put back whatever simavr's
    // reset changed (simavr 1.6 changes nothing; the count says so in "stats").
    uint64_t changed = 0;
    for (uint16_t a = kRamStart; a <= kRamEnd; ++a) {
        const uint8_t was = before[a - kRamStart];
        if (avr_->data[a] != was) {
            avr_->data[a] = was;
            ++changed;
        }
    }
    sramMended_ += changed;
}

void UnoChip::powerCycle()
{
    const uint64_t at = avr_->cycle;
    // The deepest stack point so far, before the new paint hides it.
    const int free = stackFreePainted();
    if (free >= 0 && (stackFreeBefore_ < 0 || free < stackFreeBefore_))
        stackFreeBefore_ = free;
    const bool high = servos_.anyHigh();
    avr_reset(avr_);
    powerOnSram();
    avr_->data[reg::MCUSR] = kPorf;
    afterReset(ResetKind::PowerOn);
    withhold_ = false;
    wdtInterruptAt_ = 0;
    say("power cycle t=%.6f pin-high-at-reset=%s (SRAM undefined, PORF)", seconds(at), high ? "yes" : "no");
}

void UnoChip::mendAfterReset()
{
    servos_.markReset(avr_->cycle);
    // simavr's reset turns the strict level trigger back on.
    avr_extint_set_strict_lvl_trig(avr_, 0, 0);
    avr_extint_set_strict_lvl_trig(avr_, 1, 0);
    line_.onReset();
    lastLoopKick_ = 0;
    lastWdr_ = 0;
    rtTail_ = facts_.rtTail ? avr_->data[facts_.rtTail] : 0;
}

void UnoChip::afterReset(ResetKind kind)
{
    mendAfterReset();
    if (kind == ResetKind::Watchdog)
        ++resetsWatchdog_;
    else if (kind == ResetKind::External)
        ++resetsExternal_;
    else
        ++powerOns_;
    if (options_.optiboot)
        avr_->data[reg::MCUSR] = 0; // the bootloader reads and clears the flags
}

void UnoChip::runUntil(uint64_t end)
{
    while (avr_->cycle < end && !crashed_)
        step();
}

inline void UnoChip::step()
{
    if (avr_->run != run_) {
        // simavr's watchdog swapped in its reset callback: this run resets the chip.
        const uint64_t at = avr_->cycle;
        const bool high = servos_.anyHigh();
        const uint64_t rises = servos_.rises() - risesAtInterrupt_;
        const std::vector<uint8_t> sram(avr_->data + kRamStart, avr_->data + kRamEnd + 1);
        avr_run(avr_);
        keepSram(sram);
        afterReset(ResetKind::Watchdog);
        withhold_ = false;
        if (wdtInterruptAt_)
            say("reset watchdog t=%.6f interrupt=%.3fms-before pulses-begun-after-interrupt=%llu "
                "pin-high-at-reset=%s",
                seconds(at), cyclesToMs(at - wdtInterruptAt_), static_cast<unsigned long long>(rises),
                high ? "yes" : "no");
        else
            say("reset watchdog t=%.6f (no watchdog interrupt ran first)", seconds(at));
        wdtInterruptAt_ = 0;
        return;
    }
    const int state = avr_run(avr_);
    if (state == cpu_Done || state == cpu_Crashed) {
        crashed_ = true;
        say("error: the simulated chip stopped (state %d) at t=%.6f pc=0x%x", state, seconds(avr_->cycle),
            static_cast<unsigned>(avr_->pc));
        return;
    }
    const uint32_t pc = avr_->pc;
    if (pc == facts_.kickEntry)
        onKick();
    else if (pc == kWdtVector)
        onWatchdogInterrupt();
    const uint16_t sp = static_cast<uint16_t>(avr_->data[reg::SPL] | (avr_->data[reg::SPH] << 8));
    if (sp < minSp_)
        minSp_ = sp;
    if (facts_.rtTail && avr_->data[facts_.rtTail] != rtTail_) {
        rtTail_ = avr_->data[facts_.rtTail];
        for (Stop &s : openStops_)
            if (!s.taken)
                s.taken = avr_->cycle;
    }
    line_.poll(avr_->cycle);
}

void UnoChip::onKick()
{
    // The return address on the stack tells the call sites apart.
    const uint16_t sp = static_cast<uint16_t>(avr_->data[reg::SPL] | (avr_->data[reg::SPH] << 8));
    if (sp + 2u > kRamEnd)
        return;
    const uint32_t site = static_cast<uint32_t>(avr_->data[sp + 1] << 8 | avr_->data[sp + 2]);
    if (!loopSite_)
        loopSite_ = site;
    if (site != loopSite_)
        return;
    const uint64_t now = avr_->cycle;
    if (lastLoopKick_) {
        const uint64_t pass = now - lastLoopKick_;
        ++loopPasses_;
        if (pass > loopMax_) {
            loopMax_ = pass;
            loopMaxAt_ = now;
        }
        if (!eepromInPass_ && pass > loopMaxNoEeprom_)
            loopMaxNoEeprom_ = pass;
    }
    lastLoopKick_ = now;
    eepromInPass_ = false;
}

void UnoChip::onWatchdogInterrupt()
{
    wdtInterruptAt_ = avr_->cycle;
    risesAtInterrupt_ = servos_.rises();
    say("watchdog interrupt t=%.6f last-wdr=%.3fms-before", seconds(avr_->cycle),
        lastWdr_ ? cyclesToMs(avr_->cycle - lastWdr_) : -1.0);
}

int UnoChip::watchdogIoctl(avr_io_t *io, uint32_t ctl, void *param)
{
    UnoChip *self = g_chip;
    if (self && ctl == AVR_IOCTL_WATCHDOG_RESET) {
        const uint64_t now = self->avr_->cycle;
        if (self->withhold_)
            return 0; // the kick never reaches the watchdog
        if (self->lastWdr_ && now - self->lastWdr_ > self->kickGapMax_)
            self->kickGapMax_ = now - self->lastWdr_;
        self->lastWdr_ = now;
    }
    return self->watchdogIoctlOriginal_(io, ctl, param);
}

void UnoChip::withholdKicks()
{
    withhold_ = true;
    withholdSince_ = avr_->cycle;
    say("watchdog kicks withheld t=%.6f", seconds(avr_->cycle));
}

void UnoChip::externalReset()
{
    const uint64_t at = avr_->cycle;
    const bool high = servos_.anyHigh();
    const std::vector<uint8_t> sram(avr_->data + kRamStart, avr_->data + kRamEnd + 1);
    avr_reset(avr_);
    keepSram(sram);
    avr_->data[reg::MCUSR] = kExtrf;
    afterReset(ResetKind::External);
    withhold_ = false;
    say("reset external t=%.6f pin-high-at-reset=%s", seconds(at), high ? "yes" : "no");
}

void UnoChip::onEecr(void *owner, avr_t *avr, uint16_t, uint8_t value)
{
    // simavr has written the byte and cleared EEPE at once; the chip keeps EEPE set for the
    // 3.4 ms it takes to program the cell, and avr-libc waits for it before the next access.
    UnoChip *self = static_cast<UnoChip *>(owner);
    if (!((self->eecrHook_.old & kEempe) && (value & kEepe)))
        return;
    avr->data[reg::EECR] = static_cast<uint8_t>(avr->data[reg::EECR] | kEepe);
    avr_cycle_timer_register(avr, kEepromWriteCycles, &UnoChip::eepromReady, self);
    self->eepromDirty_ = true;
    self->eepromInPass_ = true;
    ++self->eepromWrites_;
}

void UnoChip::onWdtcsr(void *owner, avr_t *avr, uint16_t, uint8_t)
{
    // The second write of a timed sequence (WDCE was set before it) may change the prescaler;
    // simavr keeps its old timeout, so restart its timer with the new period. The firmware's
    // interrupt runs microseconds after the timeout, when the chip's counter is near zero too.
    UnoChip *self = static_cast<UnoChip *>(owner);
    if ((self->wdtcsrHook_.old & kWdce) && (avr->data[kWdtcsr] & (kWde | kWdie)))
        self->watchdogIoctlOriginal_(self->watchdog_, AVR_IOCTL_WATCHDOG_RESET, nullptr);
}

avr_cycle_count_t UnoChip::eepromReady(avr_t *avr, avr_cycle_count_t, void *)
{
    avr->data[reg::EECR] = static_cast<uint8_t>(avr->data[reg::EECR] & ~kEepe);
    return 0;
}

void UnoChip::onByte(uint8_t byte, uint64_t cycle)
{
    // Any byte after a STOP ends the window in which its pulses must settle: it may be a new
    // command that moves the arm again.
    for (Stop &s : openStops_)
        if (!s.windowEnd || s.windowEnd > cycle)
            s.windowEnd = cycle;
    if (byte == kRtStop) {
        Stop s;
        s.at = cycle;
        s.windowEnd = cycle + kStopWindow;
        openStops_.push_back(s);
    }
}

void UnoChip::finishStops(bool all)
{
    const uint64_t now = avr_->cycle;
    for (size_t i = 0; i < openStops_.size();) {
        Stop &s = openStops_[i];
        if (!all && now < s.windowEnd + kConfirmCycles) {
            ++i;
            continue;
        }
        const uint64_t change = servos_.lastChangeIn(s.at, s.windowEnd);
        const uint64_t settle = change ? change - s.at : 0;
        const uint64_t taken = s.taken ? s.taken - s.at : 0;
        ++stops_;
        if (settle > stopSettleMax_)
            stopSettleMax_ = settle;
        if (taken > stopTakenMax_)
            stopTakenMax_ = taken;
        char changeText[64];
        if (change)
            std::snprintf(changeText, sizeof changeText, "+%llu cycles (%.3f ms)",
                          static_cast<unsigned long long>(settle), cyclesToMs(settle));
        else
            std::snprintf(changeText, sizeof changeText, "none");
        say("stop t=%.6f taken=+%llu cycles (%.3f ms) last-pulse-change=%s", seconds(s.at),
            static_cast<unsigned long long>(taken), cyclesToMs(taken), changeText);
        openStops_.erase(openStops_.begin() + static_cast<long>(i));
    }
}

void UnoChip::tick()
{
    const uint64_t now = avr_->cycle;
    servos_.tick(now);
    zx_.tick(now);
    if (!openStops_.empty())
        finishStops(false);
    if (withhold_ && now - withholdSince_ > kWithholdLimit) {
        withhold_ = false;
        say("error: no watchdog reset %.1f s after the kicks were withheld", seconds(kWithholdLimit));
    }
    if (eepromDirty_ && now - eepromSavedAt_ >= 100 * kCyclesPerMs) {
        std::string error;
        if (!saveEeprom(error))
            say("error: %s", error.c_str());
    }
}

bool UnoChip::saveEeprom(std::string &error)
{
    eepromSavedAt_ = avr_ ? avr_->cycle : 0;
    eepromDirty_ = false;
    if (options_.eeprom.empty())
        return true;
    // Write a new file and rename it over the old one: a killed harness leaves a whole image.
    const std::string temp = options_.eeprom + ".new";
    std::FILE *f = std::fopen(temp.c_str(), "wb");
    if (!f || std::fwrite(eeprom_, 1, 1024, f) != 1024 || std::fclose(f) != 0 ||
        std::rename(temp.c_str(), options_.eeprom.c_str()) != 0) {
        error = "cannot write " + options_.eeprom + ": " + std::strerror(errno);
        return false;
    }
    return true;
}

void UnoChip::clearMaxima()
{
    loopMax_ = loopMaxNoEeprom_ = loopMaxAt_ = 0;
    kickGapMax_ = 0;
    stopTakenMax_ = stopSettleMax_ = 0;
    lastLoopKick_ = 0; // the pass under way began before the clear
    lastWdr_ = 0;
}

int UnoChip::stackFreePainted() const
{
    if (!facts_.staticEnd)
        return -1;
    for (uint16_t a = facts_.staticEnd; a <= kRamEnd; ++a)
        if (avr_->data[a] != kPaint)
            return a - facts_.staticEnd;
    return kRamEnd + 1 - facts_.staticEnd;
}

UnoChip::Figures UnoChip::figures() const
{
    Figures f;
    f.cycles = avr_->cycle;
    f.flash = facts_.flashBytes;
    f.sram = facts_.sramBytes;
    f.stackFreePainted = stackFreePainted();
    if (stackFreeBefore_ >= 0 && (f.stackFreePainted < 0 || stackFreeBefore_ < f.stackFreePainted))
        f.stackFreePainted = stackFreeBefore_;
    if (facts_.staticEnd && minSp_ != 0xFFFF)
        f.stackFreeSp = minSp_ + 1 - facts_.staticEnd; // SP points below the deepest used byte
    f.loopPasses = loopPasses_;
    f.loopMax = loopMax_;
    f.loopMaxNoEeprom = loopMaxNoEeprom_;
    f.loopMaxAt = loopMaxAt_;
    f.kickGapMax = kickGapMax_;
    f.rxFrames = line_.framesReceived();
    f.rxOverruns = line_.overruns();
    f.rxLostOff = line_.lostReceiverOff();
    f.txBytes = line_.bytesSent();
    if (facts_.overruns)
        f.fwOverruns = avr_->data[facts_.overruns] | (avr_->data[facts_.overruns + 1] << 8);
    f.stops = stops_;
    f.stopTakenMax = stopTakenMax_;
    f.stopSettleMax = stopSettleMax_;
    f.resetsWatchdog = resetsWatchdog_;
    f.resetsExternal = resetsExternal_;
    f.powerOns = powerOns_;
    f.sramMended = sramMended_;
    f.pulsesCut = servos_.pulsesCut();
    f.eepromWrites = eepromWrites_;
    f.longestPulseUs = servos_.longestPulseUs();
    return f;
}

} // namespace avrsim
