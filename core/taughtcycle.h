// taughtcycle.h - the rules taken from a robot's settings that teaching needs: the feeding
// cycles a pose belongs to as the firmware drives them, and the check of a pose taught into
// them (checkPath with the robot's table and calibration). The console's model and the CLI
// check the same way.
#ifndef SPOONFUL_CORE_TAUGHTCYCLE_H
#define SPOONFUL_CORE_TAUGHTCYCLE_H

#include <QVector>

#include "armgeometry.h"
#include "settings.h"

namespace spoonful {

// (The calibration the settings hold is armgeometry.h's calibrationOf.)
// The table plane in inches (the setting is in tenths of an inch).
double tableInchesOf(const Settings &s);
// The rules the firmware keeps: its table plane; level within checkPath's default tolerance.
PathRules pathRulesOf(const Settings &s);
// The bowls in use: the setting "bowls", 1 to kMaxBowls.
int bowlsInUse(const Settings &s);
ServoPose poseOf(const Settings &s, uint8_t slot);
ServoPose poseOf(const proto::Telemetry &t);

// One bowl's feeding cycle as the firmware drives it: rest, approach, dip, scoop, lift, mouth,
// rest; the lift -> mouth move carries food. replaceSlot (if < kSlots) takes replacement.
QVector<PathPoint> taughtCycle(const Settings &s, uint8_t bowl0, int replaceSlot = -1,
                               const ServoPose &replacement = {});
// The bowls whose cycle uses the slot: rest and mouth every bowl in use, a bowl slot its bowl.
QVector<uint8_t> bowlsUsing(const Settings &s, uint8_t slot);
// checkPath on every cycle that uses slot, with pose in it, the spoon allowed pitchTolerance
// degrees either side of level while it carries food. The reason names the bowl first:
// "bowl 1: segment 2 (b1.approach (new) -> b1.dip) at 10%: the spoon tip is 0.02 in below the table".
PathCheck checkTaughtPose(const Settings &s, uint8_t slot, const ServoPose &pose,
                          double pitchTolerance = PathRules().pitchTolerance);

} // namespace spoonful

#endif
