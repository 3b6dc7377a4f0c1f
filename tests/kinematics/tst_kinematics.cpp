// tst_kinematics.cpp - the console's arm model (core/armgeometry.h) against hand-worked values,
// against itself (IK <-> FK round trips over the whole workspace) and against the firmware's
// planar table check (firmware/spoonful/src/kinematics.cpp, compiled into this test).
#include <QElapsedTimer>
#include <QtTest>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

#include "armgeometry.h" // core's arm model
#include "spoonful/src/kinematics.h" // the firmware's
#include "spoonful/src/settings.h"

using namespace spoonful;

namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double deg) { return deg * kPi / 180.0; }

double wrapDeg(double d)
{
    d = std::fmod(d, 360.0);
    if (d > 180.0)
        d -= 360.0;
    if (d <= -180.0)
        d += 360.0;
    return d;
}

QByteArray str(const Eigen::Vector3d &v)
{
    return QByteArray("(") + QByteArray::number(v.x(), 'f', 4) + ", "
           + QByteArray::number(v.y(), 'f', 4) + ", " + QByteArray::number(v.z(), 'f', 4) + ")";
}

QByteArray str(const ServoPose &p)
{
    QByteArray s("[");
    for (int j = 0; j < proto::kJoints; ++j)
        s += QByteArray::number(p[j]) + (j + 1 < proto::kJoints ? " " : "]");
    return s;
}

ServoPose pose4(int base, int shoulder, int elbow, int wrist)
{
    return ServoPose{int16_t(base), int16_t(shoulder), int16_t(elbow), int16_t(wrist),
                     kDefaultRoll, kDefaultGripper};
}

ServoPose slotPose(const Settings &s, uint8_t slot)
{
    ServoPose p{};
    for (int j = 0; j < proto::kJoints; ++j)
        p[j] = s.pose(slot)[j];
    return p;
}

bool near(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double tol = 1e-9)
{
    return (a - b).norm() <= tol;
}

Settings defaultSettings()
{
    Settings s;
    loadDefaults(s);
    return s;
}

// Another calibration, some directions reversed, in both: the settings off1..off4 and dir1..dir4
// are Calibration's offset[] and dir[].
void reverseCalibration(Settings &s, Calibration &cal)
{
    const int off[4] = {870, 1800, 915, 880}, dir[4] = {1, -1, 1, -1};
    for (int i = 0; i < 4; ++i) {
        s.values[uint8_t(proto::Setting::Off1) + i] = int16_t(off[i]);
        s.values[uint8_t(proto::Setting::Dir1) + i] = int16_t(dir[i]);
        cal.offset[i] = off[i];
        cal.dir[i] = dir[i];
    }
}

} // namespace

class TestKinematics : public QObject
{
    Q_OBJECT

private slots:
    void linkTransformIsThePapersProduct();
    void forwardByHand_data();
    void forwardByHand();
    void framesChainTheLinks();
    void closedFormMatches();
    void rollDoesNotMoveTheTip();
    void calibrationDefaults();
    void calibrationRoundTrips();
    void calibrationRejectsBadInput();
    void ikReproducesEveryTargetInTheWorkspace();
    void fkThenIkFindsTheOriginalPose();
    void ikWithAnotherCalibration();
    void ikUnreachable();
    void ikFiltersJointLimits();
    void ikPassesRollAndGripperThrough();
    void ikBenchmark();
    void jogUpKeepsPitch();
    void jogTowardAndAwayFromMouth();
    void jogLevelsTheSpoon();
    void jogRefusals();
    void jogPropertyOverManyPoses();
    void pathDefaultCycleIsClean();
    void pathBelowTableMidSegment();
    void pathOutOfLimits();
    void pathTiltedCarry();
    void pathBadInput();
    void agreesWithFirmware();
    void agreesWithFirmwareTableCheck();
    void firmwareFrontPose();
};

// T_i = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i), built from Eigen's own
// elementary transforms, must equal the paper's multiplied-out matrix.
void TestKinematics::linkTransformIsThePapersProduct()
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> ang(-360, 360), len(-20, 20);
    for (int n = 0; n < 200; ++n) {
        const double alpha = ang(rng), a = len(rng), theta = ang(rng), d = len(rng);
        Eigen::Affine3d t = Eigen::Affine3d::Identity();
        t.rotate(Eigen::AngleAxisd(rad(alpha), Eigen::Vector3d::UnitX()));
        t.translate(Eigen::Vector3d(a, 0, 0));
        t.rotate(Eigen::AngleAxisd(rad(theta), Eigen::Vector3d::UnitZ()));
        t.translate(Eigen::Vector3d(0, 0, d));
        QVERIFY((linkTransform(alpha, a, theta, d) - t.matrix()).cwiseAbs().maxCoeff() < 1e-12);
    }
}

void TestKinematics::forwardByHand_data()
{
    QTest::addColumn<double>("t1");
    QTest::addColumn<double>("t2");
    QTest::addColumn<double>("t3");
    QTest::addColumn<double>("t4");
    QTest::addColumn<Eigen::Vector3d>("elbow");
    QTest::addColumn<Eigen::Vector3d>("wrist");
    QTest::addColumn<Eigen::Vector3d>("tip");
    QTest::addColumn<double>("pitch");

    // All zero: 0_1T lifts by d1 = 3; 1_2T = RotX(90) turns z2 to -y0 but leaves x2 = x0; the
    // three links then lie along x0: elbow 5, wrist 10, tip 22 in out, all at z = 3. Level.
    QTest::newRow("zero") << 0.0 << 0.0 << 0.0 << 0.0 << Eigen::Vector3d(5, 0, 3)
                          << Eigen::Vector3d(10, 0, 3) << Eigen::Vector3d(22, 0, 3) << 0.0;
    // theta2 = 90: RotZ(90) about z2 = -y0 turns x2 from x0 to +z0, so the arm stands up:
    // elbow z = 3 + 5 = 8, wrist 13, tip 3 + 22 = 25. The spoon points straight up: pitch 90.
    QTest::newRow("upright") << 0.0 << 90.0 << 0.0 << 0.0 << Eigen::Vector3d(0, 0, 8)
                             << Eigen::Vector3d(0, 0, 13) << Eigen::Vector3d(0, 0, 25) << 90.0;
    // theta1 = 90 turns x1 to +y0; everything else as "zero": tip (0, 22, 3), level.
    QTest::newRow("base 90") << 90.0 << 0.0 << 0.0 << 0.0 << Eigen::Vector3d(0, 5, 3)
                             << Eigen::Vector3d(0, 10, 3) << Eigen::Vector3d(0, 22, 3) << 0.0;
    // theta2 = 90, theta3 = -90: upper arm up to (0, 0, 8), forearm turned back to +x0:
    // wrist (5, 0, 8), spoon on along x0: tip (17, 0, 8). Pitch 90 - 90 + 0 = 0.
    QTest::newRow("L") << 0.0 << 90.0 << -90.0 << 0.0 << Eigen::Vector3d(0, 0, 8)
                       << Eigen::Vector3d(5, 0, 8) << Eigen::Vector3d(17, 0, 8) << 0.0;
    // General: theta = (30, 60, -30, -60). In the arm's plane (r, z):
    //   elbow r = 5 cos 60 = 2.5,              z = 3 + 5 sin 60 = 3 + 4.330127 = 7.330127
    //   wrist r = 2.5 + 5 cos 30 = 6.830127,   z = 7.330127 + 5 sin 30 = 9.830127
    //   tip   r = 6.830127 + 12 cos(-30) = 6.830127 + 10.392305 = 17.222432,
    //         z = 9.830127 + 12 sin(-30) = 3.830127;  pitch 60 - 30 - 60 = -30.
    // Turned by theta1 = 30: (x, y) = r (cos 30, sin 30) = r (0.866025, 0.5):
    //   elbow (2.165064, 1.25), wrist (5.915064, 3.415064), tip (14.915064, 8.611216).
    QTest::newRow("general") << 30.0 << 60.0 << -30.0 << -60.0
                             << Eigen::Vector3d(2.165064, 1.25, 7.330127)
                             << Eigen::Vector3d(5.915064, 3.415064, 9.830127)
                             << Eigen::Vector3d(14.915064, 8.611216, 3.830127) << -30.0;
    // The default mouth pose, servo (90, 90, 53, 37) -> theta (0, 90, -37, -53):
    //   elbow (0, 8); wrist r = 5 cos 53 = 3.009075, z = 8 + 5 sin 53 = 11.993178;
    //   pitch 90 - 37 - 53 = 0, so the tip is 12 in straight out: (15.009075, 0, 11.993178).
    QTest::newRow("mouth") << 0.0 << 90.0 << -37.0 << -53.0 << Eigen::Vector3d(0, 0, 8)
                           << Eigen::Vector3d(3.009075, 0, 11.993178)
                           << Eigen::Vector3d(15.009075, 0, 11.993178) << 0.0;
    // Over the top: theta1 = -90 faces -y0; theta2 = 135 leans back (elbow r = -3.535534,
    // z = 3 + 3.535534), theta3 = 45 carries the forearm straight back (t23 = 180: wrist
    // r = -8.535534), theta4 = -180 folds the spoon forward again (pitch 0): tip r = 3.464466.
    // r along -y0: elbow (0, 3.535534, 6.535534), wrist (0, 8.535534, 6.535534),
    // tip (0, -3.464466, 6.535534).
    QTest::newRow("over the top") << -90.0 << 135.0 << 45.0 << -180.0
                                  << Eigen::Vector3d(0, 3.535534, 6.535534)
                                  << Eigen::Vector3d(0, 8.535534, 6.535534)
                                  << Eigen::Vector3d(0, -3.464466, 6.535534) << 0.0;
}

