// sim_options.h - the command line both simulators share (spoonful-sim and spoonful-avrsim):
// --link, --speed, --baud, --eeprom, --person, --no-person, --no-zx, --monitor, --duration and
// --help, each parsed and checked once. A simulator adds its own options as extras.
#ifndef SPOONFUL_HOST_SIM_OPTIONS_H
#define SPOONFUL_HOST_SIM_OPTIONS_H

#include <functional>
#include <string>
#include <vector>

namespace spoonful {
namespace sim {

struct SimOptions {
    std::string link;
    double speed = 1.0;
    unsigned baud = 9600;
    std::string eeprom;
    std::string person; // the default script unless --person
    bool noPerson = false;
    bool zx = true;
    bool monitor = false;
    double duration = 0.0; // simulated seconds, 0 = for ever
};

struct ExtraOption {
    const char *name;   // without the dashes
    bool takesArgument;
    // Takes the option (arg is null without an argument); returns an error message or "".
    std::function<std::string(const char *arg)> take;
};

// program: for messages ("spoonful-sim: ..."); maxSpeed: the largest --speed factor;
// help: prints the usage text. Returns -1 to go on, else the exit code (0 after --help, 2 for a
// bad command line, with the reason on stderr).
int parseSimOptions(int argc, char **argv, const char *program, double maxSpeed, SimOptions &o,
                    const std::vector<ExtraOption> &extras, const std::function<void()> &help);

} // namespace sim
} // namespace spoonful

#endif
