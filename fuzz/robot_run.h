// robot_run.h - a SimRobot, its watch and (optionally) a scripted person, stepped together one
// simulated millisecond at a time, as spoonful-sim runs them. With FUZZ_TRACE=1 in the
// environment it prints what the robot sends, and every pulse change with the state and the
// ZX distance, to stderr: run a target on one input to see what led to a broken rule.
#ifndef SPOONFUL_FUZZ_ROBOT_RUN_H
#define SPOONFUL_FUZZ_ROBOT_RUN_H

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "safety_watch.h"
#include "sim_person.h"
#include "sim_robot.h"

namespace fuzz {

struct RobotRun {
    static spoonful::sim::Options options()
    {
        spoonful::sim::Options o;
        o.baud = 115200; // the HC-06's fast setting: replies reach the watch soon after their pulses
        return o;
    }

    spoonful::sim::SimRobot robot{options()};
    SafetyWatch watch{robot};
    std::unique_ptr<spoonful::sim::SimPerson> person; // null: the harness moves the person
    std::string sent;                                 // everything the robot said
    const bool trace = std::getenv("FUZZ_TRACE") != nullptr;
    int16_t traced[6] = {};

    void receive(const std::string &bytes)
    {
        if (trace) {
            std::fprintf(stderr, "%6u >>", robot.now());
            for (unsigned char c : bytes)
                std::fprintf(stderr, c >= 0x20 && c < 0x7F ? "%c" : "\\x%02x", c);
            std::fputc('\n', stderr);
        }
        robot.receive(bytes);
    }

    void step(uint32_t ms = 1)
    {
        for (uint32_t i = 0; i < ms; ++i) {
            robot.run(1);
            if (person)
                person->tick();
            std::string out = robot.takeSent();
            if (trace)
                show(out);
            watch.frame(out);
            sent += out;
            if (sent.size() > 4096)
                sent.erase(0, sent.size() - 2048); // only the tail matters for messages
        }
    }
    void show(const std::string &out)
    {
        if (!out.empty())
            std::fprintf(stderr, "%6u << %s", robot.now(), out.c_str());
        bool changed = false;
        for (uint8_t j = 0; j < 6; ++j)
            changed = changed || robot.pulse(j) != traced[j];
        if (!changed)
            return;
        std::fprintf(stderr, "%6u pulses", robot.now());
        for (uint8_t j = 0; j < 6; ++j)
            std::fprintf(stderr, " %d", traced[j] = robot.pulse(j));
        std::fprintf(stderr, " state %c z %d%s\n", static_cast<char>(robot.robot().state()), robot.zx().distance(),
                     robot.zx().connected() ? "" : " unplugged");
    }
    // Until the soft start is over (about 4.5 s).
    bool boot()
    {
        for (uint32_t i = 0; i < 8000; ++i) {
            if (robot.robot().state() == spoonful::proto::State::Idle)
                return true;
            step();
        }
        return false;
    }
};

} // namespace fuzz

#endif