void TestKinematics::forwardByHand()
{
    QFETCH(double, t1);
    QFETCH(double, t2);
    QFETCH(double, t3);
    QFETCH(double, t4);
    QFETCH(Eigen::Vector3d, elbow);
    QFETCH(Eigen::Vector3d, wrist);
    QFETCH(Eigen::Vector3d, tip);
    QFETCH(double, pitch);
    const ArmFrames f = forwardKinematics(DhAngles{t1, t2, t3, t4, 0.0});
    QVERIFY(near(f.base, Eigen::Vector3d::Zero()));
    QVERIFY2(near(f.shoulder, Eigen::Vector3d(0, 0, 3)), str(f.shoulder));
    QVERIFY2(near(f.elbow, elbow, 1e-6), str(f.elbow) + " vs " + str(elbow));
    QVERIFY2(near(f.wrist, wrist, 1e-6), str(f.wrist) + " vs " + str(wrist));
    QVERIFY2(near(f.tip, tip, 1e-6), str(f.tip) + " vs " + str(tip));
    QVERIFY2(std::fabs(f.pitch - pitch) < 1e-9, QByteArray::number(f.pitch));
    // The spoon is the last 12 in, and the tip frame's origin is where the matrices say.
    QVERIFY(std::fabs((f.tip - f.wrist).norm() - 12.0) < 1e-9);
    QVERIFY(near(f.toBase[4].block<3, 1>(0, 3), f.tip));
}

void TestKinematics::framesChainTheLinks()
{
    const DhAngles t{12.5, 47.0, -63.0, 21.0, 33.0};
    const ArmFrames f = forwardKinematics(t);
    Eigen::Matrix4d product = Eigen::Matrix4d::Identity();
    for (int i = 0; i < 5; ++i) {
        const Eigen::Matrix4d expect =
            linkTransform(kDhTable[i].alphaDeg, kDhTable[i].a, t[i], kDhTable[i].d);
        QVERIFY((f.link[i] - expect).cwiseAbs().maxCoeff() < 1e-15);
        product = product * f.link[i];
        QVERIFY((f.toBase[i] - product).cwiseAbs().maxCoeff() < 1e-12);
        // Every product is a rigid transform.
        const Eigen::Matrix3d r = f.toBase[i].block<3, 3>(0, 0);
        QVERIFY((r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12);
    }
    QCOMPARE(kDhTable[0].d, 3.0);
    QCOMPARE(kDhTable[1].alphaDeg, 90.0);
    QCOMPARE(kDhTable[2].a, 5.0);
    QCOMPARE(kDhTable[3].a, 5.0);
    QCOMPARE(kDhTable[4].a, 12.0);
    // pitch = theta2 + theta3 + theta4.
    QVERIFY(std::fabs(f.pitch - (47.0 - 63.0 + 21.0)) < 1e-9);
}

// docs/kinematics.md's closed form of 0_5T, with c1 = cos theta1, phi = theta2 + ... + theta5
// and the planar r, z:
//   [ c1 cos phi   -c1 sin phi    s1   c1 r ]
//   [ s1 cos phi   -s1 sin phi   -c1   s1 r ]
//   [    sin phi       cos phi     0      z ]
void TestKinematics::closedFormMatches()
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ang(-180, 180);
    for (int n = 0; n < 500; ++n) {
        const DhAngles t{ang(rng), ang(rng), ang(rng), ang(rng), ang(rng)};
        const double c1 = std::cos(rad(t[0])), s1 = std::sin(rad(t[0]));
        const double a2 = rad(t[1]), a23 = rad(t[1] + t[2]), a234 = rad(t[1] + t[2] + t[3]);
        const double phi = a234 + rad(t[4]);
        const double r = 5 * std::cos(a2) + 5 * std::cos(a23) + 12 * std::cos(a234);
        const double z = 3 + 5 * std::sin(a2) + 5 * std::sin(a23) + 12 * std::sin(a234);
        Eigen::Matrix4d m;
        m << c1 * std::cos(phi), -c1 * std::sin(phi), s1, c1 * r,
            s1 * std::cos(phi), -s1 * std::sin(phi), -c1, s1 * r,
            std::sin(phi), std::cos(phi), 0, z,
            0, 0, 0, 1;
        const ArmFrames f = forwardKinematics(t);
        QVERIFY((f.toBase[4] - m).cwiseAbs().maxCoeff() < 1e-12);
        QVERIFY(std::fabs(f.reach - r) < 1e-12);
        QVERIFY(std::fabs(wrapDeg(f.pitch - (t[1] + t[2] + t[3]))) < 1e-9);
    }
}

void TestKinematics::rollDoesNotMoveTheTip()
{
    for (double roll : {-90.0, -30.0, 45.0, 90.0}) {
        const ArmFrames a = forwardKinematics(DhAngles{20, 70, -40, -10, 0});
        const ArmFrames b = forwardKinematics(DhAngles{20, 70, -40, -10, roll});
        QVERIFY(near(a.tip, b.tip, 1e-12));
        QCOMPARE(a.pitch, b.pitch);
    }
    ServoPose p = pose4(900, 900, 530, 370);
    const Eigen::Vector3d tip = forwardKinematics(p).tip;
    p[proto::WristRoll] = 0;
    QVERIFY(near(forwardKinematics(p).tip, tip, 1e-12));
    QCOMPARE(servoToDh(p)[4], -90.0); // theta5 = (roll - 900) / 10
}

