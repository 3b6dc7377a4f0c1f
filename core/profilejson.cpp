// profilejson.cpp - the profile's JSON format (profile.h; schemas 1 and 2, docs/profiles.md);
// the fields are read by profilereader.cpp.
//
// The writer is hand-made rather than QJsonDocument::toJson() because the format promises a fixed,
// readable key order (QJsonObject sorts keys) and angles with exactly one decimal ("90.0"). The
// reader is QJsonDocument, so line and column of a syntax error come from QJsonParseError.
#include "profile.h"
#include "profilereader.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>


namespace spoonful {

using proto::Setting;

namespace {

constexpr uint8_t kNumeric = proto::kNumericSettings;

Setting settingAt(uint8_t i) { return static_cast<Setting>(i); }

// ---- writing --------------------------------------------------------------------------------

QByteArray quoted(const QString &text)
{
    QByteArray out("\"");
    for (const char c : text.toUtf8()) {
        switch (c) {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\r': out += "\\r"; break;
        case '\t': out += "\\t"; break;
        default:
            if (static_cast<unsigned char>(c) < 0x20)
                out += QByteArray("\\u00") + QByteArray::number(static_cast<unsigned char>(c), 16)
                                                 .rightJustified(2, '0');
            else
                out += c;
        }
    }
    return out + '"';
}

QString syntaxProblem(const QByteArray &json, const QJsonParseError &e)
{
    const int offset = qBound(0, e.offset, int(json.size()));
    const QByteArray before = json.left(offset);
    const int line = before.count('\n') + 1;
    const int column = offset - (before.lastIndexOf('\n') + 1) + 1;
    return QCoreApplication::translate("spoonful::Profile",
                                       "not valid JSON at line %1, column %2 (byte %3): %4")
        .arg(line)
        .arg(column)
        .arg(offset)
        .arg(e.errorString());
}

} // namespace

QByteArray toJson(const Profile &p)
{
    QByteArray out("{\n");
    out += "  \"schema\": " + QByteArray::number(kProfileSchema) + ",\n";
    out += "  \"name\": " + quoted(p.name) + ",\n";
    out += "  \"person\": " + quoted(p.person) + ",\n";
    out += "  \"setting\": " + quoted(p.setting) + ",\n";
    out += "  \"notes\": " + quoted(p.notes) + ",\n";
    out += "  \"poses\": {\n";
    for (uint8_t slot = 0; slot < proto::kSlots; ++slot) {
        out += "    " + quoted(slotName(slot)) + ": [";
        for (uint8_t j = 0; j < proto::kJoints; ++j)
            out += (j ? ", " : "") + formatTenths(p.poses[slot][j]).toLatin1();
        out += slot + 1 < proto::kSlots ? "],\n" : "]\n";
    }
    out += "  },\n";
    out += "  \"foods\": [";
    for (uint8_t b = 0; b < proto::kMaxBowls; ++b)
        out += (b ? ", " : "") + quoted(p.foods[b]);
    out += "],\n";
    out += "  \"settings\": {\n";
    for (uint8_t i = 0; i < kNumeric; ++i)
        out += "    " + quoted(settingName(settingAt(i))) + ": " + QByteArray::number(p.values[i])
            + (i + 1 < kNumeric ? ",\n" : "\n");
    out += "  }\n}\n";
    return out;
}

ParsedProfile parseProfile(const QByteArray &json)
{
    ParsedProfile result;
    if (json.trimmed().isEmpty()) {
        result.problems << QCoreApplication::translate("spoonful::Profile", "empty file");
        return result;
    }
    if (json.size() > kProfileMaxBytes) {
        result.problems << QCoreApplication::translate(
                               "spoonful::Profile",
                               "%1 bytes, too large to be a profile (at most %2)")
                               .arg(json.size())
                               .arg(kProfileMaxBytes);
        return result;
    }
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError) {
        result.problems << syntaxProblem(json, error);
        return result;
    }
    if (!doc.isObject()) {
        result.problems << QCoreApplication::translate(
            "spoonful::Profile", "expected a JSON object at the top, found a list");
        return result;
    }
    const QJsonObject root = doc.object();

    int schema = 0;
    const QJsonValue sv = root.value(QStringLiteral("schema"));
    if (sv.isUndefined()) {
        result.problems << QCoreApplication::translate(
            "spoonful::Profile", "schema: missing (a profile says which schema it follows)");
        return result;
    }
    if (!profilereader::integer(sv, QStringLiteral("schema"), schema, result.problems))
        return result;
    result.schema = schema;
    if (schema > kProfileSchema) {
        result.problems << QCoreApplication::translate(
                               "spoonful::Profile",
                               "schema %1 is newer than this console reads (up to %2): "
                               "open it with a newer Spoonful")
                               .arg(schema)
                               .arg(kProfileSchema);
        return result;
    }
    if (schema < 1) {
        result.problems << QCoreApplication::translate("spoonful::Profile",
                                                       "schema %1 is no profile schema")
                               .arg(schema);
        return result;
    }

    Profile p = Profile::defaults(); // what schema 1 lacks keeps the firmware default
    result.problems = profilereader::fields(root, schema, p);
    if (!result.problems.isEmpty())
        return result; // the fields did not read: validating half a profile says nothing more
    result.problems = p.problems();
    if (result.problems.isEmpty())
        result.profile = p;
    return result;
}

} // namespace spoonful
