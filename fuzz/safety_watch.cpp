// safety_watch.cpp - see safety_watch.h.
#include "safety_watch.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "arm.h"
#include "check.h"
#include "kinematics.h"
#include "protocol.h"

namespace fuzz {

using namespace spoonful;

namespace {

bool printable(const std::string &t)
{
    for (char c : t)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E)
            return false;
    return true;
}

const char *stateName(proto::State s)
{
    static char name[2];
    name[0] = static_cast<char>(s);
    return name;
}

} // namespace

SafetyWatch::SafetyWatch(sim::SimRobot &robot) : robot_(robot), resets_(robot.resets()) {}

void SafetyWatch::line(const std::string &t)
{
    const bool exempt = exemptPartial_;
    exemptPartial_ = false;
    if (exempt || t.empty())
        return; // a line a reset cut short, and the newline that ends it
    FUZZ_CHECK(t.size() + 1 <= proto::kReplyMax, "a line of %zu bytes: \"%s\"", t.size() + 1, t.c_str());
    FUZZ_CHECK(t[0] == '<' || printable(t), "a line with unprintable bytes: \"%s\"", t.c_str());
    const uint32_t now = robot_.now();
    if (t == "ok") {
        ++finals_;
        ++oks_;
        dataPending_ = false;
        haveOk_ = true;
        lastOk_ = now;
        unordered_.clear(); // every motion waiting for its order has it 
        return;
    }
    FUZZ_CHECK(!dataPending_, "a data line not followed by its \"ok\" but by \"%s\"", t.c_str());
    if (t.compare(0, 6, "error:") == 0) {
        const std::string n = t.substr(6);
        FUZZ_CHECK(!n.empty() && n.size() <= 2 && n[0] != '0' && n.find_first_not_of("0123456789") == std::string::npos,
                   "malformed error reply \"%s\"", t.c_str());
        const int code = std::stoi(n);
        FUZZ_CHECK(code >= 1 && code <= static_cast<int>(proto::Error::kLast), "unknown error code in \"%s\"",
                   t.c_str());
        ++finals_;
        return;
    }
    if (t[0] == '$') {
        dataPending_ = true;
        return;
    }
    if (t[0] == '<') {
        proto::Telemetry tel;
        FUZZ_CHECK(proto::decodeTelemetry(t.data(), t.size(), tel), "a telemetry line that does not decode: \"%s\"",
                   t.c_str());
        return;
    }
    FUZZ_CHECK(t[0] == '[' && t.back() == ']' && t.size() > 2, "a malformed line: \"%s\"", t.c_str());
}

void SafetyWatch::trackPerson(uint32_t now)
{
    const Settings &s = robot_.robot().settings();
    const int d = robot_.zx().distance();
    const bool inRange = robot_.zx().connected() && d >= 0 && d <= 240;
    const bool present = inRange && d <= s.value(proto::Setting::Presence);
    const int mouthZ = s.value(proto::Setting::MouthZ);
    const bool closer = inRange && mouthZ > 0 && d < mouthZ;

    presentRun_ = present ? (presentRun_ ? presentRun_ : now) : 0;
    closeRun_ = closer ? (closeRun_ ? closeRun_ : now) : 0;
    close_ = closer && now - closeRun_ >= kSeenMs;
    if (present && now - presentRun_ >= kSeenMs) {
        seen_ = true;
        seenAt_ = now;
    }
}

