// fuzz_robot - the whole robot on the host seam, fed a fuzzed script of bytes, people and time.
//
// Input: opcodes from power-on, each with its argument byte a (and maybe more bytes):
//   0 send a & 63 + 1 raw bytes that follow (anything: commands, voice, control bytes)
//   1 let (a + 1) * 8 ms pass
//   2 the person at ZX distance a (above 240: nobody in range); the script, if any, stops
//   3 a scripted person (firmware/host/sim_person.h): a >= 0x80 the default eater, else the
//     script text of the a & 63 bytes that follow (a bad script leaves the person as they are)
//   4 unplug the sensor (a even) or plug it back
//   5 a watchdog reset (a even), an external reset, or a hang of a * 8 ms the watchdog ends
//   6 a real-time byte: stop, reset or status (a % 3)
//   7 a whole line from the table below (a % its size), the commands that move the arm
// Every opcode lets at least one millisecond pass; after the script, 3 s more.
// Asserts the rules of safety_watch.h on every simulated millisecond, from power-on on.
#include <cstddef>
#include <cstdint>
#include <string>

#include "check.h"
#include "protocol.h"
#include "robot_run.h"

namespace proto = spoonful::proto;
using spoonful::sim::SimPerson;

namespace {

const char *const kLines[] = {
    "$F 1", "$F 2", "$F 3", "$G mouth", "$G rest", "$G b1.lift", "$G b2.dip", "$H", "$R", "$X",
    "rice", "soup please", "stop", "resume", "continue", "$J 2 5", "$J 3 -10", "$J 4 20",
    "$JP 90 100 60 60 90 73", "$JP 90 157 21 7 90 73", "$P mouth here", "$P b1.lift here",
    "$presence=240", "$presence=10", "$drawback=200", "$mouthz=0", "$mouthz=200", "$table=50",
    "$table=-100", "$near=90", "$speed=180", "$approach=90", "$wait=1", "$bowls=1", "$W", "$L",
    "$D", "$T 25", "$T 0", "$S", "$V", "*rice#", "*stop.", "$off2=100", "$dir3=-1",
};
const size_t kLineCount = sizeof(kLines) / sizeof(kLines[0]);
const uint32_t kMaxMs = 40000; // simulated time per input, soft start included

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz::RobotRun run;
    size_t i = 0;
    auto next = [&]() -> uint8_t { return i < size ? data[i++] : 0; };
    while (i < size && run.robot.now() < kMaxMs) {
        const uint8_t op = next() & 7;
        const uint8_t a = next();
        switch (op) {
        case 0: {
            std::string bytes;
            for (unsigned n = (a & 63) + 1u; n > 0 && i < size; --n)
                bytes.push_back(static_cast<char>(next()));
            run.receive(bytes);
            break;
        }
        case 1:
            run.step((a + 1u) * 8u);
            break;
        case 2:
            run.person.reset();
            run.robot.zx().setDistance(a <= 240 ? a : -1);
            break;
        case 3: {
            std::string script = SimPerson::kDefaultScript;
            if (a < 0x80) {
                script.clear();
                for (unsigned n = a & 63u; n > 0 && i < size; --n)
                    script.push_back(static_cast<char>(next()));
            }
            std::string why;
            std::vector<SimPerson::Step> steps;
            if (SimPerson::parse(script, steps, why))
                run.person.reset(new SimPerson(run.robot, script));
            break;
        }
        case 4:
            run.robot.zx().setConnected(a & 1);
            break;
        case 5:
            if (a % 3 == 0)
                run.robot.watchdogReset();
            else if (a % 3 == 1)
                run.robot.externalReset();
            else
                run.robot.hang(a * 8u);
            break;
        case 6: {
            const uint8_t rt[] = {proto::kRtStop, proto::kRtReset, proto::kRtStatus};
            run.receive(std::string(1, static_cast<char>(rt[a % 3])));
            break;
        }
        default:
            run.receive(std::string(kLines[a % kLineCount]) + "\n");
            break;
        }
        run.step();
    }
    run.step(3000);
    run.watch.finish();
    return 0;
}