void TestKinematics::calibrationDefaults()
{
    const Calibration c = Calibration::defaults();
    QVERIFY(c.valid());
    // arm.h: base 90 faces +x0, shoulder 90 stands up, elbow and wrist 90 continue the link.
    QCOMPARE(c.offset[0], 900);
    QCOMPARE(c.offset[1], 0);
    QCOMPARE(c.offset[2], 900);
    QCOMPARE(c.offset[3], 900);
    for (int i = 0; i < 4; ++i)
        QCOMPARE(c.dir[i], 1);
    // The robot's settings defaults (off1..off4, dir1..dir4) say the same.
    for (int i = 0; i < 4; ++i) {
        QCOMPARE(int(proto::settingRange(proto::Setting(int(proto::Setting::Off1) + i)).def),
                 c.offset[i]);
        QCOMPARE(int(proto::settingRange(proto::Setting(int(proto::Setting::Dir1) + i)).def),
                 c.dir[i]);
    }
    // Servo (90, 90, 90, 90) -> theta (0, 90, 0, 0): the arm upright, tip at (0, 0, 25).
    const DhAngles t = servoToDh(pose4(900, 900, 900, 900));
    QCOMPARE(t[0], 0.0);
    QCOMPARE(t[1], 90.0);
    QCOMPARE(t[2], 0.0);
    QCOMPARE(t[3], 0.0);
    QVERIFY(near(forwardKinematics(pose4(900, 900, 900, 900)).tip, Eigen::Vector3d(0, 0, 25), 1e-9));
}

void TestKinematics::calibrationRoundTrips()
{
    Calibration odd = Calibration::defaults();
    odd.offset[0] = 870;
    odd.dir[1] = -1;
    odd.offset[1] = 1800;
    odd.offset[2] = 915;
    odd.dir[3] = -1;
    QVERIFY(odd.valid());
    QVERIFY(odd != Calibration::defaults());
    for (const Calibration &cal : {Calibration::defaults(), odd}) {
        for (int j = 1; j <= 4; ++j) {
            for (int s = -1800; s <= 3600; s += 7) {
                QCOMPARE(cal.toServo(j, cal.toDh(j, s)), double(s));
                // theta = dir (s - off) / 10, by definition.
                QCOMPARE(cal.toDh(j, s), cal.dir[j - 1] * (s - cal.offset[j - 1]) / 10.0);
            }
        }
        for (int b = 0; b <= 1800; b += 150)
            for (int s = 150; s <= 1650; s += 150)
                for (int e = 0; e <= 1800; e += 180)
                    for (int w = 0; w <= 1800; w += 225) {
                        ServoPose p = pose4(b, s, e, w);
                        p[proto::WristRoll] = int16_t(w / 2);
                        p[proto::Gripper] = 400;
                        const auto back = dhToServo(servoToDh(p, cal), cal, 400);
                        QVERIFY(back.has_value());
                        QCOMPARE(*back, p);
                    }
    }
    // With dir -1 the shoulder servo runs the other way: servo 1800 - 10 theta.
    QCOMPARE(odd.toDh(2, 1500), 30.0);
    QCOMPARE(odd.toServo(2, 165.0), 150.0);
    // Rounding to the nearest tenth.
    const auto r = dhToServo(DhAngles{0.04, 90.06, -0.05, 12.34, 0}, Calibration::defaults());
    QVERIFY(r.has_value());
    QCOMPARE(*r, (ServoPose{900, 901, 900, 1023, 900, kDefaultGripper}));
}

void TestKinematics::calibrationRejectsBadInput()
{
    Calibration c = Calibration::defaults();
    c.dir[2] = 0;
    QVERIFY(!c.valid());
    QVERIFY(!dhToServo(DhAngles{0, 90, 0, 0, 0}, c).has_value());
    QVERIFY(inverseKinematics(Eigen::Vector3d(15, 0, 12), 0, c).isEmpty());
    c = Calibration::defaults();
    c.offset[1] = 2000; // beyond the settings' -1800..1800
    QVERIFY(!c.valid());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    QVERIFY(!dhToServo(DhAngles{0, nan, 0, 0, 0}).has_value());
    QVERIFY(!dhToServo(DhAngles{0, 1e9, 0, 0, 0}).has_value()); // does not fit int16
    QVERIFY(!dhToServo(DhAngles{0, 90, 0, 0, std::numeric_limits<double>::infinity()}).has_value());
}

// A grid over the whole space around the arm: every bearing, reach 0-23 in, height -12..26 in,
// pitch -90..90. Every solution returned must be within limits and put the tip on the target.
void TestKinematics::ikReproducesEveryTargetInTheWorkspace()
{
    int targets = 0, reachable = 0, solutions = 0, overTop = 0, elbowDown = 0;
    for (int bearing = -180; bearing < 180; bearing += 30) {
        for (int r10 = 0; r10 <= 230; r10 += 10) {
            for (int z = -12; z <= 26; ++z) {
                for (int pitch = -90; pitch <= 90; pitch += 10) {
                    const double r = r10 / 10.0;
                    const Eigen::Vector3d target(r * std::cos(rad(bearing)),
                                                 r * std::sin(rad(bearing)), z);
                    const QVector<IkSolution> sols = inverseKinematics(target, pitch);
                    ++targets;
                    reachable += sols.isEmpty() ? 0 : 1;
                    for (const IkSolution &s : sols) {
                        ++solutions;
                        overTop += s.overTheTop;
                        elbowDown += !s.elbowUp;
                        QVERIFY2(withinJointLimits(s.pose), str(s.pose));
                        const ArmFrames f = forwardKinematics(s.pose);
                        QVERIFY2((f.tip - target).norm() <= 0.05,
                                 str(target) + " -> " + str(s.pose) + " -> " + str(f.tip));
                        QVERIFY2(std::fabs(wrapDeg(f.pitch - pitch)) <= 0.2,
                                 str(target) + " pitch " + QByteArray::number(f.pitch));
                        QCOMPARE(s.pose[proto::WristRoll], kDefaultRoll);
                        QCOMPARE(s.pose[proto::Gripper], kDefaultGripper);
                        // The flags describe the pose.
                        const DhAngles t = servoToDh(s.pose);
                        if (r > 0)
                            QCOMPARE(s.overTheTop, f.reach < 0);
                        if (std::fabs(t[2]) > 0.5)
                            QCOMPARE(s.elbowUp, s.overTheTop ? t[2] > 0 : t[2] < 0);
                    }
                    // Solutions are distinct poses.
                    for (int i = 0; i < sols.size(); ++i)
                        for (int k = i + 1; k < sols.size(); ++k)
                            QVERIFY(sols[i].pose != sols[k].pose);
                }
            }
        }
    }
    qInfo("IK grid: %d targets, %d reachable, %d solutions (%d over the top, %d elbow down)",
          targets, reachable, solutions, overTop, elbowDown);
    // The grid really covers the workspace. For a given pitch the wrist must lie 7.07-10 in
    // from the shoulder (elbow within +/-90), a thin shell, so only a few percent of the grid's
    // targets are reachable; every branch occurs.
    QVERIFY(reachable > targets / 50);
    QVERIFY(overTop > 0);
    QVERIFY(elbowDown > 0);
}

// Servo poses across the limits (odd steps, so not only round numbers): FK, then IK must find
// the very pose among its solutions.
void TestKinematics::fkThenIkFindsTheOriginalPose()
{
    int poses = 0;
    for (int b = 0; b <= 1800; b += 257) {
        for (int s = 150; s <= 1650; s += 77) {
            for (int e = 0; e <= 1800; e += 83) {
                for (int w = 0; w <= 1800; w += 89) {
                    const ServoPose p = pose4(b, s, e, w);
                    const ArmFrames f = forwardKinematics(p);
                    const QVector<IkSolution> sols = inverseKinematics(f.tip, f.pitch,
                                                                       Calibration::defaults(), p);
                    ++poses;
                    bool found = false;
                    for (const IkSolution &sol : sols)
                        found = found || sol.pose == p;
                    QVERIFY2(found, str(p) + " tip " + str(f.tip) + " pitch "
                                        + QByteArray::number(f.pitch) + " solutions "
                                        + QByteArray::number(sols.size()));
                }
            }
        }
    }
    // The limits themselves.
    for (const ServoPose &p : {pose4(0, 150, 0, 0), pose4(1800, 1650, 1800, 1800),
                               pose4(0, 1650, 0, 1800), pose4(1800, 150, 1800, 0)}) {
        const ArmFrames f = forwardKinematics(p);
        bool found = false;
        for (const IkSolution &sol : inverseKinematics(f.tip, f.pitch, Calibration::defaults(), p))
            found = found || sol.pose == p;
        QVERIFY2(found, str(p));
    }
    qInfo("FK -> IK: %d poses found again", poses);
}

