// profilereader.cpp - see profilereader.h.
#include "profilereader.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QSet>

#include <climits>
#include <cmath>

namespace spoonful::profilereader {

using proto::Setting;

namespace {

constexpr uint8_t kNumeric = proto::kNumericSettings;

Setting settingAt(uint8_t i) { return static_cast<Setting>(i); }

// Calibration is the contiguous run off1..dir4 of proto::Setting; schema 1 had none of it.
bool isCalibration(Setting s) { return s >= Setting::Off1 && s <= Setting::Dir4; }

QString typeName(const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Null: return QCoreApplication::translate("spoonful::Profile", "null");
    case QJsonValue::Bool: return QCoreApplication::translate("spoonful::Profile", "true/false");
    case QJsonValue::Double: return QCoreApplication::translate("spoonful::Profile", "a number");
    case QJsonValue::String: return QCoreApplication::translate("spoonful::Profile", "a string");
    case QJsonValue::Array: return QCoreApplication::translate("spoonful::Profile", "a list");
    case QJsonValue::Object: return QCoreApplication::translate("spoonful::Profile", "an object");
    default: return QCoreApplication::translate("spoonful::Profile", "nothing");
    }
}

// Reads a JSON file's fields, collecting every problem rather than stopping at the first.
class Reader {
public:
    QStringList problems;

    void unknownKeys(const QJsonObject &o, const QSet<QString> &known, const QString &where)
    {
        for (auto it = o.begin(); it != o.end(); ++it)
            if (!known.contains(it.key()))
                problems << QCoreApplication::translate(
                                "spoonful::Profile",
                                "%1unknown key \"%2\" (it would be lost on saving)")
                                .arg(where.isEmpty() ? QString() : where + QStringLiteral(": "),
                                     it.key());
    }

    bool text(const QJsonObject &o, const QString &key, bool required, QString &out)
    {
        const QJsonValue v = o.value(key);
        if (v.isUndefined()) {
            if (required)
                problems
                    << QCoreApplication::translate("spoonful::Profile", "%1: missing").arg(key);
            return !required;
        }
        if (!v.isString()) {
            problems << QCoreApplication::translate("spoonful::Profile",
                                                    "%1: expected text, found %2")
                            .arg(key, typeName(v));
            return false;
        }
        out = v.toString();
        return true;
    }

    bool integer(const QJsonValue &v, const QString &where, int &out)
    {
        if (!v.isDouble()) {
            problems << QCoreApplication::translate("spoonful::Profile",
                                                    "%1: expected a whole number, found %2")
                            .arg(where, typeName(v));
            return false;
        }
        const double d = v.toDouble();
        if (!std::isfinite(d) || d != std::floor(d) || d < INT_MIN || d > INT_MAX) {
            problems << QCoreApplication::translate("spoonful::Profile",
                                                    "%1: expected a whole number, found %2")
                            .arg(where, QString::number(d, 'g', 17));
            return false;
        }
        out = static_cast<int>(d);
        return true;
    }

    // A joint angle in degrees: one decimal in schema 2, whole degrees in schema 1.
    bool angle(const QJsonValue &v, const QString &where, bool wholeDegrees, int &tenths)
    {
        if (!v.isDouble()) {
            problems << QCoreApplication::translate("spoonful::Profile",
                                                    "%1: expected a number, found %2")
                            .arg(where, typeName(v));
            return false;
        }
        const double t = v.toDouble() * 10.0;
        if (!std::isfinite(t) || t < INT_MIN || t > INT_MAX) {
            problems << QCoreApplication::translate("spoonful::Profile", "%1: %2 is no angle")
                            .arg(where, QString::number(v.toDouble()));
            return false;
        }
        const double r = std::round(t);
        if (std::fabs(t - r) > 1e-6 || (wholeDegrees && std::fmod(r, 10.0) != 0.0)) {
            problems
                << QCoreApplication::translate(
                       "spoonful::Profile", "%1: %2 has more decimals than the format allows (%3)")
                       .arg(where, QString::number(v.toDouble(), 'g', 17),
                            wholeDegrees
                                ? QCoreApplication::translate("spoonful::Profile", "whole degrees")
                                : QCoreApplication::translate("spoonful::Profile", "one decimal"));
            return false;
        }
        tenths = static_cast<int>(r);
        return true;
    }

    void poses(const QJsonValue &v, bool wholeDegrees, Profile &p)
    {
        if (!v.isObject()) {
            problems << QCoreApplication::translate("spoonful::Profile", "poses: %1")
                            .arg(v.isUndefined()
                                     ? QCoreApplication::translate("spoonful::Profile", "missing")
                                     : QCoreApplication::translate("spoonful::Profile",
                                                                   "expected an object, found %1")
                                           .arg(typeName(v)));
            return;
        }
        const QJsonObject o = v.toObject();
        QSet<QString> known;
        for (uint8_t slot = 0; slot < proto::kSlots; ++slot) {
            const QString name = slotName(slot);
            known << name;
            const QString where
                = QCoreApplication::translate("spoonful::Profile", "pose %1").arg(name);
            const QJsonValue pv = o.value(name);
            if (pv.isUndefined()) {
                problems << QCoreApplication::translate("spoonful::Profile", "%1: missing")
                                .arg(where); // never invent a pose
                continue;
            }
            const QJsonArray a = pv.toArray();
            if (!pv.isArray() || a.size() != proto::kJoints) {
                problems << QCoreApplication::translate(
                                "spoonful::Profile", "%1: expected a list of %2 angles, found %3")
                                .arg(where)
                                .arg(proto::kJoints)
                                .arg(pv.isArray() ? QCoreApplication::translate("spoonful::Profile",
                                                                                "%1 values")
                                                        .arg(a.size())
                                                  : typeName(pv));
                continue;
            }
            for (uint8_t j = 0; j < proto::kJoints; ++j)
                angle(a.at(j),
                      QCoreApplication::translate("spoonful::Profile", "%1: joint %2")
                          .arg(where)
                          .arg(j + 1),
                      wholeDegrees, p.poses[slot][j]);
        }
        unknownKeys(o, known, QStringLiteral("poses"));
    }

