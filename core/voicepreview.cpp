// voicepreview.cpp - see voicepreview.h.
#include "voicepreview.h"

#include "taughtcycle.h"

namespace spoonful {

QByteArray voicePhrase(const QString &text)
{
    // As RobotClient::voice: the framing characters and control bytes become spaces.
    QByteArray t = text.toUtf8();
    for (char &c : t)
        if (c == '#' || c == '.' || c == '*' || uchar(c) < 0x20 || c == 0x7F)
            c = ' ';
    return t.simplified();
}

VoicePreview previewVoice(const QString &text, const Settings &robot)
{
    VoicePreview v;
    const QByteArray phrase = voicePhrase(text);
    if (phrase.size() > proto::kLineMax) {
        v.tooLong = true;
        v.match.kind = voice::Kind::None;
        return v;
    }
    const char *foods[proto::kMaxBowls];
    const int bowls = bowlsInUse(robot);
    char names[proto::kMaxBowls][proto::kFoodNameMax + 1];
    for (int b = 0; b < proto::kMaxBowls; ++b) {
        // The mirror may hold a name without its NUL only if it is 11 long: copy it bounded.
        qstrncpy(names[b], robot.foods[b], sizeof names[b]);
        foods[b] = b < bowls ? names[b] : "";
    }
    v.match = voice::match(phrase.constData(), uint8_t(phrase.size()), foods, proto::kMaxBowls);
    if (v.match.kind == voice::Kind::Food || v.match.kind == voice::Kind::Ambiguous) {
        v.bowl = v.match.food + 1;
        v.food = QString::fromLatin1(names[v.match.food]);
    }
    if (v.match.kind == voice::Kind::Ambiguous) {
        v.otherBowl = v.match.other + 1;
        v.otherFood = QString::fromLatin1(names[v.match.other]);
    }
    return v;
}

} // namespace spoonful
