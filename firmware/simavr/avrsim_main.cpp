// avrsim_main.cpp - spoonful-avrsim: the real Uno firmware on a simulated chip, on a serial
// line you can open.
//
// The AVR image that firmware/avr/build.sh makes runs instruction by instruction in simavr
// (uno_chip.h) with the board around it: the serial line on a pseudo-terminal, the six servo
// lines decoded to angles, the soft-start line watched, a ZX sensor with a scripted person in
// front of it, the EEPROM in a file. The first line on stdout is "pty: /dev/pts/N", as with
// spoonful-sim, so the console's --port and the tests open it the same way. See --help and
// docs/simavr.md.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "control_line.h"
#include "harness_loop.h"
#include "person.h"
#include "pty.h"
#include "sim_options.h"
#include "sim_person.h"
#include "figures_text.h"
#include "switch_press.h"
#include "uno_chip.h"

using spoonful::sim::ControlLine;
using spoonful::sim::sensorCommand;
using spoonful::sim::switchCommand;
using spoonful::sim::splitControlLine;

using avrsim::kCyclesPerMs;
using avrsim::servosLine;
using avrsim::statsLine;
using avrsim::UnoChip;

namespace {

const char kUsage[] =
    "Usage: spoonful-avrsim [options]\n"
    "The Spoonful firmware's real AVR image on a simulated ATmega328P at 16 MHz (simavr), with\n"
    "the serial line on a pseudo-terminal, servo pulses decoded, a ZX sensor and a person.\n"
    "\n"
    "  --elf FILE         the firmware (default: the build's %s)\n"
    "  --baud N           9600 (default) or 115200: picks the default ELF built for that rate\n"
    "                     (the sketch's rate is fixed at compile time: SPOONFUL_BAUD)\n"
    "  --link PATH        also make PATH a symlink to the pseudo-terminal (removed at exit)\n"
    "  --speed X          time factor: 1 = real time (default), 0 = as fast as the CPU goes\n"
    "                     (about 7x real time here)\n"
    "  --eeprom FILE      keep the EEPROM in FILE between runs (created blank if missing)\n"
    "  --person SCRIPT    what the person in front of the sensor does (default below)\n"
    "  --no-person        nobody ever comes\n"
    "  --no-zx            start with the ZX sensor unplugged\n"
    "  --optiboot         clear MCUSR after every reset, as the Uno's bootloader does\n"
    "  --monitor          once per simulated second a status line on stderr\n"
    "  --duration S       stop after S simulated seconds\n"
    "  --help             this text\n"
    "\n"
    "Person script: steps separated by ';' (as spoonful-sim's):\n"
    "  away | z N | glide N SECONDS | wait SECONDS | until-mouth | until-rest |\n"
    "  until-moved DEGREES |\n"
    "  swipe right|left|up | hover | unplug | plug | repeat\n"
    "  until-mouth waits for the robot's \"[cycle N mouth]\", until-rest for \"[cycle N done]\"\n"
    "  or \"[ready]\", then for the servo pulses to hold still for 100 ms.\n"
    "  default: \"%s\"\n"
    "\n"
    "stdin takes control commands, one a line, each answered on stderr by \"ok\" or\n"
    "\"error: ...\" (servos and stats first print one line of data):\n"
    "  person SCRIPT | zx unplug|plug | z N|away | swipe right|left|up | hover\n"
    "  switch N down|up   pull accessibility switch N's pin low or let it go (1: PC0 = A0,\n"
    "                     2: PC1 = A1; the harness is the pull-up the firmware turns on)\n"
    "  press N MS [B]     switch N closed for MS simulated ms from now, bouncing B times\n"
    "                     (1 ms each) at either end before it settles (default 0)\n"
    "  byte HH            byte 0xHH onto the serial line, as from the host (18: STOP)\n"
    "  at T COMMAND       run COMMAND when the simulated clock reaches T s (servos' t=);\n"
    "                     its answer comes as a note: \"avrsim: at T COMMAND: ok\"\n"
    "  reset              press the reset button (EXTRF); SRAM is kept, as on the chip\n"
    "  power              switch the board off and on (PORF): SRAM undefined, EEPROM kept\n"
    "  watchdog           withhold the main loop's watchdog kicks until the watchdog resets\n"
    "                     the chip (the firmware's 1 s timeout, interrupt and reset run as on\n"
    "                     the chip)\n"
    "  servos [T]         the decoded servo angles, pulse widths, soft-start state, the time\n"
    "                     and the time of the last confirmed pulse change (simulated s); with\n"
    "                     T, also the first confirmed change at or after T s (0: none yet)\n"
    "  stats              the figures so far (stack, main loop, overruns, stops, ...)\n"
    "  stats clear        start the maxima afresh (longest pass, kick gap, stop latencies)\n"
    "  quit               stop (as SIGTERM or SIGINT do)\n"
    "Notes (resets, stops, soft start) go to stderr as lines starting \"avrsim: \".\n";

struct Config : spoonful::sim::SimOptions {
    std::string elf;
    bool optiboot = false;
};

int parseOptions(int argc, char **argv, Config &c)
{
    const std::vector<spoonful::sim::ExtraOption> extras = {
        {"elf", true, [&c](const char *arg) { c.elf = arg; return std::string(); }},
        {"pty", false, [](const char *) { return std::string(); }}, // the only mode, as spoonful-sim's
        {"optiboot", false, [&c](const char *) { c.optiboot = true; return std::string(); }},
    };
    const int code = spoonful::sim::parseSimOptions(
        argc, argv, "spoonful-avrsim", 1000, c, extras,
        [] { std::printf(kUsage, SPOONFUL_AVRSIM_ELF_9600, spoonful::sim::SimPerson::kDefaultScript); });
    if (code < 0 && c.elf.empty())
        c.elf = c.baud == 115200 ? SPOONFUL_AVRSIM_ELF_115200 : SPOONFUL_AVRSIM_ELF_9600;
    return code;
}

class Harness {
public:
    Harness(const Config &c, UnoChip &chip, spoonful::sim::Pty &pty)
        : c_(c), chip_(chip), pty_(pty), person_(chip.zx(), chip.servos()),
          input_([this](const std::string &line) { control(line); })
    {
    }
    bool start(std::string &error);
    int run();
    void printFigures() { avrsim::printFigures(chip_); }

private:
    void control(const std::string &line);
    void reply(const std::string &text);
    void millisecond();
    bool timedCommand(const ControlLine &c);

