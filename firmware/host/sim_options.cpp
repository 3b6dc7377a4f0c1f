// sim_options.cpp - see sim_options.h.
#include "sim_options.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <getopt.h>

#include "sim_person.h"

namespace spoonful {
namespace sim {

namespace {

bool parseNumber(const char *text, double &out)
{
    char *end = nullptr;
    errno = 0;
    const double v = std::strtod(text, &end);
    if (errno != 0 || end == text || *end != '\0' || !std::isfinite(v))
        return false;
    out = v;
    return true;
}

// Above any character, so that getopt's '?' (unknown option) is none of them.
enum { kLink = 256, kSpeed, kBaud, kEeprom, kPerson, kNoPerson, kNoZx, kMonitor, kDuration, kHelp,
       kFirstExtra };

// One common option; returns an error message or "".
std::string takeCommon(int id, const char *arg, double maxSpeed, SimOptions &o)
{
    double v = 0;
    char why[160] = "";
    switch (id) {
    case kLink: o.link = arg; break;
    case kSpeed:
        if (!parseNumber(arg, v) || v < 0 || v > maxSpeed)
            std::snprintf(why, sizeof why, "--speed wants a factor 0-%g, not '%s'", maxSpeed, arg);
        else
            o.speed = v;
        break;
    case kBaud:
        if (std::strcmp(arg, "9600") == 0)
            o.baud = 9600;
        else if (std::strcmp(arg, "115200") == 0)
            o.baud = 115200;
        else
            std::snprintf(why, sizeof why, "--baud is 9600 or 115200, not '%s'", arg);
        break;
    case kEeprom: o.eeprom = arg; break;
    case kPerson:
        o.person = arg;
        o.noPerson = false;
        break;
    case kNoPerson: o.noPerson = true; break;
    case kNoZx: o.zx = false; break;
    case kMonitor: o.monitor = true; break;
    case kDuration:
        if (!parseNumber(arg, v) || v <= 0)
            std::snprintf(why, sizeof why, "--duration wants seconds > 0, not '%s'", arg);
        else
            o.duration = v;
        break;
    default: break;
    }
    return why;
}

} // namespace

int parseSimOptions(int argc, char **argv, const char *program, double maxSpeed, SimOptions &o,
                    const std::vector<ExtraOption> &extras, const std::function<void()> &help)
{
    if (o.person.empty())
        o.person = SimPerson::kDefaultScript;
    std::vector<option> table = {
        {"link", required_argument, nullptr, kLink},
        {"speed", required_argument, nullptr, kSpeed},
        {"baud", required_argument, nullptr, kBaud},
        {"eeprom", required_argument, nullptr, kEeprom},
        {"person", required_argument, nullptr, kPerson},
        {"no-person", no_argument, nullptr, kNoPerson},
        {"no-zx", no_argument, nullptr, kNoZx},
        {"monitor", no_argument, nullptr, kMonitor},
        {"duration", required_argument, nullptr, kDuration},
        {"help", no_argument, nullptr, kHelp},
    };
    for (size_t i = 0; i < extras.size(); ++i)
        table.push_back({extras[i].name, extras[i].takesArgument ? required_argument : no_argument,
                         nullptr, kFirstExtra + static_cast<int>(i)});
    table.push_back({nullptr, 0, nullptr, 0});

    opterr = 0;
    optind = 1;
    int id;
    while ((id = getopt_long(argc, argv, "", table.data(), nullptr)) != -1) {
        std::string why;
        if (id == kHelp) {
            help();
            return 0;
        } else if (id >= kFirstExtra && id < kFirstExtra + static_cast<int>(extras.size())) {
            why = extras[static_cast<size_t>(id - kFirstExtra)].take(optarg);
        } else if (id >= kLink && id < kHelp) {
            why = takeCommon(id, optarg, maxSpeed, o);
        } else {
            std::fprintf(stderr, "%s: unknown or incomplete option '%s' (see --help)\n", program,
                         argv[optind - 1]);
            return 2;
        }
        if (!why.empty()) {
            std::fprintf(stderr, "%s: %s\n", program, why.c_str());
            return 2;
        }
    }
    if (optind < argc) {
        std::fprintf(stderr, "%s: unexpected argument '%s' (see --help)\n", program, argv[optind]);
        return 2;
    }
    return -1;
}

} // namespace sim
} // namespace spoonful
