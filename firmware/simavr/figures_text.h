// figures_text.h - what spoonful-avrsim prints of the simulated board: the "servos" and "stats"
// lines of its control channel (key=value words, read by the tests) and the figures at exit.
#ifndef SPOONFUL_AVRSIM_FIGURES_TEXT_H
#define SPOONFUL_AVRSIM_FIGURES_TEXT_H

#include <string>

#include "uno_chip.h"

namespace avrsim {

// "j=90.0,... us=1472,... power=full duty=1.000 still=yes"
std::string servosLine(UnoChip &chip);
// "stats t=... cycles=... flash=..." with every figure of UnoChip::Figures
std::string statsLine(UnoChip &chip);
// The figures, a few lines of "avrsim:   ..." on stderr.
void printFigures(UnoChip &chip);

} // namespace avrsim

#endif
