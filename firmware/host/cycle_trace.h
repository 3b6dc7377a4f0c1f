// cycle_trace.h - a feeding cycle recorded frame by frame on the simulated robot, and the
// figures of issue "faster and still level" taken from it: spoonful-bench prints them and
// tests/firmware/tst_motion asserts them. Simulated time only.
//
// The spoon's effective tilt is what the food feels: the angle between the spoon bowl's normal
// and g minus the tip's acceleration. The acceleration is the second difference of the tip's
// position over +-kTiltFrames frames (100 ms): the servos turn smoothly between pulses, while a
// one-frame difference would mostly measure the tenth-of-a-degree rounding of the pulses.
#ifndef SPOONFUL_HOST_CYCLE_TRACE_H
#define SPOONFUL_HOST_CYCLE_TRACE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "../spoonful/src/kinematics.h"
#include "sim_robot.h"

namespace spoonful {
namespace sim {

struct TracedFrame {
    uint32_t t;       // ms on the virtual clock, when the frame's pulses were latched
    proto::State state;
    std::array<int16_t, proto::kJoints> pose;
    uint16_t framesLeft; // of the move under way (Motion): it grows where a move starts
};

struct TipState {
    double x, y, z;    // inches, frame {0}
    double pitch;      // degrees
    double nx, ny, nz; // the spoon bowl's normal (bowl up)
    double heading;    // the base's bearing, radians
};

inline TipState tipOf(const Settings &s, const int16_t *pose)
{
    const double d2r = M_PI / 180.0;
    double t[4];
    for (uint8_t j = 0; j < 4; ++j)
        t[j] = dhTenths(s, j, pose[j]) / 10.0 * d2r;
    const double a = t[1], b = t[1] + t[2], c = t[1] + t[2] + t[3];
    const double r = 5 * std::cos(a) + 5 * std::cos(b) + 12 * std::cos(c);
    TipState p;
    p.heading = t[0];
    p.x = r * std::cos(t[0]);
    p.y = r * std::sin(t[0]);
    p.z = 3 + 5 * std::sin(a) + 5 * std::sin(b) + 12 * std::sin(c);
    p.pitch = c / d2r;
    p.nx = -std::sin(c) * std::cos(t[0]);
    p.ny = -std::sin(c) * std::sin(t[0]);
    p.nz = std::cos(c);
    return p;
}

struct Trace {
    uint32_t phraseEnd = 0;    // the last byte of the order reached the robot
    std::vector<TracedFrame> frames;
};

// Sends `order` to an idle robot and records every frame until `until` (or maxMs).
inline Trace traceOrder(SimRobot &r, const std::string &order, proto::State until, uint32_t maxMs)
{
    Trace tr;
    r.receive(order);
    uint32_t lastFrame = r.frames();
    auto record = [&] {
        tr.frames.push_back({r.now(), r.robot().state(), {}, r.robot().motion().framesLeft()});
        for (uint8_t j = 0; j < proto::kJoints; ++j)
            tr.frames.back().pose[j] = r.pulse(j);
    };
    record();
    bool delivered = false;
    int after = 0;
    for (uint32_t ms = 0; ms < maxMs; ++ms) {
        r.run(1);
        if (!delivered && r.pendingToRobot() == 0) {
            delivered = true;
            tr.phraseEnd = r.lastByteDeliveredAt();
        }
        if (r.frames() != lastFrame) {
            lastFrame = r.frames();
            record();
            if (r.robot().state() == until && ++after > 3)
                break; // and a few frames more, to see the arm stand
        }
    }
    return tr;
}

constexpr int kTiltFrames = 5;
constexpr double kG = 386.09; // in/s^2

struct Figures {
    double toMouth = -1;       // s from the order's last byte to the spoon at the mouth
    double firstChange = -1;   // ms to the first servo change
    double twoDegrees = -1;    // ms until a joint has turned 2 degrees
    double worstPitch = 0;     // degrees from level while carrying
    double worstTilt = 0;      // effective tilt while carrying
    int fullStops = 0;         // the arm stands still on the way (a frame with no change)
    int arrivalSpread = 0;     // frames between the joints' arrivals at a stop (worst)
    double fastestJoint = 0;   // deg/s, over kTiltFrames-frame spans
    double hardestJoint = 0;   // deg/s^2, the same
    double approachSpeed = 0;  // deg/s, fastest joint while Approaching
    double speedStep = 0;      // deg/s: the largest change of a joint's speed in one frame
    double overshoot = -1e9;   // in: deepest point of the tip beyond the mouth, towards the person
    double lineDeviation = 0;  // in: farthest from the final approach's line within its last 3 in
    double zoneTipSpeed = 0;   // in/s: the tip's fastest in the mouth zone on the way in (carry, approach)
    double approachTipSpeed = 0; // in/s: the tip's fastest while Approaching
};
constexpr double kFinalInches = 3.0;

inline Figures measure(const Settings &s, const Trace &tr)
{
    Figures f;
    const auto &fr = tr.frames;
    const size_t n = fr.size();
    if (n < 2 * kTiltFrames + 2)
        return f;
    const auto start = fr.front().pose;
    for (const auto &x : fr) {
        int far = 0;
        for (uint8_t j = 0; j < proto::kJoints; ++j)
            far = std::max(far, std::abs(x.pose[j] - start[j]));
        if (far > 0 && f.firstChange < 0)
            f.firstChange = double(x.t) - tr.phraseEnd;
        if (far >= 20 && f.twoDegrees < 0)
            f.twoDegrees = double(x.t) - tr.phraseEnd;
        if (x.state == proto::State::AtMouth && f.toMouth < 0)
            f.toMouth = (double(x.t) - tr.phraseEnd) / 1000.0;
    }
    std::vector<TipState> tip(n);
    for (size_t k = 0; k < n; ++k)
        tip[k] = tipOf(s, fr[k].pose.data());
    const double h = kTiltFrames * 0.020;
    for (size_t k = 0; k < n; ++k) {
        if (fr[k].state != proto::State::Carrying && fr[k].state != proto::State::Approaching)
            continue;
        f.worstPitch = std::max(f.worstPitch, std::fabs(tip[k].pitch));
        if (k < size_t(kTiltFrames) || k + kTiltFrames >= n)
            continue;
        const TipState &a = tip[k - kTiltFrames], &b = tip[k], &c = tip[k + kTiltFrames];
        const double ax = (a.x - 2 * b.x + c.x) / (h * h), ay = (a.y - 2 * b.y + c.y) / (h * h),
                     az = (a.z - 2 * b.z + c.z) / (h * h);
        // g minus the acceleration, as "up" for the food: (a_x, a_y, g + a_z).
        const double ux = ax, uy = ay, uz = kG + az;
        const double cosine = (ux * b.nx + uy * b.ny + uz * b.nz) / std::sqrt(ux * ux + uy * uy + uz * uz);
        f.worstTilt = std::max(f.worstTilt, std::acos(std::min(1.0, cosine)) * 180.0 / M_PI);
    }
    // Speeds over spans, per joint; speed steps frame to frame over the same spans.
    auto speed = [&](size_t k, uint8_t j) { // deg/s over the span ending at frame k
        return (fr[k].pose[j] - fr[k - kTiltFrames].pose[j]) / 10.0 / h;
    };
    for (size_t k = kTiltFrames; k < n; ++k) {
        for (uint8_t j = 0; j < proto::kJoints; ++j) {
            const double v = speed(k, j);
            f.fastestJoint = std::max(f.fastestJoint, std::fabs(v));
            if (fr[k].state == proto::State::Approaching && fr[k - kTiltFrames].state == proto::State::Approaching)
                f.approachSpeed = std::max(f.approachSpeed, std::fabs(v));
            if (k >= size_t(2 * kTiltFrames))
                f.hardestJoint = std::max(f.hardestJoint, std::fabs(v - speed(k - kTiltFrames, j)) / h);
            if (k > size_t(kTiltFrames))
                f.speedStep = std::max(f.speedStep, std::fabs(v - speed(k - 1, j)));
        }
    }
    // Stops: a move that arrives holds its pose for a frame (Motion: the arrival is the frame
    // its last pulse is on the wire); a passed via pose never does. At each stop before the
    // mouth, and at the mouth, the joints that the last move took there (from the frame it
    // began) arrive within 2% of their travel in it together.
    for (size_t k = 2; k < n; ++k) {
        if (fr[k].pose != fr[k - 1].pose || fr[k - 1].pose == fr[k - 2].pose || (fr[k - 1].framesLeft != 0 && fr[k - 1].framesLeft <= fr[k - 2].framesLeft))
            continue; // (a frame of rounding to the same tenths on the way is no arrival)
        if (fr[k].state != proto::State::AtMouth)
            ++f.fullStops;
        const size_t at = k - 1;
        size_t moveStart = 0;
        for (size_t b = at; b > 0; --b)
            if (fr[b].framesLeft > fr[b - 1].framesLeft) {
                moveStart = b - 1;
                break;
            }
        int first = int(at), last = 0;
        for (uint8_t j = 0; j < proto::kJoints; ++j) {
            const int travel = std::abs(fr[at].pose[j] - fr[moveStart].pose[j]);
            if (travel < 20)
                continue;
            size_t arrive = at;
            while (arrive > moveStart && std::abs(fr[at].pose[j] - fr[arrive - 1].pose[j]) * 50 <= travel)
                --arrive;
            first = std::min(first, int(arrive));
            last = std::max(last, int(arrive));
        }
        if (last >= first)
            f.arrivalSpread = std::max(f.arrivalSpread, last - first);
    }
    // The tip's speed over the same spans, in the mouth zone (kinematics.h nearMouth) and on the
    // final approach.
    for (size_t k = kTiltFrames; k < n; ++k) {
        const proto::State st = fr[k].state;
        if (st != proto::State::Carrying && st != proto::State::Approaching)
            continue;
        const TipState &a = tip[k - kTiltFrames], &b = tip[k];
        const double v = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (b.z - a.z) * (b.z - a.z)) / h;
        if (nearMouth(s, fr[k].pose.data()))
            f.zoneTipSpeed = std::max(f.zoneTipSpeed, v);
        if (st == proto::State::Approaching)
            f.approachTipSpeed = std::max(f.approachTipSpeed, v);
    }
    // The final approach: the line through the mouth's tip along the way the person faces (the
    // mouth pose's heading, level). u is the depth along it (0 at the mouth, > 0 beyond it).
    const TipState m = tipOf(s, s.pose(proto::kSlotMouth));
    const double hx = std::cos(m.heading), hy = std::sin(m.heading);
    for (size_t k = 0; k < n; ++k) {
        const double dx = tip[k].x - m.x, dy = tip[k].y - m.y, dz = tip[k].z - m.z;
        const double u = dx * hx + dy * hy;
        f.overshoot = std::max(f.overshoot, u);
        if (u >= -kFinalInches) {
            const double side = -dx * hy + dy * hx;
            f.lineDeviation = std::max(f.lineDeviation, std::sqrt(side * side + dz * dz));
        }
    }
    return f;
}

} // namespace sim
} // namespace spoonful

#endif
