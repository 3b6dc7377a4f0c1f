// cmd_kinematics.cpp - "spoonful-cli fk" and "ik": the console's arm model, no robot needed.
//
// fk takes the paper's DH joint angles (or servo degrees with --servo) and prints where the
// spoon tip is; ik goes the other way and prints every solution core's inverse kinematics
// finds. Both use core/armgeometry.h, the model the console checks taught poses with.
#include <QJsonArray>

#include <cmath>

#include "cli.h"
#include "armgeometry.h"

namespace spoonful {
namespace cli {

namespace {

const QString kCal = QStringLiteral("cal");
const QString kServo = QStringLiteral("servo");

void addCalibrationOption(QCommandLineParser &p)
{
    p.addOption({kCal,
                 QStringLiteral("Calibration for servo degrees: off1,off2,off3,off4,dir1,dir2,dir3,dir4 "
                                "(offsets in servo tenths, directions +1 or -1). Default: the "
                                "Braccio's, 900,0,900,900,1,1,1,1."),
                 QStringLiteral("list")});
}

// The calibration from --cal, or the default one. false (with a message) on bad text.
bool readCalibration(const QCommandLineParser &p, Calibration &cal, QString &why)
{
    cal = Calibration::defaults();
    if (!p.isSet(kCal))
        return true;
    const QStringList parts = optionValue(p, kCal).split(',');
    if (parts.size() != 8) {
        why = QStringLiteral("--cal wants 8 numbers (4 offsets, 4 directions), not %1").arg(parts.size());
        return false;
    }
    for (int i = 0; i < 8; ++i) {
        bool ok = false;
        const int v = parts[i].trimmed().toInt(&ok);
        if (!ok) {
            why = QStringLiteral("--cal: \"%1\" is not a whole number").arg(parts[i]);
            return false;
        }
        (i < 4 ? cal.offset[i] : cal.dir[i - 4]) = v;
    }
    if (!cal.valid()) {
        why = QStringLiteral("--cal: each direction must be 1 or -1 and each offset within -1800 to 1800");
        return false;
    }
    return true;
}

// The positional arguments as numbers; false (with a message) if any is not one.
bool readNumbers(const QStringList &args, QVector<double> &out, QString &why)
{
    for (const QString &a : args) {
        double v;
        if (!toNumber(a, v)) {
            why = QStringLiteral("\"%1\" is not a number").arg(a);
            return false;
        }
        out << v;
    }
    return true;
}

QJsonArray array(const double *v, int n)
{
    QJsonArray a;
    for (int i = 0; i < n; ++i)
        a << v[i];
    return a;
}

} // namespace

int runFk(Context &c)
{
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("T1 T2 T3 T4 T5"),
                            QStringLiteral("DH joint angles in degrees (Table II): base, shoulder, elbow, "
                                           "wrist pitch, wrist roll."));
    p.addOption({kServo, QStringLiteral("The angles are servo degrees (5, or 6 with the gripper), turned "
                                        "into DH angles by the calibration.")});
    addCalibrationOption(p);
    int r = parse(c, p, QStringLiteral("Prints one line: the spoon tip's x y z in inches in the base frame {0}\n"
                                       "and the spoon's pitch in degrees (the elevation of the wrist-to-tip\n"
                                       "segment; 0 is level)."));
    if (r >= 0)
        return r;
    const bool servo = p.isSet(kServo);
    const QStringList args = positionals(p);
    QVector<double> v;
    QString why;
    if (!readNumbers(args, v, why))
        return fail(c, Usage, why);
    if (!(v.size() == 5 || (servo && v.size() == 6)))
        return fail(c, Usage, servo ? QStringLiteral("give 5 or 6 servo angles, not %1").arg(v.size())
                                    : QStringLiteral("give 5 joint angles T1..T5, not %1").arg(v.size()));
    Calibration cal;
    if (!readCalibration(p, cal, why))
        return fail(c, Usage, why);
    if (p.isSet(kCal) && !servo)
        return fail(c, Usage, QStringLiteral("--cal applies to servo degrees: add --servo"));

