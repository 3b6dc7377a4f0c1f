// livereadouts.h - the live panel's readings in words and numbers: the feeding cycle and the
// robot's health (CycleReadout), and the joint angles with their gauges (JointReadout).
//
// Each shows the latest telemetry sample it was given (or dashes before the first) and words
// it again when the language or the locale changes. At 20 Hz most texts do not change, so a
// label is only set when its text does (QLabel repaints on every setText).
#ifndef SPOONFUL_APP_LIVEREADOUTS_H
#define SPOONFUL_APP_LIVEREADOUTS_H

#include <QWidget>

#include "protocol.h"

class QLabel;
class QProgressBar;

namespace spoonful::ui {

// A read-only label of the live view: named, wrapped and selectable.
QLabel *liveDisplay(QWidget *parent, const char *name);
// Sets the text only if it changed.
void setLiveText(QLabel *label, const QString &text);

class CycleReadout : public QWidget {
    Q_OBJECT
public:
    explicit CycleReadout(QWidget *parent = nullptr);

    // sample: nullptr before the first one. food: the current bowl's name, if known.
    // cycleSeen: a spoonful was seen since the robot connected.
    void showSample(const spoonful::proto::Telemetry *sample, const QString &food, bool cycleSeen);
    // Something of the view's own in the free corner under the robot's health (the plots'
    // history): there it costs the view no height.
    void addToCorner(QLayout *item);
    // Greys the readings (not what addToCorner put there).
    void setReadingsEnabled(bool enabled);

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();
    void render();

    bool haveSample_ = false;
    spoonful::proto::Telemetry sample_{};
    QString food_;
    bool cycleSeen_ = false;

    QLabel *caption_ = nullptr;
    QLabel *state_ = nullptr;
    QLabel *bowl_ = nullptr;
    QLabel *presence_ = nullptr;
    QLabel *zxHealth_ = nullptr;
    QLabel *unsaved_ = nullptr;
    QLabel *storeFault_ = nullptr;
};

class JointReadout : public QWidget {
    Q_OBJECT
public:
    explicit JointReadout(QWidget *parent = nullptr);

    void showSample(const spoonful::proto::Telemetry *sample); // nullptr: no sample yet

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();
    void render();

    bool haveSample_ = false;
    spoonful::proto::Telemetry sample_{};
    QLabel *title_ = nullptr;
    QLabel *names_[spoonful::proto::kJoints] = {};
    QLabel *values_[spoonful::proto::kJoints] = {};
    QProgressBar *gauges_[spoonful::proto::kJoints] = {};
};

} // namespace spoonful::ui

#endif
