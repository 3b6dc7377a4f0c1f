// voicepreview.h - what the robot will make of a spoken or typed line, before it is sent: the
// firmware's own matcher (voice.cpp, compiled into core) on the robot's foods in use.
#ifndef SPOONFUL_CORE_VOICEPREVIEW_H
#define SPOONFUL_CORE_VOICEPREVIEW_H

#include <QByteArray>
#include <QString>

#include "settings.h"
#include "voice.h"

namespace spoonful {

// The phrase bytes the robot receives for text (RobotClient::voice sends them as "*...#").
QByteArray voicePhrase(const QString &text);
struct VoicePreview {
    voice::Match match{voice::Kind::Empty, 0, 0, 0};
    bool tooLong = false; // the robot would refuse the line (error:4) before matching it
    int bowl = 0;         // 1-based, for Food and Ambiguous
    int otherBowl = 0;    // 1-based, for Ambiguous
    QString food, otherFood;
};
// What the robot will make of text: the firmware's matcher on the robot's foods in use.
VoicePreview previewVoice(const QString &text, const Settings &robot);

} // namespace spoonful

#endif
