// recorder.cpp - see recorder.h.
#include "recorder.h"

#include <cmath>

#include "armgeometry.h"
#include "robotclient.h"

namespace spoonful {

Recorder::Recorder(RobotClient *client, QObject *parent) : QObject(parent), client_(client)
{
    connect(client_, &RobotClient::telemetryReceived, this, &Recorder::onTelemetry);
}

Recorder::~Recorder() { stop(); }

QString Recorder::header()
{
    return QStringLiteral("t_s,state,j1,j2,j3,j4,j5,j6,x_in,y_in,z_in,pitch_deg,zx,present");
}

QString Recorder::row(double t, const proto::Telemetry &s, const Settings &robot)
{
    Calibration c = calibrationOf(robot);
    ServoPose pose;
    std::copy(s.joints, s.joints + proto::kJoints, pose.begin());
    ArmFrames f = forwardKinematics(pose, c);
    QStringList cells{QString::number(t, 'f', 3), QString(QChar(char(s.state)))};
    for (int j = 0; j < proto::kJoints; ++j)
        cells << QString::number(s.joints[j] / 10.0, 'f', 1);
    cells << QString::number(f.tip.x(), 'f', 3) << QString::number(f.tip.y(), 'f', 3)
          << QString::number(f.tip.z(), 'f', 3)
          << QString::number(std::abs(f.pitch) < 0.005 ? 0.0 : f.pitch, 'f', 2) // never "-0.00"
          << (s.z == proto::kNoDistance ? QString() : QString::number(s.z))
          << QString::number((s.flags & proto::kFlagPresent) ? 1 : 0);
    return cells.join(',');
}

bool Recorder::start(const QString &path)
{
    stop();
    file_.setFileName(path);
    if (!file_.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
        error_ = QStringLiteral("%1: %2").arg(path, file_.errorString());
        return false;
    }
    stream_.setDevice(&file_);
    stream_ << header() << '\n';
    rows_ = 0;
    error_.clear();
    clock_.start();
    return true;
}

void Recorder::stop()
{
    if (!file_.isOpen())
        return;
    stream_.flush();
    file_.close();
}

void Recorder::onTelemetry(const proto::Telemetry &t)
{
    if (!file_.isOpen())
        return;
    stream_ << row(clock_.elapsed() / 1000.0, t, client_->state()) << '\n';
    ++rows_;
    if (stream_.status() != QTextStream::Ok) {
        error_ = QStringLiteral("%1: write failed").arg(file_.fileName());
        stop();
    }
}

} // namespace spoonful
