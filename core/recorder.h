// recorder.h - telemetry to CSV, with the spoon's position worked out by forward kinematics.
//
// One row per telemetry line: seconds since the start, the cycle state, the six joint angles
// (servo degrees), the spoon tip's x, y, z (inches, frame {0}) and pitch (degrees) under the
// robot's own calibration, the ZX distance (empty when nothing is in range) and presence.
// Plotting time against x, y and z gives the paper's Figure 6.
#ifndef SPOONFUL_CORE_RECORDER_H
#define SPOONFUL_CORE_RECORDER_H

#include <QElapsedTimer>
#include <QFile>
#include <QObject>
#include <QTextStream>

#include "protocol.h"
#include "settings.h"

namespace spoonful {

class RobotClient;

class Recorder : public QObject {
    Q_OBJECT
public:
    explicit Recorder(RobotClient *client, QObject *parent = nullptr);
    ~Recorder() override;

    // Starts a new file (overwrites); false with error() set when it cannot be written.
    bool start(const QString &path);
    void stop();
    bool recording() const { return file_.isOpen(); }
    qint64 rows() const { return rows_; }
    QString error() const { return error_; }

    static QString header();
    // One CSV row for a telemetry sample at time t (seconds), with the robot's settings.
    static QString row(double t, const proto::Telemetry &sample, const Settings &robot);

private:
    void onTelemetry(const proto::Telemetry &t);

    RobotClient *client_;
    QFile file_;
    QTextStream stream_;
    QElapsedTimer clock_;
    qint64 rows_ = 0;
    QString error_;
};

} // namespace spoonful

#endif
