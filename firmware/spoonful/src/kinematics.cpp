// kinematics.cpp - see kinematics.h.
#include "codegen.h" // first: see codegen.h
#include "kinematics.h"
#include "motion.h"
#include "platform.h"

#include <string.h>

namespace spoonful {

namespace {
const uint8_t kPathSamples = 16; // 1/16 of a move is at most ~11 degrees of any joint

// Link lengths of Table II in 1/1000 in: d1, a2, a3, a4 (the spoon).
const int16_t kBase = 3000, kUpper = 5000, kSpoon = 12000; // the forearm is as long as the upper arm

// round(16384 sin(i degrees)), i = 0..90.
const int16_t kSin[91] SF_FLASH = {0,286,572,857,1143,1428,1713,1997,2280,2563,2845,3126,3406,3686,3964,4240,4516,4790,5063,5334,5604,5872,6138,6402,6664,6924,7182,7438,7692,7943,8192,8438,8682,8923,9162,9397,9630,9860,10087,10311,10531,10749,10963,11174,11381,11585,11786,11982,12176,12365,12551,12733,12911,13085,13255,13421,13583,13741,13894,14044,14189,14330,14466,14598,14726,14849,14968,15082,15191,15296,15396,15491,15582,15668,15749,15826,15897,15964,16026,16083,16135,16182,16225,16262,16294,16322,16344,16362,16374,16382,16384};

int16_t sinTable(uint8_t degree) { return static_cast<int16_t>(sf_flash_word(&kSin[degree])); }
} // namespace

int16_t sinTenths(int16_t a)
{
    // 16 bits (kinematics.h): on the Uno a 32-bit division costs ~40 us, and a cycle's path
    // check evaluates this some 300 times.
    a = static_cast<int16_t>(a % 3600);
    if (a < 0)
        a = static_cast<int16_t>(a + 3600);
    bool negative = false;
    if (a >= 1800) { // sin(a) = -sin(a - 180)
        a = static_cast<int16_t>(a - 1800);
        negative = true;
    }
    if (a > 900) // sin(a) = sin(180 - a)
        a = static_cast<int16_t>(1800 - a);
    // 0 <= a <= 900 here: unsigned, the quotient and the remainder of one division.
    const uint16_t ua = static_cast<uint16_t>(a);
    uint8_t whole = static_cast<uint8_t>(ua / 10);
    uint8_t frac = static_cast<uint8_t>(ua % 10);
    int16_t v = sinTable(whole);
    if (frac != 0) {
        uint16_t step = static_cast<uint16_t>(sinTable(static_cast<uint8_t>(whole + 1)) - v); // <= 286
        v = static_cast<int16_t>(v + static_cast<uint16_t>(step * frac) / 10u);
    }
    return negative ? static_cast<int16_t>(-v) : v;
}

__attribute__((noinline)) int16_t scaledSin(int16_t length, int16_t tenths)
{
    // x / 16384 without the image's last signed 32-bit division (see partWay): 50 B less
    // of the Uno's flash. Truncated towards zero it is (x + 16383) >> 14 for a negative x, and
    // the low 16 bits of the shift, all the result keeps, are the same whether it shifts in sign
    // bits or zeros.
    const int32_t x = static_cast<int32_t>(length) * sinTenths(tenths);
    uint32_t u = static_cast<uint32_t>(x);
    if (x < 0)
        u += 16383u;
    return static_cast<int16_t>(static_cast<uint16_t>((u << 2) >> 16)); // bits 14-29: shifted by bytes
}

int16_t dhTenths(const Settings &s, uint8_t joint, int16_t servo)
{
    uint8_t off = static_cast<uint8_t>(static_cast<uint8_t>(proto::Setting::Off1) + joint);
    uint8_t dir = static_cast<uint8_t>(static_cast<uint8_t>(proto::Setting::Dir1) + joint);
    return static_cast<int16_t>(s.values[dir] * (servo - s.values[off]));
}

ArmHeights armHeights(const Settings &s, const int16_t pose[proto::kJoints])
{
    // Link by link (upper arm, forearm, spoon), each at the sum of the pitch angles so far:
    // one loop costs the Uno far less flash than the three links written out. 16 bits hold
    // every sum: the links are 25,000 long in all.
    ArmHeights h;
    int16_t t = 0, r = 0, z = kBase;
    for (uint8_t j = 0; j < 3; ++j) {
        const int16_t length = j == 2 ? kSpoon : kUpper;
        t = static_cast<int16_t>(t + dhTenths(s, static_cast<uint8_t>(proto::Shoulder + j), pose[proto::Shoulder + j]));
        z = static_cast<int16_t>(z + scaledSin(length, t));
        r = static_cast<int16_t>(r + scaledSin(length, static_cast<int16_t>(t + 900)));
        if (j == 0) {
            h.elbow = z;
        } else if (j == 1) {
            h.wrist = z;
            h.wristReach = r;
        }
    }
    h.tip = z;
    h.tipReach = r;
    h.pitch = t;
    return h;
}

bool aboveTable(const Settings &s, const int16_t pose[proto::kJoints])
{
    const int16_t table = static_cast<int16_t>(s.value(proto::Setting::Table) * 100); // +-20,000
    ArmHeights h = armHeights(s, pose);
    return h.elbow >= table && h.wrist >= table && h.tip >= table;
}

namespace {
// Point k of kPathSamples along the straight joint-space path from a to b. Out of line: the
// path's loop then counts k in 8 bits (2 B less of the Uno's flash).
__attribute__((noinline)) void pathPoint(const int16_t *a, const int16_t *b, uint8_t k, int16_t *p)
{
    for (uint8_t j = 0; j < proto::kJoints; ++j)
        p[j] = partWay(a[j], b[j], k, kPathSamples);
}
} // namespace

bool pathAboveTable(const Settings &s, const int16_t a[proto::kJoints],
                    const int16_t b[proto::kJoints])
{
    int16_t p[proto::kJoints];
    for (uint8_t k = 0; k <= kPathSamples; ++k) {
        pathPoint(a, b, k, p);
        if (!aboveTable(s, p))
            return false;
    }
    return true;
}

namespace {
// -kMouthZone < a - b < kMouthZone, in 16 bits: the tip's reach and height are within
// +-25,000, so the difference's wrap lies far outside the window.
bool within(int16_t a, int16_t b)
{
    return static_cast<uint16_t>(a - b + (kMouthZone - 1)) < static_cast<uint16_t>(2 * kMouthZone - 1);
}
} // namespace

bool nearMouth(const Settings &s, const int16_t pose[proto::kJoints])
{
    const int16_t *mouth = s.pose(proto::kSlotMouth);
    ArmHeights a = armHeights(s, pose);
    ArmHeights m = armHeights(s, mouth);
    // A box around the mouth's tip rather than a ball, in the arm's own coordinates: reach,
    // height, and the arc the base's turn sweeps at the mouth's reach. It holds the ball of
    // kMouthZone, and costs the Uno no square root and far less flash than the law of cosines.
    // Tenths of a degree to radians is / 573; with the reach in eighths, / 72 (0.5% wide): the
    // arc (dt eighths / 72, 1/1000 in) is within the zone when dt eighths is below 72 times it.
    // The base's turn is the servo's, whichever its direction (+-1) and offset. The angle
    // (+-1800) and the eighths (+-2750) are 16 bits each; their product is not.
    int16_t dt = static_cast<int16_t>(pose[proto::Base] - mouth[proto::Base]);
    if (dt < 0)
        dt = static_cast<int16_t>(-dt);
    return within(a.tipReach, m.tipReach) && within(a.tip, m.tip)
        && static_cast<int32_t>(dt) * static_cast<int16_t>(m.tipReach / 8) < 72 * kMouthZone;
}

} // namespace spoonful

