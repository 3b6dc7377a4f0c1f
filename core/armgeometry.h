// armgeometry.h - the console's model of the arm: the paper's Table II in Eigen.
//
// Forward kinematics (Craig's modified DH, inches, frame {0} on the table under the base axis),
// the calibration between servo tenths and DH angles, inverse kinematics for a spoon tip and
// pitch, Cartesian jogs that keep the spoon's pitch, and the check the console runs on a taught
// sequence before upload. The firmware keeps a planar float copy of the same geometry for its
// own table check (firmware/spoonful/src/kinematics.h); tests hold the two in agreement.
// docs/kinematics.md explains the frames, the formulas and the rules. (armgeometry.cpp holds
// calibration, FK and IK, armjog.cpp the jogs, pathcheck.cpp the path check.) Reasons are
// translated, in contexts spoonful::ArmGeometry, spoonful::Jog and spoonful::PathCheck.
#ifndef SPOONFUL_CORE_ARMGEOMETRY_H
#define SPOONFUL_CORE_ARMGEOMETRY_H

#include <QString>
#include <QVector>

#include <Eigen/Dense>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>

#include "arm.h"
#include "protocol.h"
#include "settings.h"

namespace spoonful {

// A pose as the robot holds it: servo tenths of a degree, one per joint in proto::Joint order
// (base, shoulder, elbow, wrist pitch, wrist roll, gripper).
using ServoPose = std::array<int16_t, proto::kJoints>;

// DH joint angles theta1..theta5 in degrees, index 0..4. theta5 (the wrist roll) turns about
// the last axis and does not move the spoon tip.
using DhAngles = std::array<double, 5>;

// One row of Table II: alpha_{i-1} (degrees), a_{i-1} and d_i (inches).
struct DhRow {
    double alphaDeg, a, d;
};
// Table II, rows 1..5 at index 0..4. The origin of frame {5} is the spoon tip.
constexpr DhRow kDhTable[5] = {
    {0.0, 0.0, double(arm::kBaseHeight)},
    {90.0, 0.0, 0.0},
    {0.0, double(arm::kUpperArm), 0.0},
    {0.0, double(arm::kForearm), 0.0},
    {0.0, double(arm::kSpoon), 0.0},
};

// Servo pass-through values the IK puts in poses when it is given no current pose.
constexpr int16_t kDefaultRoll = 900;    // wrist roll: theta5 = 0, spoon bowl up
constexpr int16_t kDefaultGripper = 730; // gripper closed on the spoon handle

// How servo tenths map to DH degrees for DH joints 1-4 (base, shoulder, elbow, wrist pitch),
// stored at index 0..3 (= proto::Joint Base..WristPitch, = settings Off1..Off4 / Dir1..Dir4):
//     theta_i = dir[i-1] * (servo_i - offset[i-1]) / 10
// offset is the servo reading (tenths) at which theta_i is zero; dir is +1 when the servo's
// degrees grow with theta_i and -1 when the servo is mounted the other way round. The wrist roll
// is fixed: theta5 = (servo_roll - 900) / 10. Defaults come from arm.h (Braccio geometry).
struct Calibration {
    int offset[4];
    int dir[4];

