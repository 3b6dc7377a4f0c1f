// kinematics.h - just enough forward kinematics on the robot to keep the spoon off the table.
//
// The paper's arm (Table II, Craig's modified DH) is planar once the base has turned: the
// shoulder, elbow and wrist pitch about parallel axes. So each point of the arm is a radius r
// from the base axis and a height z, and the spoon's pitch is theta2 + theta3 + theta4.
// The console has the full Eigen model (core/kinematics.h); this is the firmware's safety
// check, in integers (a sine table in flash): floating point would cost the Uno 2 KB of flash.
#ifndef SPOONFUL_KINEMATICS_H
#define SPOONFUL_KINEMATICS_H

#include <stdint.h>
#include "settings.h"

namespace spoonful {

struct ArmHeights {
    // 16 bits hold any pose: the links are 25,000 long in all (kinematics.cpp).
    int16_t elbow, wrist, tip; // z of each joint and of the spoon tip, 1/1000 in, base frame
    int16_t tipReach;          // r of the spoon tip, 1/1000 in
    int16_t wristReach;        // r of the wrist, 1/1000 in
    int16_t pitch;             // spoon pitch, tenths of a degree above horizontal
};

// sin of an angle in tenths of a degree, scaled by 16384 (exact at whole degrees). 16 bits
// hold every angle the arm makes: a DH angle is a servo angle (0..1800) less an offset
// (-1800..1800), so a sum of three, plus 900 for a cosine, is within +-11700.
int16_t sinTenths(int16_t tenths);
// length * sin(tenths), rounded toward zero: at most a length, so 16 bits.
int16_t scaledSin(int16_t length, int16_t tenths);
// DH theta_i in tenths of a degree for joint i (0-based base..wrist pitch) from servo tenths.
int16_t dhTenths(const Settings &s, uint8_t joint, int16_t servo);
ArmHeights armHeights(const Settings &s, const int16_t pose[proto::kJoints]);
// True when the elbow, the wrist and the spoon tip are all above the table plane.
bool aboveTable(const Settings &s, const int16_t pose[proto::kJoints]);
// The same along the straight joint-space path from a to b (as Motion drives it), sampled.
bool pathAboveTable(const Settings &s, const int16_t a[proto::kJoints],
                    const int16_t b[proto::kJoints]);

// The mouth zone: the spoon tip within kMouthZone (1/1000 in) of the mouth pose's tip. A spoon
// there is at the person's face: a move into it obeys the approach rules (sensor, slow, stop
// short), and nothing may move it while the person is at it (docs/safety.md, rule 3).
constexpr int32_t kMouthZone = 4000;
bool nearMouth(const Settings &s, const int16_t pose[proto::kJoints]);

// The front pose: the mouth pose with the spoon tip kFrontReach (1/1000 in) further back along
// the way the person faces - the arm's own reach at the mouth's base angle - at the same height
// and the same spoon pitch. The cycle's last move runs from there to the mouth: joint space
// between two poses this close keeps the tip within 0.17 in of that straight line (factory
// mouth; docs/safety.md). False, and out undefined, when the arm cannot hold the spoon there
// inside its joint limits. The table is the cycle's path check's to judge.
constexpr int16_t kFrontReach = 3250;
bool frontPose(const Settings &s, int16_t out[proto::kJoints]);

} // namespace spoonful

#endif
