// nod.cpp - see nod.h.
//
// The hump is (1 - cos)/2 sampled in 32 steps (17 values, mirrored), interpolated: 16-bit
// arithmetic only, a 17-byte table in flash.
#include "codegen.h" // first: see codegen.h
#include "nod.h"

#include "kinematics.h"
#include "platform.h"

#include <string.h>

namespace spoonful {

namespace {

// round(255 (1 - cos(pi i / 16)) / 2), i = 0..16: the rising half of the hump.
const uint8_t kHump[17] SF_FLASH = {0, 2, 10, 21, 37, 57, 79, 103, 127, 152, 176, 198, 218, 234, 245, 253, 255};

// Per kind: ms per 1/32 of a hump, humps, and the base's and the wrist's share in halves of
// the size. Selected: one 1.28 s nod, the base the whole size, the wrist half of it (peak
// speed about 12 deg/s at 5 degrees). Serving: two 0.77 s nods, the wrist leading. Worked
// out from the kind (0 or 1) rather than read from a table: less of the Uno's flash.
uint8_t stepMs(NodKind kind) { return static_cast<uint8_t>(40 - 16 * static_cast<uint8_t>(kind)); } // 40, 24
uint8_t humps(NodKind kind) { return static_cast<uint8_t>(1 + static_cast<uint8_t>(kind)); }
uint8_t baseShare(NodKind kind) { return static_cast<uint8_t>(2 - static_cast<uint8_t>(kind)); }
uint8_t wristShare(NodKind kind) { return humps(kind); } // 1 and 2, as the humps

__attribute__((noinline)) uint8_t hump(uint8_t i) { return sf_flash_byte(&kHump[i <= 16 ? i : 32 - i]); }

// Tenths of a degree for a share (halves) of size degrees at hump value v (0-255), times sign
// (-1, 0, +1): v / 256, rounded, is exact at the top (255) for every size up to kNodMaxDegrees
// and costs no division.
__attribute__((noinline)) int16_t amplitude(uint8_t sizeDeg, uint8_t share, uint8_t v, int8_t sign)
{
    return static_cast<int16_t>(
        static_cast<int16_t>((static_cast<uint16_t>(sizeDeg * share * 5u) * v + 128u) >> 8) * sign);
}

// The square of the spoon tip's distance from the mouth pose's tip m, less m's reach squared
// (the same for every pose, so comparisons hold), in the kinematics' 1/1000 in: the law of
// cosines in the arm's own coordinates, r (r - 2 r_m cos(base turn)) + (z - z_m)^2. A turn's
// cosine is the same whichever the base servo's direction, and one sine costs far less than
// the tip's x and y. Every tip lies within 22,000 of the shoulder, so the square of a distance
// is below 1.94e9 and r_m^2 below 4.9e8: the result and each term fit 32 bits.
__attribute__((noinline)) int32_t distance2(const Settings &s, const int16_t *pose, const ArmHeights &m,
                                            int16_t mouthBase)
{
    const ArmHeights a = armHeights(s, pose);
    const int16_t c = scaledSin(m.tipReach, static_cast<int16_t>(pose[proto::Base] - mouthBase + 900));
    // Each product of two 16-bit factors, the Uno's cheapest multiplication; the sum in
    // unsigned 32 bits, which wraps the way the result's bits need (the result itself fits).
    const int16_t r = a.tipReach;
    const uint16_t zm = static_cast<uint16_t>(m.tip), za = static_cast<uint16_t>(a.tip);
    const uint16_t dz = static_cast<uint16_t>(a.tip < m.tip ? zm - za : za - zm); // |a.tip - m.tip|
    const uint32_t rr = static_cast<uint32_t>(static_cast<int32_t>(r) * r);
    const uint32_t rc = static_cast<uint32_t>(static_cast<int32_t>(r) * c);
    return static_cast<int32_t>(rr - 2 * rc + static_cast<uint32_t>(dz) * dz);
}

} // namespace

uint16_t nodLength(NodKind kind)
{
    return static_cast<uint16_t>(stepMs(kind) * 32u * humps(kind));
}

bool nodOffset(NodKind kind, uint16_t elapsedMs, uint8_t sizeDeg, int8_t baseSign, int8_t wristSign,
               NodOffset &out)
{
    out.base = out.wrist = 0;
    // One division: the 1/32 humps since the start (past nodLength() once over 32 per hump),
    // this hump's the last five bits of it.
    const uint8_t step = stepMs(kind);
    const uint16_t steps = static_cast<uint16_t>(elapsedMs / step);
    if (sizeDeg == 0 || steps >= 32u * humps(kind))
        return false;
    if (sizeDeg > kNodMaxDegrees)
        sizeDeg = kNodMaxDegrees;
    const uint8_t i = static_cast<uint8_t>(steps & 31), frac = static_cast<uint8_t>(elapsedMs % step);
    const int16_t a = hump(i), b = hump(static_cast<uint8_t>(i + 1));
    const uint8_t v = static_cast<uint8_t>(a + (b - a) * frac / step);
    out.base = amplitude(sizeDeg, baseShare(kind), v, baseSign);
    out.wrist = amplitude(sizeDeg, wristShare(kind), v, wristSign);
    return true;
}

bool nodDirections(const Settings &s, const int16_t pose[proto::kJoints], uint8_t bowl0, NodKind kind,
                   uint8_t sizeDeg, int8_t &baseSign, int8_t &wristSign)
{
    if (sizeDeg > kNodMaxDegrees)
        sizeDeg = kNodMaxDegrees;
    const int16_t *mouthPose = s.pose(proto::kSlotMouth);
    const int16_t bowlBase = s.pose(proto::bowlSlot(bowl0, proto::Approach))[proto::Base];
    int8_t toward = bowlBase > pose[proto::Base] ? 1 : bowlBase < pose[proto::Base] ? -1 : 0;
    // Turning the base only nears the mouth when it turns toward the mouth's own angle: the
    // tip's distance grows with the angle between them, whatever the reach and height.
    const int16_t fromMouth = static_cast<int16_t>(pose[proto::Base] - mouthPose[proto::Base]);
    if (static_cast<int32_t>(fromMouth) * toward < 0) // opposite signs
        toward = 0;
    // Down first (towards the food): the DH pitch falls when the servo moves against dir4.
    const int8_t down = static_cast<int8_t>(-s.value(proto::Setting::Dir4));
    const ArmHeights mouth = armHeights(s, mouthPose);
    const int16_t mouthBase = mouthPose[proto::Base];
    const int32_t here = distance2(s, pose, mouth, mouthBase);
    // Both joints, then the wrist alone either way, then the base alone: try t gives the base
    // toward (t 0, 1, 4) or 0, the wrist down (t 0, 2), up (t 1, 3) or 0 (t 4). Each with the
    // whole nod checked at sixteen points of its way out (the way back retraces them): within
    // the limits, above the table and no nearer the mouth. Between two of them the joints move
    // at most 0.6 degree, too little for the tip to dip nearer in between.
    const uint8_t bShare = baseShare(kind), wShare = wristShare(kind);
    int8_t ws = static_cast<int8_t>(-down); // turned over before each try
    for (uint8_t t = 0; t < 5 && sizeDeg > 0; ++t) {
        const int8_t bs = t == 2 || t == 3 ? 0 : toward;
        ws = t == 4 ? 0 : static_cast<int8_t>(-ws);
        int16_t p[proto::kJoints];
        memcpy(p, pose, sizeof p);
        bool safe = true;
        for (uint8_t k = 1; k <= 16 && safe; ++k) {
            const uint8_t v = k == 16 ? 255 : static_cast<uint8_t>(k * 16);
            p[proto::Base] = static_cast<int16_t>(pose[proto::Base] + amplitude(sizeDeg, bShare, v, bs));
            p[proto::WristPitch] =
                static_cast<int16_t>(pose[proto::WristPitch] + amplitude(sizeDeg, wShare, v, ws));
            safe = validPose(p) && aboveTable(s, p) && distance2(s, p, mouth, mouthBase) >= here;
        }
        if (safe) {
            baseSign = bs;
            wristSign = ws;
            return bs != 0 || ws != 0;
        }
    }
    baseSign = wristSign = 0;
    return false;
}

} // namespace spoonful
