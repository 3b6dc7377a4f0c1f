// motion.cpp - see motion.h.
#include "codegen.h" // first: see codegen.h
#include "motion.h"

#include <string.h>

namespace spoonful {

namespace {

// 16 bits hold any two int16_t's distance: unsigned, so that it wraps rather than overflows.
uint16_t absDiff(int16_t a, int16_t b)
{
    uint16_t ua = static_cast<uint16_t>(a), ub = static_cast<uint16_t>(b);
    return static_cast<uint16_t>(a < b ? ub - ua : ua - ub);
}

// A trapezoidal profile in whole numbers: at frame k of n, with ramps of r frames and
// m = n - r, the way done is k^2 while speeding up, r (2k - r) at full speed and 2rm - (n-k)^2
// while slowing down, out of 2rm. No division at all; r <= 63 and m <= 5 * 1800 / 4 keep 2rm
// under 2^31 / 1800, so that a joint's 1800 tenths times it fits 32 bits.
__attribute__((noinline)) uint32_t wayDone(uint16_t k, uint16_t n, uint16_t r)
{
    // 16-bit factors, 32-bit products: the Uno's cheapest multiplication that fits. The factors
    // are picked first, so that the code multiplies in one place (and the whole in another).
    const uint16_t m = static_cast<uint16_t>(n - r);
    uint16_t x = static_cast<uint16_t>(n - k), y = x; // slowing down: whole - (n-k)^2
    if (k >= n) {
        x = static_cast<uint16_t>(2u * r); // the whole
        y = m;
    } else if (k <= r) {
        x = y = k;
    } else if (k <= m) {
        x = r;
        y = static_cast<uint16_t>(2u * k - r);
    } else {
        return static_cast<uint32_t>(2u * r) * m - static_cast<uint32_t>(x) * y;
    }
    return static_cast<uint32_t>(x) * y;
}

// The largest of the joints' distances between two poses.
uint16_t farthest(const int16_t *a, const int16_t *b)
{
    uint16_t far = 0;
    for (uint8_t j = 0; j < proto::kJoints; ++j) {
        uint16_t d = absDiff(a[j], b[j]);
        if (d > far)
            far = d;
    }
    return far;
}

// A pose copied as one run of bytes: a smaller loop than word by word.
void copy(int16_t *dst, const int16_t *src) { memcpy(dst, src, 2 * proto::kJoints); }

} // namespace

// In sign and magnitude: |b - a| fits 16 bits unsigned, so a 16 x 32-bit product and an unsigned
// division, truncated towards zero as the signed one was. The same value, and 58 B less of the
// Uno's flash: no 32 x 32-bit multiplication linked in, nor (with scaledSin's) signed division.
__attribute__((noinline)) int16_t partWay(int16_t a, int16_t b, uint32_t part, uint32_t whole)
{
    const uint16_t q = static_cast<uint16_t>(absDiff(a, b) * part / whole);
    return static_cast<int16_t>(b < a ? a - q : a + q);
}

void Motion::timing(uint16_t travel, uint16_t degPerS, uint16_t &frames, uint16_t &ramp)
{
    if (degPerS == 0)
        degPerS = 1;
    // In frames of 20 ms: at full speed the move takes m = (travel/10) / speed / 0.02 =
    // 5 travel / speed. The ramps of r frames accelerate by speed / (r 0.02 s), the bound the
    // caller chose; a move too short to reach full speed is a triangle of r' = sqrt(m r) frames
    // each way, which keeps that bound.
    // 16 bits hold it all (no 32-bit arithmetic on the Uno): travel is at most a joint's 1800
    // tenths, so m <= 9000, and the triangle's m r is below r^2 < 2^16 (r is 8 bits).
    uint16_t m = static_cast<uint16_t>((5u * travel + degPerS - 1) / degPerS);
    uint16_t r = ramp;
    if (m < r) {
        const uint16_t need = static_cast<uint16_t>(m * r);
        for (r = 1; r * r < need;)
            ++r;
        m = r;
    }
    frames = static_cast<uint16_t>(r + m);
    ramp = static_cast<uint16_t>(r);
}

uint16_t Motion::profileFrames(uint16_t maxTravel, uint16_t degPerS, uint16_t rampFrames)
{
    timing(maxTravel, degPerS, maxTravel, rampFrames);
    return maxTravel;
}

void Motion::begin(const int16_t pose[proto::kJoints])
{
    copy(out_, pose);
    copy(shown_, pose);
    copy(to_, pose);
    copy(from_, pose);
    mode_ = Mode::Still;
}

void Motion::moveTo(const int16_t target[proto::kJoints], uint16_t degPerS, uint8_t rampFrames,
                    uint8_t passBelow)
{
    uint16_t left = 0;
    if (handover()) { // pass the via pose: the present move runs on, this one starts from its end
        copy(from_, via_);
        copy(via_, to_);
        framesA_ = frames_;
        frameA_ = frame_;
        rampA_ = ramp_;
        left = static_cast<uint16_t>(frames_ - frame_);
    } else {
        copy(from_, out_);
        copy(via_, out_);
        framesA_ = frameA_ = 0;
    }
    uint16_t travel = farthest(target, via_);
    copy(to_, target);
    ramp_ = rampFrames;
    timing(travel, degPerS, frames_, ramp_);
    if (frames_ < left)
        frames_ = left; // every joint arrives together, at the end of the later move (slower)
    frame_ = 0;
    passBelow_ = passBelow;
    mode_ = travel == 0 && left == 0 ? Mode::Still : Mode::Profile;
}

bool Motion::handover() const
{
    // lastStep_ < passBelow_ holds for no passBelow_ of 0 (no via pose).
    return mode_ == Mode::Profile && frameA_ >= framesA_ && frames_ - frame_ <= ramp_ &&
           lastStep_ < passBelow_; // slowing down for the via
}

void Motion::track(const int16_t target[proto::kJoints], uint16_t degPerS)
{
    copy(to_, target);
    // tenths per 20 ms frame = degPerS * 10 / 50
    trackStep_ = static_cast<uint16_t>(degPerS / 5 > 0 ? degPerS / 5 : 1);
    mode_ = Mode::Track;
}

void Motion::hold()
{
    copy(out_, shown_);
    copy(to_, shown_);
    mode_ = Mode::Still;
}

// Out of line: inlined by LTO it cost 310 bytes more of the Uno's flash (build.sh).
__attribute__((noinline)) bool Motion::step()
{
    copy(shown_, out_); // what was written last frame is on the wire now
    idle_ = mode_ == Mode::Still;
    if (mode_ == Mode::Profile && frame_ >= frames_) {
        mode_ = Mode::Still; // the last pulse is on the wire: arrived
        return true;
    }
    if (mode_ == Mode::Profile) {
        if (frameA_ < framesA_)
            ++frameA_;
        ++frame_;
        uint32_t wholeA = wayDone(framesA_, framesA_, rampA_), doneA = wayDone(frameA_, framesA_, rampA_);
        uint32_t whole = wayDone(frames_, frames_, ramp_), done = wayDone(frame_, frames_, ramp_);
        for (uint8_t j = 0; j < proto::kJoints; ++j) {
            out_[j] = partWay(via_[j], to_[j], done, whole);
            if (doneA < wholeA) // the passed move still runs
                out_[j] = static_cast<int16_t>(out_[j] + partWay(from_[j], via_[j], doneA, wholeA) - via_[j]);
        }
        uint16_t far = farthest(out_, shown_);
        lastStep_ = static_cast<uint8_t>(far > 255 ? 255 : far);
        return false;
    }
    if (mode_ == Mode::Track) {
        uint16_t far = farthest(to_, out_);
        if (far <= trackStep_) {
            copy(out_, to_);
            mode_ = Mode::Still;
            return true;
        }
        for (uint8_t j = 0; j < proto::kJoints; ++j)
            out_[j] = partWay(out_[j], to_[j], trackStep_, far); // trackStep_ < far: short of to_
    }
    return false;
}

} // namespace spoonful
