// profilereader.h - the fields of a profile file, read for parseProfile (profilejson.cpp).
// Every problem is collected rather than stopping at the first, each naming its field
// ("pose b1.dip: joint 2: expected a number, found a string"); translated (spoonful::Profile).
#ifndef SPOONFUL_CORE_PROFILEREADER_H
#define SPOONFUL_CORE_PROFILEREADER_H

#include <QJsonObject>
#include <QJsonValue>
#include <QStringList>

#include "profile.h"

namespace spoonful::profilereader {

// A whole number; false with the problem added when v is none.
bool integer(const QJsonValue &v, const QString &where, int &out, QStringList &problems);
// The fields of schema 1 or 2 into p, which starts as the firmware defaults (what schema 1
// lacks keeps them); the problems found, empty when every field read.
QStringList fields(const QJsonObject &root, int schema, Profile &p);

} // namespace spoonful::profilereader

#endif