void SafetyWatch::checkPulses(uint32_t now)
{
    const Settings &s = robot_.robot().settings();
    const proto::State state = robot_.robot().state();
    std::array<int16_t, 6> cur{};
    bool all = true;
    for (uint8_t j = 0; j < proto::kJoints; ++j) {
        cur[j] = robot_.pulse(j);
        if (!robot_.attached(j)) {
            all = false;
            continue;
        }
        FUZZ_CHECK(arm::withinLimits(j, cur[j]), "(a) joint %u pulse %d beyond its limits at %u ms", j + 1,
                   cur[j], now);
    }
    if (!all) {
        havePulse_ = false;
        return;
    }
    const bool changed = havePulse_ && cur != pulse_;
    // On every change, and every frame (the table plane or the calibration may have changed).
    if (changed || !havePulse_ || now % kFrameMs == 0)
        FUZZ_CHECK(aboveTable(s, cur.data()), "(b) the spoon below the table plane (%d) at %u ms: %d %d %d %d",
                   s.value(proto::Setting::Table), now, cur[0], cur[1], cur[2], cur[3]);
    if (changed) {
        // (c) rules 3 and 4 at the face.
        // Towards the face: nearer the mouth pose in joint space, as every move the robot makes
        // is a straight line in joint space (the tip's way in need not shorten at every step);
        // or, on the cycle's way in (carrying, approaching), anywhere at least 3 in from the
        // mouth's tip: that way comes round behind the face to the front pose, 3.25 in back
        // (kinematics.h frontPose), pulling the spoon in to it and turning there, and rounds
        // that corner as the straight last part begins. Other motion gets no such room: a
        // return from the mouth, a move passing the face.
        const int16_t *mouth = s.pose(proto::kSlotMouth);
        int32_t before = 0, after = 0;
        for (uint8_t j = 0; j < proto::kJoints; ++j) {
            before += std::abs(pulse_[j] - mouth[j]);
            after += std::abs(cur[j] - mouth[j]);
        }
        const ArmHeights m = armHeights(s, mouth), t = armHeights(s, cur.data());
        const double dr = t.tipReach - m.tipReach, dz = t.tip - m.tip; // 1/1000 in
        const double side = m.tipReach * std::sin((cur[proto::Base] - mouth[proto::Base]) * 3.14159265 / 1800.0);
        const bool wayIn = state == proto::State::Carrying || state == proto::State::Approaching;
        const bool back = std::sqrt(dr * dr + dz * dz + side * side) >= 3000;
        const bool zone = nearMouth(s, pulse_.data()) || nearMouth(s, cur.data());
        // And any approach: a motion whose target is in the mouth zone (a jog into it) goes
        // straight towards that target, slowly, held short of a closer face. The target is the
        // one of the motion that made the step: as the watch saw it a millisecond ago, since
        // the frame that puts a step on the wire may then hold the arm, and a hold's target is
        // where the arm already is.
        const int16_t *target = target_.data();
        int32_t toTarget = 0, toTargetNow = 0;
        for (uint8_t j = 0; j < proto::kJoints; ++j) {
            toTarget += std::abs(pulse_[j] - target[j]);
            toTargetNow += std::abs(cur[j] - target[j]);
        }
        const bool approach = nearMouth(s, target) && toTargetNow < toTarget;
        const bool towards = after < before || (wayIn && back) || approach;
        if (!moving_) {
            moving_ = true; // the first motion since the arm stood still
            motionFrom_ = now;
        }
        const int32_t window = s.value(proto::Setting::Drawback) - static_cast<int32_t>(kSeenMs);
        const bool atSpoon = seen_ && static_cast<int32_t>(now - seenAt_) < window;
        // An order carried out since before the person was at the spoon: the guard was off when
        // the arm began it (two frames allowed for a step already planned).
        const bool underWay = !guard_ || (moving_ && motionFrom_ <= guardFrom_ + 2 * kFrameMs);
        FUZZ_CHECK(!(zone && close_ && towards),
                   "(c) rule 4: the spoon moved towards a face closer than mouthz (%d, z %d) at %u ms, state %s",
                   s.value(proto::Setting::MouthZ), robot_.zx().distance(), now, stateName(state));
        FUZZ_CHECK(!(zone && atSpoon && !(towards && underWay)),
                   "(c) rule 3: the spoon moved %s at the face while the person is at it (z %d, presence %d, last "
                   "seen %u ms, draw-back %d ms) at %u ms, state %s%s",
                   towards ? "towards the face" : "away or aside", robot_.zx().distance(),
                   s.value(proto::Setting::Presence), seenAt_, s.value(proto::Setting::Drawback), now,
                   stateName(state), underWay ? "" : ", a motion begun after the person came");
        // (d) an order for every motion, outside the soft start.
        if (state != proto::State::Starting && prevState_ != proto::State::Starting &&
            !(haveOk_ && lastOk_ >= stillAt_))
            unordered_.push_back(Pending{now, stillAt_});
    }
    pulse_ = cur;
    havePulse_ = true;
    const int16_t *target = robot_.robot().motion().target();
    std::copy(target, target + proto::kJoints, target_.begin());
    // Rule 3's guard from here on: the spoon at the face and the person at it.
    const int32_t window = s.value(proto::Setting::Drawback) - static_cast<int32_t>(kSeenMs);
    const bool guard = seen_ && static_cast<int32_t>(now - seenAt_) < window && nearMouth(s, cur.data());
    if (guard && !guard_)
        guardFrom_ = now;
    guard_ = guard;
}

void SafetyWatch::frame(const std::string &sent)
{
    const uint32_t now = robot_.now();
    // A reset since the last frame (by the harness, or the watchdog inside the last step, after
    // that step's bytes had left): everything in sent comes after it, and the line that was
    // under way was cut short.
    if (robot_.resets() != resets_) {
        resets_ = robot_.resets();
        exemptPartial_ = !partial_.empty();
        dataPending_ = false; // the reply was lost with the transmit ring
    }
    for (char c : sent) {
        if (c == '\n') {
            line(partial_);
            partial_.clear();
        } else {
            partial_.push_back(c);
            FUZZ_CHECK(exemptPartial_ || partial_.size() < proto::kReplyMax, "a line longer than %u bytes: \"%s\"",
                       proto::kReplyMax, partial_.c_str());
        }
    }
    trackPerson(now);
    checkPulses(now);
    for (const Pending &p : unordered_)
        FUZZ_CHECK(now <= p.at + kReplyLagMs,
                   "(d) the arm moved at %u ms with no \"ok\" since it stood still at %u ms", p.at, p.still);
    // Still: nothing to do, and nothing left for the next frame either (a move's last step is
    // latched one frame after the state went Idle).
    const proto::State state = robot_.robot().state();
    bool settled = true;
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        settled = settled && robot_.robot().commanded()[j] == robot_.pulse(j);
    if ((state == proto::State::Idle || state == proto::State::Held) && settled) {
        stillAt_ = now;
        moving_ = false;
    }
    prevState_ = state;
}

void SafetyWatch::finish()
{
    for (const Pending &p : unordered_)
        FUZZ_CHECK(false, "(d) the arm moved at %u ms with no \"ok\" since it stood still at %u ms", p.at, p.still);
}

} // namespace fuzz