    void foods(const QJsonValue &v, Profile &p)
    {
        const QJsonArray a = v.toArray();
        if (!v.isArray() || a.size() != proto::kMaxBowls) {
            problems << QCoreApplication::translate("spoonful::Profile", "foods: %1")
                            .arg(
                                v.isUndefined()
                                    ? QCoreApplication::translate("spoonful::Profile", "missing")
                                : v.isArray()
                                    ? QCoreApplication::translate("spoonful::Profile",
                                                                  "expected %1 names, found %2")
                                          .arg(proto::kMaxBowls)
                                          .arg(a.size())
                                    : QCoreApplication::translate(
                                          "spoonful::Profile", "expected a list of names, found %1")
                                          .arg(typeName(v)));
            return;
        }
        for (uint8_t b = 0; b < proto::kMaxBowls; ++b) {
            if (!a.at(b).isString())
                problems << QCoreApplication::translate("spoonful::Profile",
                                                        "food %1: expected text, found %2")
                                .arg(b + 1)
                                .arg(typeName(a.at(b)));
            else
                p.foods[b] = a.at(b).toString();
        }
    }

    // Numeric settings from object o; those for which include() is false are not read, and a
    // missing one is a problem only when required (schema 2) and otherwise keeps its default.
    template <typename Include>
    void settings(const QJsonObject &o, bool required, Include include, QSet<QString> &known,
                  Profile &p)
    {
        for (uint8_t i = 0; i < kNumeric; ++i) {
            const Setting s = settingAt(i);
            if (!include(s))
                continue;
            const QString name = settingName(s);
            known << name;
            const QJsonValue v = o.value(name);
            if (v.isUndefined()) {
                if (required)
                    problems << QCoreApplication::translate("spoonful::Profile",
                                                            "setting %1: missing")
                                    .arg(name);
                continue;
            }
            integer(v, QCoreApplication::translate("spoonful::Profile", "setting %1").arg(name),
                    p.values[i]);
        }
    }
};

void readSchema2(Reader &r, const QJsonObject &root, Profile &p)
{
    r.text(root, QStringLiteral("name"), true, p.name);
    r.text(root, QStringLiteral("person"), false, p.person);
    r.text(root, QStringLiteral("setting"), false, p.setting);
    r.text(root, QStringLiteral("notes"), false, p.notes);
    r.poses(root.value(QStringLiteral("poses")), false, p);
    r.foods(root.value(QStringLiteral("foods")), p);
    const QJsonValue sv = root.value(QStringLiteral("settings"));
    if (!sv.isObject()) {
        r.problems << QCoreApplication::translate("spoonful::Profile", "settings: %1")
                          .arg(sv.isUndefined()
                                   ? QCoreApplication::translate("spoonful::Profile", "missing")
                                   : QCoreApplication::translate("spoonful::Profile",
                                                                 "expected an object, found %1")
                                         .arg(typeName(sv)));
    } else {
        QSet<QString> known;
        r.settings(sv.toObject(), true, [](Setting) { return true; }, known, p);
        r.unknownKeys(sv.toObject(), known, QStringLiteral("settings"));
    }
    r.unknownKeys(root,
                  {QStringLiteral("schema"), QStringLiteral("name"), QStringLiteral("person"),
                   QStringLiteral("setting"), QStringLiteral("notes"), QStringLiteral("poses"),
                   QStringLiteral("foods"), QStringLiteral("settings")},
                  QString());
}

// Schema 1 (docs/profiles.md): name, poses in whole degrees, foods, and the non-calibration
// settings at the top level. What it lacks keeps the firmware default (p starts as defaults()).
void readSchema1(Reader &r, const QJsonObject &root, Profile &p)
{
    r.text(root, QStringLiteral("name"), true, p.name);
    r.poses(root.value(QStringLiteral("poses")), true, p);
    r.foods(root.value(QStringLiteral("foods")), p);
    QSet<QString> known{QStringLiteral("schema"), QStringLiteral("name"), QStringLiteral("poses"),
                        QStringLiteral("foods")};
    r.settings(root, false, [](Setting s) { return !isCalibration(s); }, known, p);
    r.unknownKeys(root, known, QString());
}

} // namespace

bool integer(const QJsonValue &v, const QString &where, int &out, QStringList &problems)
{
    Reader r;
    const bool ok = r.integer(v, where, out);
    problems << r.problems;
    return ok;
}

QStringList fields(const QJsonObject &root, int schema, Profile &p)
{
    Reader r;
    if (schema == 1)
        readSchema1(r, root, p);
    else
        readSchema2(r, root, p);
    return r.problems;
}

} // namespace spoonful::profilereader
