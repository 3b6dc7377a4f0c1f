// sim_process.h - spoonful-sim for a test: the shared launcher (tests/support/pty_program.h)
// on the path in SPOONFUL_SIM (set by spoonful_add_test).
#ifndef SPOONFUL_TESTS_SIM_SIM_PROCESS_H
#define SPOONFUL_TESTS_SIM_SIM_PROCESS_H

#include "pty_program.h"

namespace simtest {

class SimProcess : public testsupport::PtyProgram {
public:
    SimProcess() : PtyProgram("SPOONFUL_SIM", 5000) {}
    static QString program();

    QByteArray control(const QByteArray &command, int timeoutMs = 5000)
    {
        return PtyProgram::control(command, timeoutMs);
    }
    bool terminate(int timeoutMs = 5000) { return PtyProgram::terminate(timeoutMs); }
};

} // namespace simtest

#endif