    static Calibration defaults();
    bool valid() const; // every dir is +1 or -1 and every offset within the settings' range
    // DH degrees of DH joint 1..4 from servo tenths, and back (not rounded, not limited).
    double toDh(int dhJoint, double servoTenths) const;
    double toServo(int dhJoint, double thetaDeg) const;
    bool operator==(const Calibration &o) const;
    bool operator!=(const Calibration &o) const { return !(*this == o); }
};

// The calibration a robot holds in its settings (off1-off4, dir1-dir4).
Calibration calibrationOf(const Settings &settings);

DhAngles servoToDh(const ServoPose &pose, const Calibration &cal = Calibration::defaults());
// Servo tenths for the angles, rounded to the nearest tenth, the gripper as given. Empty when an
// angle is not finite, the calibration is invalid or a value does not fit the servo range type.
// Joint limits are not checked here (see withinJointLimits).
std::optional<ServoPose> dhToServo(const DhAngles &theta,
                                   const Calibration &cal = Calibration::defaults(),
                                   int16_t gripper = kDefaultGripper);
// True when every joint is inside arm.h's limits.
bool withinJointLimits(const ServoPose &pose);

// --- Forward kinematics --------------------------------------------------------------------

// The general link transform of Table II's convention:
//     {i-1}_i T = RotX(alpha_{i-1}) * TransX(a_{i-1}) * RotZ(theta_i) * TransZ(d_i)
Eigen::Matrix4d linkTransform(double alphaDeg, double a, double thetaDeg, double d);

// Everything the console needs to draw the arm and judge a pose.
struct ArmFrames {
    std::array<Eigen::Matrix4d, 5> link;   // link[i] = {i}_{i+1} T  (0_1T, 1_2T, ... 4_5T)
    std::array<Eigen::Matrix4d, 5> toBase; // toBase[i] = 0_{i+1} T (products of the links)
    Eigen::Vector3d base, shoulder, elbow, wrist, tip; // joint positions in {0}, inches
    double reach;  // signed horizontal distance of the tip along the arm's facing direction
    double pitch;  // spoon pitch, degrees: elevation of wrist->tip above the horizontal,
                   // measured in the arm's plane from its facing direction, so it equals
                   // theta2 + theta3 + theta4 wrapped to (-180, 180]. 0 is level with the
                   // bowl up; beyond +/-90 the spoon has tipped over backwards.
};

ArmFrames forwardKinematics(const DhAngles &theta);
ArmFrames forwardKinematics(const ServoPose &pose,
                            const Calibration &cal = Calibration::defaults());

// --- Inverse kinematics --------------------------------------------------------------------

// Rounded servo solutions must reproduce the target this closely (FK check) to be returned.
constexpr double kIkTipTolerance = 0.05;  // inches
constexpr double kIkPitchTolerance = 0.2; // degrees

struct IkSolution {
    ServoPose pose;
    bool elbowUp;    // the elbow lies above the shoulder-wrist line (seen from the target side)
    bool overTheTop; // the base faces away from the target; the arm reaches back over itself
};

// Every pose within joint limits that puts the spoon tip at (x, y, z) in {0} with the given
// pitch (theta2 + theta3 + theta4, degrees): base towards the target or turned 180 degrees
// (reaching over the top), elbow up or down. Rounded to servo tenths and verified by FK.
// Roll and gripper are kDefaultRoll/kDefaultGripper, or copied from current when given; a tip
// on the base axis takes the base angle of current (else facing +x0). Empty if unreachable
// or on bad input. Order: facing the target first, elbow up first.
QVector<IkSolution> inverseKinematics(const Eigen::Vector3d &tip, double pitchDeg,
                                      const Calibration &cal = Calibration::defaults());
QVector<IkSolution> inverseKinematics(const Eigen::Vector3d &tip, double pitchDeg,
                                      const Calibration &cal, const ServoPose &current);

// Index of the solution nearest to pose in joint space (Euclidean, servo tenths), -1 if none.
int closestSolution(const QVector<IkSolution> &solutions, const ServoPose &pose);

// --- Cartesian jog -------------------------------------------------------------------------

enum class JogPitch {
    Keep,  // hold the spoon at the current pose's pitch
    Level, // bring the spoon to pitch 0 (level) with this step
};

struct JogResult {
    bool ok = false;
    ServoPose pose{};  // the pose to jog to when ok; the current pose when not
    QString reason;    // why not, for people (translated), when !ok
};

// No table plane: the jog is not checked against the table.
constexpr double kNoTable = -std::numeric_limits<double>::infinity();

// The pose that moves the spoon tip by delta (inches, frame {0}), solved by IK and nearest to
// current. Refused with a reason when the target is out of reach or outside joint limits, when
// the straight servo-space move there (how the firmware drives it) would swing the tip away
// from the straight line, or goes below the table plane (tableInches, z in {0}).
JogResult jogCartesian(const ServoPose &current, const Eigen::Vector3d &delta,
                       JogPitch pitch = JogPitch::Keep,
                       const Calibration &cal = Calibration::defaults(),
                       double tableInches = kNoTable);
// Straight up (positive) or down (negative).
JogResult jogVertical(const ServoPose &current, double dzInches, JogPitch pitch = JogPitch::Keep,
                      const Calibration &cal = Calibration::defaults(),
                      double tableInches = kNoTable);
// Horizontally along the line from the current tip to the mouth pose's tip: positive towards
// the mouth, negative away. Refused when the tip is straight above or below the mouth tip.
JogResult jogTowardMouth(const ServoPose &current, const ServoPose &mouth, double inches,
                         JogPitch pitch = JogPitch::Keep,
                         const Calibration &cal = Calibration::defaults(),
                         double tableInches = kNoTable);
// Sideways, spoon height and pitch kept: to the robot's left (positive inches) or right, at
// right angles to the horizontal line from the tip towards the mouth pose's tip (or, with the
// tip right above the mouth, to the arm's facing direction).
JogResult jogSideways(const ServoPose &current, const ServoPose &mouth, double inches,
                      JogPitch pitch = JogPitch::Keep,
                      const Calibration &cal = Calibration::defaults(),
                      double tableInches = kNoTable);

// --- Path check ----------------------------------------------------------------------------

// One taught pose of a sequence.
struct PathPoint {
    ServoPose pose{};
    QString name;          // for messages, e.g. "b1.lift"; empty gives "pose N"
    bool carrying = false; // the move from this pose to the next carries food: keep level
};

struct PathRules {
    double tableInches = 0.0;    // table plane, z in {0}; the settings' "table" is in tenths
    double pitchTolerance = 5.0; // degrees either side of level while carrying
    double levelPitch = 0.0;     // the pitch that counts as level
};

// Result of checkPath. segment is 0-based: the move from points[segment] to points[segment+1]
// (0 when a single pose is checked); at is the fraction of that move, 0..1, where the problem
// is worst; reason counts segments from 1, for people. ok: segment -1, at 0, reason empty.
struct PathCheck {
    bool ok = true;
    int segment = -1;
    double at = 0.0;
    QString reason;
};

// Checks a taught sequence as the firmware executes it: each move a straight line in servo
// space, sampled at least every degree of the joint that travels furthest. Every joint within
// limits; elbow, wrist and spoon tip at or above the table; on carrying moves the spoon within
// the tolerance of level. The first failing move is reported.
PathCheck checkPath(const QVector<PathPoint> &points, const PathRules &rules,
                    const Calibration &cal = Calibration::defaults());

} // namespace spoonful

#endif