void TestKinematics::ikWithAnotherCalibration()
{
    Calibration cal = Calibration::defaults();
    cal.dir[1] = -1;     // shoulder servo mounted the other way: servo = 1800 - 10 theta2
    cal.offset[1] = 1800;
    cal.offset[2] = 950; // elbow 5 degrees off
    cal.dir[3] = -1;     // wrist reversed: servo = 900 - 10 theta4
    int checked = 0;
    for (int s = 150; s <= 1650; s += 150)
        for (int e = 0; e <= 1800; e += 150)
            for (int w = 0; w <= 1800; w += 150) {
                const ServoPose p = pose4(600, s, e, w);
                const ArmFrames f = forwardKinematics(p, cal);
                bool found = false;
                for (const IkSolution &sol : inverseKinematics(f.tip, f.pitch, cal, p)) {
                    found = found || sol.pose == p;
                    const ArmFrames g = forwardKinematics(sol.pose, cal);
                    QVERIFY((g.tip - f.tip).norm() <= 0.05);
                    QVERIFY(withinJointLimits(sol.pose));
                }
                QVERIFY2(found, str(p));
                ++checked;
            }
    QVERIFY(checked > 1000);
    // Limits are servo limits: with the elbow offset by 5 degrees (servo = 950 + 10 theta3),
    // theta3 = +90 needs servo 1850, outside 0..1800, although the default calibration reaches
    // it (servo 1800).
    const ServoPose folded = pose4(900, 900, 1800, 900); // default theta (0, 90, 90, 0)
    const ArmFrames f = forwardKinematics(folded);
    bool defaultFinds = false;
    for (const IkSolution &sol : inverseKinematics(f.tip, f.pitch))
        defaultFinds = defaultFinds || sol.pose == folded;
    QVERIFY(defaultFinds);
    Calibration shifted = Calibration::defaults();
    shifted.offset[2] = 950;
    for (const IkSolution &sol : inverseKinematics(f.tip, f.pitch, shifted)) {
        const DhAngles t = servoToDh(sol.pose, shifted);
        QVERIFY2(std::fabs(t[2] - 90.0) > 1.0, str(sol.pose)); // not the folded elbow
    }
}

void TestKinematics::ikUnreachable()
{
    // Beyond 22 in from the shoulder.
    QVERIFY(inverseKinematics(Eigen::Vector3d(30, 0, 3), 0).isEmpty());
    QVERIFY(inverseKinematics(Eigen::Vector3d(0, 0, 40), 90).isEmpty());
    QVERIFY(inverseKinematics(Eigen::Vector3d(-10, 20, 3), 0).isEmpty());
    // The wrist point (tip minus the 12 in spoon) beyond the 5 + 5 in links: tip (20, 0, 3)
    // level puts the wrist 8 in out at the shoulder's height, fine (theta3 = +/-73.7); pointing
    // straight down at the same tip puts it 12 in above: sqrt(20^2 + 12^2) = 23.3 > 10.
    // And too close: tip (15, 0, 3) level puts the wrist 3 in from the shoulder, but the
    // elbow's +/-90 keeps it at least 5 sqrt 2 = 7.07 in away.
    QVERIFY(!inverseKinematics(Eigen::Vector3d(20, 0, 3), 0).isEmpty());
    QVERIFY(inverseKinematics(Eigen::Vector3d(20, 0, 3), -90).isEmpty());
    QVERIFY(inverseKinematics(Eigen::Vector3d(15, 0, 3), 0).isEmpty());
    // Nonsense.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    QVERIFY(inverseKinematics(Eigen::Vector3d(nan, 0, 3), 0).isEmpty());
    QVERIFY(inverseKinematics(Eigen::Vector3d(15, inf, 3), 0).isEmpty());
    QVERIFY(inverseKinematics(Eigen::Vector3d(15, 0, 12), nan).isEmpty());
    QVERIFY(inverseKinematics(Eigen::Vector3d(1e300, 0, 3), 0).isEmpty());
}

void TestKinematics::ikFiltersJointLimits()
{
    // The arm stretched level, tip (22, 0, 3), is geometrically a solution (theta 0,0,0,0)
    // but needs the shoulder at 0 (limit 15): nothing is returned.
    QVERIFY(inverseKinematics(Eigen::Vector3d(22, 0, 3), 0).isEmpty());

    // The default b1.lift pose, servo (150, 58, 18, 104) -> theta (60, 58, -72, 14), pitch 0.
    // The wrist point lies in direction phi = theta2 + theta3 / 2 = 58 - 36 = 22 degrees from
    // the shoulder (equal links). The elbow-down mirror has theta3 = +72 and
    // theta2 = phi - 36 = -14: below the shoulder's 15, so only the taught pose comes back.
    // (Over the top, the wrist would be 19.5 + 12 in behind the base: out of reach.)
    const Settings s = defaultSettings();
    const ServoPose lift = slotPose(s, proto::bowlSlot(0, proto::Lift));
    QCOMPARE(lift, pose4(1500, 580, 180, 1040));
    const ArmFrames f = forwardKinematics(lift);
    const QVector<IkSolution> sols = inverseKinematics(f.tip, f.pitch);
    QCOMPARE(sols.size(), 1);
    QCOMPARE(sols[0].pose, lift);
    QVERIFY(sols[0].elbowUp);
    QVERIFY(!sols[0].overTheTop);

    // A target with both elbows inside the limits: theta (0, 90, -37, -53) for the mouth; the
    // mirror through the wrist direction phi = 90 - 18.5 = 71.5 is theta2 = 71.5 - 18.5 = 53,
    // theta3 = +37, theta4 = 0 - 53 - 37 = -90: at the wrist's limit, still inside.
    const ServoPose mouth = pose4(900, 900, 530, 370);
    const ArmFrames m = forwardKinematics(mouth);
    const QVector<IkSolution> both = inverseKinematics(m.tip, m.pitch);
    QCOMPARE(both.size(), 2);
    QCOMPARE(both[0].pose, mouth);
    QVERIFY(both[0].elbowUp && !both[1].elbowUp);
    QCOMPARE(int(both[1].pose[proto::Shoulder]), 530);
    QCOMPARE(int(both[1].pose[proto::Elbow]), 1270);
    QCOMPARE(int(both[1].pose[proto::WristPitch]), 0);
    // With the wrist's zero one degree further on (servo = 890 + 10 theta4) the mirror's
    // theta4 = -90 needs servo -10: filtered out; the elbow-up pose (theta4 -53, servo 360)
    // stays.
    Calibration wrist = Calibration::defaults();
    wrist.offset[3] = 890;
    const QVector<IkSolution> one = inverseKinematics(m.tip, m.pitch, wrist);
    QCOMPARE(one.size(), 1);
    QVERIFY(one[0].elbowUp);
    QCOMPARE(one[0].pose, pose4(900, 900, 530, 360));

    // Across the base's reach: facing a target at bearing atan2(2, -0.5) = 104 needs base 194
    // (limit 180), so only the over-the-top solutions (base 14, reaching back) can serve, and
    // only if the wrist can get there. With the spoon straight up (pitch 90) the wrist is 12 in
    // below a tip 22 in high: (r, z) = (-2.06, 10) in the arm's plane, 7.28 in from the
    // shoulder: theta3 = +/-86.6, both elbows inside the limits.
    const Eigen::Vector3d side(-0.5, 2.0, 22.0);
    const QVector<IkSolution> over = inverseKinematics(side, 90);
    QCOMPARE(over.size(), 2);
    QVERIFY(!over.isEmpty());
    for (const IkSolution &sol : over) {
        QVERIFY(sol.overTheTop);
        QVERIFY(sol.pose[proto::Base] < 900);
    }
}