namespace spoonful {

namespace {
// Servo tenths of a joint for DH theta tenths: the inverse of dhTenths (the direction is +-1).
__attribute__((noinline)) int16_t servoTenths(const Settings &s, uint8_t joint, int16_t theta)
{
    uint8_t off = static_cast<uint8_t>(static_cast<uint8_t>(proto::Setting::Off1) + joint);
    return static_cast<int16_t>(s.values[off] + s.values[off + 4] * theta);
}
} // namespace

// With the spoon's pitch held, the tip moves back as the wrist does. The wrist, seen from the
// shoulder, is the end of two equal links: at the direction phi and the distance
// 2 a2 cos(alpha), with theta2 = phi + alpha and theta3 = -2 alpha (elbow up; the mouth's side
// is kept). phi and alpha are found in halving steps on the sine table, some 40 sines: atan2
// and acos would take the Uno's floating point (2 KB of flash). Each is then within a tenth of
// a degree, which puts the tip within 0.04 in (tests/kinematics checks it against the
// console's model over some 1,400 mouth poses and two calibrations).
bool frontPose(const Settings &s, int16_t out[proto::kJoints])
{
    const int16_t *mouth = s.pose(proto::kSlotMouth);
    memcpy(out, mouth, 2 * proto::kJoints);
    const ArmHeights m = armHeights(s, mouth);
    const int16_t wr = static_cast<int16_t>(m.wristReach - kFrontReach), wz = static_cast<int16_t>(m.wrist - kBase);
    // phi: where wr sin(a) - wz cos(a) turns positive, searched over 204 degrees from 90 below
    // the half-plane the wrist is in (in front of the shoulder or behind it).
    int16_t phi = wr < 0 ? 900 : -900;
    for (int16_t step = 1024; step > 0; step = static_cast<int16_t>(step >> 1))
        if (scaledSin(wr, static_cast<int16_t>(phi + step)) < scaledSin(wz, static_cast<int16_t>(phi + step + 900)))
            phi = static_cast<int16_t>(phi + step);
    // alpha: the largest whose 2 a2 cos(alpha) still reaches the wrist (never past 90 degrees,
    // where the cosine turns negative).
    const int16_t reach = static_cast<int16_t>(scaledSin(wr, static_cast<int16_t>(phi + 900)) + scaledSin(wz, phi));
    int16_t alpha = 0;
    for (int16_t step = 512; step > 0; step = static_cast<int16_t>(step >> 1))
        if (scaledSin(2 * kUpper, static_cast<int16_t>(alpha + step + 900)) >= reach)
            alpha = static_cast<int16_t>(alpha + step);
    if (dhTenths(s, proto::Elbow, mouth[proto::Elbow]) > 0)
        alpha = static_cast<int16_t>(-alpha);
    out[proto::Shoulder] = servoTenths(s, proto::Shoulder, static_cast<int16_t>(phi + alpha));
    out[proto::Elbow] = servoTenths(s, proto::Elbow, static_cast<int16_t>(-2 * alpha));
    out[proto::WristPitch] = servoTenths(s, proto::WristPitch, static_cast<int16_t>(m.pitch - phi + alpha));
    return reach <= 2 * kUpper && validPose(out);
}

} // namespace spoonful
