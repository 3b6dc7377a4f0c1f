// describe.h - the robot's state in words and JSON for spoonful-cli, and the cycle check it runs.
// The rules themselves (the taught cycle, the bowls using a slot, the calibration held in the
// settings) are core's (consolemodel.h, armgeometry.h): the console and the CLI check the same.
#ifndef SPOONFUL_CLI_DESCRIBE_H
#define SPOONFUL_CLI_DESCRIBE_H

#include <QJsonObject>
#include <QString>
#include <QVector>

#include <optional>

#include "connection.h" // before consolemodel.h, which needs the complete type
#include "consolemodel.h"
#include "armgeometry.h"
#include "protocol.h"
#include "settings.h"

namespace spoonful {
namespace cli {

QString stateName(proto::State s);       // "Idle", "AtMouth", ...
QString flagsText(uint8_t flags);        // "present,zx-ok,unsaved" or "none"
QString degreesList(const int16_t *tenths, int n, QChar sep = QLatin1Char(',')); // "90.0,157.0"

ServoPose servoPose(const int16_t *tenths);

// "Idle j=90.0,... z=120 flags=zx-ok bowl=1 tip=x,y,z pitch=p" and the same as JSON.
QString statusLine(const proto::Telemetry &t, const Calibration &cal);
QJsonObject statusJson(const proto::Telemetry &t, const Calibration &cal);

// Parses a slot name ("rest", "mouth", "b2.dip"); -1 if it is none.
int parseSlot(const QString &name);

// checkPath of bowl bowl0's taught cycle (core's taughtCycle) under the settings' own table and
// calibration, with the given carrying tolerance; replaceSlot >= 0 puts replacement in that slot.
PathCheck checkCycle(const Settings &s, uint8_t bowl0, double pitchTolerance, int replaceSlot = -1,
                     const ServoPose &replacement = {});

} // namespace cli
} // namespace spoonful

#endif