void TestKinematics::ikPassesRollAndGripperThrough()
{
    ServoPose current = pose4(900, 900, 530, 370);
    current[proto::WristRoll] = 450;
    current[proto::Gripper] = 500;
    const QVector<IkSolution> sols = inverseKinematics(Eigen::Vector3d(12, 5, 10), -10,
                                                       Calibration::defaults(), current);
    QVERIFY(!sols.isEmpty());
    for (const IkSolution &sol : sols) {
        QCOMPARE(int(sol.pose[proto::WristRoll]), 450);
        QCOMPARE(int(sol.pose[proto::Gripper]), 500);
    }
    // On the base axis any base angle works: the current one is kept. Tip (0, 0, 22) with the
    // spoon at 100 (just past upright): wrist (r, z) = (-12 cos 100, 22 - 12 sin 100) =
    // (2.08, 10.18), 7.47 in from the shoulder: theta2 115.5, theta3 -83.3, theta4 67.8.
    current[proto::Base] = 1234;
    const QVector<IkSolution> axis =
        inverseKinematics(Eigen::Vector3d(0, 0, 22), 100, Calibration::defaults(), current);
    QVERIFY(!axis.isEmpty());
    QCOMPARE(int(axis[0].pose[proto::Base]), 1234);
    QCOMPARE(closestSolution(axis, current), 0);
    QCOMPARE(closestSolution({}, current), -1);
}

void TestKinematics::ikBenchmark()
{
    // Targets from random poses within limits, so most are reachable.
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> base(0, 1800), sh(150, 1650), el(0, 1800), wr(0, 1800);
    const int kTargets = 1000, kSolves = 200000;
    QVector<Eigen::Vector3d> tips;
    QVector<double> pitches;
    for (int i = 0; i < kTargets; ++i) {
        const ArmFrames f = forwardKinematics(pose4(base(rng), sh(rng), el(rng), wr(rng)));
        tips.append(f.tip);
        pitches.append(f.pitch);
    }
    long found = 0;
    QElapsedTimer timer;
    timer.start();
    for (int n = 0; n < kSolves; ++n)
        found += inverseKinematics(tips[n % kTargets], pitches[n % kTargets]).size();
    const qint64 ns = timer.nsecsElapsed();
    qInfo("IK benchmark: %.2f us per solve (%d solves, %.2f solutions each)",
          ns / 1000.0 / kSolves, kSolves, double(found) / kSolves);
    QVERIFY(found >= kSolves); // every target came from a pose within limits
}

void TestKinematics::jogUpKeepsPitch()
{
    // Steps that stay within reach. (The mouth pose is near the top: its wrist is 9.49 in from
    // the shoulder, so 1 in up (10.44 in) is out of reach; see jogRefusals. The rest pose has
    // the shoulder leant back to 157: 1 in down needs it past 165.)
    const Settings s = defaultSettings();
    const struct {
        uint8_t slot;
        double dz;
    } cases[] = {
        {proto::kSlotMouth, -1.0}, {proto::kSlotMouth, 0.4}, {proto::kSlotMouth, -2.0},
        {proto::bowlSlot(0, proto::Lift), 1.0}, {proto::bowlSlot(0, proto::Lift), 3.0},
        {proto::bowlSlot(1, proto::Approach), 1.0}, {proto::bowlSlot(1, proto::Approach), -1.0},
        {proto::kSlotRest, 1.0}, {proto::bowlSlot(2, proto::Approach), -1.0},
    };
    for (const auto &c : cases) {
        const ServoPose start = slotPose(s, c.slot);
        const ArmFrames before = forwardKinematics(start);
        const JogResult j = jogVertical(start, c.dz, JogPitch::Keep, Calibration::defaults(), 0.0);
        QVERIFY2(j.ok, qPrintable(QStringLiteral("slot %1 dz %2: %3").arg(c.slot).arg(c.dz).arg(j.reason)));
        const ArmFrames after = forwardKinematics(j.pose);
        QVERIFY2(near(after.tip, before.tip + Eigen::Vector3d(0, 0, c.dz), 0.05),
                 str(before.tip) + " -> " + str(after.tip));
        QVERIFY(std::fabs(wrapDeg(after.pitch - before.pitch)) <= 0.2);
        QVERIFY(withinJointLimits(j.pose));
        QVERIFY(j.reason.isEmpty());
        // Roll and gripper are left alone.
        QCOMPARE(j.pose[proto::WristRoll], start[proto::WristRoll]);
        QCOMPARE(j.pose[proto::Gripper], start[proto::Gripper]);
    }
}

void TestKinematics::jogTowardAndAwayFromMouth()
{
    // From each bowl's lift pose (r 19.5, z 6, level) half an inch towards the mouth and away.
    const Settings s = defaultSettings();
    const ServoPose mouth = slotPose(s, proto::kSlotMouth);
    const Eigen::Vector3d mouthTip = forwardKinematics(mouth).tip;
    for (uint8_t bowl = 0; bowl < 3; ++bowl) {
        const ServoPose lift = slotPose(s, proto::bowlSlot(bowl, proto::Lift));
        const ArmFrames before = forwardKinematics(lift);
        Eigen::Vector3d dir = mouthTip - before.tip;
        dir.z() = 0;
        dir.normalize();
        for (double d : {0.5, -0.5, 1.0}) {
            const JogResult j = jogTowardMouth(lift, mouth, d);
            if (bowl == 1 && d < 0) {
                // Bowl 2 sits at base 180, the end of its turn: away from the mouth (at +x)
                // means a bearing past 90 degrees.
                QVERIFY(!j.ok);
                QVERIFY2(j.reason.contains(QLatin1String("the base would be outside its limits")),
                         qPrintable(j.reason));
                continue;
            }
            QVERIFY2(j.ok, qPrintable(QStringLiteral("bowl %1, %2 in: %3").arg(bowl + 1).arg(d).arg(j.reason)));
            const ArmFrames after = forwardKinematics(j.pose);
            const Eigen::Vector3d moved = after.tip - before.tip;
            QVERIFY2(near(moved, d * dir, 0.05), str(moved) + " vs " + str(d * dir));
            QVERIFY(std::fabs(moved.z()) <= 0.05);
            QVERIFY(std::fabs(wrapDeg(after.pitch - before.pitch)) <= 0.2);
        }
    }
    // From 3 in short of the mouth, 2 in towards it, at mouth height.
    const JogResult back = jogCartesian(mouth, Eigen::Vector3d(-3, 0, 0));
    QVERIFY2(back.ok, qPrintable(back.reason));
    const JogResult in = jogTowardMouth(back.pose, mouth, 2.0);
    QVERIFY2(in.ok, qPrintable(in.reason));
    QVERIFY(near(forwardKinematics(in.pose).tip, mouthTip - Eigen::Vector3d(1, 0, 0), 0.08));
    // Towards the mouth from a spoon straight above it: no horizontal direction.
    const JogResult up = jogVertical(mouth, 0.4);
    QVERIFY(up.ok);
    const JogResult j = jogTowardMouth(up.pose, mouth, 1.0);
    QVERIFY(!j.ok);
    QCOMPARE(j.pose, up.pose);
    QVERIFY2(j.reason.contains(QLatin1String("straight above or below")), qPrintable(j.reason));
}