    const Config &c_;
    UnoChip &chip_;
    spoonful::sim::Pty &pty_;
    avrsim::Person person_;
    avrsim::ControlInput input_;
    bool quit_ = false;
    std::string sentLine_; // the robot's current output line, for the person's cues
    avrsim::SwitchPresses presses_;
    std::multimap<uint64_t, std::string> later_; // "at": commands by the cycle they are due
    std::string running_;                        // the "at" command being run, for its answer
    uint64_t nextMonitor_ = 0;
};

bool Harness::start(std::string &error)
{
    if (!c_.noPerson && !person_.setScript(c_.person, error)) {
        error = "--person: " + error;
        return false;
    }
    chip_.zx().setPlugged(c_.zx);
    chip_.note = [](const std::string &text) { std::fprintf(stderr, "avrsim: %s\n", text.c_str()); };
    return true;
}

void Harness::millisecond()
{
    chip_.runUntil((chip_.cycle() / kCyclesPerMs + 1) * kCyclesPerMs);
    chip_.tick();
    // Due "at" commands first, so that a press they start makes its first contact this ms.
    while (!later_.empty() && later_.begin()->first <= chip_.cycle()) {
        char at[32];
        std::snprintf(at, sizeof at, "at %.3f ", later_.begin()->first / 16e6);
        running_ = at + later_.begin()->second;
        const std::string line = later_.begin()->second;
        later_.erase(later_.begin());
        control(line);
        running_.clear();
    }
    presses_.tick(chip_.cycle() / kCyclesPerMs, [this](uint8_t i, bool closed) { chip_.setSwitch(i, closed); });
    person_.tick(chip_.cycle());
    std::string out;
    chip_.line().takeSent(chip_.cycle(), out);
    if (!out.empty()) {
        pty_.write(reinterpret_cast<const uint8_t *>(out.data()), out.size());
        for (char ch : out) {
            if (ch == '\n') {
                person_.noteLine(sentLine_);
                sentLine_.clear();
            } else if (ch != '\r' && sentLine_.size() < 128) {
                sentLine_ += ch;
            }
        }
    }
    if (c_.monitor && chip_.cycle() >= nextMonitor_) {
        nextMonitor_ = chip_.cycle() + 1000 * kCyclesPerMs;
        const int z = chip_.zx().distance();
        std::fprintf(stderr, "avrsim: t=%.1f %s z=%s%s\n", chip_.cycle() / 16e6, servosLine(chip_).c_str(),
                     z < 0 ? "-" : std::to_string(z).c_str(), chip_.zx().plugged() ? "" : " (unplugged)");
    }
}

void Harness::control(const std::string &raw)
{
    ControlLine c;
    if (!splitControlLine(raw, c))
        return;
    const std::string &word = c.word;
    const std::string &rest = c.rest;
    const std::string sensor =
        sensorCommand(c, chip_.zx(), [this](bool on) { chip_.zx().setPlugged(on); });
    if (!sensor.empty())
        return reply(sensor);
    const std::string sw = switchCommand(c, [this](uint8_t i, bool closed) {
        presses_.cancel(i);
        chip_.setSwitch(i, closed);
    });
    if (!sw.empty())
        return reply(sw);
    if (timedCommand(c))
        return;

    if (word == "person") {
        std::string error;
        if (!person_.setScript(rest, error))
            return reply("error: " + error);
        return reply("ok");
    }
    if (word == "stats" && rest == "clear") {
        chip_.clearMaxima();
        return reply("ok");
    }
    if (word == "servos") {
        // The times let a test ask whether any pin changed after a moment it noted, and when
        // the first change after a moment of its choosing (an "at" command's) was.
        char *end = nullptr;
        const double since = rest.empty() ? -1 : std::strtod(rest.c_str(), &end);
        if (!rest.empty() && (end == rest.c_str() || *end || since < 0))
            return reply("error: servos wants no argument or a time in simulated seconds");
        char times[120];
        int n = std::snprintf(times, sizeof times, " t=%.6f last-change=%.6f", chip_.cycle() / 16e6,
                              chip_.servos().lastMotion() / 16e6);
        if (since >= 0) {
            const uint64_t from = static_cast<uint64_t>(since * 16e6 + 0.5);
            std::snprintf(times + n, sizeof times - static_cast<size_t>(n), " first-change=%.6f",
                          chip_.servos().firstChangeIn(from, chip_.cycle() + 1) / 16e6);
        }
        reply("servos " + servosLine(chip_) + times);
        return reply("ok");
    }
    if (!rest.empty())
        return reply("error: " + word + " takes no arguments");
    if (word == "reset") {
        chip_.externalReset();
        return reply("ok");
    }
    if (word == "power") {
        chip_.powerCycle();
        return reply("ok");
    }
    if (word == "watchdog") {
        chip_.withholdKicks();
        return reply("ok");
    }
    if (word == "stats") {
        reply(statsLine(chip_));
        return reply("ok");
    }
    if (word == "quit") {
        quit_ = true;
        return reply("ok");
    }
    std::string shown;
    for (char ch : word)
        shown += (ch >= 0x20 && ch < 0x7F) ? ch : '?';
    reply("error: unknown command '" + shown +
          "' (person, zx, z, swipe, hover, switch, press, byte, at, reset, power, watchdog, servos, stats, quit)");
}

void Harness::reply(const std::string &text)
{
    if (running_.empty()) {
        std::fprintf(stderr, "%s\n", text.c_str());
        return;
    }
    // An "at" command's answer is a note: the control channel's answers stay one per line read.
    const bool error = text.compare(0, 6, "error:") == 0;
    std::fprintf(stderr, "avrsim: %s%s: %s\n", error ? "error: " : "", running_.c_str(), text.c_str());
}

// press, byte, at: what a test needs to act at a moment of the chip's time rather than the
// wall clock's. False when the word is none of them.
bool Harness::timedCommand(const ControlLine &c)
{
    char *end = nullptr;
    if (c.word == "press") {
        const long n = std::strtol(c.rest.c_str(), &end, 10);
        const long ms = std::strtol(end, &end, 10);
        const long bounces = *end ? std::strtol(end, &end, 10) : 0;
        if ((n != 1 && n != 2) || ms < 1 || ms > 60000 || bounces < 0 ||
            bounces > static_cast<long>(avrsim::SwitchPresses::kMaxBounces) || *end)
            reply("error: press wants a switch 1 or 2, a time 1-60000 ms and bounces 0-50");
        else {
            presses_.press(static_cast<uint8_t>(n - 1), chip_.cycle() / kCyclesPerMs, static_cast<uint32_t>(ms),
                           static_cast<unsigned>(bounces));
            reply("ok");
        }
        return true;
    }
    if (c.word == "byte") {
        const long b = std::strtol(c.rest.c_str(), &end, 16);
        if (c.rest.empty() || *end || b < 0 || b > 0xFF) {
            reply("error: byte wants one byte in hex (18: STOP)");
        } else {
            const uint8_t value = static_cast<uint8_t>(b);
            chip_.line().send(&value, 1);
            reply("ok");
        }
        return true;
    }
    if (c.word == "at") {
        const double t = std::strtod(c.rest.c_str(), &end);
        const size_t space = c.rest.find(' ');
        const uint64_t cycle = static_cast<uint64_t>(t * 16e6 + 0.5);
        if (end == c.rest.c_str() || (*end && *end != ' ') || space == std::string::npos || t < 0)
            reply("error: at wants a time in simulated seconds and a command");
        else if (cycle < chip_.cycle())
            reply("error: at " + c.rest.substr(0, space) + " is past (t=" + std::to_string(chip_.cycle() / 16e6) + ")");
        else {
            later_.emplace(cycle, c.rest.substr(space + 1));
            reply("ok");
        }
        return true;
    }
    return false;
}

int Harness::run()
{
    // Up to 5 simulated ms between looks at stdin and the pty; waits of up to 20 ms.
    avrsim::Pacer pacer(c_.speed, 5, 20, chip_.cycle());
    const uint64_t limit = c_.duration > 0 ? static_cast<uint64_t>(c_.duration * 16e6) : 0;
    while (!avrsim::stopSignalled() && !quit_ && !chip_.crashed()) {
        input_.read([this] { return quit_; });
        if (quit_)
            break;
        avrsim::feedLine(pty_, chip_.line());
        if (limit && chip_.cycle() >= limit)
            break;
        const uint32_t batch = pacer.due(chip_.cycle(), input_.fd(), pty_.masterFd());
        for (uint32_t i = 0; i < batch && !chip_.crashed(); ++i)
            millisecond();
    }
    return chip_.crashed() ? 1 : 0;
}

} // namespace

int main(int argc, char **argv)
{
    Config config;
    const int early = parseOptions(argc, argv, config);
    if (early >= 0)
        return early;
    avrsim::catchStopSignals();

    UnoChip chip;
    UnoChip::Options options;
    options.elf = config.elf;
    options.eeprom = config.eeprom;
    options.optiboot = config.optiboot;
    std::string error;
    if (!chip.load(options, error)) {
        std::fprintf(stderr, "spoonful-avrsim: %s\n", error.c_str());
        return 1;
    }
    spoonful::sim::Pty pty;
    if (!avrsim::openPty(pty, config.link, error)) {
        std::fprintf(stderr, "spoonful-avrsim: %s\n", error.c_str());
        return 1;
    }
    Harness harness(config, chip, pty);
    if (!harness.start(error)) {
        std::fprintf(stderr, "spoonful-avrsim: %s\n", error.c_str());
        return 2;
    }
    std::printf("pty: %s\n", pty.slavePath().c_str());
    std::fflush(stdout);
    const int code = harness.run();
    harness.printFigures();
    if (!chip.saveEeprom(error)) {
        std::fprintf(stderr, "spoonful-avrsim: %s\n", error.c_str());
        pty.close();
        return 1;
    }
    pty.close();
    return code;
}
