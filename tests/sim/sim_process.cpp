// sim_process.cpp - see sim_process.h.
#include "sim_process.h"

namespace simtest {

QString SimProcess::program() { return qEnvironmentVariable("SPOONFUL_SIM"); }

} // namespace simtest