void TestKinematics::jogLevelsTheSpoon()
{
    // The mouth pose with the spoon tipped down 10 degrees (wrist servo 27): tip at
    // (3.01 + 12 cos 10, 11.99 - 12 sin 10) = (14.83, 9.91). Level at that tip the wrist goes
    // to (2.83, 9.91), 7.47 in from the shoulder: reachable.
    const ServoPose tipped = pose4(900, 900, 530, 270);
    const ArmFrames before = forwardKinematics(tipped);
    QVERIFY(std::fabs(before.pitch + 10.0) < 1e-9);
    const JogResult j = jogCartesian(tipped, Eigen::Vector3d::Zero(), JogPitch::Level);
    QVERIFY2(j.ok, qPrintable(j.reason));
    const ArmFrames after = forwardKinematics(j.pose);
    QVERIFY(std::fabs(after.pitch) <= 0.2);
    QVERIFY(near(after.tip, before.tip, 0.05));
    // And with a step up at the same time.
    const JogResult k = jogCartesian(tipped, Eigen::Vector3d(0, 0, 1), JogPitch::Level);
    QVERIFY2(k.ok, qPrintable(k.reason));
    QVERIFY(std::fabs(forwardKinematics(k.pose).pitch) <= 0.2);
    QVERIFY(near(forwardKinematics(k.pose).tip, before.tip + Eigen::Vector3d(0, 0, 1), 0.05));
    // Keep leaves it tipped (down 1 in: up, the tipped spoon's wrist would be out of reach).
    const JogResult keep = jogCartesian(tipped, Eigen::Vector3d(0, 0, -1), JogPitch::Keep);
    QVERIFY2(keep.ok, qPrintable(keep.reason));
    QVERIFY(std::fabs(forwardKinematics(keep.pose).pitch + 10.0) <= 0.2);
}

void TestKinematics::jogRefusals()
{
    const ServoPose mouth = pose4(900, 900, 530, 370);
    // Out of reach: 20 in further out.
    JogResult j = jogCartesian(mouth, Eigen::Vector3d(20, 0, 0));
    QVERIFY(!j.ok);
    QCOMPARE(j.pose, mouth);
    QVERIFY2(j.reason.contains(QLatin1String("out of the arm's reach")), qPrintable(j.reason));
    // Reachable only with the shoulder at 0: the arm stretched level at (22, 0, 3).
    const Eigen::Vector3d tip = forwardKinematics(mouth).tip;
    j = jogCartesian(mouth, Eigen::Vector3d(22, 0, 3) - tip);
    QVERIFY(!j.ok);
    QVERIFY2(j.reason.contains(QLatin1String("shoulder would be outside its limits")),
             qPrintable(j.reason));
    // 1 in up from the mouth: the wrist would be 10.44 in from the shoulder.
    j = jogVertical(mouth, 1.0);
    QVERIFY(!j.ok);
    QVERIFY2(j.reason.contains(QLatin1String("out of the arm's reach")), qPrintable(j.reason));
    // Below the table: b1.approach has the tip at z 5 (pitch -20; elbow 7.8, wrist 9.1); a
    // table at 4.5 stops a 1 in step down 0.5 in short, one at 3.5 does not.
    const ServoPose approach = slotPose(defaultSettings(), proto::bowlSlot(0, proto::Approach));
    j = jogVertical(approach, -1.0, JogPitch::Keep, Calibration::defaults(), 4.5);
    QVERIFY(!j.ok);
    QCOMPARE(j.pose, approach);
    QVERIFY2(j.reason.contains(QLatin1String("the spoon tip is 0.5 in below the table")),
             qPrintable(j.reason));
    QVERIFY(jogVertical(approach, -1.0, JogPitch::Keep, Calibration::defaults(), 3.5).ok);
    // Sideways past the base's limit: the spoon held upright at (0, 2, 22), base 180, moved
    // to -x only has the over-the-top solutions (see ikFiltersJointLimits), a swing of the
    // whole arm through the base's range: refused, not done.
    const QVector<IkSolution> upright = inverseKinematics(Eigen::Vector3d(0, 2.0, 22.0), 90);
    QVERIFY(!upright.isEmpty());
    const ServoPose side = upright[0].pose;
    QCOMPARE(int(side[proto::Base]), 1800);
    QVERIFY(!inverseKinematics(Eigen::Vector3d(-0.5, 2.0, 22.0), 90).isEmpty());
    j = jogCartesian(side, Eigen::Vector3d(-0.5, 0, 0));
    QVERIFY(!j.ok);
    QCOMPARE(j.pose, side);
    QVERIFY2(j.reason.contains(QLatin1String("swing")), qPrintable(j.reason));
    // Bad input.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    j = jogCartesian(mouth, Eigen::Vector3d(nan, 0, 0));
    QVERIFY(!j.ok);
    QCOMPARE(j.pose, mouth);
    QVERIFY(!jogTowardMouth(mouth, mouth, nan).ok);
    Calibration bad = Calibration::defaults();
    bad.dir[0] = 0;
    QVERIFY(!jogVertical(mouth, 1.0, JogPitch::Keep, bad).ok);
    QVERIFY(!jogVertical(mouth, 1.0, JogPitch::Keep, Calibration::defaults(), nan).ok);
}

