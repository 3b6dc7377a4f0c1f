// jointjogbox.h - the teach panel's joints: one row per joint to jog it and see its angle.
//
// A held -/+ button or a dragged slider keeps the joint going through the JogRepeater (the
// firmware's dead-man jog: letting go stops the arm). The selected joint is the one the
// panel's keys move; it shows in bold and is remembered ("teach/joint"), as is the step size
// of the buttons and keys ("teach/step": fine or coarse).
#ifndef SPOONFUL_APP_JOINTJOGBOX_H
#define SPOONFUL_APP_JOINTJOGBOX_H

#include <QGroupBox>
#include <QPointer>

#include <array>

#include "protocol.h"

class QLabel;
class QPushButton;
class QRadioButton;
class QSlider;

namespace spoonful {
class ConsoleModel;
}

namespace spoonful::ui {

class JogRepeater;

class JointJogBox : public QGroupBox {
    Q_OBJECT
public:
    static constexpr int kFineDegrees = 1;
    static constexpr int kCoarseDegrees = 5;

    JointJogBox(spoonful::ConsoleModel *model, JogRepeater *jog, QWidget *parent = nullptr);

    int selected() const { return selected_; } // 1-6
    bool coarse() const;
    void selectJoint(int joint);
    int jointOf(const QObject *slider) const; // 1-6, or 0 for anything but a joint's slider
    // Joint 1-6, direction -1/+1; nothing happens unless the robot can be taught.
    void startJog(int joint, int direction, bool coarse);
    void stopJog();
    void showTelemetry(const spoonful::proto::Telemetry &t);

signals:
    void jointSelected(int joint);
    void jogTaken(); // a button, the slider or a stop took the jog over from a held key

protected:
    void changeEvent(QEvent *event) override;

private:
    void retranslate();
    void onSlider(int joint, int value);

    spoonful::ConsoleModel *model_;
    QPointer<JogRepeater> jog_;
    int selected_ = 1;
    bool updatingSliders_ = false;

    std::array<QLabel *, spoonful::proto::kJoints> name_{};
    std::array<QLabel *, spoonful::proto::kJoints> value_{};
    std::array<QSlider *, spoonful::proto::kJoints> slider_{};
    std::array<QPushButton *, spoonful::proto::kJoints> minus_{}, plus_{};
    QLabel *stepLabel_ = nullptr;
    QRadioButton *fine_ = nullptr, *coarse_ = nullptr;
    QLabel *keysHint_ = nullptr;
};

} // namespace spoonful::ui

#endif
