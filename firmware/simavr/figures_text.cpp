// figures_text.cpp - see figures_text.h.
#include "figures_text.h"

#include <cstdio>

namespace avrsim {

namespace {

std::string tenths(int v)
{
    if (v < 0)
        return "-";
    char t[16];
    std::snprintf(t, sizeof t, "%d.%d", v / 10, v % 10);
    return t;
}

} // namespace

std::string servosLine(UnoChip &chip)
{
    auto &s = chip.servos();
    std::string j = "j=", us = "us=";
    for (int i = 0; i < avrsim::ServoProbe::kJoints; ++i) {
        if (i) {
            j += ',';
            us += ',';
        }
        j += tenths(s.angle(i, chip.cycle()));
        us += std::to_string(s.widthUs(i));
    }
    char tail[96];
    std::snprintf(tail, sizeof tail, " power=%s duty=%.3f still=%s", avrsim::powerName(s.power()),
                  s.powerDuty(), s.still(chip.cycle(), 100 * kCyclesPerMs) ? "yes" : "no");
    return j + " " + us + tail;
}

std::string statsLine(UnoChip &chip)
{
    const UnoChip::Figures f = chip.figures();
    char t[1024];
    std::snprintf(
        t, sizeof t,
        "stats t=%.6f cycles=%llu flash=%u sram=%u stack_free_painted=%d stack_free_sp=%d loop_passes=%llu "
        "loop_max_cycles=%llu loop_max_at=%.6f loop_max_noeeprom_cycles=%llu kick_gap_max_cycles=%llu "
        "rx_frames=%llu rx_overruns=%llu rx_lost_receiver_off=%llu fw_overruns=%d tx_bytes=%llu stops=%llu "
        "stop_taken_max_cycles=%llu stop_settle_max_cycles=%llu resets_watchdog=%llu resets_external=%llu "
        "eeprom_writes=%llu longest_pulse_us=%u chipbaud=%.0f host_baud=%.0f zx_transactions=%llu "
        "power_ons=%llu sram_mended=%llu pulses_cut_by_reset=%llu",
        f.cycles / 16e6, static_cast<unsigned long long>(f.cycles), f.flash, f.sram, f.stackFreePainted,
        f.stackFreeSp, static_cast<unsigned long long>(f.loopPasses),
        static_cast<unsigned long long>(f.loopMax), f.loopMaxAt / 16e6,
        static_cast<unsigned long long>(f.loopMaxNoEeprom), static_cast<unsigned long long>(f.kickGapMax),
        static_cast<unsigned long long>(f.rxFrames), static_cast<unsigned long long>(f.rxOverruns),
        static_cast<unsigned long long>(f.rxLostOff), f.fwOverruns,
        static_cast<unsigned long long>(f.txBytes), static_cast<unsigned long long>(f.stops),
        static_cast<unsigned long long>(f.stopTakenMax), static_cast<unsigned long long>(f.stopSettleMax),
        static_cast<unsigned long long>(f.resetsWatchdog), static_cast<unsigned long long>(f.resetsExternal),
        static_cast<unsigned long long>(f.eepromWrites), f.longestPulseUs, chip.line().chipBaud(),
        chip.line().hostBaud(), static_cast<unsigned long long>(chip.zx().transactions()),
        static_cast<unsigned long long>(f.powerOns), static_cast<unsigned long long>(f.sramMended),
        static_cast<unsigned long long>(f.pulsesCut));
    return t;
}

void printFigures(UnoChip &chip)
{
    chip.finishOpenStops();
    const UnoChip::Figures f = chip.figures();
    auto ms = [](uint64_t c) { return avrsim::cyclesToMs(c); };
    std::fprintf(stderr, "avrsim: figures after %.3f simulated s:\n", f.cycles / 16e6);
    std::fprintf(stderr, "avrsim:   flash %u bytes, static SRAM %u bytes\n", f.flash, f.sram);
    std::fprintf(stderr,
                 "avrsim:   free stack at the deepest point: %d bytes (painted), %d bytes (lowest SP)\n",
                 f.stackFreePainted, f.stackFreeSp);
    std::fprintf(stderr,
                 "avrsim:   main loop: %llu passes, longest %llu cycles (%.3f ms), longest without an EEPROM "
                 "write %llu cycles (%.3f ms); longest gap between watchdog kicks %.3f ms\n",
                 static_cast<unsigned long long>(f.loopPasses), static_cast<unsigned long long>(f.loopMax),
                 ms(f.loopMax), static_cast<unsigned long long>(f.loopMaxNoEeprom), ms(f.loopMaxNoEeprom),
                 ms(f.kickGapMax));
    std::fprintf(
        stderr,
        "avrsim:   serial: %llu frames in, %llu lost to receive overruns, %llu while the receiver was "
        "off, firmware's overrun count %d; %llu bytes out\n",
        static_cast<unsigned long long>(f.rxFrames), static_cast<unsigned long long>(f.rxOverruns),
        static_cast<unsigned long long>(f.rxLostOff), f.fwOverruns,
        static_cast<unsigned long long>(f.txBytes));
    std::fprintf(
        stderr,
        "avrsim:   stops: %llu, taken by the main loop within %llu cycles (%.3f ms), last pulse change "
        "within %llu cycles (%.3f ms)\n",
        static_cast<unsigned long long>(f.stops), static_cast<unsigned long long>(f.stopTakenMax),
        ms(f.stopTakenMax), static_cast<unsigned long long>(f.stopSettleMax), ms(f.stopSettleMax));
    std::fprintf(stderr,
                 "avrsim:   resets: %llu watchdog, %llu external, %llu power cycles; longest servo pulse %u us\n",
                 static_cast<unsigned long long>(f.resetsWatchdog),
                 static_cast<unsigned long long>(f.resetsExternal), static_cast<unsigned long long>(f.powerOns),
                 f.longestPulseUs);
}

} // namespace avrsim