// From many poses, unit steps along each axis: every accepted jog does what was asked, every
// refusal says why and leaves the pose alone.
void TestKinematics::jogPropertyOverManyPoses()
{
    const Eigen::Vector3d steps[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    int accepted = 0, refused = 0, swings = 0;
    for (int b = 100; b <= 1700; b += 400)
        for (int s = 300; s <= 1500; s += 200)
            for (int e = 100; e <= 1700; e += 200)
                for (int w = 100; w <= 1700; w += 200) {
                    const ServoPose p = pose4(b, s, e, w);
                    const ArmFrames before = forwardKinematics(p);
                    for (const Eigen::Vector3d &d : steps) {
                        const JogResult j = jogCartesian(p, d);
                        if (!j.ok) {
                            ++refused;
                            swings += j.reason.contains(QLatin1String("swing"));
                            QVERIFY(!j.reason.isEmpty());
                            QCOMPARE(j.pose, p);
                            continue;
                        }
                        ++accepted;
                        const ArmFrames after = forwardKinematics(j.pose);
                        QVERIFY2(near(after.tip, before.tip + d, 0.05), str(p));
                        QVERIFY(std::fabs(wrapDeg(after.pitch - before.pitch)) <= 0.2);
                        QVERIFY(withinJointLimits(j.pose));
                        // No accepted 1 in step swings the wrist or elbow more than 3 in.
                        QVERIFY2((after.wrist - before.wrist).norm() <= 3.0, str(p));
                        QVERIFY2((after.elbow - before.elbow).norm() <= 3.0, str(p));
                    }
                }
    qInfo("jog steps: %d accepted, %d refused (%d as swings)", accepted, refused, swings);
    QVERIFY(accepted > refused);
}

void TestKinematics::pathDefaultCycleIsClean()
{
    // The firmware's factory cycle for each bowl in use: rest, approach, dip, scoop, lift,
    // carry (level) to the mouth, back to rest.
    const Settings s = defaultSettings();
    PathRules rules;
    rules.tableInches = s.value(proto::Setting::Table) / 10.0;
    rules.pitchTolerance = 1.0;
    for (uint8_t bowl = 0; bowl < s.value(proto::Setting::Bowls); ++bowl) {
        QVector<PathPoint> path;
        for (uint8_t slot : {proto::kSlotRest, proto::bowlSlot(bowl, proto::Approach),
                             proto::bowlSlot(bowl, proto::Dip), proto::bowlSlot(bowl, proto::Scoop),
                             proto::bowlSlot(bowl, proto::Lift), proto::kSlotMouth,
                             proto::kSlotRest}) {
            char name[16];
            proto::slotName(slot, name);
            path.append(PathPoint{slotPose(s, slot), QString::fromLatin1(name),
                                  slot == proto::bowlSlot(bowl, proto::Lift)});
        }
        const PathCheck c = checkPath(path, rules);
        QVERIFY2(c.ok, qPrintable(c.reason));
        QCOMPARE(c.segment, -1);
        QVERIFY(c.reason.isEmpty());
    }
}

void TestKinematics::pathBelowTableMidSegment()
{
    // A = servo (90, 60, 0, 60): theta (0, 60, -90, -30). Elbow z = 3 + 5 sin 60 = 7.330,
    // wrist z = 7.330 + 5 sin(-30) = 4.830; spoon pitch -60: tip z = 4.830 - 12 sin 60 = -5.562.
    // B = the wrist at servo 0 (theta4 -90): pitch -120, tip z again -5.562. On the way the
    // wrist servo passes 30 (pitch -90, halfway), where the spoon hangs straight down:
    // tip z = 4.830 - 12 = -7.170. With the table at -7 in both ends are clear and the middle is
    // 0.17 in below: segment 2 (A -> B) fails at 50%.
    const ServoPose mouth = pose4(900, 900, 530, 370);
    const ServoPose a = pose4(900, 600, 0, 600);
    const ServoPose b = pose4(900, 600, 0, 0);
    PathRules rules;
    rules.tableInches = -7.0;
    QVERIFY(checkPath({PathPoint{mouth, "mouth"}, PathPoint{a, "A"}}, rules).ok);
    QVERIFY(checkPath({PathPoint{a, "A"}}, rules).ok);
    QVERIFY(checkPath({PathPoint{b, "B"}}, rules).ok);
    const PathCheck c =
        checkPath({PathPoint{mouth, "mouth"}, PathPoint{a, "A"}, PathPoint{b, "B"}}, rules);
    QVERIFY(!c.ok);
    QCOMPARE(c.segment, 1);
    QVERIFY2(std::fabs(c.at - 0.5) < 1e-9, QByteArray::number(c.at));
    QCOMPARE(c.reason, QStringLiteral("segment 2 (A -> B) at 50%: the spoon tip is 0.2 in below the table"));
    // The firmware's own end-point check passes both ends (the table in tenths).
    Settings s = defaultSettings();
    s.values[uint8_t(proto::Setting::Table)] = -70;
    QVERIFY(aboveTable(s, a.data()) && aboveTable(s, b.data()));
    // A lower table clears the whole move; unnamed poses are numbered from 1.
    rules.tableInches = -7.2;
    QVERIFY(checkPath({PathPoint{a}, PathPoint{b}}, rules).ok);
    rules.tableInches = 5.0; // above A's wrist (4.83) and tip: the first pose fails at once
    const PathCheck d = checkPath({PathPoint{a}, PathPoint{b}}, rules);
    QVERIFY(!d.ok);
    QCOMPARE(d.segment, 0);
    QVERIFY2(d.reason.startsWith(QLatin1String("segment 1 (pose 1 -> pose 2) at ")), qPrintable(d.reason));
}

void TestKinematics::pathOutOfLimits()
{
    const Settings s = defaultSettings();
    const ServoPose rest = slotPose(s, proto::kSlotRest);
    const ServoPose mouth = slotPose(s, proto::kSlotMouth);
    ServoPose wide = mouth;
    wide[proto::Base] = 1900; // 190 degrees: the base only turns 0..180; heights unchanged
    PathRules rules;
    const PathCheck c = checkPath({PathPoint{rest, "rest"}, PathPoint{mouth, "mouth"},
                                   PathPoint{wide, "wide"}, PathPoint{rest, "rest"}},
                                  rules);
    QVERIFY(!c.ok);
    QCOMPARE(c.segment, 1);
    QCOMPARE(c.at, 1.0);
    QCOMPARE(c.reason, QStringLiteral("segment 2 (mouth -> wide) at 100%: the base servo is at "
                                      "190.0°, outside its limits 0.0°-180.0°"));
    // A single pose out of limits (gripper beyond closed).
    ServoPose grip = rest;
    grip[proto::Gripper] = 800;
    const PathCheck g = checkPath({PathPoint{grip, "rest"}}, rules);
    QVERIFY(!g.ok);
    QCOMPARE(g.segment, 0);
    QCOMPARE(g.reason, QStringLiteral("rest: the gripper servo is at 80.0°, outside its limits "
                                      "10.0°-73.0°"));
    // Out of limits at the start is reported at 0%.
    const PathCheck first = checkPath({PathPoint{wide, "wide"}, PathPoint{mouth, "mouth"}}, rules);
    QVERIFY(!first.ok);
    QCOMPARE(first.segment, 0);
    QCOMPARE(first.at, 0.0);
}

void TestKinematics::pathTiltedCarry()
{
    const Settings s = defaultSettings();
    const ServoPose rest = slotPose(s, proto::kSlotRest);
    const ServoPose lift = slotPose(s, proto::bowlSlot(0, proto::Lift));
    ServoPose mouth = slotPose(s, proto::kSlotMouth);
    mouth[proto::WristPitch] = int16_t(mouth[proto::WristPitch] + 100); // pitch +10 at the mouth
    PathRules rules;
    rules.pitchTolerance = 5.0;
    QVector<PathPoint> path = {PathPoint{rest, "rest"}, PathPoint{lift, "b1.lift", true},
                               PathPoint{mouth, "mouth"}, PathPoint{rest, "rest"}};
    const PathCheck c = checkPath(path, rules);
    QVERIFY(!c.ok);
    QCOMPARE(c.segment, 1);
    QCOMPARE(c.at, 1.0); // the pitch runs linearly from 0 to 10: worst at the mouth
    QCOMPARE(c.reason, QStringLiteral("segment 2 (b1.lift -> mouth) at 100%: the spoon tilts "
                                      "10.0° from level while carrying food (tolerance 5.0°)"));
    // Not carrying: the tilt does not matter.
    path[1].carrying = false;
    QVERIFY(checkPath(path, rules).ok);
    // Carrying with a reference of 5 degrees: 0 and 10 are both within 5 of it.
    path[1].carrying = true;
    rules.levelPitch = 5.0;
    QVERIFY(checkPath(path, rules).ok);
    rules.levelPitch = 0.0;
    rules.pitchTolerance = 10.0;
    QVERIFY(checkPath(path, rules).ok);
}

void TestKinematics::pathBadInput()
{
    const ServoPose rest = pose4(900, 1570, 210, 70);
    PathRules rules;
    QVERIFY(!checkPath({}, rules).ok);
    rules.tableInches = std::numeric_limits<double>::quiet_NaN();
    PathCheck c = checkPath({PathPoint{rest}}, rules);
    QVERIFY(!c.ok);
    QVERIFY(!c.reason.isEmpty());
    rules = PathRules();
    rules.pitchTolerance = -1;
    QVERIFY(!checkPath({PathPoint{rest}}, rules).ok);
    Calibration bad = Calibration::defaults();
    bad.dir[3] = 2;
    QVERIFY(!checkPath({PathPoint{rest}}, PathRules(), bad).ok);
    // Poses at the far ends of int16 do not crash the sampler.
    const ServoPose wild{-32768, 32767, -32768, 32767, -32768, 32767};
    c = checkPath({PathPoint{wild}, PathPoint{rest}}, PathRules());
    QVERIFY(!c.ok);
    QCOMPARE(c.segment, 0);
}

// The firmware's planar check (integers: lengths in 1/1000 in, a sine table of whole degrees
// scaled by 16384, interpolated between degrees) and this Eigen model give the same heights,
// reach and pitch for the same servo pose, with the default and with a reversed calibration.
// The firmware's error per link term: table rounding 0.5/16384 = 3.1e-5 of the length, linear
// interpolation within a degree at most (pi/180)^2 / 8 = 3.8e-5, truncation 1/1000 in. Over
// the three terms (22 in): 22 * 6.9e-5 + 0.003 = 0.0045 in. Pitch is the sum of integer tenths
// on both sides: exact.
constexpr double kFirmwareTolerance = 0.0045; // inches

void TestKinematics::agreesWithFirmware()
{
    Settings s = defaultSettings();
    Calibration cal = Calibration::defaults();
    double worst = 0;
    for (int round = 0; round < 2; ++round) {
        if (round == 1) {
            reverseCalibration(s, cal);
            QVERIFY(validSettings(s));
        }
        int compared = 0;
        for (int b = 0; b <= 1800; b += 300)
            for (int sh = 150; sh <= 1650; sh += 50)
                for (int e = 0; e <= 1800; e += 60)
                    for (int w = 0; w <= 1800; w += 60) {
                        // Odd tenths too, so the table's interpolation is exercised.
                        const ServoPose p = pose4(b, sh + (e % 7), e + (w % 9), w + (sh % 5));
                        const ArmHeights h = armHeights(s, p.data());
                        const ArmFrames f = forwardKinematics(p, cal);
                        const double d[4] = {h.elbow / 1000.0 - f.elbow.z(),
                                             h.wrist / 1000.0 - f.wrist.z(),
                                             h.tip / 1000.0 - f.tip.z(),
                                             h.tipReach / 1000.0 - f.reach};
                        for (double v : d) {
                            worst = std::max(worst, std::fabs(v));
                            QVERIFY2(std::fabs(v) <= kFirmwareTolerance,
                                     str(p) + " differs by " + QByteArray::number(v));
                        }
                        QVERIFY2(std::fabs(wrapDeg(h.pitch / 10.0 - f.pitch)) < 1e-9, str(p));
                        const DhAngles t = servoToDh(p, cal);
                        for (int j = 0; j < 4; ++j)
                            QCOMPARE(dhTenths(s, uint8_t(j), p[j]) / 10.0, t[j]);
                        ++compared;
                    }
        QVERIFY(compared > 20000);
    }
    qInfo("firmware vs Eigen FK: largest difference %.4f in", worst);
}

// The firmware's aboveTable() and a one-pose checkPath() agree wherever the margin is more
// than the firmware's rounding, for several table heights.
void TestKinematics::agreesWithFirmwareTableCheck()
{
    Settings s = defaultSettings();
    int above = 0, below = 0;
    for (int table10 : {-50, 0, 30, 80}) {
        s.values[uint8_t(proto::Setting::Table)] = int16_t(table10);
        PathRules rules;
        rules.tableInches = table10 / 10.0;
        for (int sh = 150; sh <= 1650; sh += 100)
            for (int e = 0; e <= 1800; e += 100)
                for (int w = 0; w <= 1800; w += 100) {
                    const ServoPose p = pose4(900, sh, e, w);
                    const ArmFrames f = forwardKinematics(p);
                    const double low = std::min({f.elbow.z(), f.wrist.z(), f.tip.z()});
                    if (std::fabs(low - rules.tableInches) <= kFirmwareTolerance)
                        continue;
                    const bool fw = aboveTable(s, p.data());
                    QCOMPARE(checkPath({PathPoint{p}}, rules).ok, fw);
                    (fw ? above : below)++;
                }
    }
    QVERIFY(above > 100 && below > 100);
}

// The firmware's front pose (kinematics.h frontPose), judged by this Eigen model: the spoon tip
// 3.25 in further back along the mouth pose's facing direction, at the mouth's height and
// pitch, the base, roll and gripper the mouth's, the elbow on the mouth's side, inside the joint
// limits and above the table. Wherever the console's inverse kinematics finds such a pose, the
// firmware finds one too; where it finds none, the firmware says so. Over a grid of mouth poses,
// with the default and with a reversed calibration.
void TestKinematics::firmwareFrontPose()
{
    Settings s = defaultSettings();
    Calibration cal = Calibration::defaults();
    const double back = kFrontReach / 1000.0;
    // Each of the firmware's two searches ends within a tenth of a degree, 0.04 in at the tip
    // (kinematics.cpp), and its integers round against Eigen's.
    const double tol = 0.05 + 2 * kFirmwareTolerance;
    int found = 0, none = 0;
    for (int round = 0; round < 2; ++round) {
        if (round == 1)
            reverseCalibration(s, cal);
        for (int sh = 150; sh <= 1650; sh += 75)
            for (int e = 0; e <= 1800; e += 75)
                for (int w = 0; w <= 1800; w += 75) {
                    const ServoPose mouth = pose4(900, sh, e, w);
                    const ArmFrames m = forwardKinematics(mouth, cal);
                    if (std::fabs(m.pitch) > 30 || !aboveTable(s, mouth.data()))
                        continue; // not a mouth pose: the spoon is held near level
                    for (int j = 0; j < proto::kJoints; ++j)
                        s.poses[proto::kSlotMouth][j] = mouth[j];
                    ServoPose out{};
                    const bool fw = frontPose(s, out.data());
                    // The console's answer: the tip back along the facing direction.
                    const Eigen::Vector3d facing(std::cos(rad(servoToDh(mouth, cal)[0])),
                                                 std::sin(rad(servoToDh(mouth, cal)[0])), 0);
                    const Eigen::Vector3d target = m.tip - back * facing;
                    const bool mouthUp = servoToDh(mouth, cal)[2] <= 0;
                    bool console = false;
                    for (const IkSolution &k : inverseKinematics(target, m.pitch, cal, mouth)) {
                        const bool up = servoToDh(k.pose, cal)[2] <= 0;
                        // A degree inside the limits: the two round differently at a limit.
                        bool inside = aboveTable(s, k.pose.data());
                        for (int j = 1; j <= 3; ++j)
                            inside = inside && k.pose[j] >= arm::jointMin(uint8_t(j)) + 10 &&
                                     k.pose[j] <= arm::jointMax(uint8_t(j)) - 10;
                        if (!k.overTheTop && up == mouthUp && inside)
                            console = true;
                    }
                    if (!fw) {
                        ++none;
                        QVERIFY2(!console, "the console finds a front pose for " + str(mouth));
                        continue;
                    }
                    ++found;
                    const ArmFrames f = forwardKinematics(out, cal);
                    QVERIFY2((f.tip - target).norm() <= tol, str(mouth) + " -> " + str(out) + ": tip " + str(f.tip) + " wanted " + str(target));
                    QVERIFY2(std::fabs(wrapDeg(f.pitch - m.pitch)) < 1e-9, str(mouth) + " -> " + str(out));
                    QCOMPARE(out[0], mouth[0]);
                    QCOMPARE(out[4], mouth[4]);
                    QCOMPARE(out[5], mouth[5]);
                    // The elbow's side, unless the arm is stretched straight (theta3 0: either).
                    const double t3 = servoToDh(out, cal)[2];
                    QVERIFY2(t3 == 0 || (t3 < 0) == mouthUp, str(mouth) + " -> " + str(out));
                    QVERIFY(validPose(out.data()));
                    QVERIFY(aboveTable(s, out.data()));
                }
    }
    qInfo("front pose: found for %d mouth poses, none for %d", found, none);
    QVERIFY(found > 500);
    // The factory mouth's, by hand: 3.25 in back from r 15.01, z 11.99, level.
    Settings d = defaultSettings();
    ServoPose out{};
    QVERIFY(frontPose(d, out.data()));
    const ArmFrames f = forwardKinematics(out);
    QVERIFY2(std::fabs(f.reach - (15.009 - 3.25)) < 0.03 && std::fabs(f.tip.z() - 11.993) < 0.03, str(f.tip));
}

QTEST_GUILESS_MAIN(TestKinematics)
#include "tst_kinematics.moc"
