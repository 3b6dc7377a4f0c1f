// fuzz_commands - whole command lines through the simulated robot, one at a time.
//
// Input: byte 0 is where the person is (the ZX distance, 0-240; above that nobody is in range),
// the rest is lines separated by LF (CR is dropped). Each line is sent with a newline once the
// robot has answered the one before, after the robot has booted to Idle.
// Asserts: every line the robot can see (non-blank once real-time bytes are taken out; a '*'
// line splits at '#' and '.' as the phone framing does; a RESET byte drops what came before it
// in the line) gets exactly one final reply, "ok" or "error:N", within 3 s; nothing the robot
// sends is malformed; and the safety rules of safety_watch.h hold on every millisecond.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "check.h"
#include "protocol.h"
#include "robot_run.h"

namespace proto = spoonful::proto;

namespace {

const size_t kMaxLines = 64;

// How many lines the robot makes of these bytes and the newline after them (lineinput.h).
unsigned linesIn(const std::string &bytes)
{
    unsigned lines = 0;
    bool started = false, starred = false;
    for (unsigned char b : bytes) {
        if (b == proto::kRtReset) {
            started = starred = false;
            continue;
        }
        if (proto::isRealtime(b))
            continue;
        if (!started) {
            if (b == ' ' || b == '\t')
                continue;
            started = true;
            starred = b == '*';
        } else if (starred && (b == '#' || b == '.')) {
            ++lines;
            started = starred = false;
        }
    }
    return lines + (started ? 1 : 0);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size == 0)
        return 0;
    fuzz::RobotRun run;
    run.robot.zx().setDistance(data[0] <= 240 ? data[0] : -1);
    FUZZ_CHECK(run.boot(), "the robot did not boot to Idle");

    std::vector<std::string> lines(1);
    for (size_t i = 1; i < size; ++i) {
        if (data[i] == '\n') {
            if (lines.size() == kMaxLines)
                break;
            lines.emplace_back();
        } else if (data[i] != '\r') {
            lines.back().push_back(static_cast<char>(data[i]));
        }
    }
    unsigned expected = 0;
    for (const std::string &l : lines) {
        // A RESET drops every byte that came before it and was not read yet, whole lines too
        // (docs/protocol.md): the lines before the last RESET of a burst may go unanswered, the
        // ones after it may not.
        const size_t reset = l.rfind(static_cast<char>(proto::kRtReset));
        const unsigned maybe = reset == std::string::npos ? 0 : linesIn(l.substr(0, reset));
        const unsigned sure = linesIn(reset == std::string::npos ? l : l.substr(reset + 1));
        expected += sure;
        run.receive(l + "\n");
        for (uint32_t ms = 0; run.watch.finalReplies() < expected; ++ms) {
            FUZZ_CHECK(ms < 3000, "no reply in 3 s to \"%s\"; the robot said:\n%s", fuzz::shown(l).c_str(),
                       run.sent.c_str());
            run.step();
        }
        run.step(100);
        FUZZ_CHECK(run.watch.finalReplies() >= expected && run.watch.finalReplies() <= expected + maybe,
                   "%u final replies for %u to %u lines after \"%s\":\n%s", run.watch.finalReplies(), expected,
                   expected + maybe, fuzz::shown(l).c_str(), run.sent.c_str());
        expected = run.watch.finalReplies();
    }
    run.step(2000); // whatever the lines started goes on under the watch
    FUZZ_CHECK(run.watch.finalReplies() == expected, "%u final replies for %u lines:\n%s", run.watch.finalReplies(),
               expected, run.sent.c_str());
    run.watch.finish();
    return 0;
}
