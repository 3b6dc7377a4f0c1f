// motion.cpp - see motion.h.
#include "motion.h"

namespace spoonful {

namespace {

uint16_t absDiff(int16_t a, int16_t b)
{
    int32_t d = static_cast<int32_t>(a) - b;
    return static_cast<uint16_t>(d < 0 ? -d : d);
}

// Minimum-jerk position at s = k/n, in 1/32768ths, in 32-bit integers (64-bit arithmetic
// would cost the Uno half a kilobyte of flash). The last product drops three bits of the
// polynomial's 19 to stay in range: far below a tenth of a degree.
int32_t profileQ15(uint16_t k, uint16_t n)
{
    int32_t s = static_cast<int32_t>((static_cast<uint32_t>(k) << 15) / n);
    int32_t s2 = (s * s) >> 15;
    int32_t s3 = (s2 * s) >> 15;
    int32_t inner = 10 * 32768 - 15 * s + 6 * s2; // 10 - 15 s + 6 s^2, at most 10 in Q15
    return (s3 * (inner >> 3)) >> 12;
}

int16_t lerpQ15(int16_t a, int16_t b, int32_t q)
{
    int32_t d = static_cast<int32_t>(b) - a; // |d| <= 1800, so d * q fits in 32 bits
    int32_t v = d * q;
    v = (v >= 0 ? v + 16384 : v - 16384) / 32768; // round half away from zero
    return static_cast<int16_t>(a + v);
}

void copy(int16_t *dst, const int16_t *src)
{
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        dst[j] = src[j];
}

} // namespace

uint16_t Motion::profileFrames(uint16_t maxTravel, uint16_t degPerS)
{
    if (degPerS == 0)
        degPerS = 1;
    // The profile peaks at 1.875x its mean speed: T = 1.875 * travel / speed.
    // frames = T / 20 ms = 1.875 * (travel/10) / speed / 0.02 = 9.375 * travel / speed.
    uint32_t frames = (static_cast<uint32_t>(maxTravel) * 75 + 8u * degPerS - 1) / (8u * degPerS);
    if (frames < 1)
        frames = 1;
    if (frames > 60000u)
        frames = 60000u;
    return static_cast<uint16_t>(frames);
}

void Motion::begin(const int16_t pose[proto::kJoints])
{
    copy(out_, pose);
    copy(shown_, pose);
    copy(to_, pose);
    copy(from_, pose);
    mode_ = Mode::Still;
}

void Motion::moveTo(const int16_t target[proto::kJoints], uint16_t degPerS)
{
    uint16_t travel = 0;
    for (uint8_t j = 0; j < proto::kJoints; ++j) {
        uint16_t d = absDiff(target[j], out_[j]);
        if (d > travel)
            travel = d;
    }
    copy(from_, out_);
    copy(to_, target);
    frames_ = profileFrames(travel, degPerS);
    frame_ = 0;
    mode_ = travel == 0 ? Mode::Still : Mode::Profile;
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

bool Motion::step()
{
    copy(shown_, out_); // what was written last frame is on the wire now
    if (mode_ == Mode::Profile) {
        ++frame_;
        int32_t q = profileQ15(frame_, frames_);
        for (uint8_t j = 0; j < proto::kJoints; ++j)
            out_[j] = frame_ >= frames_ ? to_[j] : lerpQ15(from_[j], to_[j], q);
        if (frame_ >= frames_) {
            mode_ = Mode::Still;
            return true;
        }
        return false;
    }
    if (mode_ == Mode::Track) {
        uint16_t far = 0;
        for (uint8_t j = 0; j < proto::kJoints; ++j) {
            uint16_t d = absDiff(to_[j], out_[j]);
            if (d > far)
                far = d;
        }
        if (far <= trackStep_) {
            copy(out_, to_);
            mode_ = Mode::Still;
            return true;
        }
        for (uint8_t j = 0; j < proto::kJoints; ++j) {
            int32_t d = static_cast<int32_t>(to_[j]) - out_[j];
            out_[j] = static_cast<int16_t>(out_[j] + d * trackStep_ / far);
        }
    }
    return false;
}

} // namespace spoonful