    DhAngles theta{};
    ServoPose pose{};
    if (servo) {
        for (int j = 0; j < proto::kJoints; ++j) {
            const double tenths = j < v.size() ? v[j] * 10.0 : kDefaultGripper;
            if (std::fabs(tenths) > 32767)
                return fail(c, Usage, QStringLiteral("%1 is no servo angle").arg(v[j]));
            pose[j] = int16_t(std::lround(tenths));
        }
        theta = servoToDh(pose, cal);
        if (!withinJointLimits(pose))
            c.err << "spoonful-cli fk: note: a joint is outside the Braccio's limits\n";
    } else {
        std::copy(v.begin(), v.begin() + 5, theta.begin());
    }
    const ArmFrames f = forwardKinematics(theta);
    if (c.json) {
        QJsonObject o{{"x", f.tip.x()}, {"y", f.tip.y()}, {"z", f.tip.z()}, {"pitch", f.pitch},
                      {"theta", array(theta.data(), 5)}};
        if (servo) {
            double s[proto::kJoints];
            for (int j = 0; j < proto::kJoints; ++j)
                s[j] = pose[j] / 10.0;
            o["servo"] = array(s, proto::kJoints);
        }
        printJson(c, o);
    } else {
        c.out << fixed(f.tip.x(), 3) << ' ' << fixed(f.tip.y(), 3) << ' ' << fixed(f.tip.z(), 3) << ' '
              << fixed(f.pitch, 2) << '\n';
    }
    return Ok;
}

int runIk(Context &c)
{
    QCommandLineParser p;
    p.addPositionalArgument(QStringLiteral("X Y Z PITCH"),
                            QStringLiteral("Spoon tip in inches in the base frame {0}, spoon pitch in degrees."));
    p.addOption({kServo, QStringLiteral("Print servo degrees (base shoulder elbow wrist roll gripper, as "
                                        "$P takes them) instead of DH angles.")});
    addCalibrationOption(p);
    int r = parse(c, p, QStringLiteral("Prints every pose within the joint limits that puts the spoon tip\n"
                                       "at X Y Z with the given pitch, one a line, as DH angles T1..T5\n"
                                       "(T5 = 0: roll at servo 90), facing the target first, elbow up\n"
                                       "first; or \"unreachable\" (exit 1)."));
    if (r >= 0)
        return r;
    QVector<double> v;
    QString why;
    if (!readNumbers(positionals(p), v, why))
        return fail(c, Usage, why);
    if (v.size() != 4)
        return fail(c, Usage, QStringLiteral("give X Y Z PITCH, 4 numbers, not %1").arg(v.size()));
    Calibration cal;
    if (!readCalibration(p, cal, why))
        return fail(c, Usage, why);

    const QVector<IkSolution> sols = inverseKinematics(Eigen::Vector3d(v[0], v[1], v[2]), v[3], cal);
    if (sols.isEmpty()) {
        if (c.json)
            printJson(c, QJsonObject{{"unreachable", true}});
        else
            c.out << "unreachable\n";
        return No;
    }
    const bool servo = p.isSet(kServo);
    for (const IkSolution &s : sols) {
        const DhAngles theta = servoToDh(s.pose, cal);
        double deg[proto::kJoints];
        for (int j = 0; j < proto::kJoints; ++j)
            deg[j] = s.pose[j] / 10.0;
        if (c.json) {
            printJson(c, QJsonObject{{"theta", array(theta.data(), 5)},
                                     {"servo", array(deg, proto::kJoints)},
                                     {"elbowUp", s.elbowUp},
                                     {"overTheTop", s.overTheTop}});
            continue;
        }
        QStringList cells;
        if (servo)
            for (double d : deg)
                cells << fixed(d, 1);
        else
            for (double t : theta)
                cells << fixed(t, 1);
        c.out << cells.join(' ') << '\n';
    }
    return Ok;
}

} // namespace cli
} // namespace spoonful
