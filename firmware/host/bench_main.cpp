// bench_main.cpp - spoonful-bench: the firmware's figures, measured on the simulated robot.
//
// Everything is in simulated time on the virtual clock (deterministic, independent of the
// machine), except the last line, which says how fast the simulation runs here.
//   stop latency      STOP byte fully received -> last change of any servo pulse
//   command latency   last byte of a voice phrase received -> first change of any servo pulse
//   telemetry         lines and bytes per second after "$T 20", against a 9600-baud line
//   spoon pitch       worst tilt on the lift -> mouth carry, ours against Braccio-library
//                     stepping (every joint one degree per step, 10-30 ms a step)
//   order to mouth    per default bowl: time to the mouth, first servo change, 2 degrees,
//                     pitch and effective tilt while carrying, stops, arrival spread, speeds,
//                     the final approach against its line (cycle_trace.h)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "cycle_trace.h"
#include "kinematics.h"
#include "sim_robot.h"

using namespace spoonful;
using sim::SimRobot;

namespace {

bool runUntilState(SimRobot &r, proto::State s, uint32_t maxMs)
{
    return r.runUntil([&] { return r.robot().state() == s; }, maxMs);
}

void boot(SimRobot &r)
{
    runUntilState(r, proto::State::Idle, 10000);
    r.takeSent();
}

struct Stats {
    std::vector<double> v;
    void add(double x) { v.push_back(x); }
    double min() const { return *std::min_element(v.begin(), v.end()); }
    double max() const { return *std::max_element(v.begin(), v.end()); }
    double mean() const
    {
        double s = 0;
        for (double x : v)
            s += x;
        return s / double(v.size());
    }
};

void stopLatency(int trials)
{
    std::mt19937 rng(1);
    Stats wire, horn;
    for (int i = 0; i < trials; ++i) {
        SimRobot r;
        boot(r);
        r.receive("*rice#");
        r.run(300 + rng() % 9000); // somewhere in the scoop or the carry
        if (r.robot().state() == proto::State::AtMouth)
            continue;
        r.receive(std::string(1, char(proto::kRtStop)));
        r.runUntil([&] { return r.pendingToRobot() == 0; }, 10);
        uint32_t arrived = r.lastByteDeliveredAt();
        // The horns lag their pulses a little; they stand still once within half a degree.
        uint32_t settled = 0;
        for (uint32_t t = 0; t < 1000; ++t) {
            r.run(1);
            double lag = 0;
            for (uint8_t j = 0; j < proto::kJoints; ++j)
                lag = std::max(lag, std::fabs(r.physical(j) - r.pulse(j)));
            if (lag < 5 && settled == 0)
                settled = r.now() - arrived;
        }
        uint32_t last = r.lastPulseChangeAt();
        wire.add(last > arrived ? double(last - arrived) : 0.0);
        horn.add(double(settled));
    }
    size_t late = size_t(std::count_if(wire.v.begin(), wire.v.end(), [](double x) { return x > 0; }));
    std::printf("stop latency (STOP byte in -> last pulse change), %zu trials: a pulse changed after "
                "the byte in %zu, at most %.0f ms after it (rule: within one 20 ms frame)\n",
                wire.v.size(), late, wire.max());
    std::printf("stop to horns still (simulated servos within 0.5 deg of their pulse): mean %.1f ms, "
                "max %.1f ms\n", horn.mean(), horn.max());
}

void commandLatency(const char *label, const std::string &phrase, int trials)
{
    Stats s;
    for (int i = 0; i < trials; ++i) {
        SimRobot r;
        boot(r);
        r.run(uint32_t(i * 7 % 20)); // every phase against the servo frame
        r.receive(phrase);
        r.runUntil([&] { return r.pendingToRobot() == 0; }, 1000);
        uint32_t end = r.lastByteDeliveredAt();
        uint32_t before = r.lastPulseChangeAt();
        r.runUntil([&] { return r.lastPulseChangeAt() != before; }, 5000);
        s.add(double(r.lastPulseChangeAt() - end));
    }
    std::printf("command latency, %s: mean %.0f ms, min %.0f ms, max %.0f ms (paper: mean 1030 ms, "
                "best 930 ms)\n", label, s.mean(), s.min(), s.max());
}

void telemetry()
{
    SimRobot r;
    boot(r);
    r.receive("$T 20\n");
    r.run(500);
    r.takeSent();
    r.receive("*rice#"); // moving, so every line differs
    r.run(10000);
    std::string out = r.takeSent();
    size_t lines = 0, bytes = 0, pos = 0;
    while ((pos = out.find('<', pos)) != std::string::npos) {
        size_t nl = out.find('\n', pos);
        if (nl == std::string::npos)
            break;
        ++lines;
        bytes += nl - pos + 1;
        pos = nl;
    }
    double perSecond = double(bytes) / 10.0;
    std::printf("telemetry: %.1f lines/s, %.0f bytes/s = %.1f%% of a 9600-baud line (960 bytes/s)\n",
                double(lines) / 10.0, perSecond, perSecond / 9.60);
}

// Worst |pitch - start pitch| along a sequence of poses.
double worstTilt(const Settings &s, const std::vector<std::array<int16_t, 6>> &path)
{
    double start = armHeights(s, path.front().data()).pitch / 10.0, worst = 0;
    for (const auto &p : path)
        worst = std::max(worst, std::fabs(armHeights(s, p.data()).pitch / 10.0 - start));
    return worst;
}

void spoonPitch()
{
    SimRobot r;
    boot(r);
    const Settings &s = r.robot().settings();
    std::array<int16_t, 6> lift{}, mouth{};
    for (int j = 0; j < 6; ++j) {
        lift[j] = s.pose(proto::bowlSlot(0, proto::Lift))[j];
        mouth[j] = s.pose(proto::kSlotMouth)[j];
    }
    // Ours: the firmware's own motion, frame by frame.
    Motion m;
    m.begin(lift.data());
    m.moveTo(mouth.data(), uint16_t(s.value(proto::Setting::Speed)), 9);
    std::vector<std::array<int16_t, 6>> ours{lift};
    while (m.moving()) {
        m.step();
        std::array<int16_t, 6> p{};
        std::copy(m.output(), m.output() + 6, p.begin());
        ours.push_back(p);
    }
    // Braccio library: whole degrees, each joint one degree closer per step.
    std::vector<std::array<int16_t, 6>> braccio{lift};
    std::array<int16_t, 6> p = lift;
    for (int j = 0; j < 6; ++j)
        p[j] = int16_t(p[j] / 10 * 10);
    bool moving = true;
    while (moving) {
        moving = false;
        for (int j = 0; j < 6; ++j) {
            int goal = mouth[j] / 10 * 10;
            if (p[j] != goal) {
                p[j] = int16_t(p[j] + (goal > p[j] ? 10 : -10));
                moving = true;
            }
        }
        braccio.push_back(p);
    }
    std::printf("spoon pitch, bowl 1 lift -> mouth: ours worst %.2f deg over %.2f s; Braccio-library "
                "stepping worst %.1f deg over %.2f-%.2f s (10-30 ms steps)\n",
                worstTilt(s, ours), double(ours.size() - 1) * 0.020, worstTilt(s, braccio),
                double(braccio.size() - 1) * 0.010, double(braccio.size() - 1) * 0.030);
}

// Each default bowl ordered by voice at factory settings, frame by frame (cycle_trace.h).
void orderToMouth()
{
    std::printf("order to spoon at the mouth, factory settings and poses (was 9.9 s; paper about 7 s; "
                "Braccio-library sketch 5.7 s):\n");
    for (uint8_t bowl0 = 0; bowl0 < 3; ++bowl0) {
        SimRobot r;
        boot(r);
        const Settings &s = r.robot().settings();
        const std::string food = s.foods[bowl0];
        sim::Trace tr = sim::traceOrder(r, "*" + food + "#", proto::State::AtMouth, 60000);
        sim::Figures f = sim::measure(s, tr);
        std::printf("  bowl %d (*%s#): at the mouth %.2f s; first servo change %.0f ms, 2 degrees %.0f ms; "
                    "carrying: worst pitch %.2f deg, worst effective tilt %.2f deg; full stops on the way %d "
                    "(dip, scoop); arrival spread %d frames; fastest joint %.0f deg/s, hardest %.0f deg/s^2, "
                    "largest speed step in a frame %.1f deg/s; final approach fastest %.1f deg/s; "
                    "tip beyond the mouth %.2f in; within the last %.0f in of depth %.2f in from the "
                    "approach line; the tip's fastest in the mouth zone %.1f in/s, on the final approach %.1f in/s\n",
                    bowl0 + 1, food.c_str(), f.toMouth, f.firstChange, f.twoDegrees, f.worstPitch, f.worstTilt,
                    f.fullStops, f.arrivalSpread, f.fastestJoint, f.hardestJoint, f.speedStep, f.approachSpeed,
                    f.overshoot, sim::kFinalInches, f.lineDeviation, f.zoneTipSpeed, f.approachTipSpeed);
    }
}

void simSpeed()
{
    SimRobot r;
    auto t0 = std::chrono::steady_clock::now();
    r.run(60000);
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("simulation on this machine: 60 s of robot time in %.3f s (%.0fx real time)\n", wall, 60.0 / wall);
}

} // namespace

int main(int argc, char **argv)
{
    int trials = argc > 1 ? std::atoi(argv[1]) : 200;
    stopLatency(trials);
    commandLatency("'*rice#' (terminated)", "*rice#", 40);
    commandLatency("'rice' (no terminator, 200 ms pause)", "rice", 40);
    telemetry();
    spoonPitch();
    orderToMouth();
    simSpeed();
    return 0;
}
